/** Exercise slerp (lesson slerp): slerp of unit quaternions along the shorter arc. */
import fc from 'fast-check';
import { slerp as coreSlerp } from '../core/slerp';
import { EPS_INPUT } from '../core/tolerance';
import { normalized, param01, paramInside, unitQuat } from './arbitraries';
import { compareRotation, notUnitQuaternion, notVector, show } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `slerp` (shortest path), returning a new array. */
export function reference(a: number[], b: number[], t: number): number[] {
  return coreSlerp([0, 0, 0, 0], a, b, t) as number[];
}

/**
 * Looser than EPS64 on purpose: a student's small-angle branch may switch to
 * a plain lerp at a threshold of their own (gl-matrix switches at
 * 1 − cos ω < 1e-6, where the lerp is off the sphere by up to about
 * ω²/8 ≈ 2.5e-7); nlerp in place of slerp is off by about 10⁻² at 90°.
 */
const TOL = EPS_INPUT;

/** Pairs the issue names: equal keys, opposite keys, keys a tiny angle apart (either sign). */
const edgePairs: fc.Arbitrary<[number[], number[]]> = fc.oneof(
  unitQuat().map((a) => [a, a.slice()] as [number[], number[]]),
  unitQuat().map((a) => [a, a.map((x) => -x)] as [number[], number[]]),
  fc.tuple(unitQuat(), fc.constantFrom(1e-12, 1e-9, 1e-7, 1e-5), fc.constantFrom(1, -1)).map(
    ([a, e, s]) => [a, normalized([a[0] + e, a[1] - e, a[2], a[3] + e]).map((x) => s * x)] as [number[], number[]],
  ),
  fc.constant([[0, 0, 0, 1], [0, 0, 0, 1]] as [number[], number[]]),
  fc.constant([[0, 0, 0, 1], [0, 0, 0, -1]] as [number[], number[]]),
);

const anyPair = fc.oneof({ arbitrary: fc.tuple(unitQuat(), unitQuat()), weight: 3 }, { arbitrary: edgePairs, weight: 1 });

function withT(pairs: fc.Arbitrary<[number[], number[]]>, t: fc.Arbitrary<number>): fc.Arbitrary<unknown[]> {
  return fc.tuple(pairs, t).map(([[a, b], t]) => [a, b, t]);
}

function sameRotation(fn: StudentFn, input: unknown[]) {
  const [a, b, t] = input as [number[], number[], number];
  const expected = reference(a, b, t);
  const actual = fn(a, b, t);
  const bad = compareRotation(actual, expected, TOL);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'returns a unit quaternion for every t in [0, 1]',
    arbitrary: withT(anyPair, param01()),
    check(fn, input) {
      const [a, b, t] = input as [number[], number[], number];
      const actual = fn(a, b, t);
      const bad = notUnitQuaternion(actual, TOL);
      return bad ? { expected: 'a quaternion of length 1', actual, message: bad } : null;
    },
  },
  {
    name: 'gives a at t = 0 and b at t = 1 (up to sign)',
    arbitrary: withT(anyPair, fc.constantFrom(0, 1)),
    check: sameRotation,
  },
  {
    name: 'follows the shorter great arc from a to b at constant speed',
    arbitrary: withT(fc.tuple(unitQuat(), unitQuat()), paramInside()),
    check: sameRotation,
  },
  {
    name: 'never gives NaN, also for a = b, a ≈ b and a = −b',
    arbitrary: withT(edgePairs, param01()),
    check(fn, input) {
      const [a, b, t] = input as [number[], number[], number];
      const actual = fn(a, b, t);
      const bad = notVector(actual, 4);
      if (bad) return { expected: show(reference(a, b, t)), actual, message: bad };
      return sameRotation(fn, input);
    },
  },
];

export const exercise: Exercise = {
  id: 'slerp',
  lesson: 'slerp',
  signature: { name: 'slerp', params: ['a', 'b', 't'] },
  task: 'Return the spherical linear interpolation from the unit quaternion a to b at t, along the shorter arc.',
  starter: `function slerp(a, b, t) {
  // The angle between a and b comes from their dot product.
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return a.map((x, i) => (1 - t) * x + t * b[i]);
}
`,
  properties,
  reference,
};
