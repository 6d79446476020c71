/**
 * Inputs the graders share. Numbers are drawn evenly over their range (not
 * fc.double: it spreads its draws over the representable doubles, so most of
 * those it draws from a range around 0 are tiny), with the range's exact edge
 * values (0, ±1, both ends) mixed in as constants. Coordinates below 1e-6 in
 * size are snapped to 0, so a shrunk case never asks about 1 / 1e-8.
 * Exercises mix in their own edge cases as constants too.
 */
import fc from 'fast-check';
import { fromRotationTranslation } from '../core/mat4';

const snap = (x: number) => (Math.abs(x) < 1e-6 ? 0 : x);

/** The fewest decimals (up to 17) that write x exactly. */
function decimals(x: number): number {
  for (let d = 0; d < 17; d++) if (Number(x.toFixed(d)) === x) return d;
  return 17;
}

/**
 * A double drawn uniformly from [lo, hi], unbiased (fast-check's bias would
 * put a fifth of the draws next to `toward` and the ends, which the constants
 * of {@link spread} cover). It shrinks to `toward`, then to fewer decimals
 * (truncated, then rounded), then ½, ¼, … of the way to `toward` at the same
 * decimals: each step writes shorter, or as short and nearer, so shrinking
 * ends, and a failing 2.718281828 ends as 2 or 2.7, not as 2.0000000001.
 */
class Uniform extends fc.Arbitrary<number> {
  constructor(
    private readonly lo: number,
    private readonly hi: number,
    private readonly toward: number,
  ) {
    super();
  }
  generate(mrng: fc.Random): fc.Value<number> {
    return new fc.Value(Math.min(this.hi, this.lo + (this.hi - this.lo) * mrng.nextDouble()), undefined);
  }
  canShrinkWithoutContext(v: unknown): v is number {
    return typeof v === 'number' && v >= this.lo && v <= this.hi;
  }
  shrink(x: number): fc.Stream<fc.Value<number>> {
    return fc.stream(this.simpler(x)).map((y) => new fc.Value(y, undefined));
  }
  private *simpler(x: number): Generator<number> {
    const { lo, hi, toward } = this;
    if (x === toward) return;
    yield toward;
    const d = decimals(x);
    const tried = new Set([x, toward]);
    const fresh = (y: number) => {
      if (y < lo || y > hi || tried.has(y)) return false;
      tried.add(y);
      return true;
    };
    for (let e = 0; e < d; e++) {
      for (const y of [Math.trunc(x * 10 ** e) / 10 ** e, Number(x.toFixed(e))]) {
        if (decimals(y) < d && fresh(y)) yield y;
      }
    }
    for (let f = 0.5; f > 1e-6; f /= 2) {
      const y = Number((x - (x - toward) * f).toFixed(d));
      if (Math.abs(y - toward) >= Math.abs(x - toward)) break;
      if (fresh(y)) yield y;
    }
  }
}

/**
 * Nine parts in ten uniform over [lo, hi] (through `uniform`), shrinking to
 * the value nearest 0; one part the exact edge values 0, ±1, lo, hi that lie
 * in [lo, hi]. As parts for fc.oneof, so {@link niceCoord} adds its integers
 * without a oneof inside a oneof (a full check draws thousands).
 */
function spread(lo: number, hi: number, uniform = (a: fc.Arbitrary<number>) => a) {
  const toward = Math.min(Math.max(0, lo), hi);
  const edges = [...new Set([toward, 0, 1, -1, lo, hi])].filter((x) => lo <= x && x <= hi);
  return [
    { arbitrary: uniform(new Uniform(lo, hi, toward)), weight: 9 },
    { arbitrary: fc.constantFrom(...edges), weight: 1 },
  ];
}

const snapped = (a: fc.Arbitrary<number>) => a.map(snap);

/** A double in [−r, r], even over the range, with 0, ±1 and ±r as constants, tiny values snapped to 0; shrinks to 0. */
export function coord(r = 10): fc.Arbitrary<number> {
  return fc.oneof(...spread(-r, r, snapped));
}

/** A double in [lo, hi], even over the range, with lo, hi and 0, ±1 where inside as constants; shrinks to the value nearest 0. */
export function between(lo: number, hi: number): fc.Arbitrary<number> {
  return fc.oneof(...spread(lo, hi));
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
  return fc.oneof({ withCrossShrink: true }, { arbitrary: fc.integer({ min: -r, max: r }), weight: 10 }, ...spread(-r, r, snapped));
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

/**
 * A double spread evenly over [lo, hi], shrinking to the middle, with no
 * constants (the exercises that use it give their own edge cases).
 */
export function evenly(lo: number, hi: number): fc.Arbitrary<number> {
  return new Uniform(lo, hi, (lo + hi) / 2);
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
