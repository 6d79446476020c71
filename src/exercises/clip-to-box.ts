/** Exercise clip-to-box (lesson taa): a colour moved along the line to the box centre until it is inside. */
import fc from 'fast-check';
import { clipToBox } from '../core/taa';
import { EPS64 } from '../core/tolerance';
import { between, niceVec } from './arbitraries';
import { compareVector } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `clipToBox`, returning a new array. */
export function reference(h: number[], lo: number[], hi: number[]): number[] {
  return clipToBox([0, 0, 0], h, lo, hi);
}

/** A box with sides in [0.05, 2] (flat sides are in their own cases). */
const side = fc.oneof({ withCrossShrink: true }, fc.integer({ min: 1, max: 2 }), between(0.05, 2));
const box = fc.tuple(niceVec(3, 2), fc.array(side, { minLength: 3, maxLength: 3 })).map(([lo, s]) => [lo, lo.map((x, i) => x + s[i])]);

/** h outside the box by up to 3 box sizes along each axis. */
const outside: fc.Arbitrary<unknown[]> = fc
  .tuple(box, niceVec(3, 3))
  .map(([[lo, hi], f]) => [lo.map((x, i) => x + (hi[i] - x) * (0.5 + f[i])), lo, hi])
  .filter(([h, lo, hi]) => (h as number[]).some((x, i) => x < (lo as number[])[i] || x > (hi as number[])[i]));

const inside: fc.Arbitrary<unknown[]> = fc.tuple(box, niceVec(3, 1)).map(([[lo, hi], f]) => [lo.map((x, i) => x + ((f[i] + 1) / 2) * (hi[i] - x)), lo, hi]);

/** Flat axes (lo = hi): h on the centre there, and h off it; exact numbers. */
const flat: unknown[][] = [
  [[0.5, 3, 0.5], [0, 0.5, 0], [1, 0.5, 1]], // flat y, h off it: the centre
  [[3, 0.5, 0.5], [0, 0.5, 0], [1, 0.5, 1]], // flat y, h on it, outside in x: clipped in x
  [[0.5, 0.5, 0.5], [0, 0.5, 0], [1, 0.5, 1]], // flat y, h on it, inside: unchanged
  [[2, 0.5, 0.25], [0.5, 0.5, 0.25], [0.5, 0.5, 0.25]], // a point box, h off it in x: the point
  [[0.5, 0.5, 0.25], [0.5, 0.5, 0.25], [0.5, 0.5, 0.25]], // a point box, h on it: unchanged
  [[0.5, 4, 9], [0, 0.5, 1], [1, 0.5, 3]], // flat y, h off it in y and out in z: the centre
];

/** Random boxes with one or two flat axes, h on the centre of each flat axis or off it. */
const flatRandom: fc.Arbitrary<unknown[]> = fc
  .tuple(outside, fc.array(fc.constantFrom('flat-on', 'flat-off', 'keep'), { minLength: 3, maxLength: 3 }))
  .map(([[h, lo, hi], how]) => {
    const hh = (h as number[]).slice();
    const l = (lo as number[]).slice();
    const u = (hi as number[]).slice();
    for (let i = 0; i < 3; i++) {
      if (how[i] === 'keep') continue;
      u[i] = l[i];
      if (how[i] === 'flat-on') hh[i] = l[i];
    }
    return [hh, l, u];
  });

function agrees(fn: StudentFn, input: unknown[]) {
  const [h, lo, hi] = input as number[][];
  const expected = reference(h, lo, hi);
  const actual = fn(h, lo, hi);
  const scale = Math.max(...[...h, ...lo, ...hi].map(Math.abs));
  const bad = compareVector(actual, expected, EPS64, scale);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'moves h outside the box along the line to the box centre until it is on the box',
    arbitrary: fc.oneof({ arbitrary: outside, weight: 3 }, { arbitrary: fc.constantFrom(...flat), weight: 1 }),
    check: agrees,
  },
  {
    name: 'leaves h unchanged when it is inside the box',
    arbitrary: fc.oneof(inside, fc.constantFrom(flat[2], flat[4])),
    check: agrees,
  },
  {
    name: 'gives the centre across a flat axis (lo = hi) where h differs, and never NaN when h is on it',
    arbitrary: fc.oneof(fc.constantFrom(...flat), flatRandom),
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'clip-to-box',
  lesson: 'taa',
  signature: { name: 'clipToBox', params: ['h', 'lo', 'hi'] },
  task: 'Return h moved along the line to the centre of the box [lo, hi] until it reaches the box’s surface; h itself (a copy) when it is inside already.',
  starter: `function clipToBox(h, lo, hi) {
  // The centre of the box, and how far h is from it along each axis.
  const centre = lo.map((x, i) => (x + hi[i]) / 2);
  return h.map((x, i) => Math.min(Math.max(x, lo[i]), hi[i]));
}
`,
  properties,
  reference,
};
