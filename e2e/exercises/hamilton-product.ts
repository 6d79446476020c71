import type { ExerciseSources } from './types';

/** A student's Hamilton product, written from the lesson's scalar-and-vector formula (not src/core's code), and a wrong one. */
export const hamiltonProduct: ExerciseSources = {
  id: 'hamilton-product',
  lesson: 'quaternions',
  answer: `function multiply(a: number[], b: number[]): number[] {
  const s1 = a[3], s2 = b[3];
  const v1 = a.slice(0, 3), v2 = b.slice(0, 3);
  const dot = v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2];
  const cross = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
  // (s1 s2 − v1·v2, s1 v2 + s2 v1 + v1 × v2), stored [x, y, z, w]
  const v = [0, 1, 2].map((i) => s1 * v2[i] + s2 * v1[i] + cross[i]);
  return [v[0], v[1], v[2], s1 * s2 - dot];
}`,
  wrong: {
    mistake: 'reads quaternions as [w, x, y, z], the scalar first',
    source: `function multiply(a, b) {
  const [s1, x1, y1, z1] = a;
  const [s2, x2, y2, z2] = b;
  return [
    s1 * s2 - x1 * x2 - y1 * y2 - z1 * z2,
    s1 * x2 + x1 * s2 + y1 * z2 - z1 * y2,
    s1 * y2 + y1 * s2 + z1 * x2 - x1 * z2,
    s1 * z2 + z1 * s2 + x1 * y2 - y1 * x2,
  ];
}`,
  },
};
