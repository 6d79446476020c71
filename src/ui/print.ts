/**
 * Printing a lesson: the page runtime (page.ts) puts a still image of each
 * mounted canvas next to its stage before printing; this moves that still into
 * the stage, under the figure's labels (positioned in percent, so they stay
 * on their points at the printed size), and opens every question's answer and
 * explanation for the paper copy, closing again those the reader had closed.
 * Runs after mountLessonPage, so its beforeprint handler comes second.
 */
export function preparePrint(doc: Document): void {
  let opened: HTMLDetailsElement[] = [];
  window.addEventListener('beforeprint', () => {
    for (const img of doc.querySelectorAll<HTMLImageElement>('figure[data-figure] img.print-still')) {
      const stage = img.closest('figure')?.querySelector<HTMLElement>('[data-stage]');
      if (stage && img.parentElement !== stage) stage.prepend(img);
    }
    opened = [...doc.querySelectorAll<HTMLDetailsElement>('details.question-reveal:not([open])')];
    for (const d of opened) d.open = true;
  });
  window.addEventListener('afterprint', () => {
    for (const d of opened) d.open = false;
    opened = [];
  });
}
