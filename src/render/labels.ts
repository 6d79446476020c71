/**
 * Text labels over a canvas (point names, axis names): HTML spans in an
 * overlay, positioned through the CSSOM (allowed by the strict CSP), never
 * drawn into the WebGL canvas. aria-hidden: the figure's description and
 * readouts carry the same information for screen readers.
 *
 * Positions are percentages of the overlay, so the labels stay on their points
 * when the picture is shown at another size: the print still (print.ts) is the
 * canvas's image scaled to the printed page's width.
 */
export class Labels {
  private readonly layer: HTMLElement;
  private readonly spans: HTMLSpanElement[] = [];
  private used = 0;
  private width = 0;
  private height = 0;

  constructor(host: HTMLElement) {
    this.layer = document.createElement('div');
    this.layer.className = 'figure-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    host.appendChild(this.layer);
  }

  /** Call before placing this frame's labels. */
  begin(): void {
    this.used = 0;
    this.width = this.layer.clientWidth;
    this.height = this.layer.clientHeight;
  }

  /** A label at CSS pixel (x, y) from the canvas top left. */
  add(text: string, x: number, y: number, className = ''): void {
    let span = this.spans[this.used];
    if (!span) {
      span = document.createElement('span');
      this.spans.push(span);
      this.layer.appendChild(span);
    }
    if (span.textContent !== text) span.textContent = text;
    const cls = `figure-label ${className}`.trim();
    if (span.className !== cls) span.className = cls;
    if (this.width > 0 && this.height > 0) {
      span.style.left = `${((Math.round(x) / this.width) * 100).toFixed(3)}%`;
      span.style.top = `${((Math.round(y) / this.height) * 100).toFixed(3)}%`;
    } else {
      span.style.left = `${Math.round(x)}px`;
      span.style.top = `${Math.round(y)}px`;
    }
    span.hidden = false;
    this.used++;
  }

  /** A label at world point (x, y, z) of a view, offset by (dx, dy) CSS px. */
  at(view: { toPixel(out: number[], x: number, y?: number, z?: number): number[] }, text: string, x: number, y: number, z = 0, dx = 0, dy = 0, className = ''): void {
    view.toPixel(this.px, x, y, z);
    this.add(text, this.px[0] + dx, this.px[1] + dy, className);
  }

  /** Like at(), but only when the point falls inside the view (a label that would float off it is left out). */
  atInside(view: { toPixel(out: number[], x: number, y?: number, z?: number): number[]; contains(px: number, py: number): boolean }, text: string, x: number, y: number, z = 0, dx = 0, dy = 0, className = ''): void {
    view.toPixel(this.px, x, y, z);
    if (view.contains(this.px[0], this.px[1])) this.add(text, this.px[0] + dx, this.px[1] + dy, className);
  }

  private readonly px = [0, 0];

  /** Hides the labels not placed since begin(). */
  end(): void {
    for (let i = this.used; i < this.spans.length; i++) this.spans[i].hidden = true;
  }

  dispose(): void {
    this.layer.remove();
  }
}
