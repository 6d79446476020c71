/**
 * The interpolation lesson's glue (lessons/interpolation/model.ts): from the
 * schema's lists to the arrays the core takes, and the arc-length helper the
 * figures and plots share.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson from '../../lessons/interpolation/lesson';
import { arcLengthTable, bezier, curveLength } from '../../src/core/interpolation';
import {
  activeControlRows,
  ArcLength,
  armAngleLerp,
  armEndpointLerp,
  armLength,
  controlPoints,
  easeOf,
  JOIN_READOUT,
  JOIN_TITLE,
  joinKind,
  type JoinKind,
  keyArrays,
  MAX_DEGREE,
  Piecewise,
  sampleCurve,
  trueLength,
} from '../../lessons/interpolation/model';
import { EPS64, FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';

/** The lesson's default control points (start, five attractors, end). */
const CTRL = lesson.params.ctrl.default.map((r) => [...r]);
const coord = fc.double({ min: -1, max: 1, noNaN: true });
const unitT = fc.double({ min: 0, max: 1, noNaN: true });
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

describe('arm: choosing the animation variable', () => {
  it('interpolating the endpoint shortens the arm (to 0 halfway from 0 to π)', () => {
    const p = armEndpointLerp([0, 0], 0, Math.PI, 2, 0.5);
    expect(armLength(p)).toBeLessThan(EPS64);
    expect(armLength(armEndpointLerp([0, 0], 0, Math.PI / 2, 2, 0.5))).toBeCloseTo(Math.SQRT2, 14);
  });

  it('interpolating the angle keeps the length and passes through the top', () => {
    const p = armAngleLerp([0, 0], 0, Math.PI, 2, 0.5);
    expectClose(p, [0, 2]);
  });

  it(`both agree at s = 0 and s = 1; the angle version keeps |p| = length (seed ${SEED})`, () => {
    const angle = fc.double({ min: -7, max: 7, noNaN: true });
    fc.assert(
      fc.property(angle, angle, fc.double({ min: 0, max: 5, noNaN: true }), unitT, (a0, a1, len, s) => {
        for (const end of [0, 1]) {
          expectClose(armEndpointLerp([0, 0], a0, a1, len, end), armAngleLerp([0, 0], a0, a1, len, end), EPS64);
        }
        expect(Math.abs(armLength(armAngleLerp([0, 0], a0, a1, len, s)) - len)).toBeLessThanOrEqual(EPS64);
        // The chord never lies outside the circle.
        expect(armLength(armEndpointLerp([0, 0], a0, a1, len, s))).toBeLessThanOrEqual(len + EPS64);
      }),
      FC_PARAMS,
    );
  });
  it('arm functions write out and return it; a reused out gives the same result', () => {
    const out = new Float64Array(2).fill(NaN);
    expect(armEndpointLerp(out, 0.2, 1.4, 3, 0.3)).toBe(out);
    expectClose(out, armEndpointLerp([0, 0], 0.2, 1.4, 3, 0.3), 0);
    expect(armAngleLerp(out, 0.2, 1.4, 3, 0.3)).toBe(out);
    expectClose(out, armAngleLerp([0, 0], 0.2, 1.4, 3, 0.3), 0);
  });
});

