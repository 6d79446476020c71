/** Exercise hamilton-product (lesson quaternions): the Hamilton product a·b of quaternions [x, y, z, w]. */
import fc from 'fast-check';
import * as quat from '../core/quaternion';
import { EPS64 } from '../core/tolerance';
import { niceVec, unitQuat } from './arbitraries';
import { compareVector } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `multiply`, returning a new array. */
export function reference(a: number[], b: number[]): number[] {
  return quat.multiply([0, 0, 0, 0], a, b) as number[];
}

const I = [1, 0, 0, 0];
const J = [0, 1, 0, 0];
const K = [0, 0, 1, 0];
const ONE = [0, 0, 0, 1];
const basis = [I, J, K, ONE];
/** Every ordered pair of 1, i, j, k (and their negatives for a few). */
const basisPairs = basis.flatMap((a) => basis.map((b) => [a, b] as unknown[]));

function agrees(fn: StudentFn, input: unknown[]) {
  const [a, b] = input as [number[], number[]];
  const expected = reference(a, b);
  const actual = fn(a, b);
  const scale = Math.max(1, quat.norm(a) * quat.norm(b));
  const bad = compareVector(actual, expected, EPS64, scale);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'gives the Hamilton product a·b of any two quaternions (not only unit ones)',
    arbitrary: fc.oneof(fc.tuple(niceVec(4, 3), niceVec(4, 3)), fc.constantFrom(...basisPairs)),
    check: agrees,
  },
  {
    name: 'follows the rules of 1, i, j, k: i·j = k, j·i = −k, i·i = −1, 1·q = q',
    arbitrary: fc.constantFrom(...basisPairs),
    check: agrees,
  },
  {
    name: 'for unit quaternions, rotating by a·b is rotating by b first, then by a',
    arbitrary: fc.tuple(unitQuat(), unitQuat()),
    check(fn, input) {
      const [a, b] = input as [number[], number[]];
      const ab = fn(a, b);
      const bad = compareVector(ab, reference(a, b), EPS64);
      if (!bad) return null;
      const p = [1, 2, 3];
      const expected = quat.rotatePoint([0, 0, 0], a, quat.rotatePoint([0, 0, 0], b, p));
      const actual = Array.isArray(ab) && ab.length === 4 ? Array.from(quat.rotatePoint([0, 0, 0], ab, p)) : ab;
      return { expected, actual, message: `the point [1, 2, 3] rotated by your a·b: ${bad}` };
    },
  },
];

export const exercise: Exercise = {
  id: 'hamilton-product',
  lesson: 'quaternions',
  signature: { name: 'multiply', params: ['a', 'b'] },
  task: 'Return the Hamilton product a·b of the quaternions a and b (as a rotation: b first, then a).',
  starter: `function multiply(a, b) {
  // Quaternions are [x, y, z, w]: the vector part first, then the scalar.
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [0, 0, 0, aw * bw];
}
`,
  properties,
  reference,
};
