import type { ExerciseSources } from './types';

/** A student's slerp, written from the lesson's formula (not src/core's code), and a wrong one. */
export const slerp: ExerciseSources = {
  id: 'slerp',
  lesson: 'slerp',
  answer: `function slerp(a: number[], b: number[], t: number): number[] {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  // the shorter arc: go to -b when the keys are more than a half turn apart
  const s = d < 0 ? -1 : 1;
  d = Math.min(1, s * d);
  if (d > 0.9995) {
    const m = a.map((x, i) => x + t * (s * b[i] - x));
    const len = Math.hypot(...m);
    return m.map((x) => x / len);
  }
  const w = Math.acos(d);
  const ka = Math.sin((1 - t) * w) / Math.sin(w);
  const kb = (s * Math.sin(t * w)) / Math.sin(w);
  return [0, 1, 2, 3].map((i) => ka * a[i] + kb * b[i]);
}`,
  wrong: {
    mistake: 'lerp, not normalized: leaves the unit sphere',
    source: `const slerp = (a, b, t) => a.map((x, i) => (1 - t) * x + t * b[i]);`,
  },
};
