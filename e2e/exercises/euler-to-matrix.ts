import type { ExerciseSources } from './types';

/** A student's Euler-angle matrix, written from the lesson's products of single turns (not src/core's code), and a wrong one. */
export const eulerToMatrix: ExerciseSources = {
  id: 'euler-to-matrix',
  lesson: 'gimbal-lock',
  answer: `function eulerToMatrix(angles: number[], sequence: string): number[] {
  // one right-handed turn about an axis, as rows
  const turn = (axis: string, a: number): number[][] => {
    const c = Math.cos(a), s = Math.sin(a);
    if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
    if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
  };
  const mul = (A: number[][], B: number[][]) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
  const fixed = sequence === sequence.toLowerCase();
  let R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let n = 0; n < 3; n++) {
    const T = turn(sequence[n].toLowerCase(), angles[n]);
    // a fixed axis turns everything so far (left); a moving axis turns the object's own frame (right)
    R = fixed ? mul(T, R) : mul(R, T);
  }
  const out: number[] = [];
  for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) out.push(R[i][j]);
  return out;
}`,
  wrong: {
    mistake: 'treats gimbal lock as undefined: returns the identity when the middle angle is ±π/2',
    source: `function eulerToMatrix(angles, sequence) {
  // at the lock the angles are not unique, so (wrongly) give up on the matrix too
  if (Math.abs(Math.cos(angles[1])) < 1e-12) return [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const turn = (axis, a) => {
    const c = Math.cos(a), s = Math.sin(a);
    if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
    if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
  };
  const mul = (A, B) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
  const fixed = sequence === sequence.toLowerCase();
  let R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let n = 0; n < 3; n++) {
    const T = turn(sequence[n].toLowerCase(), angles[n]);
    R = fixed ? mul(T, R) : mul(R, T);
  }
  const out = [];
  for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) out.push(R[i][j]);
  return out;
}`,
  },
};
