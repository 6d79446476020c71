import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { CatmullRomCurve3, CubicBezierCurve, Vector2, Vector3 } from 'three';
import { catmullRomTangents, cubicBezierTiming, sampleHermite, segmentHandles } from '../../src/core/curves';
import { bezier } from '../../src/core/interpolation';
import { FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';

const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const unit = fc.double({ min: 0, max: 1, noNaN: true });

/** n keys with strictly increasing times (gaps ≥ 0.05) and 2D values. */
const keys2d = fc.integer({ min: 2, max: 7 }).chain((n) =>
  fc.record({
    gaps: fc.array(fc.double({ min: 0.05, max: 2, noNaN: true }), { minLength: n - 1, maxLength: n - 1 }),
    values: fc.array(coord, { minLength: 2 * n, maxLength: 2 * n }),
  }).map(({ gaps, values }) => {
    const times = [0];
    for (const g of gaps) times.push(times[times.length - 1] + g);
    return { times: Float64Array.from(times), values: Float64Array.from(values) };
  }),
);

function at(times: ArrayLike<number>, values: ArrayLike<number>, tin: ArrayLike<number>, tout: ArrayLike<number>, t: number) {
  return sampleHermite(new Float64Array(2), times, values, tin, tout, 2, t);
}

/** One-sided velocity by a second-order finite difference of width h (right when h > 0). */
function velocity(times: Float64Array, values: Float64Array, tin: Float64Array, tout: Float64Array, t: number, h: number) {
  const a = at(times, values, tin, tout, t);
  const b = at(times, values, tin, tout, t + h);
  const c = at(times, values, tin, tout, t + 2 * h);
  return [(-3 * a[0] + 4 * b[0] - c[0]) / (2 * h), (-3 * a[1] + 4 * b[1] - c[1]) / (2 * h)];
}

describe('catmullRomTangents', () => {
  test('interior: slope of the chord through the neighbours; ends: one-sided', () => {
    const m = catmullRomTangents(new Float64Array(3), [0, 1, 4], [0, 1, 4], 1);
    // Keys on the line v = t: every tangent is 1, even with unequal gaps.
    expectClose(m, [1, 1, 1]);
    expectClose(catmullRomTangents([0, 0, 0], [0, 1, 2], [0, 1, 4], 1), [1, 2, 3]);
  });

  test('coincident neighbours or a single key give zero tangents, not NaN', () => {
    expectClose(catmullRomTangents([9], [0.5], [3], 1), [0]);
    expectClose(catmullRomTangents([9, 9], [0.5, 0.5], [3, 4], 1), [0, 0]);
  });

  test('matches three.js CatmullRomCurve3 (catmullrom, tension ½) for keys one time unit apart', () => {
    const rnd = fc.sample(fc.array(coord, { minLength: 15, maxLength: 15 }), { seed: SEED, numRuns: 1 })[0];
    const n = 5;
    const times = Float64Array.from({ length: n }, (_, i) => i);
    const values = Float64Array.from(rnd);
    const curve = new CatmullRomCurve3(
      Array.from({ length: n }, (_, i) => new Vector3(values[3 * i], values[3 * i + 1], values[3 * i + 2])),
      false,
      'catmullrom',
      0.5,
    );
    const m = catmullRomTangents(new Float64Array(3 * n), times, values, 3);
    const out = new Float64Array(3);
    const v = new Vector3();
    for (let j = 0; j <= 40; j++) {
      const u = j / 40;
      sampleHermite(out, times, values, m, m, 3, u * (n - 1));
      curve.getPoint(u, v);
      expectClose(out, [v.x, v.y, v.z], 1e-12);
    }
  });
});

describe('segmentHandles and sampleHermite', () => {
  test('each segment is the cubic Bézier of its handles (interpolation.bezier, three.js CubicBezierCurve)', () => {
    const times = [0, 0.4, 1], values = [0, 0, 1, 1, 2, 0];
    const m = catmullRomTangents(new Float64Array(6), times, values, 2);
    const h = segmentHandles(new Float64Array(8), times, values, m, m, 2, 1);
    // Tangents (2, 0) at key 1 and (1, −1)/0.6 at key 2; h/3 = 0.2.
    expectClose(h, [1, 1, 1.4, 1, 2 - 1 / 3, 1 / 3, 2, 0], 1e-15);
    const three = new CubicBezierCurve(new Vector2(h[0], h[1]), new Vector2(h[2], h[3]), new Vector2(h[4], h[5]), new Vector2(h[6], h[7]));
    const v = new Vector2();
    for (let j = 0; j <= 10; j++) {
      const s = j / 10;
      const p = at(times, values, m, m, 0.4 + 0.6 * s);
      expectClose(p, bezier(new Float64Array(2), h, 2, s), 1e-15);
      three.getPoint(s, v);
      expectClose(p, [v.x, v.y], 1e-14);
    }
  });

  test('passes through every key; holds outside; a jump at coincident times; one key', () => {
    const times = [0, 0.5, 0.5, 1], values = [0, 0, 1, 1, 2, 2, 3, 0];
    const m = catmullRomTangents(new Float64Array(8), times, values, 2);
    expectClose(at(times, values, m, m, 0), [0, 0]);
    expectClose(at(times, values, m, m, 1), [3, 0]);
    expectClose(at(times, values, m, m, -1), [0, 0]);
    expectClose(at(times, values, m, m, 2), [3, 0]);
    // At the shared time the later key holds; just before, the segment arriving at the earlier one.
    expectClose(at(times, values, m, m, 0.5), [2, 2]);
    expectClose(at(times, values, m, m, 0.5 - 1e-12), [1, 1], 1e-9);
    expectClose(sampleHermite([0], [0.3], [7], [1], [1], 1, 5), [7]);
    expect(() => sampleHermite([0], [], [], [], [], 1, 0)).toThrow(RangeError);
    expect(Number.isNaN(at(times, values, m, m, NaN)[0])).toBe(true);
  });

  test(`properties: through the keys; C¹ joins with one tangent array, a velocity jump with broken handles (seed ${SEED})`, () => {
    fc.assert(
      fc.property(keys2d, ({ times, values }) => {
        const n = times.length;
        const m = catmullRomTangents(new Float64Array(2 * n), times, values, 2);
        for (let i = 0; i < n; i++) expectClose(at(times, values, m, m, times[i]), values.subarray(2 * i, 2 * i + 2), 1e-12);
        // Broken: the outgoing tangent differs from the incoming one at interior keys.
        const out = m.map((x, j) => (j >= 2 && j < 2 * n - 2 ? x + 1 : x));
        const h = 1e-5;
        for (let i = 1; i < n - 1; i++) {
          const left = velocity(times, values, m, m, times[i], -h);
          const right = velocity(times, values, m, m, times[i], h);
          // C¹: both sides equal the tangent (O(h²) differences; values ≤ 10, gaps ≥ 0.05).
          const scale = 1e-4;
          expectClose(left, m.subarray(2 * i, 2 * i + 2), scale);
          expectClose(right, m.subarray(2 * i, 2 * i + 2), scale);
          // C⁰ only: the right velocity is the changed one.
          const broken = velocity(times, values, m, out, times[i], h);
          expectClose(broken, out.subarray(2 * i, 2 * i + 2), scale);
          // Still continuous in position.
          expectClose(at(times, values, m, out, times[i] - 1e-9), values.subarray(2 * i, 2 * i + 2), 1e-6);
        }
      }),
      FC_PARAMS,
    );
  });

  test(`keys on a straight line in time give exactly that line: Catmull–Rom reproduces linear motion (seed ${SEED})`, () => {
    fc.assert(
      fc.property(keys2d, coord, coord, coord, coord, unit, ({ times }, a, b, c, d, u) => {
        const n = times.length;
        const values = new Float64Array(2 * n);
        for (let i = 0; i < n; i++) { values[2 * i] = a + b * times[i]; values[2 * i + 1] = c + d * times[i]; }
        const m = catmullRomTangents(new Float64Array(2 * n), times, values, 2);
        const t = u * times[n - 1];
        expectClose(at(times, values, m, m, t), [a + b * t, c + d * t], 1e-11 * (1 + Math.abs(a) + Math.abs(b) + Math.abs(c) + Math.abs(d)) * 10);
      }),
      FC_PARAMS,
    );
  });

  test('writes out and returns it; inputs unchanged; a reused out gives the same result', () => {
    const times = Float64Array.of(0, 0.3, 1), values = Float64Array.of(0, 1, 2, -1, 3, 3);
    const copy = [Array.from(times), Array.from(values)];
    const m = catmullRomTangents(new Float64Array(6), times, values, 2);
    const mCopy = Array.from(m);
    const out = new Float64Array(2).fill(NaN);
    expect(sampleHermite(out, times, values, m, m, 2, 0.6)).toBe(out);
    expectClose(out, sampleHermite([0, 0], times, values, m, m, 2, 0.6), 0);
    const hOut = new Float64Array(8).fill(NaN);
    expect(segmentHandles(hOut, times, values, m, m, 2, 0)).toBe(hOut);
    expect([Array.from(times), Array.from(values)]).toEqual(copy);
    expect(Array.from(m)).toEqual(mCopy);
    const mOut = [NaN, NaN, NaN, NaN, NaN, NaN];
    expect(catmullRomTangents(mOut, times, values, 2)).toBe(mOut);
    expectClose(mOut, m, 0);
  });
});

/** Oracle: bisection on a dense parameter, independent of the Newton solver. */
function timingOracle(x1: number, y1: number, x2: number, y2: number, x: number): number {
  let lo = 0, hi = 1;
  for (let i = 0; i < 200; i++) {
    const u = (lo + hi) / 2;
    const xu = bezier([0], [0, x1, x2, 1], 1, u)[0];
    if (xu > x) hi = u; else lo = u;
  }
  return bezier([0], [0, y1, y2, 1], 1, (lo + hi) / 2)[0];
}

describe('cubicBezierTiming', () => {
  test('fixed cases: linear is the identity, exact ends, clamped outside, symmetric ease-in-out', () => {
    for (const x of [0, 0.1, 0.5, 0.9, 1]) expect(cubicBezierTiming(0, 0, 1, 1, x)).toBeCloseTo(x, 13);
    expect(cubicBezierTiming(0.42, 0, 0.58, 1, 0)).toBe(0);
    expect(cubicBezierTiming(0.42, 0, 0.58, 1, 1)).toBe(1);
    expect(cubicBezierTiming(0.42, 0, 0.58, 1, -2)).toBe(0);
    expect(cubicBezierTiming(0.42, 0, 0.58, 1, 3)).toBe(1);
    expect(cubicBezierTiming(0.42, 0, 0.58, 1, 0.5)).toBeCloseTo(0.5, 13);
    // Ease-in is slow at the start: at half the time, less than half the progress.
    expect(cubicBezierTiming(0.42, 0, 1, 1, 0.5)).toBeLessThan(0.5);
    expect(cubicBezierTiming(0, 0, 0.58, 1, 0.5)).toBeGreaterThan(0.5);
    expect(Number.isNaN(cubicBezierTiming(0.42, 0, 0.58, 1, NaN))).toBe(true);
    // Degenerate handles (x1 = x2 = 0: x(u) flat at u = 0) still converge.
    expect(cubicBezierTiming(0, 0.5, 0, 0.5, 1e-9)).toBeCloseTo(timingOracle(0, 0.5, 0, 0.5, 1e-9), 9);
  });

  test(`matches a bisection oracle, is non-decreasing in x for y handles in [0, 1] (seed ${SEED})`, () => {
    fc.assert(
      fc.property(unit, unit, unit, unit, unit, unit, (x1, y1, x2, y2, xa, xb) => {
        const ya = cubicBezierTiming(x1, y1, x2, y2, xa);
        // Where x(u) is flat a tiny error in x moves u (and y) much more: 1e-7.
        expect(Math.abs(ya - timingOracle(x1, y1, x2, y2, xa))).toBeLessThanOrEqual(1e-7);
        const [lo, hi] = xa <= xb ? [xa, xb] : [xb, xa];
        expect(cubicBezierTiming(x1, y1, x2, y2, hi) - cubicBezierTiming(x1, y1, x2, y2, lo)).toBeGreaterThanOrEqual(-1e-12);
      }),
      FC_PARAMS,
    );
  });

  test(`ease-in-out handles (a, 0, 1 − a, 1) are point-symmetric: f(1 − x) = 1 − f(x) (seed ${SEED})`, () => {
    fc.assert(
      fc.property(unit, unit, (a, x) => {
        expect(Math.abs(cubicBezierTiming(a, 0, 1 - a, 1, 1 - x) - (1 - cubicBezierTiming(a, 0, 1 - a, 1, x)))).toBeLessThanOrEqual(1e-9);
      }),
      FC_PARAMS,
    );
  });
});
