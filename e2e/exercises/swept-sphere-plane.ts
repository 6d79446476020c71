import type { ExerciseSources } from './types';

/** A student's swept test, written from s(τ) = r on the side the sphere starts, and a wrong one. */
export const sweptSpherePlane: ExerciseSources = {
  id: 'swept-sphere-plane',
  lesson: 'collisions',
  answer: `function sweptSpherePlane(c0: number[], c1: number[], r: number, n: number[], d: number): number {
  const dist = (c: number[]) => n[0] * c[0] + n[1] * c[1] + n[2] * c[2] - d;
  const s0 = dist(c0);
  const s1 = dist(c1);
  if (Math.abs(s0) <= r) return 0;
  // contact is at s = r from the front, s = -r from behind
  const touch = s0 > 0 ? r : -r;
  if (s0 === s1) return Infinity;
  const tau = (s0 - touch) / (s0 - s1);
  return tau >= 0 && tau <= 1 ? tau : Infinity;
}`,
  wrong: {
    mistake: 'the centre, not the surface: τ where the centre reaches the plane',
    source: `function sweptSpherePlane(c0, c1, r, n, d) {
  const s0 = n[0] * c0[0] + n[1] * c0[1] + n[2] * c0[2] - d;
  const s1 = n[0] * c1[0] + n[1] * c1[1] + n[2] * c1[2] - d;
  if (Math.abs(s0) <= r) return 0;
  const tau = s0 / (s0 - s1);
  return tau >= 0 && tau <= 1 ? tau : Infinity;
}`,
  },
};
