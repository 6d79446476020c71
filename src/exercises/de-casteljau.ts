/** Exercise de-casteljau (lesson interpolation): a point on a Bézier curve of any degree ≥ 1 and any dimension. */
import fc from 'fast-check';
import { bezier } from '../core/interpolation';
import { EPS64 } from '../core/tolerance';
import { niceCoord, param01, paramInside } from './arbitraries';
import { compareVector } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `bezier` in the exercise's style: points as an array of equal-length arrays, a new array back. */
export function reference(points: number[][], t: number): number[] {
  const dim = points[0].length;
  return bezier(new Array<number>(dim).fill(0), points.flat(), dim, t);
}

const MAX_DEGREE = 6;
const MAX_DIM = 4;

/** A curve of degree 1…6 (degree 1 and 3 also as constants) in 1 to 4 dimensions, and t. */
function curve(degree: fc.Arbitrary<number>, t: fc.Arbitrary<number>): fc.Arbitrary<unknown[]> {
  return fc
    .record({
      degree,
      dim: fc.integer({ min: 1, max: MAX_DIM }),
      coords: fc.array(niceCoord(), { minLength: (MAX_DEGREE + 1) * MAX_DIM, maxLength: (MAX_DEGREE + 1) * MAX_DIM }),
      t,
    })
    .map(({ degree, dim, coords, t }) => [
      Array.from({ length: degree + 1 }, (_, i) => coords.slice(i * dim, (i + 1) * dim)),
      t,
    ]);
}

const anyDegree = fc.oneof(fc.integer({ min: 1, max: MAX_DEGREE }), fc.constantFrom(1, 3));

function agrees(fn: StudentFn, input: unknown[]) {
  const [points, t] = input as [number[][], number];
  const expected = reference(points, t);
  const actual = fn(points, t);
  const scale = Math.max(...points.flat().map(Math.abs));
  const bad = compareVector(actual, expected, EPS64, scale);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'gives the point at t on the curve, for any degree ≥ 1 and points of any dimension',
    arbitrary: curve(anyDegree, param01()),
    check: agrees,
  },
  {
    name: 'starts at the first point (t = 0) and ends at the last (t = 1)',
    arbitrary: curve(anyDegree, fc.constantFrom(0, 1)),
    check: agrees,
  },
  {
    name: 'on a degree 1 curve gives the straight segment (1 − t)·P₀ + t·P₁',
    arbitrary: curve(fc.constant(1), param01()),
    check: agrees,
  },
  {
    name: 'works for degrees other than 3 (2, 4, 5, 6)',
    arbitrary: curve(fc.constantFrom(2, 4, 5, 6), paramInside()),
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'de-casteljau',
  lesson: 'interpolation',
  signature: { name: 'deCasteljau', params: ['points', 't'] },
  task: 'Return the point at t on the Bézier curve with these control points (any degree ≥ 1, any dimension), by repeated linear interpolation.',
  starter: `function deCasteljau(points, t) {
  // Lerp each pair of neighbours at t, then do it again on the new points,
  // until one point is left.
  let level = points.map((p) => p.slice());
  return level[0];
}
`,
  properties,
  reference,
};
