/**
 * Inputs the graders share. Coordinates are doubles in a modest range, with
 * values below 1e-6 in size snapped to 0: fast-check likes denormals such as
 * 5e-324, and 1 / 5e-324 = Infinity turns a fair question into a question
 * about overflow. Edge cases are mixed in by each exercise as constants.
 */
import fc from 'fast-check';
import { fromRotationTranslation } from '../core/mat4';

const snap = (x: number) => (Math.abs(x) < 1e-6 ? 0 : x);

/** A double in [−r, r], tiny values snapped to 0. */
export function coord(r = 10): fc.Arbitrary<number> {
  return fc.double({ min: -r, max: r, noNaN: true }).map(snap);
}

/** A double in [lo, hi]. */
export function between(lo: number, hi: number): fc.Arbitrary<number> {
  return fc.double({ min: lo, max: hi, noNaN: true }).map((x) => (Math.abs(x - lo) < 1e-12 ? lo : x));
}

export function vec(n: number, r = 10): fc.Arbitrary<number[]> {
  return fc.array(coord(r), { minLength: n, maxLength: n });
}

function normalized(v: number[]): number[] {
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
}

/** A unit vector of n numbers (a random direction, normalized). */
export function unit(n: number): fc.Arbitrary<number[]> {
  return vec(n, 1)
    .filter((v) => Math.hypot(...v) > 0.1)
    .map(normalized);
}

/** A unit quaternion [x, y, z, w]. */
export const unitQuat = (): fc.Arbitrary<number[]> => unit(4);

/**
 * A coordinate that shrinks to a small integer when it can (fast-check's
 * cross shrink moves a failing value into the first arbitrary), so a student
 * reads [[0, 0], [1, 0]] rather than [[0, 0], [1e-6, 0]]. Not for questions
 * where an exact tie (a ray through an edge) would let round-off decide.
 */
export function niceCoord(r = 10): fc.Arbitrary<number> {
  return fc.oneof({ withCrossShrink: true }, fc.integer({ min: -r, max: r }), coord(r));
}

export function niceVec(n: number, r = 10): fc.Arbitrary<number[]> {
  return fc.array(niceCoord(r), { minLength: n, maxLength: n });
}

/** t in [0, 1]: twentieths first (a failing t shrinks to one), any double, and 0, ½ and 1 as constants. */
export function param01(): fc.Arbitrary<number> {
  return fc.oneof(
    { withCrossShrink: true },
    fc.integer({ min: 0, max: 20 }).map((i) => i / 20),
    { arbitrary: between(0, 1), weight: 2 },
    fc.constantFrom(0, 0.5, 1),
  );
}

/** t strictly inside (0, 1), twentieths first. */
export function paramInside(): fc.Arbitrary<number> {
  return fc.oneof({ withCrossShrink: true }, fc.integer({ min: 1, max: 19 }).map((i) => i / 20), between(1e-3, 1 - 1e-3));
}

export { normalized };

const STEPS = 2 ** 30;

/**
 * A double spread evenly over [lo, hi], shrinking to the middle. Unlike
 * {@link between} around 0: fc.double spreads over the representable
 * doubles, so most of those it draws from a range around 0 are tiny.
 */
export function evenly(lo: number, hi: number): fc.Arbitrary<number> {
  const mid = (lo + hi) / 2;
  const half = (hi - lo) / 2;
  return fc.integer({ min: -STEPS, max: STEPS }).map((k) => (k === STEPS ? hi : k === -STEPS ? lo : mid + (half * k) / STEPS));
}

/**
 * A rigid 4×4 matrix T(t)·R, column-major (16 numbers): R the rotation of a
 * quaternion of whole components in [−9, 9], normalized (from a plain half
 * turn such as [1, 0, 0, 0] to any axis), t with coordinates in quarters of
 * [−r, r]. Whole numbers are cheap to draw and shrink to a short case.
 */
export function rigidMat4(r = 2): fc.Arbitrary<number[]> {
  const rotation = fc
    .array(fc.integer({ min: -9, max: 9 }), { minLength: 4, maxLength: 4 })
    .filter((q) => q.some((x) => x !== 0))
    .map(normalized);
  const t = fc.array(fc.integer({ min: -4 * r, max: 4 * r }).map((k) => k / 4), { minLength: 3, maxLength: 3 });
  return fc.tuple(rotation, t).map(([q, v]) => fromRotationTranslation(new Array<number>(16).fill(0), q, v) as number[]);
}
