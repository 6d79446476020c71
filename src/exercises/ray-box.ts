/** Exercise ray-box (lesson bvh): where a ray enters an axis-aligned box. */
import fc from 'fast-check';
import { rayBox as coreRayBox } from '../core/bvh';
import { EPS64 } from '../core/tolerance';
import { between, coord, vec } from './arbitraries';
import { compareNumber } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `rayBox` (it already returns a number). */
export function reference(origin: number[], dir: number[], min: number[], max: number[]): number {
  return coreRayBox(origin, dir, min, max);
}

/** A box: its min corner and sizes ≥ 0.5 (flat boxes are in the constants). */
const box = fc.tuple(vec(3, 5), fc.array(between(0.5, 4), { minLength: 3, maxLength: 3 })).map(([lo, size]) => [lo, lo.map((x, i) => x + size[i])]);

/**
 * A direction with components in [−1, 1], some set to 0 or −0. A component
 * shrinks to 0, 1 or −1 first: with those, (bound − o)/dir is exact however it
 * is computed, so a shrunk case reads [0, 0, 1] rather than [0, 0, 1e-6].
 */
const component = fc.oneof({ withCrossShrink: true }, fc.constantFrom(0, 1, -1), coord(1));
const dir = fc
  .tuple(fc.array(component, { minLength: 3, maxLength: 3 }), fc.array(fc.constantFrom('keep', 'keep', 'zero', 'negzero'), { minLength: 3, maxLength: 3 }))
  .map(([d, z]) => d.map((x, i) => (z[i] === 'zero' ? 0 : z[i] === 'negzero' ? -0 : x)))
  .filter((d) => d.some((x) => x !== 0));

/**
 * Where a point lies across the box on each axis, −1 (min) to 1 (max), kept
 * off the faces: a ray aimed exactly at an edge, or an origin exactly on the
 * surface, is a tie that round-off decides (the exact ones are constants).
 */
const across = vec(3, 0.999);

/** Rays aimed at a point of the box (most hit), and rays in any direction (most miss). */
const generic: fc.Arbitrary<unknown[]> = fc.oneof(
  fc.tuple(vec(3, 10), box, across, between(0.2, 3)).map(([o, [lo, hi], f, k]) => {
    const target = lo.map((x, i) => x + ((f[i] + 1) / 2) * (hi[i] - x));
    return [o, target.map((x, i) => (x - o[i]) * k), lo, hi];
  }),
  fc.tuple(vec(3, 10), dir, box).map(([o, d, [lo, hi]]) => [o, d, lo, hi]),
);

/**
 * Zero components of dir with the origin exactly on that slab's plane (0/0 in
 * a slab test), and next to it; exact numbers, so no round-off decides.
 */
