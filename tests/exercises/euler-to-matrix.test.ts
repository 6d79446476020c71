import { exercise } from '../../src/exercises/euler-to-matrix';
import { gradesExercise } from './harness';
import { rejectsStarter } from './rejects-starter';

type M = number[];

/** Row-major 3×3 product, the way it is written on paper. */
const mul = (a: M[], b: M[]): M[] => a.map((row) => [0, 1, 2].map((c) => row[0] * b[0][c] + row[1] * b[1][c] + row[2] * b[2][c]));
const columnMajor = (r: M[]): M => [0, 1, 2].flatMap((c) => [r[0][c], r[1][c], r[2][c]]);
const rowMajor = (r: M[]): M => r.flat();

/** The three axis matrices written out by hand, rows first (right-handed). */
function axisRows(axis: string, t: number): M[] {
  const c = Math.cos(t);
  const s = Math.sin(t);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

/** The turns in the order they are applied to a point, each multiplied on the left. */
function applied(turns: [string, number][], rows = axisRows): M[] {
  return turns.reduce<M[]>((r, [axis, t]) => mul(rows(axis, t), r), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
}

/** Fixed axes apply the letters in order; moving axes in the reverse order (the last turn is the innermost). */
function turnsOf(angles: number[], sequence: string): [string, number][] {
  const turns = sequence.split('').map((l, i) => [l.toLowerCase(), angles[i]] as [string, number]);
  return sequence === sequence.toLowerCase() ? turns : turns.reverse();
}

/** Through a quaternion: the product of the three half-angle quaternions, then its matrix. */
function viaQuaternion(angles: number[], sequence: string): M {
  const q = (axis: string, t: number) => {
    const v = [0, 0, 0];
    v['xyz'.indexOf(axis)] = Math.sin(t / 2);
    return [...v, Math.cos(t / 2)];
  };
  const qmul = (a: M, b: M) => [
    a[3] * b[0] + b[3] * a[0] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] + b[3] * a[1] + a[2] * b[0] - a[0] * b[2],
    a[3] * b[2] + b[3] * a[2] + a[0] * b[1] - a[1] * b[0],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
  const [x, y, z, w] = turnsOf(angles, sequence).reduce<M>((acc, [axis, t]) => qmul(q(axis, t), acc), [0, 0, 0, 1]);
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y),
  ];
}

const ONE_TURN = 'gives the matrix of one right-handed turn about x, y or z when the other two angles are 0, column-major';
const ORDER = 'multiplies the three turns in the order of the sequence: fixed axes (lowercase) put the last turn on the left, moving axes (uppercase) on the right';
const TWIN = 'gives fixed-axes ijk with angles (a, b, c) the same matrix as moving-axes KJI with (c, b, a)';

gradesExercise(
  exercise,
  {
    'the turns applied one by one, each multiplied on the left, rows first then stored by columns': (angles: number[], sequence: string) =>
      columnMajor(applied(turnsOf(angles, sequence))),
    'the product of the half-angle quaternions, then its matrix': viaQuaternion,
  },
  {
    'multiplies the three axis rotations in the opposite order': [
      (angles: number[], sequence: string) => columnMajor(applied(turnsOf(angles, sequence).reverse())),
      ORDER,
    ],
    'transposed axis matrices (each turn by −angle)': [
      (angles: number[], sequence: string) => columnMajor(applied(turnsOf(angles, sequence), (axis, t) => axisRows(axis, -t))),
      ONE_TURN,
    ],
    'returns the matrix row-major': [(angles: number[], sequence: string) => rowMajor(applied(turnsOf(angles, sequence))), ONE_TURN],
    'ignores the case: every sequence as moving axes': [
      (angles: number[], sequence: string) => columnMajor(applied(turnsOf(angles, sequence.toUpperCase()))),
      TWIN,
    ],
    'fixed axes with the letters reversed but not the angles (the first angle on the outer ring)': [
      (angles: number[], sequence: string) => {
        if (sequence === sequence.toUpperCase()) return columnMajor(applied(turnsOf(angles, sequence)));
        const reversed = sequence.split('').reverse().join('').toUpperCase();
        return columnMajor(applied(turnsOf(angles, reversed)));
      },
      TWIN,
    ],
    'R_y written with the sign pattern of R_x and R_z (−sin above the diagonal)': [
      (angles: number[], sequence: string) =>
        columnMajor(
          applied(turnsOf(angles, sequence), (axis, t) =>
            axis === 'y' ? [[Math.cos(t), 0, -Math.sin(t)], [0, 1, 0], [Math.sin(t), 0, Math.cos(t)]] : axisRows(axis, t),
          ),
        ),
      ONE_TURN,
    ],
    'takes the angles as degrees': [
      (angles: number[], sequence: string) => columnMajor(applied(turnsOf(angles.map((a) => (a * Math.PI) / 180), sequence))),
      ONE_TURN,
    ],
  },
);

rejectsStarter(exercise);