describe('Piecewise (the piecewise-curve figure)', () => {
  const base = { keys: lesson.params.keys.default.map((r) => [...r]), tangents: 'catmullRom', kink: 0, ease: 'linear' };

  it('passes through every key at its time, whatever the tangents, kink and timing curve', () => {
    for (const tangents of ['catmullRom', 'zero']) {
      for (const kink of [0, 40]) {
        for (const ease of ['linear', 'easeInOut', 'easeIn', 'easeOut']) {
          const pw = new Piecewise(6).update({ ...base, tangents, kink, ease });
          for (const k of base.keys) expectClose(pw.at(new Float64Array(2), k[0]), [k[1], k[2]], 1e-12);
        }
      }
    }
  });

  it('a kink turns only the outgoing tangents of inner keys; zero tangents are zero', () => {
    const pw = new Piecewise(6).update({ ...base, kink: 90 });
    const n = base.keys.length;
    // First and last keys keep one tangent; inner ones turn by 90°: (x, y) → (−y, x).
    expectClose(pw.tangentsOut.subarray(0, 2), pw.tangentsIn.subarray(0, 2), 0);
    expectClose(pw.tangentsOut.subarray(2 * n - 2, 2 * n), pw.tangentsIn.subarray(2 * n - 2, 2 * n), 0);
    for (let i = 1; i < n - 1; i++) expectClose([pw.tangentsOut[2 * i], pw.tangentsOut[2 * i + 1]], [-pw.tangentsIn[2 * i + 1], pw.tangentsIn[2 * i]], 1e-15);
    const z = new Piecewise(6).update({ ...base, tangents: 'zero' });
    expect(Array.from(z.tangentsIn).every((x) => x === 0)).toBe(true);
  });

  it('easedTime keeps each key at its time and is non-decreasing; linear is the identity', () => {
    const lin = new Piecewise(6).update(base);
    const ease = new Piecewise(6).update({ ...base, ease: 'easeInOut' });
    let prev = -Infinity;
    for (let k = 0; k <= 200; k++) {
      const t = k / 200;
      expect(lin.easedTime(t)).toBeCloseTo(t, 12);
      const e = ease.easedTime(t);
      expect(e).toBeGreaterThanOrEqual(prev - 1e-12);
      prev = e;
    }
    for (const k of base.keys) expect(ease.easedTime(k[0])).toBeCloseTo(k[0], 12);
    // Ease in and out: at the middle of the first segment exactly its middle; a quarter in, behind.
    const [t0, t1] = [base.keys[0][0], base.keys[1][0]];
    expect(ease.easedTime((t0 + t1) / 2)).toBeCloseTo((t0 + t1) / 2, 12);
    expect(ease.easedTime(t0 + 0.25 * (t1 - t0))).toBeLessThan(t0 + 0.25 * (t1 - t0));
    // An unknown timing name falls back to linear.
    expect(Array.from(easeOf('nope'))).toEqual([0, 0, 1, 1]);
  });

  it('ease in and out is at rest at both ends of a segment; ease in only at the start, ease out only at the end', () => {
    const [t0, t1] = [base.keys[1][0], base.keys[2][0]];
    const h = 1e-6 * (t1 - t0);
    const rate = (name: string, t: number, dir: number) => {
      const pw = new Piecewise(6).update({ ...base, ease: name });
      return Math.abs(pw.easedTime(t + dir * h) - pw.easedTime(t)) / h;
    };
    // Rate of eased time against time just inside the segment: 0 means at rest there.
    expect(rate('easeInOut', t0, 1)).toBeLessThan(1e-3);
    expect(rate('easeInOut', t1, -1)).toBeLessThan(1e-3);
    expect(rate('easeIn', t0, 1)).toBeLessThan(1e-3);
    expect(rate('easeIn', t1, -1)).toBeGreaterThan(1.5);
    expect(rate('easeOut', t0, 1)).toBeGreaterThan(1.5);
    expect(rate('easeOut', t1, -1)).toBeLessThan(1e-3);
  });

  it('handles(i) gives the Bézier control points that the path follows on segment i', () => {
    const pw = new Piecewise(6).update({ ...base, kink: 30 });
    const h = pw.handles(new Float64Array(8), 1);
    const [t0, t1] = [base.keys[1][0], base.keys[2][0]];
    for (const s of [0.2, 0.5, 0.9]) expectClose(pw.at(new Float64Array(2), t0 + s * (t1 - t0)), bezier(new Float64Array(2), h, 2, s), 1e-14);
  });
});