const zeroComponent: unknown[][] = [
  [[0, 0.5, -2], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // on the plane x = min.x, sliding along it: enters at t = 2
  [[1, 0.5, -2], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // on x = max.x: t = 2
  [[1, 1, -2], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // along an edge: t = 2
  [[0, 0.5, -2], [-0, 0, 1], [0, 0, 0], [1, 1, 1]], // −0 on the plane: t = 2
  [[-0.5, 0.5, -2], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // beside the slab: a miss
  [[0.5, 0.5, -2], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // inside the slab: t = 2
  [[0, 0, 0], [0, 0, 1], [0, 0, 0], [1, 1, 1]], // at a corner, on three planes: inside, 0
  [[-3, 0, 0.5], [1, 0, 0], [0, 0, 0], [2, 2, 2]], // along the face y = 0: t = 3
  [[-3, 2, 0.5], [2, 0, 0], [0, 0, 0], [2, 2, 2]], // along the face y = max.y: t = 1.5
  [[-3, 2, 2], [1, 0, -0], [0, 0, 0], [2, 2, 2]], // along an edge, with −0: t = 3
  [[0.5, 0, 3], [0, 0, -1], [0, 0, 0], [1, 0, 1]], // a flat box (min.y = max.y), origin on its plane: t = 2
];

const inside: fc.Arbitrary<unknown[]> = fc
  .tuple(box, across, dir)
  .map(([[lo, hi], f, d]) => [lo.map((x, i) => x + ((f[i] + 1) / 2) * (hi[i] - x)), d, lo, hi]);

const insideExact: unknown[][] = [
  [[0.5, 0.5, 0.5], [1, 0, 0], [0, 0, 0], [1, 1, 1]],
  [[1, 0.5, 0.5], [1, 0, 0], [0, 0, 0], [1, 1, 1]], // on the face it leaves through
  [[0, 0.5, 0.5], [1, 0, 0], [0, 0, 0], [1, 1, 1]], // on the face it entered by
  [[0.5, 0.5, 0.5], [-1, -1, -1], [0, 0, 0], [1, 1, 1]],
];

/** The box behind the ray: dir points away from every point of it. */
const behind: fc.Arbitrary<unknown[]> = fc.tuple(box, across, between(0.5, 5)).map(([[lo, hi], f, k]) => {
  const o = lo.map((x, i) => x + ((f[i] + 1) / 2) * (hi[i] - x));
  o[0] = hi[0] + k; // in front of the max.x face
  return [o, [1, f[1] * 0.1, f[2] * 0.1], lo, hi];
});

const behindExact: unknown[][] = [
  [[2, 0.5, 0.5], [1, 0, 0], [0, 0, 0], [1, 1, 1]],
  [[-2, -2, -2], [-1, -1, -1], [0, 0, 0], [1, 1, 1]],
  [[0.5, 0.5, -1], [0, 0, -1], [0, 0, 0], [1, 1, 1]],
];

function agrees(fn: StudentFn, input: unknown[]) {
  const [o, d, lo, hi] = input as number[][];
  const expected = reference(o, d, lo, hi);
  const actual = fn(o, d, lo, hi);
  // t = (bound − o)/dir: round-off relative to the coordinates over the smallest non-zero |dir|.
  const dmin = Math.min(...d.map(Math.abs).filter((x) => x > 0));
  const bad = compareNumber(actual, expected, EPS64, 20 / dmin);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'gives the t ≥ 0 at which the ray enters the box, or Infinity when it misses',
    arbitrary: fc.oneof({ arbitrary: generic, weight: 4 }, { arbitrary: fc.constantFrom(...zeroComponent, ...insideExact, ...behindExact), weight: 1 }),
    check: agrees,
  },
  {
    name: 'gives 0 when the origin is inside the box or on its surface',
    arbitrary: fc.oneof(inside, fc.constantFrom(...insideExact, zeroComponent[6])),
    check: agrees,
  },
  {
    name: 'works when a component of dir is 0 (or −0), also with the origin on that slab’s plane',
    arbitrary: fc.oneof(
      fc.constantFrom(...zeroComponent),
      fc.tuple(vec(3, 10), dir, box, fc.integer({ min: 0, max: 2 })).map(([o, d, [lo, hi], k]) => {
        const dd: number[] = [...(d as number[])];
        dd[k] = 0;
        if (!dd.some((x) => x !== 0)) dd[(k + 1) % 3] = 1;
        return [o, dd, lo, hi];
      }),
    ),
    check: agrees,
  },
  {
    name: 'gives Infinity for a box behind the ray',
    arbitrary: fc.oneof(behind, fc.constantFrom(...behindExact)),
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'ray-box',
  lesson: 'bvh',
  signature: { name: 'rayBox', params: ['origin', 'dir', 'min', 'max'] },
  task: 'Return the t ≥ 0 at which the ray origin + t·dir enters the closed box [min, max]: 0 when the origin is inside, Infinity when it misses.',
  starter: `function rayBox(origin, dir, min, max) {
  // Slabs: on each axis the ray is between the two planes for an interval of t.
  let tNear = 0;
  let tFar = Infinity;
  return tNear;
}
`,
  properties,
  reference,
};
