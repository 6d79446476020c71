/**
 * Paper and progress, over every lesson the build finds, one test (one lesson
 * load with every figure revealed) a lesson:
 * - print media shows each figure as a still with every label it showed on
 *   screen, inside the still; its plots; every question's explanation;
 * - an answered question survives a reload (and shows on the home page's
 *   card), and "Forget my answers" forgets it.
 * The build output itself (anchors, menu, reading time, oEmbed) is tested in
 * Node: tests/build/pages.test.ts; the storage code in tests/ui/progress.test.ts.
 */
import { expect, openLesson, test, waitForLesson } from './helpers';
import { lessons } from './lessons';

for (const lesson of lessons) {
  test.describe(`lesson ${lesson.slug}`, () => {
    test('prints figures with their labels, plots and answers; remembers an answer across a reload', async ({ page }) => {
      await openLesson(page, lesson.path);

      // Answer the first question rightly (a numeric one with its own answer).
      const q = page.locator('section.question').first();
      const hasQuestion = (await q.count()) > 0;
      if (hasQuestion) {
        if ((await q.getAttribute('data-kind')) === 'choice') await q.locator('input[data-correct="true"]').first().check();
        else await q.locator('input[type=text]').fill(String(await q.getAttribute('data-answer')));
        await q.locator('.question-check').click();
        await expect(q).toHaveAttribute('data-state', 'right');
      }

      // Labels on screen, per figure (the visible ones).
      const onScreen = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('figure[data-figure]')].map((f) => ({
          id: f.dataset.figure!,
          labels: [...f.querySelectorAll<HTMLElement>('.figure-label')].filter((l) => !l.hidden && l.textContent).map((l) => l.textContent!),
        })),
      );
      expect(onScreen.map((f) => f.id)).toEqual(lesson.figures);

      await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      await page.emulateMedia({ media: 'print' });
      const printed = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('figure[data-figure]')].map((f) => {
          const still = f.querySelector<HTMLImageElement>('[data-stage] img.print-still');
          const box = still?.getBoundingClientRect();
          const canvas = f.querySelector('canvas');
          const inside = (r: DOMRect) => !!box && r.left >= box.left - 1 && r.right <= box.right + 1 && r.top >= box.top - 1 && r.bottom <= box.bottom + 1;
          return {
            id: f.dataset.figure!,
            still: !!still && still.complete && still.naturalWidth > 0 && box!.width > 100 && box!.height > 50,
            canvasHidden: !canvas || getComputedStyle(canvas).display === 'none',
            labels: [...f.querySelectorAll<HTMLElement>('.figure-label')]
              .filter((l) => !l.hidden && l.textContent && l.getBoundingClientRect().width > 0 && inside(l.getBoundingClientRect()))
              .map((l) => l.textContent!),
            plots: [...f.querySelectorAll<HTMLElement>('.plot canvas')].filter((c) => c.getBoundingClientRect().height > 0).length,
            plotsOnPage: f.querySelectorAll('.plot canvas').length,
          };
        }),
      );
      for (const [i, p] of printed.entries()) {
        expect(p.still, `${p.id}: a still inside the stage`).toBe(true);
        expect(p.canvasHidden, p.id).toBe(true);
        expect(p.labels, `${p.id}: every label shown on screen is printed over the still`).toEqual(onScreen[i].labels);
        expect(p.plots, `${p.id}: plots print`).toBe(p.plotsOnPage);
      }
      // Every explanation is open and visible on paper.
      const reveals = page.locator('details.question-reveal');
      const n = await reveals.count();
      for (let i = 0; i < n; i++) await expect(reveals.nth(i)).toHaveAttribute('open', '');
      if (n) await expect(reveals.last().locator('p').first()).toBeVisible();
      await page.emulateMedia({ media: 'screen' });
      await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
      if (n > 1) await expect(reveals.nth(1)).not.toHaveAttribute('open', '');

      if (!hasQuestion) return;
      const total = await page.locator('section.question').count();
      const line = `1 of ${total} question${total === 1 ? '' : 's'} answered, 1 right`;
      // The home page's card (no figures there: a cheap load), then the lesson again without revealing figures.
      await page.goto('./');
      await expect(page.locator(`[data-progress="${lesson.slug}"]`)).toHaveText(line);
      await page.goto(lesson.path);
      await waitForLesson(page);
      await expect(q).toHaveAttribute('data-state', 'right');
      const progress = page.locator('[data-lesson-progress]');
      await expect(progress).toContainText(line);
      await progress.getByRole('button', { name: 'Forget my answers' }).click();
      await expect(progress).toBeHidden();
      await expect(q).not.toHaveAttribute('data-state', /./);
      expect(await page.evaluate((slug) => localStorage.getItem(`basic-animation:progress:${slug}`), lesson.slug)).toBeNull();
    });
  });
}
