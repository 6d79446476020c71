/**
 * What a figure says about its input: the touch hint, the canvas's accessible
 * description, and the announcement after a keyboard edit. Pure: tested in Node.
 */
import type { StageInput } from '../render/stage';
import { formatNumber } from './format';
import { displayValue, stepDigits, type ParamSpec } from './params';

/** The touch hint of a canvas: which gesture drags, orbits or scrolls (empty when the canvas takes none). */
export function touchHint(input: Pick<StageInput, 'drag' | 'orbit'>): string {
  if (input.drag && input.orbit) return 'Touch a point to drag it; drag sideways elsewhere to turn the view. Swipe up or down to scroll the page.';
  if (input.drag) return 'Touch a point and drag to move it. Swipe anywhere else to scroll the page.';
  if (input.orbit) return 'Drag sideways to turn the view. Swipe up or down to scroll the page.';
  return '';
}

/** What the canvas's accessible description says it takes (pointer and keys). */
export function inputDescription(input: StageInput): string {
  const parts: string[] = ['Interactive figure.'];
  if (input.drag) parts.push('Drag a point to move it; the number fields in the controls move the points from the keyboard.');
  if (input.orbit) parts.push('Drag to turn the view (on a touch screen, drag sideways).');
  parts.push(...input.keys);
  return parts.join(' ');
}

/** Says what a keyboard edit changed: the parameter (the rows of a point list that moved) and the figure's readouts. */
export function editAnnouncement(spec: ParamSpec, before: unknown, after: unknown, readouts: readonly { label: string; value: string }[] = []): string {
  let what: string;
  if (spec.type === 'points') {
    const a = (before ?? []) as number[][];
    const b = after as number[][];
    const moved = b
      .map((p, i) => ({ p, i }))
      .filter(({ p, i }) => !a[i] || p.some((c, d) => c !== a[i][d]))
      .map(({ p, i }) => `${spec.rowLabels?.[i] ?? String(i + 1)}: ${p.map((c, d) => `${spec.axes[d]} ${formatNumber(c, stepDigits(spec.step))}`).join(', ')}`);
    what = `${spec.label}, ${moved.length ? moved.join('; ') : 'unchanged'}.`;
  } else {
    what = `${spec.label}: ${displayValue(spec, after)}.`;
  }
  const r = readouts.map((it) => `${it.label} ${it.value}`).join('; ');
  return r ? `${what} ${r}.` : what;
}
