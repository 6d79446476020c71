import type { ExerciseSources } from './types';

/** A student's DLB, written from the lesson's antipodality rule and its normalization (not src/core's code), and a wrong one. */
export const blendDualQuaternions: ExerciseSources = {
  id: 'blend-dual-quaternions',
  lesson: 'lbs-vs-dqs',
  answer: `function blendDualQuaternions(dqs: number[][], weights: number[]): number[] {
  // the pivot: the influence of largest weight, the first of equals
  let pivot = 0;
  weights.forEach((w, k) => { if (w > weights[pivot]) pivot = k; });
  const p = dqs[pivot];
  const sum = [0, 0, 0, 0, 0, 0, 0, 0];
  dqs.forEach((q, k) => {
    const dot = q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3];
    const w = dot < 0 ? -weights[k] : weights[k];
    for (let i = 0; i < 8; i++) sum[i] += w * q[i];
  });
  // divide all eight by the real part's length (the translation 2·d·r* survives)
  const len = Math.hypot(sum[0], sum[1], sum[2], sum[3]);
  return sum.map((x) => x / len);
}`,
  wrong: {
    mistake: 'no antipodality: q and −q cancel',
    source: `function blendDualQuaternions(dqs, weights) {
  const sum = [0, 0, 0, 0, 0, 0, 0, 0];
  dqs.forEach((q, k) => { for (let i = 0; i < 8; i++) sum[i] += weights[k] * q[i]; });
  const len = Math.hypot(sum[0], sum[1], sum[2], sum[3]);
  return sum.map((x) => x / len);
}`,
    shows: 'either',
  },
};
