import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  CubicBezierCurve,
  CubicBezierCurve3,
  QuadraticBezierCurve,
  QuadraticBezierCurve3,
  Vector2,
  Vector3,
} from 'three';
import {
  arcLengthTable,
  arcLengthTableInto,
  bernstein,
  bezier,
  bezierCubic3,
  bezierDerivative,
  createArcLengthTable,
  curveLength,
  deCasteljauLevelOffset,
  deCasteljauLevels,
  deCasteljauLevelsInto,
  deCasteljauLevelsLength,
  keyframeIndex,
  lerp,
  sampleLinear,
  speedAt,
  tAtArcLength,
  validateKeyTimes,
  type ArcLengthTable,
} from '../../src/core/interpolation';
import { EPS32, EPS64, FC_PARAMS, SEED, expectClose, maxAbsDiff } from '../helpers/tolerance';
import { mulberry32 } from '../helpers/rng';

// ---------------------------------------------------------------------------
// Helpers and arbitraries

const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const unitT = fc.double({ min: 0, max: 1, noNaN: true });

/** A random Bézier curve: stride 1..3, degree 0..maxDegree, coordinates in [-10, 10]. */
function curveArb(minDegree = 0, maxDegree = 7) {
  return fc
    .record({ stride: fc.integer({ min: 1, max: 3 }), degree: fc.integer({ min: minDegree, max: maxDegree }) })
    .chain(({ stride, degree }) =>
      fc
        .array(coord, { minLength: (degree + 1) * stride, maxLength: (degree + 1) * stride })
        .map((a) => ({ stride, degree, points: Float64Array.from(a) })),
    );
}

/** Largest |coordinate|, at least 1: the scale for absolute tolerances. */
function scaleOf(points: ArrayLike<number>): number {
  let m = 1;
  for (let i = 0; i < points.length; i++) m = Math.max(m, Math.abs(points[i]));
  return m;
}

function pointAt(points: ArrayLike<number>, stride: number, i: number): number[] {
  return Array.from({ length: stride }, (_, k) => points[i * stride + k]);
}

function dist(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let k = 0; k < a.length; k++) d += (a[k] - b[k]) ** 2;
  return Math.sqrt(d);
}

/** Bernstein-sum form B(t) = Σ Bᵢⁿ(t) Pᵢ: an independent evaluation of the same curve. */
function bernsteinSum(points: ArrayLike<number>, stride: number, t: number): number[] {
  const n = points.length / stride - 1;
  const out = new Array<number>(stride).fill(0);
  for (let i = 0; i <= n; i++) {
    const w = bernstein(n, i, t);
    for (let k = 0; k < stride; k++) out[k] += w * points[i * stride + k];
  }
  return out;
}

function reversed(points: ArrayLike<number>, stride: number): Float64Array {
  const count = points.length / stride;
  const r = new Float64Array(points.length);
  for (let i = 0; i < count; i++) for (let k = 0; k < stride; k++) r[i * stride + k] = points[(count - 1 - i) * stride + k];
  return r;
}

/** Sorted key times with many duplicates (integers / 4 in [-5, 5]). */
const keyTimesArb = fc
  .array(fc.integer({ min: -20, max: 20 }), { minLength: 1, maxLength: 12 })
  .map((a) => a.sort((x, y) => x - y).map((x) => x / 4));

/** Brute-force oracle for keyframeIndex: the last i with times[i] ≤ t, clamped to [0, n − 2]. */
function keyframeIndexOracle(times: number[], t: number): number {
  const n = times.length;
  if (n < 2) return 0;
  let i = 0;
  for (let j = 0; j < n; j++) if (times[j] <= t) i = j;
  return Math.min(i, n - 2);
}

// ---------------------------------------------------------------------------

