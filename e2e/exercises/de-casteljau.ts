import type { ExerciseSources } from './types';

/** A student's de Casteljau, written from the lesson's construction (not src/core's code), and a wrong one. */
export const deCasteljau: ExerciseSources = {
  id: 'de-casteljau',
  lesson: 'interpolation',
  answer: `function deCasteljau(points: number[][], t: number): number[] {
  const lerp = (p: number[], q: number[]) => p.map((x, d) => x + t * (q[d] - x));
  let level = points;
  // each round lerps neighbours and leaves one point fewer
  while (level.length > 1) {
    const next: number[][] = [];
    for (let i = 0; i + 1 < level.length; i++) next.push(lerp(level[i], level[i + 1]));
    level = next;
  }
  return level[0].slice();
}`,
  wrong: {
    mistake: 'stops one round early: returns the first of the last two points',
    source: `function deCasteljau(points, t) {
  let level = points.map((p) => p.slice());
  while (level.length > 2) {
    const next = [];
    for (let i = 0; i < level.length - 1; i++) next.push(level[i].map((x, d) => (1 - t) * x + t * level[i + 1][d]));
    level = next;
  }
  return level[0];
}`,
  },
};
