/**
 * The interpolation lesson's glue (lessons/interpolation/model.ts): from the
 * schema's lists to the arrays the core takes, and the arc-length helper the
 * figures and plots share.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson from '../../lessons/interpolation/lesson';
import { bezier } from '../../src/core/interpolation';
import { activeControlRows, ArcLength, controlPoints, keyArrays, MAX_DEGREE, sampleCurve } from '../../lessons/interpolation/model';
import { EPS64, FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';

/** The lesson's default control points (start, five attractors, end). */
const CTRL = lesson.params.ctrl.default.map((r) => [...r]);
const coord = fc.double({ min: -1, max: 1, noNaN: true });
const ctrlList = fc.array(fc.tuple(coord, coord), { minLength: MAX_DEGREE + 1, maxLength: MAX_DEGREE + 1 });

describe('keyArrays', () => {
  it('splits (time, x, y) rows into times and stride-2 values', () => {
    const times = new Float64Array(6), values = new Float64Array(12);
    const n = keyArrays({ keys: [[0, -0.85, -0.55], [0.2, -0.45, 0.6], [1, 0.85, -0.5]] }, times, values);
    expect(n).toBe(3);
    expectClose(times.subarray(0, 3), [0, 0.2, 1]);
    expectClose(values.subarray(0, 6), [-0.85, -0.55, -0.45, 0.6, 0.85, -0.5]);
    // Unused slots are left alone.
    expect(values[6]).toBe(0);
  });

  it('writes no more keys than the buffers hold', () => {
    const times = new Float64Array(2), values = new Float64Array(4);
    expect(keyArrays({ keys: [[0, 1, 2], [0.5, 3, 4], [1, 5, 6]] }, times, values)).toBe(2);
    expectClose(values, [1, 2, 3, 4]);
  });

  it(`round-trips every row (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 6 }), (rows) => {
        const keys = rows.map((r) => [...r]);
        const times = new Float64Array(6), values = new Float64Array(12);
        const n = keyArrays({ keys }, times, values);
        expect(n).toBe(keys.length);
        for (let i = 0; i < n; i++) expect([times[i], values[2 * i], values[2 * i + 1]]).toEqual(keys[i]);
      }),
      FC_PARAMS,
    );
  });
});

describe('controlPoints and activeControlRows', () => {
  it('degree 3: start, two attractors, and the last row as the end', () => {
    const out = controlPoints({ degree: 3, ctrl: CTRL }, new Float64Array(14));
    expectClose(out, [-0.9, -0.6, -0.75, 0.75, 0.6, 0.8, 0.9, -0.35]);
    expect(activeControlRows({ degree: 3, ctrl: CTRL })).toEqual([true, true, true, false, false, false, true]);
  });

  it('degree 1 is the segment from the start to the end', () => {
    expectClose(controlPoints({ degree: 1, ctrl: CTRL }, new Float64Array(14)), [-0.9, -0.6, 0.9, -0.35]);
    expect(activeControlRows({ degree: 1, ctrl: CTRL }).filter(Boolean).length).toBe(2);
  });

  it(`uses n + 1 points, the same rows the controls show (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: MAX_DEGREE }), ctrlList, (degree, rows) => {
        const ctrl = rows.map((r) => [...r]);
        const out = controlPoints({ degree, ctrl }, new Float64Array(2 * (MAX_DEGREE + 1)));
        expect(out.length).toBe(2 * (degree + 1));
        const active = activeControlRows({ degree, ctrl });
        const used = ctrl.filter((_, i) => active[i]).flat();
        expect(Array.from(out)).toEqual(used);
      }),
      FC_PARAMS,
    );
  });
});

describe('sampleCurve', () => {
  it('starts at P0, ends at the end point, and matches bezier at every step', () => {
    const pts = controlPoints({ degree: 4, ctrl: CTRL }, new Float64Array(14));
    const out = sampleCurve(new Float64Array(2 * 11), pts, 11);
    expectClose(out.subarray(0, 2), [-0.9, -0.6]);
    expectClose(out.subarray(20, 22), [0.9, -0.35]);
    const b = new Float64Array(2);
    for (let k = 0; k <= 10; k++) expectClose(out.subarray(2 * k, 2 * k + 2), bezier(b, pts, 2, k / 10));
  });

  it(`degree 1 gives equally spaced points on the segment (seed ${SEED})`, () => {
    fc.assert(
      fc.property(coord, coord, coord, coord, fc.integer({ min: 2, max: 50 }), (x0, y0, x1, y1, m) => {
        const out = sampleCurve(new Float64Array(2 * m), [x0, y0, x1, y1], m);
        for (let k = 0; k < m; k++) {
          const u = k / (m - 1);
          expectClose(out.subarray(2 * k, 2 * k + 2), [x0 + u * (x1 - x0), y0 + u * (y1 - y0)], 1e-12);
        }
      }),
      FC_PARAMS,
    );
  });
});

describe('ArcLength', () => {
  it('keeps its table while the sample count stays, and resizes when it changes', () => {
    const arc = new ArcLength();
    const pts = controlPoints({ degree: 3, ctrl: CTRL }, new Float64Array(14));
    const a = arc.update(pts, 12);
    expect(a.t.length).toBe(13);
    expect(arc.update(pts, 12)).toBe(a);
    expect(arc.update(pts, 40).t.length).toBe(41);
  });

  it('follows t unless constant speed is on; the ends are exact either way', () => {
    const arc = new ArcLength();
    arc.update(controlPoints({ degree: 3, ctrl: CTRL }, new Float64Array(14)), 12);
    expect(arc.parameterAt(0.37, false)).toBe(0.37);
    expect(arc.parameterAt(0, true)).toBeCloseTo(0, 12);
    expect(arc.parameterAt(1, true)).toBeCloseTo(1, 12);
  });

  it('on a uniformly parametrised line, constant speed is t itself', () => {
    const arc = new ArcLength();
    const table = arc.update([0, 0, 1, 1, 2, 2], 8);
    expect(table.s[table.s.length - 1]).toBeCloseTo(2 * Math.SQRT2, 12);
    for (const u of [0.1, 0.25, 0.5, 0.9]) expect(Math.abs(arc.parameterAt(u, true) - u)).toBeLessThan(EPS64);
  });

  it(`constant-speed parameter never runs backwards (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: MAX_DEGREE }), ctrlList, fc.integer({ min: 2, max: 200 }), (degree, rows, samples) => {
        const arc = new ArcLength();
        arc.update(controlPoints({ degree, ctrl: rows.map((r) => [...r]) }, new Float64Array(14)), samples);
        let last = -Infinity;
        for (let k = 0; k <= 20; k++) {
          const t = arc.parameterAt(k / 20, true);
          expect(t).toBeGreaterThanOrEqual(last - EPS64);
          last = t;
        }
      }),
      { ...FC_PARAMS, numRuns: 100 },
    );
  });
});