describe('lerp', () => {
  test('exact at both ends and the midpoint formula in between', () => {
    expect(lerp(0.1, 0.7, 0)).toBe(0.1);
    expect(lerp(0.1, 0.7, 1)).toBe(0.7);
    expect(lerp(2, 6, 0.25)).toBe(3);
    expect(lerp(2, 6, 2)).toBe(10); // extrapolates
  });

  test(`exact at s = 0 and s = 1 for any finite a, b (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e300, max: 1e300 }), fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e300, max: 1e300 }), (a, b) => {
        return lerp(a, b, 0) === a + 0 && lerp(a, b, 1) === b + 0;
      }),
      FC_PARAMS,
    );
  });
});

describe('validateKeyTimes', () => {
  test('accepts non-decreasing finite times, including coincident ones', () => {
    expect(validateKeyTimes([0])).toBeNull();
    expect(validateKeyTimes([0, 1, 1, 2])).toBeNull();
    expect(validateKeyTimes(new Float64Array([-3, -1, 5]))).toBeNull();
  });

  test('rejects empty, non-finite and decreasing times with a message naming the index', () => {
    expect(validateKeyTimes([])).toMatch(/at least one/);
    expect(validateKeyTimes([0, NaN, 2])).toMatch(/1 is not finite/);
    expect(validateKeyTimes([0, Infinity])).toMatch(/not finite/);
    expect(validateKeyTimes([0, 2, 1])).toMatch(/decrease at index 2/);
  });
});

describe('keyframeIndex', () => {
  const times = [0, 1, 2, 3];

  test('brackets t inside the range and clamps outside', () => {
    expect(keyframeIndex(times, -1)).toBe(0);
    expect(keyframeIndex(times, 0)).toBe(0);
    expect(keyframeIndex(times, 0.5)).toBe(0);
    expect(keyframeIndex(times, 1)).toBe(1);
    expect(keyframeIndex(times, 2.999)).toBe(2);
    expect(keyframeIndex(times, 3)).toBe(2);
    expect(keyframeIndex(times, 100)).toBe(2);
  });

  test('one key or none gives 0; NaN gives 0', () => {
    expect(keyframeIndex([5], 4)).toBe(0);
    expect(keyframeIndex([5], 6)).toBe(0);
    expect(keyframeIndex([], 6)).toBe(0);
    expect(keyframeIndex(times, NaN)).toBe(0);
  });

  test('coincident key times: the last key at that time (a jump)', () => {
    expect(keyframeIndex([0, 1, 1, 2], 1)).toBe(2);
    expect(keyframeIndex([0, 1, 1, 2], 1 - 1e-12)).toBe(0);
    expect(keyframeIndex([0, 1, 1, 1, 2], 1)).toBe(3);
    expect(keyframeIndex([0, 0, 1], 0)).toBe(1);
    // At the end the index is clamped to the last segment, n − 2.
    expect(keyframeIndex([0, 1, 1], 1)).toBe(1);
  });

  test(`matches the brute-force oracle and brackets t (seed ${SEED})`, () => {
    fc.assert(
      fc.property(keyTimesArb, fc.double({ min: -6, max: 6, noNaN: true }), (ts, t) => {
        const i = keyframeIndex(ts, t);
        expect(i).toBe(keyframeIndexOracle(ts, t));
        if (ts.length >= 2 && t >= ts[0] && t < ts[ts.length - 1]) {
          expect(ts[i]).toBeLessThanOrEqual(t);
          expect(t).toBeLessThan(ts[i + 1]);
        }
      }),
      FC_PARAMS,
    );
  });
});

describe('sampleLinear', () => {
  test('interpolates v = v0 (1 − s) + v1 s with s = (t − t0)/(t1 − t0)', () => {
    const out = new Float64Array(2);
    sampleLinear(out, [1, 3], [10, -2, 20, 2], 2, 1.5);
    expectClose(out, [12.5, -1]);
  });

  test('holds the first / last value outside the key range', () => {
    const times = [1, 2, 4];
    const values = [10, 20, 40];
    expect(sampleLinear([0], times, values, 1, -5)[0]).toBe(10);
    expect(sampleLinear([0], times, values, 1, 1)[0]).toBe(10);
    expect(sampleLinear([0], times, values, 1, 4)[0]).toBe(40);
    expect(sampleLinear([0], times, values, 1, 1e9)[0]).toBe(40);
    expect(sampleLinear([0], times, values, 1, 3)[0]).toBe(30);
  });

  test('coincident key times are a jump: just before = old segment, at t = new key', () => {
    const times = [0, 1, 1, 2];
    const values = [0, 10, 20, 30];
    const out = [0];
    expect(sampleLinear(out, times, values, 1, 0.5)[0]).toBe(5);
    expect(sampleLinear(out, times, values, 1, 1 - 1e-9)[0]).toBeCloseTo(10, 6);
    expect(sampleLinear(out, times, values, 1, 1)[0]).toBe(20);
    expect(sampleLinear(out, times, values, 1, 1.5)[0]).toBe(25);
    // Coincident first keys: before the range the first value, at the time the later key.
    expect(sampleLinear(out, [0, 0, 1], [1, 2, 3], 1, -1)[0]).toBe(1);
    expect(sampleLinear(out, [0, 0, 1], [1, 2, 3], 1, 0)[0]).toBe(2);
    // Coincident last keys: at the time the last key.
    expect(sampleLinear(out, [0, 1, 1], [1, 2, 3], 1, 1)[0]).toBe(3);
  });

  test('one key gives that value at every t; no keys throws', () => {
    for (const t of [-1, 0, 2, 1e9]) expect(sampleLinear([0, 0], [2], [7, 8], 2, t)).toEqual([7, 8]);
    expect(() => sampleLinear([0], [], [], 1, 0)).toThrow(RangeError);
  });

  test('a degenerate segment never divides by zero (invalid NaN key: the later key)', () => {
    // With valid keys the search never returns a zero-length segment inside the
    // range; a NaN key time is the case that reaches the guard.
    const out = sampleLinear([0], [0, NaN, 2], [1, 5, 9], 1, 1);
    expect(out[0]).toBe(5);
  });

  test(`stays between the neighbouring keys and is exact at key times (seed ${SEED})`, () => {
    fc.assert(
      fc.property(
        keyTimesArb.chain((ts) =>
          fc.record({
            ts: fc.constant(ts),
            values: fc.array(coord, { minLength: ts.length, maxLength: ts.length }),
            t: fc.double({ min: -6, max: 6, noNaN: true }),
            key: fc.integer({ min: 0, max: ts.length - 1 }),
          }),
        ),
        ({ ts, values, t, key }) => {
          const n = ts.length;
          const v = sampleLinear([0], ts, values, 1, t)[0];
          if (t < ts[0]) expect(v).toBe(values[0]);
          else if (t >= ts[n - 1]) expect(v).toBe(values[n - 1]);
          else {
            const i = keyframeIndexOracle(ts, t);
            const lo = Math.min(values[i], values[i + 1]);
            const hi = Math.max(values[i], values[i + 1]);
            expect(v).toBeGreaterThanOrEqual(lo - EPS64);
            expect(v).toBeLessThanOrEqual(hi + EPS64);
            const s = (t - ts[i]) / (ts[i + 1] - ts[i]);
            expect(Math.abs(v - (values[i] + (values[i + 1] - values[i]) * s))).toBeLessThanOrEqual(EPS64);
          }
          // At a key time: exactly the value of the last key with that time.
          let last = key;
          while (last + 1 < n && ts[last + 1] === ts[key]) last++;
          expect(sampleLinear([0], ts, values, 1, ts[key])[0]).toBe(values[last]);
        },
      ),
      FC_PARAMS,
    );
  });
});

describe('bernstein', () => {
  test('the quadratic weights (1−t)², 2t(1−t), t² and zero outside 0..n', () => {
    const t = 0.3;
    expect(bernstein(2, 0, t)).toBeCloseTo(0.49, 15);
    expect(bernstein(2, 1, t)).toBeCloseTo(0.42, 15);
    expect(bernstein(2, 2, t)).toBeCloseTo(0.09, 15);
    expect(bernstein(2, -1, t)).toBe(0);
    expect(bernstein(2, 3, t)).toBe(0);
    expect(bernstein(0, 0, 0.7)).toBe(1);
    expect(bernstein(5, 0, 0)).toBe(1);
    expect(bernstein(5, 5, 1)).toBe(1);
    expect(bernstein(10, 5, 0.5)).toBeCloseTo(252 / 1024, 15);
  });

  test(`the weights sum to 1 (partition of unity), degrees 0..12 (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), unitT, (n, t) => {
        let sum = 0;
        for (let i = 0; i <= n; i++) sum += bernstein(n, i, t);
        expect(Math.abs(sum - 1)).toBeLessThanOrEqual(EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('bezierCubic3', () => {
  test('gives the bits of bezier for 3D cubics, also written over its own points', () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 12, maxLength: 12 }), unitT, (pts, t) => {
        const p = Float64Array.from(pts);
        const general = bezier(new Float64Array(3), Array.from(pts), 3, t);
        expect(Array.from(bezierCubic3(new Float64Array(3), p, t))).toEqual(Array.from(general));
        const aliased = Float64Array.from(pts);
        bezierCubic3(aliased, aliased, t);
        expect(Array.from(aliased.subarray(0, 3))).toEqual(Array.from(general));
      }),
      FC_PARAMS,
    );
  });
});

