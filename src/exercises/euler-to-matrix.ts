/** Exercise euler-to-matrix (lesson gimbal-lock): the rotation matrix of three Euler angles in one of the twelve sequences. */
import fc from 'fast-check';
import { EULER_SEQUENCES, eulerToMat3, type EulerSequence } from '../core/euler';
import { EPS64 } from '../core/tolerance';
import { evenly } from './arbitraries';
import { compareVector, show } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `eulerToMat3`, returning a new array of 9 numbers (column-major). */
export function reference(angles: number[], sequence: EulerSequence): number[] {
  return eulerToMat3(new Array<number>(9).fill(0), angles, sequence) as number[];
}

const FIXED = EULER_SEQUENCES.filter((s) => s === s.toLowerCase());

/**
 * An angle in radians: whole radians first (a failing case shrinks to 1 rad
 * rather than 0.73), any angle in [−π, π], and the lock and half-turn as constants.
 */
const angle = fc.oneof(
  { withCrossShrink: true },
  fc.integer({ min: -3, max: 3 }),
  { arbitrary: evenly(-Math.PI, Math.PI), weight: 2 },
  fc.constantFrom(Math.PI / 2, -Math.PI / 2, Math.PI, Math.PI / 4),
);
/** An angle that is not 0 (nor nearly): a failing case shrinks to 1 rad, not to a tiny angle that round-off decides. */
const turn = fc.oneof(
  { withCrossShrink: true },
  fc.integer({ min: 1, max: 3 }),
  fc.integer({ min: -3, max: -1 }),
  { arbitrary: evenly(-Math.PI, Math.PI).filter((a) => Math.abs(a) > 0.05), weight: 2 },
  fc.constantFrom(Math.PI / 2, -Math.PI / 2, Math.PI, Math.PI / 4),
);
const turns = fc.array(turn, { minLength: 3, maxLength: 3 });
const sequence = fc.constantFrom(...EULER_SEQUENCES);

/** One angle not 0 (the other two 0): one turn about one axis. */
const oneTurn: fc.Arbitrary<unknown[]> = fc
  .tuple(fc.integer({ min: 0, max: 2 }), turn, sequence)
  .map(([slot, a, seq]) => [[0, 1, 2].map((i) => (i === slot ? a : 0)), seq]);

/** Three turns, and a few exact triples, in any of the twelve sequences. */
const threeTurns: fc.Arbitrary<unknown[]> = fc.oneof(
  { arbitrary: fc.tuple(turns, sequence), weight: 4 },
  fc.tuple(fc.constantFrom([1, 1, 1], [Math.PI / 2, Math.PI / 2, 0], [0.5, -1, 2]), sequence),
);

/** The middle angle at a lock (±π/2), or angles beyond ±π: the formula holds there too. */
const lockAndBeyond: fc.Arbitrary<unknown[]> = fc.oneof(
  fc.tuple(angle, fc.constantFrom(Math.PI / 2, -Math.PI / 2), angle, sequence).map(([a, b, c, seq]) => [[a, b, c], seq]),
  fc.tuple(fc.array(fc.oneof(evenly(-12, 12), fc.constantFrom(2 * Math.PI, -7, 10)), { minLength: 3, maxLength: 3 }), sequence),
);

function agrees(fn: StudentFn, input: unknown[]) {
  const [a, seq] = input as [number[], EulerSequence];
  const expected = reference(a, seq);
  const actual = fn(a, seq);
  const bad = compareVector(actual, expected, EPS64);
  return bad ? { expected, actual, message: `${bad} (element (row i, column j) is at index 3j + i)` } : null;
}

const properties: Property[] = [
  {
    name: 'gives the matrix of one right-handed turn about x, y or z when the other two angles are 0, column-major',
    arbitrary: oneTurn,
    check: agrees,
  },
  {
    name: 'multiplies the three turns in the order of the sequence: fixed axes (lowercase) put the last turn on the left, moving axes (uppercase) on the right',
    arbitrary: threeTurns,
    check: agrees,
  },
  {
    name: 'gives fixed-axes ijk with angles (a, b, c) the same matrix as moving-axes KJI with (c, b, a)',
    arbitrary: fc.tuple(turns, fc.constantFrom(...FIXED)).map(([a, s]): unknown[] => [a, s]),
    check(fn, input) {
      const bad = agrees(fn, input);
      if (bad) return bad;
      const [[a, b, c], seq] = input as [number[], string];
      const twin = seq.split('').reverse().join('').toUpperCase() as EulerSequence;
      const expected = reference([c, b, a], twin);
      const actual = fn([c, b, a], twin);
      const off = compareVector(actual, expected, EPS64);
      return off ? { expected, actual, message: `for ${twin} with ${show([c, b, a])}, the twin of ${seq} with ${show([a, b, c])}: ${off}` } : null;
    },
  },
  {
    name: 'gives the rotation at gimbal lock (middle angle ±π/2) and for angles beyond ±π alike',
    arbitrary: lockAndBeyond,
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'euler-to-matrix',
  lesson: 'gimbal-lock',
  signature: { name: 'eulerToMatrix', params: ['angles', 'sequence'] },
  task:
    "Return the 3×3 rotation matrix of the angles [a, b, c] (radians) in the sequence (one of the twelve: lowercase 'xyz' turns about the fixed axes, R = Rz(c)·Ry(b)·Rx(a); uppercase 'XYZ' about the moving axes, R = Rx(a)·Ry(b)·Rz(c)) as 9 numbers, column-major like gl-matrix mat3: element (row i, column j) at index 3j + i.",
  starter: `function eulerToMatrix(angles, sequence) {
  // One right-handed turn per letter; lowercase letters are fixed axes, uppercase moving ones.
  const [a, b, c] = angles;
  return [1, 0, 0, 0, 1, 0, 0, 0, 1];
}
`,
  properties,
  reference,
};