describe('joinKind (the piecewise figure\'s "path joins" readout and title)', () => {
  const KEY_SETS = [
    lesson.params.keys.default.map((r) => [...r]),
    [[0, -0.8, 0.1], [0.15, -0.3, 0.7], [0.4, 0.2, -0.4], [0.8, 0.5, 0.5], [1, 0.9, -0.2]],
  ];
  const H = 1e-6;
  const a = new Float64Array(2), b = new Float64Array(2);

  /** Velocity just before and just after time tk, by one-sided differences of the figure's own path. */
  function sides(pw: Piecewise, tk: number): [number[], number[]] {
    pw.at(a, tk - H);
    pw.at(b, tk);
    const before = [(b[0] - a[0]) / H, (b[1] - a[1]) / H];
    pw.at(a, tk + H);
    return [before, [(a[0] - b[0]) / H, (a[1] - b[1]) / H]];
  }

  /** What the path does at its inner keys, measured: the same kinds joinKind names. */
  function measured(pw: Piecewise): JoinKind {
    if (pw.count < 3) return 'none';
    const kinds = new Set<JoinKind>();
    for (let i = 1; i < pw.count - 1; i++) {
      const [l, r] = sides(pw, pw.times[i]);
      const nl = Math.hypot(l[0], l[1]), nr = Math.hypot(r[0], r[1]);
      const jump = Math.hypot(l[0] - r[0], l[1] - r[1]);
      if (nl < 1e-3 && nr < 1e-3) kinds.add('stops');
      else if (jump < 1e-3 * Math.max(nl, nr)) kinds.add('C1');
      else if (Math.min(nl, nr) < 1e-3) kinds.add('jumps'); // at rest on one side only
      else if (jump > 0.05 * Math.max(nl, nr)) kinds.add('C0'); // moving on both sides, not alike
      else kinds.add('none'); // unclear: fails the comparison below
    }
    expect(kinds.size, `one kind at every inner key, got ${[...kinds].join(', ')}`).toBe(1);
    return [...kinds][0];
  }

  it('names what the velocity does at the inner keys, for every tangent rule, kink and timing curve', () => {
    const seen = new Set<JoinKind>();
    for (const keys of KEY_SETS) {
      for (const tangents of ['catmullRom', 'zero']) {
        for (const kink of [0, 30, -60]) {
          for (const ease of ['linear', 'easeInOut', 'easeIn', 'easeOut']) {
            const p = { keys, tangents, kink, ease };
            const kind = joinKind(p);
            expect(measured(new Piecewise(6).update(p)), JSON.stringify({ tangents, kink, ease })).toBe(kind);
            seen.add(kind);
          }
        }
      }
    }
    expect([...seen].sort()).toEqual(['C0', 'C1', 'jumps', 'stops']);
  });

  it('the cases the timing curve decides: ease in or out jumps even with collinear handles; ease in and out stops even with turned ones', () => {
    const keys = KEY_SETS[0];
    expect(joinKind({ keys, tangents: 'catmullRom', kink: 0, ease: 'easeIn' })).toBe('jumps');
    expect(joinKind({ keys, tangents: 'catmullRom', kink: 0, ease: 'easeOut' })).toBe('jumps');
    expect(joinKind({ keys, tangents: 'catmullRom', kink: 30, ease: 'easeInOut' })).toBe('stops');
    expect(JOIN_READOUT.jumps).toBe('C⁰ (velocity jumps)');
    expect(JOIN_READOUT.stops).toBe('C¹ (stops at keys)');
    expect(JOIN_TITLE.jumps.startsWith('joins: C⁰')).toBe(true);
    expect(JOIN_TITLE.stops.startsWith('joins: C¹')).toBe(true);
  });

  it('with no kink the handles at each inner key are collinear, at distances in proportion to the segment durations', () => {
    for (const keys of KEY_SETS) {
      const pw = new Piecewise(6).update({ keys, tangents: 'catmullRom', kink: 0, ease: 'linear' });
      const seg = new Float64Array(8), seg2 = new Float64Array(8);
      for (let i = 1; i < pw.count - 1; i++) {
        pw.handles(seg, i - 1);
        pw.handles(seg2, i);
        const k = [pw.values[2 * i], pw.values[2 * i + 1]];
        const back = [k[0] - seg[4], k[1] - seg[5]], ahead = [seg2[2] - k[0], seg2[3] - k[1]];
        expect(Math.abs(back[0] * ahead[1] - back[1] * ahead[0])).toBeLessThan(1e-14); // on one line through the key
        expect(back[0] * ahead[0] + back[1] * ahead[1]).toBeGreaterThan(0); // on opposite sides of it
        const ratio = Math.hypot(back[0], back[1]) / Math.hypot(ahead[0], ahead[1]);
        expect(ratio).toBeCloseTo((pw.times[i] - pw.times[i - 1]) / (pw.times[i + 1] - pw.times[i]), 12);
      }
    }
  });

  it('two keys make one segment and no join', () => {
    const p = { keys: [[0, -0.5, 0], [1, 0.5, 0.2]], tangents: 'catmullRom', kink: 30, ease: 'easeIn' };
    expect(joinKind(p)).toBe('none');
    expect(measured(new Piecewise(6).update(p))).toBe('none');
  });

  it('readout and title agree with each other for every kind', () => {
    for (const k of Object.keys(JOIN_READOUT) as JoinKind[]) expect(JOIN_TITLE[k]).toContain(JOIN_READOUT[k].split(' ')[0]);
  });
});

describe('trueLength', () => {
  it('is exact for a line and agrees with a very fine chord table on the default curve', () => {
    expect(trueLength([0, 0, 3, 4], 2)).toBeCloseTo(5, 13);
    const pts = controlPoints({ degree: 3, ctrl: CTRL }, new Float64Array(14));
    const fine = curveLength(arcLengthTable(pts, 2, 20000));
    expect(Math.abs(trueLength(pts, 2) - fine)).toBeLessThan(1e-8);
    // The chord sum is below it (a chord is never longer than its arc).
    expect(curveLength(arcLengthTable(pts, 2, 12))).toBeLessThan(trueLength(pts, 2));
  });
});