describe('bezier', () => {
  test('degree 0 is the single point, degree 1 the segment, degree 2 the B² formula', () => {
    expect(bezier([0, 0], [3, 4], 2, 0.7)).toEqual([3, 4]);
    expectClose(bezier([0, 0], [0, 0, 10, 20], 2, 0.25), [2.5, 5]);
    const v = [0, 0, 2, 4, 6, 0]; // v0, v1, v2 in 2D
    const t = 0.3;
    const b2 = [0, 1].map((k) => (1 - t) ** 2 * v[k] + 2 * t * (1 - t) * v[2 + k] + t ** 2 * v[4 + k]);
    expectClose(bezier([0, 0], v, 2, t), b2);
  });

  test('extrapolates outside [0, 1] along the same polynomial', () => {
    expectClose(bezier([0], [1, 3], 1, 2), [5]);
    expectClose(bezier([0], [1, 3], 1, -1), [-1]);
    expectClose(bezier([0], [0, 0, 1], 1, 2), [4]); // B(t) = t² here
  });

  test('throws when there is no whole point or the stride is invalid', () => {
    expect(() => bezier([0], [], 1, 0.5)).toThrow(RangeError);
    expect(() => bezier([0, 0, 0], [1, 2], 3, 0.5)).toThrow(RangeError);
    expect(() => bezier([0], [1, 2], 0, 0.5)).toThrow(RangeError);
    expect(() => bezier([0], [1, 2], 1.5, 0.5)).toThrow(RangeError);
  });

  test('the scratch grows for a high degree and smaller curves stay right afterwards', () => {
    const rnd = mulberry32(SEED);
    const big = Float64Array.from({ length: 41 * 3 }, () => rnd() * 2 - 1);
    const small = Float64Array.from({ length: 4 * 3 }, () => rnd() * 2 - 1);
    const before = bezier(new Float64Array(3), small, 3, 0.37);
    expectClose(bezier(new Float64Array(3), big, 3, 0.37), bernsteinSum(big, 3, 0.37), EPS32);
    expectClose(bezier(new Float64Array(3), small, 3, 0.37), before, 0);
  });

  test(`exact endpoints: B(0) = P0 and B(1) = Pn (seed ${SEED})`, () => {
    fc.assert(
      fc.property(curveArb(), ({ stride, degree, points }) => {
        expectClose(bezier(new Float64Array(stride), points, stride, 0), pointAt(points, stride, 0), 0);
        expectClose(bezier(new Float64Array(stride), points, stride, 1), pointAt(points, stride, degree), 0);
      }),
      FC_PARAMS,
    );
  });

  test(`lies in the bounding box of its control points for t in [0, 1] (seed ${SEED})`, () => {
    fc.assert(
      fc.property(curveArb(), unitT, ({ stride, degree, points }, t) => {
        const p = bezier(new Float64Array(stride), points, stride, t);
        const tol = EPS64 * scaleOf(points);
        for (let k = 0; k < stride; k++) {
          let lo = Infinity;
          let hi = -Infinity;
          for (let i = 0; i <= degree; i++) {
            lo = Math.min(lo, points[i * stride + k]);
            hi = Math.max(hi, points[i * stride + k]);
          }
          expect(p[k]).toBeGreaterThanOrEqual(lo - tol);
          expect(p[k]).toBeLessThanOrEqual(hi + tol);
        }
      }),
      FC_PARAMS,
    );
  });

  test(`symmetric under reversing the control points: B(P; t) = B(reversed P; 1 − t) (seed ${SEED})`, () => {
    fc.assert(
      fc.property(curveArb(), fc.double({ min: -0.5, max: 1.5, noNaN: true }), ({ stride, points }, t) => {
        const a = bezier(new Float64Array(stride), points, stride, t);
        const b = bezier(new Float64Array(stride), reversed(points, stride), stride, 1 - t);
        expectClose(a, b, EPS64 * scaleOf(points));
      }),
      FC_PARAMS,
    );
  });

  test(`de Casteljau matches the Bernstein-sum form, each degree 0..8 (seed ${SEED})`, () => {
    const rnd = mulberry32(SEED);
    for (let degree = 0; degree <= 8; degree++) {
      for (let trial = 0; trial < 20; trial++) {
        const stride = 1 + (trial % 3);
        const points = Float64Array.from({ length: (degree + 1) * stride }, () => 20 * rnd() - 10);
        const t = trial === 0 ? 0 : trial === 1 ? 1 : rnd();
        expectClose(bezier(new Float64Array(stride), points, stride, t), bernsteinSum(points, stride, t), EPS64 * 10);
      }
    }
  });

  test(`matches three.js QuadraticBezierCurve(3) and CubicBezierCurve(3).getPoint (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 12, maxLength: 12 }), unitT, (c, t) => {
        const v3 = (i: number) => new Vector3(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
        const v2 = (i: number) => new Vector2(c[2 * i], c[2 * i + 1]);
        const tol = EPS64 * scaleOf(c);

        const q3 = new QuadraticBezierCurve3(v3(0), v3(1), v3(2)).getPoint(t, new Vector3());
        expectClose(bezier(new Float64Array(3), c.slice(0, 9), 3, t), q3.toArray(), tol);
        const c3 = new CubicBezierCurve3(v3(0), v3(1), v3(2), v3(3)).getPoint(t, new Vector3());
        expectClose(bezier(new Float64Array(3), c, 3, t), c3.toArray(), tol);
        const q2 = new QuadraticBezierCurve(v2(0), v2(1), v2(2)).getPoint(t, new Vector2());
        expectClose(bezier(new Float64Array(2), c.slice(0, 6), 2, t), q2.toArray(), tol);
        const c2 = new CubicBezierCurve(v2(0), v2(1), v2(2), v2(3)).getPoint(t, new Vector2());
        expectClose(bezier(new Float64Array(2), c.slice(0, 8), 2, t), c2.toArray(), tol);
      }),
      FC_PARAMS,
    );
  });
});

describe('deCasteljauLevels', () => {
  const points = [0, 0, 1, 2, 3, 2, 4, 0]; // a 2D cubic

  test('level 0 is the control points, level r lerps level r − 1, the last is B(t)', () => {
    const t = 0.4;
    const levels = deCasteljauLevels(points, 2, t);
    expect(levels.length).toBe(4);
    expect(levels.map((l) => l.length)).toEqual([8, 6, 4, 2]);
    expectClose(levels[0], points, 0);
    for (let r = 1; r < 4; r++) {
      for (let j = 0; j < levels[r].length; j++) {
        expect(levels[r][j]).toBeCloseTo((1 - t) * levels[r - 1][j] + t * levels[r - 1][j + 2], 14);
      }
    }
    expectClose(levels[3], bezier([0, 0], points, 2, t));
    // Degree 0: one level holding the point.
    expect(deCasteljauLevels([5, 6], 2, 0.5).map((l) => Array.from(l))).toEqual([[5, 6]]);
  });

  test('the flat Into variant matches, with the documented offsets and length', () => {
    const degree = 3;
    expect(deCasteljauLevelsLength(degree, 2)).toBe(20);
    expect([0, 1, 2, 3].map((r) => deCasteljauLevelOffset(degree, r, 2))).toEqual([0, 8, 14, 18]);
    const flat = deCasteljauLevelsInto(new Float64Array(20), points, 2, 0.4);
    const levels = deCasteljauLevels(points, 2, 0.4);
    for (let r = 0; r <= degree; r++) {
      const start = deCasteljauLevelOffset(degree, r, 2);
      expectClose(flat.subarray(start, start + levels[r].length), levels[r], 0);
    }
    expect(() => deCasteljauLevelsInto(new Float64Array(19), points, 2, 0.4)).toThrow(RangeError);
    // A plain array grows.
    expect(deCasteljauLevelsInto([], points, 2, 0.4).length).toBe(20);
  });

  test(`the last level equals bezier for random curves (seed ${SEED})`, () => {
    fc.assert(
      fc.property(curveArb(), unitT, ({ stride, degree, points }, t) => {
        const flat = deCasteljauLevelsInto(new Float64Array(deCasteljauLevelsLength(degree, stride)), points, stride, t);
        const start = deCasteljauLevelOffset(degree, degree, stride);
        expectClose(flat.subarray(start, start + stride), bezier(new Float64Array(stride), points, stride, t), 0);
      }),
      FC_PARAMS,
    );
  });
});

describe('bezierDerivative and speedAt', () => {
  test('degree 0 is the zero vector; degree 1 the constant P1 − P0; degree 2 the formula', () => {
    expect(bezierDerivative([9, 9], [3, 4], 2, 0.3)).toEqual([0, 0]);
    expectClose(bezierDerivative([0, 0], [1, 1, 4, 5], 2, 0.8), [3, 4]);
    expect(speedAt([1, 1, 4, 5], 2, 0.8)).toBeCloseTo(5, 14);
    // B(t) = (t, t²) from (0,0), (0.5,0), (1,1): B'(t) = (1, 2t).
    expectClose(bezierDerivative([0, 0], [0, 0, 0.5, 0, 1, 1], 2, 0.3), [1, 0.6]);
    expect(speedAt([0, 0, 0.5, 0, 1, 1], 2, 0.3)).toBeCloseTo(Math.hypot(1, 0.6), 14);
    expect(speedAt([3, 4], 2, 0.5)).toBe(0);
  });

  test('end tangents are n (P1 − P0) and n (Pn − Pn−1)', () => {
    const p = [0, 0, 1, 2, 3, 2, 4, 0];
    expectClose(bezierDerivative([0, 0], p, 2, 0), [3, 6]);
    expectClose(bezierDerivative([0, 0], p, 2, 1), [3, -6]);
  });

  test(`matches a central finite difference of bezier (seed ${SEED})`, () => {
    const h = 1e-5;
    fc.assert(
      fc.property(curveArb(), unitT, ({ stride, points }, t) => {
        const plus = bezier(new Float64Array(stride), points, stride, t + h);
        const minus = bezier(new Float64Array(stride), points, stride, t - h);
        const fd = Array.from(plus, (x, k) => (x - minus[k]) / (2 * h));
        expectClose(bezierDerivative(new Float64Array(stride), points, stride, t), fd, EPS32 * scaleOf(points));
      }),
      FC_PARAMS,
    );
  });
});

describe('arc length', () => {
  // B(t) = (t, t²): the parabola y = x², x in [0, 1], of length (2√5 + asinh 2) / 4.
  const parabola = [0, 0, 0.5, 0, 1, 1];
  const parabolaLength = (2 * Math.sqrt(5) + Math.asinh(2)) / 4;

  test('a table has samples + 1 entries, t uniform, s from 0 to the total', () => {
    const table = arcLengthTable(parabola, 2, 4);
    expect(Array.from(table.t)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(table.s[0]).toBe(0);
    let sum = 0;
    for (let k = 1; k <= 4; k++) {
      sum += Math.hypot(table.t[k] - table.t[k - 1], table.t[k] ** 2 - table.t[k - 1] ** 2);
      expect(table.s[k]).toBeCloseTo(sum, 14);
    }
    expect(curveLength(table)).toBe(table.s[4]);
  });

  test('samples = 1 gives the chord; a non-integer is floored; < 1 or non-finite throws', () => {
    const cubic = [0, 0, 1, 5, 2, -5, 3, 4];
    const one = arcLengthTable(cubic, 2, 1);
    expect(Array.from(one.t)).toEqual([0, 1]);
    expect(Array.from(one.s)).toEqual([0, 5]);
    expect(arcLengthTable(cubic, 2, 2.9).s.length).toBe(3);
    for (const bad of [0, 0.5, -1, NaN, Infinity]) expect(() => arcLengthTable(cubic, 2, bad)).toThrow(RangeError);
    expect(() => arcLengthTableInto({ t: new Float64Array(1), s: new Float64Array(1) }, cubic, 2)).toThrow(RangeError);
    expect(() => arcLengthTableInto({ t: new Float64Array(3), s: new Float64Array(4) }, cubic, 2)).toThrow(RangeError);
  });

  test('a straight line with evenly spaced control points has its exact length', () => {
    const line = [1, 1, 1, 3, 3, 3, 5, 5, 5]; // stride 3: (1,1,1) → (5,5,5), evenly spaced
    const table = arcLengthTable(line, 3, 10);
    expect(curveLength(table)).toBeCloseTo(4 * Math.sqrt(3), 12);
    // Evenly spaced control points move at constant speed: t is proportional to s.
    expect(tAtArcLength(table, curveLength(table) * 0.3)).toBeCloseTo(0.3, 12);
  });

  test('chord sums converge to the parabola length from below at O(1/samples²)', () => {
    const e100 = parabolaLength - curveLength(arcLengthTable(parabola, 2, 100));
    const e200 = parabolaLength - curveLength(arcLengthTable(parabola, 2, 200));
    expect(e100).toBeGreaterThan(0);
    expect(e200).toBeGreaterThan(0);
    expect(e100).toBeLessThan(1e-4);
    expect(e100 / e200).toBeGreaterThan(3.9);
    expect(e100 / e200).toBeLessThan(4.1);
  });

  test('a curve of zero length (all points equal): length 0 and tAtArcLength finite (0)', () => {
    const table = arcLengthTable([2, 2, 2, 2, 2, 2, 2, 2, 2], 3, 16);
    expect(curveLength(table)).toBe(0);
    for (const s of [-1, 0, 0.5, 1, NaN, Infinity]) expect(tAtArcLength(table, s)).toBe(0);
  });

  test('tAtArcLength clamps s to [0, total] and hits the table entries', () => {
    const table = arcLengthTable(parabola, 2, 50);
    const total = curveLength(table);
    expect(tAtArcLength(table, -1)).toBe(0);
    expect(tAtArcLength(table, 0)).toBe(0);
    expect(tAtArcLength(table, total)).toBe(1);
    expect(tAtArcLength(table, total * 2)).toBe(1);
    expect(tAtArcLength(table, Infinity)).toBe(1);
    expect(tAtArcLength(table, NaN)).toBe(0);
    for (const k of [1, 7, 25, 49]) expect(tAtArcLength(table, table.s[k])).toBeCloseTo(table.t[k], 14);
  });

  test('the end of a bracket is hit exactly, and rounding never overshoots it', () => {
    // In float64, 0.025 + (0.105 − 0.025) = 0.10499999999999998 (below the end)
    // and 0.03 + (0.29 − 0.03) = 0.29000000000000004 (above it).
    const below: ArcLengthTable = { t: Float64Array.from([0, 0.025, 0.105]), s: Float64Array.from([0, 1, 2]) };
    expect(tAtArcLength(below, 2)).toBe(0.105);
    expect(tAtArcLength(below, 1)).toBe(0.025);
    const above: ArcLengthTable = { t: Float64Array.from([0, 0.03, 0.29]), s: Float64Array.from([0, 1, 2]) };
    expect(tAtArcLength(above, 2)).toBe(0.29);
    for (const s of [2 - 2 ** -52, 2 - 2 ** -51, 1.999999]) expect(tAtArcLength(above, s)).toBeLessThanOrEqual(0.29);
  });

  test('stationary stretches resolve to the smallest t and never divide by zero', () => {
    const table: ArcLengthTable = {
      t: Float64Array.from([0, 0.25, 0.5, 0.75, 1]),
      s: Float64Array.from([0, 1, 1, 2, 2]),
    };
    expect(tAtArcLength(table, 0.5)).toBe(0.125);
    expect(tAtArcLength(table, 1)).toBe(0.25);
    expect(tAtArcLength(table, 1.5)).toBe(0.625);
    expect(tAtArcLength(table, 2)).toBe(0.75);
    expect(tAtArcLength(table, 3)).toBe(0.75);
    // A table whose start is stationary.
    const flatStart: ArcLengthTable = { t: Float64Array.from([0, 0.5, 1]), s: Float64Array.from([0, 0, 3]) };
    expect(tAtArcLength(flatStart, 0)).toBe(0);
    expect(tAtArcLength(flatStart, 1.5)).toBe(0.75);
  });

  test(`tAtArcLength is monotone, in [0, 1], and inverts the table: s(tAtArcLength(s)) = s (seed ${SEED})`, () => {
    fc.assert(
      fc.property(
        curveArb(1, 5),
        fc.integer({ min: 1, max: 200 }),
        fc.array(fc.double({ min: -0.2, max: 1.2, noNaN: true }), { minLength: 2, maxLength: 20 }),
        ({ stride, points }, samples, fractions) => {
          const table = arcLengthTable(points, stride, samples);
          const total = curveLength(table);
          const targets = fractions.map((f) => f * total).sort((a, b) => a - b);
          let prev = -Infinity;
          for (const s of targets) {
            const t = tAtArcLength(table, s);
            expect(Number.isFinite(t)).toBe(true);
            expect(t).toBeGreaterThanOrEqual(0);
            expect(t).toBeLessThanOrEqual(1);
            expect(t).toBeGreaterThanOrEqual(prev);
            prev = t;
            // The table's own s(t): piecewise linear through (t[k], s[k]).
            const sOfT = sampleLinear([0], table.t, table.s, 1, t)[0];
            expect(Math.abs(sOfT - Math.min(Math.max(s, 0), total))).toBeLessThanOrEqual(EPS64 * Math.max(1, total));
          }
        },
      ),
      FC_PARAMS,
    );
  });

  test(`chord |Pn − P0| ≤ arc length ≤ control polygon length (seed ${SEED})`, () => {
    fc.assert(
      fc.property(curveArb(), fc.integer({ min: 1, max: 100 }), ({ stride, degree, points }, samples) => {
        const length = curveLength(arcLengthTable(points, stride, samples));
        let polygon = 0;
        for (let i = 1; i <= degree; i++) polygon += dist(pointAt(points, stride, i - 1), pointAt(points, stride, i));
        const chord = dist(pointAt(points, stride, 0), pointAt(points, stride, degree));
        const tol = EPS64 * Math.max(1, polygon);
        expect(length).toBeGreaterThanOrEqual(chord - tol);
        expect(length).toBeLessThanOrEqual(polygon + tol);
      }),
      FC_PARAMS,
    );
  });

  test(`matches three.js Curve.getLength and getUtoTmapping on a cubic (seed ${SEED})`, () => {
    const rnd = mulberry32(SEED);
    for (let trial = 0; trial < 10; trial++) {
      const c = Array.from({ length: 12 }, () => 20 * rnd() - 10);
      const v = (i: number) => new Vector3(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
      const curve = new CubicBezierCurve3(v(0), v(1), v(2), v(3));
      curve.arcLengthDivisions = 5000;
      const table = arcLengthTable(c, 3, 5000);
      const length = curve.getLength();
      expect(Math.abs(curveLength(table) - length)).toBeLessThanOrEqual(EPS64 * length);
      for (let j = 1; j < 10; j++) {
        const u = j / 10;
        // distance 0 is falsy in three.js, so it uses u · length.
        expect(Math.abs(tAtArcLength(table, u * length) - curve.getUtoTmapping(u, 0))).toBeLessThanOrEqual(EPS64);
      }
    }
  });
});

describe('aliasing, fresh out, inputs unchanged', () => {
  const rnd = mulberry32(SEED + 1);
  const cubic3 = Float64Array.from({ length: 12 }, () => 20 * rnd() - 10);

  test('bezier: out === points gives the same result; plain-array out works; inputs unchanged', () => {
    const copy = cubic3.slice();
    const expected = bezier(new Float64Array(3), cubic3, 3, 0.3);
    expectClose(cubic3, copy, 0);
    // Plain array out, and a reused out holding garbage.
    expectClose(bezier([NaN, NaN, NaN], cubic3, 3, 0.3), expected, 0);
    const aliased = cubic3.slice();
    const r = bezier(aliased, aliased, 3, 0.3);
    expect(r).toBe(aliased);
    expectClose(aliased.subarray(0, 3), expected, 0);
    expectClose(aliased.subarray(3), copy.subarray(3), 0);
  });

  test('bezier and bezierDerivative of degree 5 (the scratch path): out === points gives the same result', () => {
    const quintic = Float64Array.from({ length: 18 }, () => 20 * rnd() - 10);
    const copy = quintic.slice();
    const expected = bezier(new Float64Array(3), quintic, 3, 0.7);
    const expectedD = bezierDerivative(new Float64Array(3), quintic, 3, 0.7);
    expectClose(quintic, copy, 0);
    const aliased = quintic.slice();
    expect(bezier(aliased, aliased, 3, 0.7)).toBe(aliased);
    expectClose(aliased.subarray(0, 3), expected, 0);
    const aliasedD = quintic.slice();
    expect(bezierDerivative(aliasedD, aliasedD, 3, 0.7)).toBe(aliasedD);
    expectClose(aliasedD.subarray(0, 3), expectedD, 0);
  });

  test('bezierDerivative: out === points gives the same result; inputs unchanged', () => {
    const copy = cubic3.slice();
    const expected = bezierDerivative(new Float64Array(3), cubic3, 3, 0.6);
    expectClose(cubic3, copy, 0);
    expectClose(bezierDerivative([NaN, NaN, NaN], cubic3, 3, 0.6), expected, 0);
    const aliased = cubic3.slice();
    expect(bezierDerivative(aliased, aliased, 3, 0.6)).toBe(aliased);
    expectClose(aliased.subarray(0, 3), expected, 0);
  });

  test('sampleLinear: returns out, leaves times/values unchanged; out === values is computed right', () => {
    const times = Float64Array.from([0, 1, 1, 3]);
    const values = Float64Array.from([1, 2, 3, 4, 5, 6, 7, 8]);
    const tCopy = times.slice();
    const vCopy = values.slice();
    for (const t of [-1, 0, 0.25, 1, 2, 5]) {
      const out = new Float64Array(2);
      const expected = [0, 1].map((k) => {
        const i = keyframeIndexOracle(Array.from(times), t);
        if (t < times[0]) return values[k];
        if (t >= times[3]) return values[6 + k];
        const s = (t - times[i]) / (times[i + 1] - times[i]);
        return lerp(values[2 * i + k], values[2 * i + 2 + k], s);
      });
      expect(sampleLinear(out, times, values, 2, t)).toBe(out);
      expectClose(out, expected, 0);
      expectClose(times, tCopy, 0);
      expectClose(values, vCopy, 0);
      const aliased = values.slice();
      sampleLinear(aliased, times, aliased, 2, t);
      expectClose(aliased.subarray(0, 2), expected, 0);
    }
  });

  test('deCasteljauLevelsInto: a reused out holding garbage gives the same levels; points unchanged', () => {
    const copy = cubic3.slice();
    const fresh = deCasteljauLevelsInto(new Float64Array(30), cubic3, 3, 0.45);
    const reused = new Float64Array(30).fill(NaN);
    expect(deCasteljauLevelsInto(reused, cubic3, 3, 0.45)).toBe(reused);
    expectClose(reused, fresh, 0);
    expectClose(cubic3, copy, 0);
  });

  test('arcLengthTableInto: a reused table gives the fresh table; points unchanged', () => {
    const copy = cubic3.slice();
    const fresh = arcLengthTable(cubic3, 3, 64);
    const reused = createArcLengthTable(64);
    reused.s.fill(NaN);
    reused.t.fill(NaN);
    expect(arcLengthTableInto(reused, cubic3, 3)).toBe(reused);
    expectClose(reused.t, fresh.t, 0);
    expectClose(reused.s, fresh.s, 0);
    expectClose(cubic3, copy, 0);
    // tAtArcLength and curveLength leave the table alone.
    const sCopy = fresh.s.slice();
    tAtArcLength(fresh, curveLength(fresh) / 3);
    expectClose(fresh.s, sCopy, 0);
  });

  test('arcLengthTable with a stride wider than the point buffers (5) matches a brute-force polyline', () => {
    const pts = Float64Array.from({ length: 15 }, () => rnd());
    const table = arcLengthTable(pts, 5, 20);
    let sum = 0;
    let prev = bernsteinSum(pts, 5, 0);
    for (let k = 1; k <= 20; k++) {
      const cur = bernsteinSum(pts, 5, k / 20);
      sum += dist(prev, cur);
      prev = cur;
    }
    expect(Math.abs(curveLength(table) - sum)).toBeLessThanOrEqual(EPS64);
    expect(maxAbsDiff([speedAt(pts, 5, 0.5)], [Math.hypot(...bezierDerivative(new Float64Array(5), pts, 5, 0.5))])).toBe(0);
  });
});

describe('bezier: the per-array-kind cubic kernels', () => {
  test(`Float64Array, plain arrays, Float32-free mixes and the generic levels agree bit for bit (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 12, maxLength: 12 }), unitT, fc.constantFrom(1, 2, 3), (raw, t, stride) => {
        const pts = raw.slice(0, 4 * stride);
        const f64 = bezier(new Float64Array(stride), Float64Array.from(pts), stride, t);
        const arr = bezier(new Array<number>(stride).fill(0), pts, stride, t);
        // Mixed kinds (Float64Array points, plain out) take the generic kernel.
        const mixed = bezier(new Array<number>(stride).fill(0), Float64Array.from(pts), stride, t);
        const levels = deCasteljauLevelsInto(new Float64Array(deCasteljauLevelsLength(3, stride)), pts, stride, t);
        const last = levels.subarray(deCasteljauLevelOffset(3, 3, stride), deCasteljauLevelOffset(3, 3, stride) + stride);
        for (let k = 0; k < stride; k++) {
          expect(f64[k]).toBe(arr[k]);
          expect(mixed[k]).toBe(arr[k]);
          expect(last[k]).toBe(arr[k]);
        }
      }),
      FC_PARAMS,
    );
  });

  test('the fast paths keep the checks: a bad stride still throws, out may alias points', () => {
    expect(() => bezier(new Float64Array(3), new Float64Array(12), 0, 0.5)).toThrow(RangeError);
    expect(() => bezier([0], [1, 2, 3, 4], 1.5, 0.5)).toThrow(RangeError);
    const p = Float64Array.of(0, 0, 1, 2, 3, 2, 4, 0);
    const expected = bezier(new Float64Array(2), p, 2, 0.3);
    expectClose(bezier(p, p, 2, 0.3).subarray(0, 2), expected, 0);
    const q = [0, 0, 1, 2, 3, 2, 4, 0];
    expectClose(bezier(q, q, 2, 0.3).slice(0, 2), expected, 0);
  });
});
