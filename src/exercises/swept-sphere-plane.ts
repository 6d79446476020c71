/** Exercise swept-sphere-plane (lesson collisions): first time of contact of a moving sphere with a plane, from either side. */
import fc from 'fast-check';
import { sweptSpherePlane } from '../core/collision';
import { EPS64 } from '../core/tolerance';
import { between, coord, evenly, unit, vec } from './arbitraries';
import { compareNumber } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `sweptSpherePlane` (it already returns a number). */
export function reference(c0: number[], c1: number[], r: number, n: number[], d: number): number {
  return sweptSpherePlane(c0, c1, r, n, d);
}

/** The centre at signed distance s from the plane n·x = d, shifted along the plane by u. */
function at(n: number[], d: number, s: number, u: number[]): number[] {
  const k = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  return [0, 1, 2].map((i) => (d + s) * n[i] + u[i] - k * n[i]);
}

/**
 * A step with the signed distances s0 and s1 of its ends drawn by `dist` (given r).
 * r ≥ 0.1 and the generated distances keep clear of ±r by a margin (or are
 * drawn by `evenly`, which has no constants such as ±1 to meet r = 1): the
 * exact boundaries (touching at the start or the end) are constants, where
 * no round-off of the centre can tip the answer.
 */
function step(dist: (r: number) => fc.Arbitrary<[number, number]>): fc.Arbitrary<unknown[]> {
  return fc
    .tuple(unit(3), coord(5), between(0.1, 3), vec(3, 5), vec(3, 5))
    .chain(([n, d, r, u0, u1]) => dist(r).map(([s0, s1]) => [at(n, d, s0, u0), at(n, d, s1, u1), r, n, d]));
}

/**
 * Steps against an axis plane (n = ±eₖ) with integer offsets and r ∈ {½, 1, 2}:
 * every signed distance and τ is then exact in any way of computing it, so an
 * exact tie (touching at the start or the end) cannot be decided by
 * round-off, and a failing case shrinks to small whole numbers.
 */
const axisStep: fc.Arbitrary<unknown[]> = fc
  .tuple(
    fc.integer({ min: 0, max: 2 }),
    fc.constantFrom(1, -1),
    fc.integer({ min: -3, max: 3 }),
    fc.integer({ min: -6, max: 6 }),
    fc.integer({ min: -6, max: 6 }),
    fc.constantFrom(1, 0.5, 2),
    fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 6, maxLength: 6 }),
  )
  .map(([k, sign, d, s0, s1, r, u]) => {
    const n = [0, 0, 0];
    n[k] = sign;
    const c = (s: number, o: number) => [0, 1, 2].map((i) => (i === k ? sign * (d + s) : u[o + i]));
    return [c(s0, 0), c(s1, 3), r, n, d];
  });

/** Exact cases on the plane y = 0 (n = [0, 1, 0]): touching at the start or the end, from above and below. */
const exact: unknown[][] = [
  [[0, 1, 0], [0, -3, 0], 1, [0, 1, 0], 0], // touching at the start, from the front
  [[2, -1, 0], [2, 3, 0], 1, [0, 1, 0], 0], // touching at the start, from behind
  [[0, 0.5, 0], [4, 0.5, 0], 1, [0, 1, 0], 0], // cutting the plane and moving along it
  [[0, 3, 0], [0, 1, 0], 1, [0, 1, 0], 0], // touching exactly at the end of the step
  [[0, -3, 0], [0, -1, 0], 1, [0, 1, 0], 0], // the same from behind
  [[0, 3, 0], [0, -3, 0], 1, [0, 1, 0], 0], // through the plane: contact at τ = 1/3
  [[0, -3, 0], [0, 3, 0], 1, [0, 1, 0], 0], // the same from behind
  [[0, 3, 0], [5, 3, 0], 1, [0, 1, 0], 0], // parallel and clear
  [[0, 2, 0], [0, 5, 0], 1, [0, 1, 0], 0], // moving away
  [[0, 2, 0], [0, 1.5, 0], 1, [0, 1, 0], 0], // approaching, but the step ends short
  [[0, 0, 0], [0, 0, 0], 0, [0, 0, 1], 0], // a point on the plane, not moving
];

function agrees(fn: StudentFn, input: unknown[]) {
  const [c0, c1, r, n, d] = input as [number[], number[], number, number[], number];
  const expected = reference(c0, c1, r, n, d);
  const actual = fn(c0, c1, r, n, d);
  // τ = Δs / (s0 − s1): its round-off grows as the step's motion along n shrinks.
  const s0 = n[0] * c0[0] + n[1] * c0[1] + n[2] * c0[2] - d;
  const s1 = n[0] * c1[0] + n[1] * c1[1] + n[2] * c1[2] - d;
  const scale = (10 + Math.abs(d) + r) / Math.max(Math.abs(s0 - s1), 1e-3);
  const bad = compareNumber(actual, expected, EPS64, scale);
  return bad ? { expected, actual, message: bad } : null;
}

const far = (r: number) => fc.oneof(between(r * 1.01 + 0.01, 10), between(-10, -r * 1.01 - 0.01));

const properties: Property[] = [
  {
    name: 'gives the first τ in [0, 1] at which the sphere touches the plane, from either side',
    arbitrary: fc.oneof(
      { arbitrary: axisStep, weight: 3 },
      { arbitrary: step(() => fc.tuple(evenly(-10, 10), evenly(-10, 10))), weight: 1 },
      { arbitrary: fc.constantFrom(...exact), weight: 1 },
    ),
    check: agrees,
  },
  {
    name: 'gives 0 when the sphere already touches or cuts the plane at the start',
    arbitrary: fc.oneof(
      step((r) => fc.tuple(between(-0.999 * r, 0.999 * r), coord())),
      fc.constantFrom(...exact.slice(0, 3)),
    ),
    check: agrees,
  },
  {
    name: 'gives Infinity when the sphere stays clear for the whole step (also moving parallel or away)',
    arbitrary: fc.oneof(
      step((r) => far(r).chain((s0) => fc.tuple(fc.constant(s0), s0 > 0 ? between(r * 1.01 + 0.01, 10) : between(-10, -r * 1.01 - 0.01)))),
      fc.constantFrom(...exact.slice(7)),
    ),
    check: agrees,
  },
  {
    name: 'finds the contact coming from behind the plane (n·c < d) as well as from the front',
    arbitrary: fc.oneof(
      step((r) => fc.tuple(between(-10, -r * 1.01 - 0.01), between(-0.99 * r, 10))),
      fc.constantFrom(exact[4], exact[6]),
    ),
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'swept-sphere-plane',
  lesson: 'collisions',
  signature: { name: 'sweptSpherePlane', params: ['c0', 'c1', 'r', 'n', 'd'] },
  task: 'Return the first τ in [0, 1] at which the sphere of radius r moving from c0 to c1 touches the plane n·x = d (from either side): 0 if it touches at the start, Infinity if it never does in the step.',
  starter: `function sweptSpherePlane(c0, c1, r, n, d) {
  // The signed distance of the centre from the plane, at the start and at the end.
  const s0 = n[0] * c0[0] + n[1] * c0[1] + n[2] * c0[2] - d;
  const s1 = n[0] * c1[0] + n[1] * c1[1] + n[2] * c1[2] - d;
  return Infinity;
}
`,
  properties,
  reference,
};
