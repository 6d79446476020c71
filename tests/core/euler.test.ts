import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3, type EulerOrder } from 'three';
import { quat as glQuat } from 'gl-matrix';
import {
  EULER_SEQUENCES,
  GIMBAL_LOCK_EPS,
  axisRotationMat3,
  degreesOfFreedom,
  eulerPathPoint,
  eulerToMat3,
  eulerToQuat,
  gimbalAxes,
  interpolateEuler,
  isEulerSequence,
  lockCompensation,
  lockedAxisPair,
  mat3ToEuler,
  parseSequence,
  quatToEuler,
  type EulerSequence,
} from '../../src/core/euler';
import { equalsRotation, toMat3 } from '../../src/core/quaternion';
import { EPS32, EPS64, FC_PARAMS, SEED, expectClose, maxAbsDiff } from '../helpers/tolerance';
import { mulberry32 } from '../helpers/rng';

const PI = Math.PI;
const HALF_PI = Math.PI / 2;
const INTRINSIC = EULER_SEQUENCES.filter((s) => s === s.toUpperCase());
const EXTRINSIC = EULER_SEQUENCES.filter((s) => s === s.toLowerCase());

// ---------------------------------------------------------------------------
// Test-local oracle, written independently of the module: row-major 3×3
// matrices typed out from the textbook formulas.

type Rows = number[][];
function rx(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[1, 0, 0], [0, c, -s], [0, s, c]];
}
function ry(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
}
function rz(t: number): Rows {
  const c = Math.cos(t), s = Math.sin(t);
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}
const HAND: Record<string, (t: number) => Rows> = { x: rx, y: ry, z: rz };
function mul(a: Rows, b: Rows): Rows {
  return a.map((row) => [0, 1, 2].map((c) => row[0] * b[0][c] + row[1] * b[1][c] + row[2] * b[2][c]));
}
/** Row-major rows → column-major 9 numbers (m[c*3 + r]). */
function colMajor(a: Rows): number[] {
  const out: number[] = [];
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out.push(a[r][c]);
  return out;
}
/** The definition in the brief, literally: intrinsic R0·R1·R2, extrinsic R2·R1·R0. */
function handMatrix(angles: number[], seq: string): number[] {
  const f = seq.toLowerCase().split('').map((ch, n) => HAND[ch](angles[n]));
  const intrinsic = seq === seq.toUpperCase();
  return colMajor(intrinsic ? mul(mul(f[0], f[1]), f[2]) : mul(mul(f[2], f[1]), f[0]));
}
function mat(angles: ArrayLike<number>, seq: EulerSequence): number[] {
  return eulerToMat3(new Array(9).fill(0), angles, seq) as number[];
}
/** Column c of a column-major matrix. */
function col(m: ArrayLike<number>, c: number): number[] {
  return [m[c * 3], m[c * 3 + 1], m[c * 3 + 2]];
}
function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
function reversedSeq(seq: EulerSequence): EulerSequence {
  const r = seq.split('').reverse().join('');
  return (seq === seq.toLowerCase() ? r.toUpperCase() : r.toLowerCase()) as EulerSequence;
}
/** Difference of two angles modulo 2π, in [0, π]. */
function angleDiff(a: number, b: number): number {
  const d = Math.abs(a - b) % (2 * PI);
  return Math.min(d, 2 * PI - d);
}
function axesOf(seq: string): number[] {
  return seq.toLowerCase().split('').map((ch) => ch.charCodeAt(0) - 120);
}

// Arbitraries: any angle, and middle angles that hit the lock exactly, nearly
// (around and below GIMBAL_LOCK_EPS), or anywhere.
const angle = fc.double({ min: -4 * PI, max: 4 * PI, noNaN: true });
const lockMiddle = fc
  .tuple(fc.constantFrom(HALF_PI, -HALF_PI, 3 * HALF_PI, -5 * HALF_PI), fc.constantFrom(0, 1e-15, -1e-12, 1e-10, -1e-9, 1e-8, -1e-7, 1e-5))
  .map(([b, d]) => b + d);
const middle = fc.oneof(angle, lockMiddle);
const triple = fc.tuple(angle, middle, angle);
const seqArb = fc.constantFrom(...EULER_SEQUENCES);

// ---------------------------------------------------------------------------

describe('sequences', () => {
  it('lists the twelve Tait–Bryan sequences, six extrinsic and six intrinsic', () => {
    expect(new Set(EULER_SEQUENCES).size).toBe(12);
    expect([...EXTRINSIC].sort()).toEqual(['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx']);
    expect([...INTRINSIC].sort()).toEqual(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
    for (const s of EULER_SEQUENCES) expect(isEulerSequence(s)).toBe(true);
    for (const s of ['', 'xy', 'xyzx', 'xyx', 'xxy', 'abc', 'xYz', 'XYX', 'ZZY', 42, null]) {
      expect(isEulerSequence(s)).toBe(false);
    }
  });

  it('parses axes, case and parity', () => {
    expect(parseSequence('XYZ')).toMatchObject({ intrinsic: true, axes: [0, 1, 2], parity: 1, intrinsicAxes: [0, 1, 2], intrinsicParity: 1 });
    expect(parseSequence('zyx')).toMatchObject({ intrinsic: false, axes: [2, 1, 0], parity: -1, intrinsicAxes: [0, 1, 2], intrinsicParity: 1 });
    expect(parseSequence('YZX')).toMatchObject({ axes: [1, 2, 0], parity: 1 });
    expect(parseSequence('xzy')).toMatchObject({ axes: [0, 2, 1], parity: -1, intrinsicAxes: [1, 2, 0], intrinsicParity: 1 });
    expect(parseSequence('XYZ')).toBe(parseSequence('XYZ')); // shared, no allocation
    expect(Object.isFrozen(parseSequence('XYZ'))).toBe(true);
  });

  it.each([
    ['', /empty/],
    ['xy', /exactly 3/],
    ['xyzx', /exactly 3/],
    ['abc', /unknown axis "a"/],
    ['xyw', /unknown axis "w"/],
    ['xYz', /mixes cases/],
    ['xxy', /back to back/],
    ['XYY', /back to back/],
    ['xyx', /proper Euler.*not supported/],
    ['ZXZ', /proper Euler.*not supported/],
  ])('rejects %j with a RangeError saying why', (s, why) => {
    expect(() => parseSequence(s)).toThrow(RangeError);
    expect(() => parseSequence(s)).toThrow(why);
  });

  it('every function rejects an unknown sequence', () => {
    const bad = 'xyx' as EulerSequence;
    const a = [0.1, 0.2, 0.3];
    expect(() => eulerToMat3([], a, bad)).toThrow(RangeError);
    expect(() => eulerToQuat([], a, bad)).toThrow(RangeError);
    expect(() => mat3ToEuler([], mat(a, 'XYZ'), bad)).toThrow(/proper Euler/);
    expect(() => quatToEuler([], [0, 0, 0, 1], bad)).toThrow(RangeError);
    expect(() => degreesOfFreedom(a, bad)).toThrow(RangeError);
    expect(() => gimbalAxes([], a, bad)).toThrow(RangeError);
    expect(() => lockedAxisPair(a, bad)).toThrow(RangeError);
    expect(() => lockCompensation([], a, bad, 0.1)).toThrow(RangeError);
    expect(() => eulerPathPoint([], a, a, bad, 0.5, [1, 0, 0])).toThrow(RangeError);
  });
});

describe('axisRotationMat3', () => {
  it('matches the hand matrices and turns counter-clockwise', () => {
    for (const t of [0, 0.3, -1.2, PI]) {
      expectClose(axisRotationMat3([], 0, t), colMajor(rx(t)));
      expectClose(axisRotationMat3([], 1, t), colMajor(ry(t)));
      expectClose(axisRotationMat3([], 2, t), colMajor(rz(t)));
    }
    // Quarter turns: x→y about z, y→z about x, z→x about y.
    expectClose(col(axisRotationMat3([], 2, HALF_PI), 0), [0, 1, 0]);
    expectClose(col(axisRotationMat3([], 0, HALF_PI), 1), [0, 0, 1]);
    expectClose(col(axisRotationMat3([], 1, HALF_PI), 2), [1, 0, 0]);
  });
  it('rejects a bad axis index', () => {
    expect(() => axisRotationMat3([], 3 as 0, 1)).toThrow(RangeError);
  });
});

describe('eulerToMat3 / eulerToQuat: fixed cases', () => {
  it.each(EULER_SEQUENCES)('%s matches the hand product of axis matrices', (seq) => {
    for (const a of [[0.3, 0.5, 0.7], [-2.1, 1.2, 3.0], [PI, -HALF_PI, 0.25]]) {
      expectClose(mat(a, seq), handMatrix(a, seq));
    }
  });

  it('XYZ is the familiar closed form (row 0 = [cb cc, −cb sc, sb])', () => {
    const [a, b, c] = [0.3, 0.5, 0.7];
    const m = mat([a, b, c], 'XYZ');
    expectClose([m[0], m[3], m[6]], [Math.cos(b) * Math.cos(c), -Math.cos(b) * Math.sin(c), Math.sin(b)]);
    expectClose([m[7], m[8]], [-Math.sin(a) * Math.cos(b), Math.cos(a) * Math.cos(b)]);
  });

  it('extrinsic applies the first letter first; intrinsic the first letter outermost', () => {
    // 'xyz' (90°, 90°, 0): y → (Rx) z → (Ry about world y) x.
    expectClose(col(mat([HALF_PI, HALF_PI, 0], 'xyz'), 1), [1, 0, 0]);
    // 'XYZ' (90°, 90°, 0) = Rx·Ry: y → (Ry) y → (Rx) z.
    expectClose(col(mat([HALF_PI, HALF_PI, 0], 'XYZ'), 1), [0, 0, 1]);
    // A single angle is the same for both cases.
    expectClose(mat([0, 0, 0.4], 'zxy'), colMajor(ry(0.4)));
    expectClose(mat([0, 0, 0.4], 'ZXY'), colMajor(ry(0.4)));
  });

  it('zero angles give the identity, as matrix and as quaternion [0,0,0,1]', () => {
    for (const seq of EULER_SEQUENCES) {
      expectClose(mat([0, 0, 0], seq), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
      expectClose(eulerToQuat([], [0, 0, 0], seq), [0, 0, 0, 1]);
    }
  });

  it('eulerToQuat has a consistent (deterministic) sign: the product of the half-angle factors', () => {
    // Rx(2π) is the identity rotation but its factor is (0,0,0,−1).
    expectClose(eulerToQuat([], [2 * PI, 0, 0], 'XYZ'), [0, 0, 0, -1]);
    const q1 = eulerToQuat(new Float64Array(4), [0.3, -1, 2], 'yzx');
    const q2 = eulerToQuat(new Float64Array(4), [0.3, -1, 2], 'yzx');
    expect(Array.from(q1)).toEqual(Array.from(q2));
  });
});

describe('mat3ToEuler: fixed cases', () => {
  it.each(EULER_SEQUENCES)('%s recovers canonical angles exactly where they are unique', (seq) => {
    for (const a of [[0.3, 0.5, 0.7], [-2.9, -1.4, 3.1], [1, 0, -1], [3.0, 1.5, -0.2]]) {
      expectClose(mat3ToEuler([0, 0, 0], mat(a, seq), seq), a, 1e-12);
    }
  });

  it.each(EULER_SEQUENCES)('%s at gimbal lock (middle = ±π/2): third = 0, round trip holds', (seq) => {
    for (const b of [HALF_PI, -HALF_PI]) {
      const a = [0.7, b, -1.1];
      const m = mat(a, seq);
      const out = mat3ToEuler([9, 9, 9], m, seq);
      expect(out[2]).toBe(0);
      expect(Object.is(out[2], -0)).toBe(false);
      expect(out[1]).toBeCloseTo(b, 12);
      expectClose(mat(out, seq), m);
      // The whole turn went into the first angle: it equals lockCompensation
      // with the delta that makes the third angle 0 (third moves by ∓delta).
      const thirdPerDelta = lockCompensation([], a, seq, 1)[2] - a[2]; // = −σ = ±1
      const zeroed = lockCompensation([], a, seq, -a[2] / thirdPerDelta);
      expect(zeroed[2]).toBeCloseTo(0, 15);
      expect(angleDiff(out[0], zeroed[0])).toBeLessThan(EPS64);
      expect(degreesOfFreedom(a, seq)).toBe(2);
      expect(lockedAxisPair(a, seq)).not.toBeNull();
      const g = gimbalAxes([], a, seq);
      expect(Math.abs(dot3(g.slice(0, 3), g.slice(6, 9)))).toBeCloseTo(1, 12);
    }
  });

  it.each(EULER_SEQUENCES)('%s wraps half turns to +π, never −π', (seq) => {
    const ax = axesOf(seq);
    // Exact half turns about a coordinate axis: diag with −1 off that axis.
    const halfTurn = (axis: number) => {
      const d = [-1, -1, -1];
      d[axis] = 1;
      return [d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]];
    };
    expect(mat3ToEuler([], halfTurn(ax[0]), seq)).toEqual([PI, 0, 0]);
    expect(mat3ToEuler([], halfTurn(ax[2]), seq)).toEqual([0, 0, PI]);
    // A half turn about the middle axis has middle angle π: outside [−π/2, π/2],
    // so it comes back as (π, 0, π).
    expect(mat3ToEuler([], halfTurn(ax[1]), seq)).toEqual([PI, 0, PI]);
    // −π in, +π out; the matrices of π and −π agree.
    const out = mat3ToEuler([], mat([-PI, 0.3, -PI], seq), seq);
    expect(out[0]).toBeGreaterThan(-PI);
    expect(out[2]).toBeGreaterThan(-PI);
    expectClose(mat([-PI, 0.3, -PI], seq), mat([PI, 0.3, PI], seq));
    expectClose(mat(out, seq), mat([PI, 0.3, PI], seq));
  });

  it('GIMBAL_LOCK_EPS separates locked from merely close', () => {
    // Just inside the threshold: third forced to 0, the matrix still reproduces to ~cos β.
    const near = [0.4, HALF_PI - GIMBAL_LOCK_EPS / 10, 0.9];
    const a = mat3ToEuler([], mat(near, 'ZXY'), 'ZXY');
    expect(a[2]).toBe(0);
    expectClose(mat(a, 'ZXY'), mat(near, 'ZXY'));
    // Just outside: the original angles come back.
    const far = [0.4, HALF_PI - GIMBAL_LOCK_EPS * 10, 0.9];
    const b = mat3ToEuler([], mat(far, 'ZXY'), 'ZXY');
    expect(b[2]).not.toBe(0);
    expectClose(mat(b, 'ZXY'), mat(far, 'ZXY'));
    expect(b[2]).toBeCloseTo(0.9, 2);
  });

  it.each(EULER_SEQUENCES)(`%s at lock through a quaternion (noisier entries) still zeroes the third angle (mulberry32 seed ${SEED})`, (seq) => {
    const rng = mulberry32(SEED);
    for (let n = 0; n < 50; n++) {
      const a = [rng() * 8 - 4, rng() < 0.5 ? HALF_PI : -HALF_PI, rng() * 8 - 4];
      const q = eulerToQuat([], a, seq);
      const e = quatToEuler([], q, seq);
      expect(e[2]).toBe(0);
      expect(equalsRotation(eulerToQuat([], e, seq), q, EPS64)).toBe(true);
    }
  });
});

describe(`properties (fast-check seed ${SEED})`, () => {
  it(`Euler → matrix → Euler → matrix round trip, all 12 sequences, lock included (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, (seq, a) => {
        const m = mat(a, seq);
        const e = mat3ToEuler(new Float64Array(3), m, seq);
        expect(maxAbsDiff(mat(e, seq), m)).toBeLessThanOrEqual(EPS64);
        // Ranges: middle in [−π/2, π/2], first and third in (−π, π].
        expect(Math.abs(e[1])).toBeLessThanOrEqual(HALF_PI);
        for (const n of [0, 2]) {
          expect(e[n]).toBeGreaterThan(-PI);
          expect(e[n]).toBeLessThanOrEqual(PI);
        }
      }),
      FC_PARAMS,
    );
  });

  it(`eulerToQuat agrees with eulerToMat3 via toMat3, and quatToEuler round-trips (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, (seq, a) => {
        const q = eulerToQuat(new Float64Array(4), a, seq);
        expect(Math.hypot(q[0], q[1], q[2], q[3])).toBeCloseTo(1, 12);
        expect(maxAbsDiff(toMat3(new Float64Array(9), q), mat(a, seq))).toBeLessThanOrEqual(EPS64);
        const e = quatToEuler([0, 0, 0], q, seq);
        expect(equalsRotation(eulerToQuat([], e, seq), q, EPS64)).toBe(true);
        // q and −q are the same orientation, so the same angles.
        expectClose(quatToEuler([], [-q[0], -q[1], -q[2], -q[3]], seq), e, 0);
      }),
      FC_PARAMS,
    );
  });

  it(`extrinsic 'ijk' (a,b,c) equals intrinsic 'KJI' (c,b,a) (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.constantFrom(...EXTRINSIC), triple, (seq, [a, b, c]) => {
        const rev = reversedSeq(seq);
        expect(maxAbsDiff(mat([a, b, c], seq), mat([c, b, a], rev))).toBeLessThanOrEqual(EPS64);
        expect(equalsRotation(eulerToQuat([], [a, b, c], seq), eulerToQuat([], [c, b, a], rev), EPS64)).toBe(true);
      }),
      FC_PARAMS,
    );
  });

  it(`lockCompensation keeps the orientation at lock (seed ${SEED})`, () => {
    const atLock = fc.tuple(angle, fc.constantFrom(HALF_PI, -HALF_PI, 5 * HALF_PI, -3 * HALF_PI), angle);
    fc.assert(
      fc.property(seqArb, atLock, fc.double({ min: -2 * PI, max: 2 * PI, noNaN: true }), (seq, a, delta) => {
        const moved = lockCompensation([0, 0, 0], a, seq, delta);
        expect(moved[0]).toBe(a[0] + delta);
        expect(moved[1]).toBe(a[1]);
        expect(Math.abs(moved[2] - a[2])).toBeCloseTo(Math.abs(delta), 12);
        expect(maxAbsDiff(mat(moved, seq), mat(a, seq))).toBeLessThanOrEqual(EPS64 * 10);
      }),
      FC_PARAMS,
    );
  });

  it(`lockCompensation changes the orientation away from lock (seed ${SEED})`, () => {
    const away = fc.tuple(angle, fc.double({ min: -1.35, max: 1.35, noNaN: true }), angle);
    fc.assert(
      fc.property(seqArb, away, fc.double({ min: 0.5, max: 2 * PI - 0.5, noNaN: true }), (seq, a, delta) => {
        const moved = lockCompensation([0, 0, 0], a, seq, delta);
        expect(maxAbsDiff(mat(moved, seq), mat(a, seq))).toBeGreaterThan(1e-3);
      }),
      FC_PARAMS,
    );
  });

  it(`lockCompensation's sign: the other sign breaks the orientation at lock (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, fc.constantFrom(HALF_PI, -HALF_PI), angle, angle, fc.double({ min: 0.5, max: 2 * PI - 0.5, noNaN: true }), (seq, b, a0, a2, delta) => {
        const a = [a0, b, a2];
        const good = lockCompensation([], a, seq, delta);
        const wrong = [good[0], b, a2 - (good[2] - a2)];
        expect(maxAbsDiff(mat(wrong, seq), mat(a, seq))).toBeGreaterThan(1e-3);
      }),
      FC_PARAMS,
    );
  });

  it(`gimbalAxes: unit, middle ⊥ outer and inner, R = Rot(inner)·Rot(middle)·Rot(outer) (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, (seq, a) => {
        const g = gimbalAxes(new Float64Array(9), a, seq);
        const outer = g.slice(0, 3), mid = g.slice(3, 6), inner = g.slice(6, 9);
        for (const v of [outer, mid, inner]) expect(Math.hypot(v[0], v[1], v[2])).toBeCloseTo(1, 12);
        expect(Math.abs(dot3(outer, mid))).toBeLessThan(EPS64);
        expect(Math.abs(dot3(inner, mid))).toBeLessThan(EPS64);
        // Which angle drives which ring (documented): intrinsic 0/1/2, extrinsic 2/1/0.
        const intrinsic = seq === seq.toUpperCase();
        const [tOuter, tInner] = intrinsic ? [a[0], a[2]] : [a[2], a[0]];
        const ax = axesOf(seq);
        // The outer ring is a world axis; the inner one is where R takes its body axis.
        const outerAxis = intrinsic ? ax[0] : ax[2];
        const innerAxis = intrinsic ? ax[2] : ax[0];
        expectClose(outer, [0, 1, 2].map((n) => (n === outerAxis ? 1 : 0)));
        const m = mat(a, seq);
        expectClose(inner, col(m, innerAxis));
        // Independent composition with three.js: turning about world axes, inner first.
        const rot = (v: ArrayLike<number>, t: number) => new Quaternion().setFromAxisAngle(new Vector3(v[0], v[1], v[2]), t);
        const q = rot(inner, tInner).multiply(rot(mid, a[1])).multiply(rot(outer, tOuter));
        expect(equalsRotation([q.x, q.y, q.z, q.w], eulerToQuat([], a, seq), EPS64 * 10)).toBe(true);
      }),
      FC_PARAMS,
    );
  });
});

describe('gimbal lock detection', () => {
  it('degreesOfFreedom is 2 exactly at ±π/2 (mod 2π) within tolerance, else 3', () => {
    for (const seq of EULER_SEQUENCES) {
      for (const b of [HALF_PI, -HALF_PI, 3 * HALF_PI, -3 * HALF_PI, HALF_PI + 2 * PI * 3, HALF_PI + 5e-7]) {
        expect(degreesOfFreedom([0.2, b, 0.3], seq)).toBe(2);
      }
      for (const b of [0, PI, HALF_PI + 1e-5, 1.5, -1.5]) {
        expect(degreesOfFreedom([0.2, b, 0.3], seq)).toBe(3);
        expect(lockedAxisPair([0.2, b, 0.3], seq)).toBeNull();
      }
      expect(degreesOfFreedom([0.2, HALF_PI + 1e-5, 0.3], seq, 1e-4)).toBe(2);
      expect(lockedAxisPair([0.2, HALF_PI + 1e-5, 0.3], seq, 1e-4)).not.toBeNull();
    }
  });

  it(`lockedAxisPair names the outer and inner angle slots, whose axes are (anti)parallel (mulberry32 seed ${SEED})`, () => {
    expect(lockedAxisPair([0, HALF_PI, 0], 'XYZ')).toEqual([0, 2]);
    expect(lockedAxisPair([0, HALF_PI, 0], 'xyz')).toEqual([2, 0]);
    const rng = mulberry32(SEED);
    for (const seq of EULER_SEQUENCES) {
      const a = [rng() * 6 - 3, rng() < 0.5 ? HALF_PI : -HALF_PI, rng() * 6 - 3];
      const pair = lockedAxisPair(a, seq);
      expect(pair).not.toBeNull();
      const g = gimbalAxes([], a, seq);
      expect(Math.abs(dot3(g.slice(0, 3), g.slice(6, 9)))).toBeCloseTo(1, 12);
      // The pair's axes are the outer (world) and inner (body) axis letters.
      const ax = axesOf(seq);
      const [o, i] = pair!;
      expect(g[ax[o]]).toBe(1); // outer ring axis = world axis seq[o]
      expectClose(g.slice(6, 9), col(mat(a, seq), ax[i]));
      // Away from lock the outer and inner axes are not parallel.
      const b = [a[0], 0.4, a[2]];
      const h = gimbalAxes([], b, seq);
      expect(Math.abs(dot3(h.slice(0, 3), h.slice(6, 9)))).toBeCloseTo(Math.sin(0.4), 12);
    }
  });

  it('lockCompensation signs for two named cases', () => {
    // 'XYZ' at +π/2: Rx(a)Ry(π/2)Rz(c) depends on a + c → third gets −δ.
    expect(lockCompensation([], [0.1, HALF_PI, 0.2], 'XYZ', 0.5)).toEqual([0.6, HALF_PI, 0.2 - 0.5]);
    // 'xyz' at +π/2: Rz(c)Ry(π/2)Rx(a) = Rz(c − a)Ry(π/2) → third gets +δ.
    expect(lockCompensation([], [0.1, HALF_PI, 0.2], 'xyz', 0.5)).toEqual([0.6, HALF_PI, 0.2 + 0.5]);
    // Flipping the middle sign flips it.
    expect(lockCompensation([], [0.1, -HALF_PI, 0.2], 'XYZ', 0.5)[2]).toBeCloseTo(0.7, 15);
  });
});

describe('interpolateEuler / eulerPathPoint', () => {
  it('is exact at the ends, the midpoint at t = 0.5, and does not wrap', () => {
    const a0 = [0.1, -0.2, 0.3];
    const a1 = [1.1, 0.8, -2.7];
    expect(interpolateEuler([], a0, a1, 0)).toEqual(a0);
    expectClose(interpolateEuler([], a0, a1, 1), a1);
    expectClose(interpolateEuler([], a0, a1, 0.5), [0.6, 0.3, -1.2]);
    expectClose(interpolateEuler([], a0, a1, 0.25), [0.35, 0.05, -0.45]);
    // 170° → −170°: the naive path goes the long way through 0, not through 180°.
    const deg = PI / 180;
    expectClose(interpolateEuler([], [170 * deg, 0, 0], [-170 * deg, 0, 0], 0.5), [0, 0, 0]);
  });

  it('eulerPathPoint rotates p by the interpolated orientation, keeps |p|, and differs from slerp', () => {
    const a0 = [0, 0, 0];
    const a1 = [HALF_PI, HALF_PI, HALF_PI];
    const p = [0.3, -0.4, 1.2];
    expectClose(eulerPathPoint([], a0, a1, 'XYZ', 0, p), p);
    const m1 = mat(a1, 'XYZ');
    expectClose(eulerPathPoint([], a0, a1, 'XYZ', 1, p), [0, 1, 2].map((r) => m1[r] * p[0] + m1[3 + r] * p[1] + m1[6 + r] * p[2]));
    for (const t of [0.1, 0.5, 0.9]) {
      const v = eulerPathPoint([], a0, a1, 'XYZ', t, p);
      expect(Math.hypot(v[0], v[1], v[2])).toBeCloseTo(Math.hypot(p[0], p[1], p[2]), 12);
    }
    // The slerp midpoint (three.js) lies elsewhere: Euler interpolation is not the great arc.
    const q1 = eulerToQuat([], a1, 'XYZ');
    const qs = new Quaternion().slerp(new Quaternion(q1[0], q1[1], q1[2], q1[3]), 0.5);
    const vs = new Vector3(p[0], p[1], p[2]).applyQuaternion(qs);
    const ve = eulerPathPoint([], a0, a1, 'XYZ', 0.5, p);
    expect(Math.hypot(ve[0] - vs.x, ve[1] - vs.y, ve[2] - vs.z)).toBeGreaterThan(0.05);
    // And the path depends on the sequence, though both ends are the same orientation.
    const aZ = mat3ToEuler([], m1, 'ZYX');
    const vz = eulerPathPoint([], a0, aZ, 'ZYX', 0.5, p);
    expectClose(eulerPathPoint([], a0, aZ, 'ZYX', 1, p), eulerPathPoint([], a0, a1, 'XYZ', 1, p));
    expect(Math.hypot(vz[0] - ve[0], vz[1] - ve[1], vz[2] - ve[2])).toBeGreaterThan(0.05);
  });
});

// ---------------------------------------------------------------------------
// Cross-checks with three.js.
//
// three's Euler order 'XYZ' is the intrinsic 'XYZ' here: makeRotationFromEuler
// builds Rx·Ry·Rz. But three stores the angles by AXIS (euler.x, .y, .z), not
// by position in the order: order 'YXZ' with (x, y, z) is our 'YXZ' with
// angles [y, x, z]. Its setFromRotationMatrix uses the same ranges (middle by
// asin in [−π/2, π/2], the others by atan2) and at lock also zeroes the third
// (innermost) angle; but it declares "lock" when |sin middle| ≥ 0.9999999,
// i.e. cos middle ≤ ~4.5e-4: inside that band it drops up to ~4.5e-4 rad of
// the true third angle and no longer reproduces the matrix exactly.

function threeOrder(seq: EulerSequence): EulerOrder {
  return seq as EulerOrder;
}
function byAxis(a: ArrayLike<number>, seq: string): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  axesOf(seq).forEach((ax, n) => (out[ax] = a[n]));
  return out;
}
function bySlot(xyz: [number, number, number], seq: string): number[] {
  return axesOf(seq).map((ax) => xyz[ax]);
}
function threeMat3(m4: Matrix4): number[] {
  const e = m4.elements; // column-major 4×4
  return [e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]];
}
function toMatrix4(m: ArrayLike<number>): Matrix4 {
  return new Matrix4().set(m[0], m[3], m[6], 0, m[1], m[4], m[7], 0, m[2], m[5], m[8], 0, 0, 0, 0, 1);
}

describe(`cross-check with three.js Euler (seed ${SEED})`, () => {
  it(`makeRotationFromEuler and Quaternion.setFromEuler match, all six orders (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.constantFrom(...INTRINSIC), triple, (seq, a) => {
        const [x, y, z] = byAxis(a, seq);
        const e = new Euler(x, y, z, threeOrder(seq));
        expect(maxAbsDiff(threeMat3(new Matrix4().makeRotationFromEuler(e)), mat(a, seq))).toBeLessThanOrEqual(EPS64);
        const q = new Quaternion().setFromEuler(e);
        expect(equalsRotation([q.x, q.y, q.z, q.w], eulerToQuat([], a, seq), EPS64)).toBe(true);
        // Our extrinsic reversed sequence is the same rotation.
        const rev = reversedSeq(seq);
        expect(maxAbsDiff(threeMat3(new Matrix4().makeRotationFromEuler(e)), mat([a[2], a[1], a[0]], rev))).toBeLessThanOrEqual(EPS64);
      }),
      FC_PARAMS,
    );
  });

  it(`setFromRotationMatrix gives our angles away from lock (seed ${SEED})`, () => {
    const awayTriple = fc.tuple(angle, fc.double({ min: -HALF_PI + 1e-3, max: HALF_PI - 1e-3, noNaN: true }), angle);
    fc.assert(
      fc.property(fc.constantFrom(...INTRINSIC), awayTriple, (seq, a) => {
        const m = mat(a, seq);
        const e = new Euler().setFromRotationMatrix(toMatrix4(m), threeOrder(seq));
        const theirs = bySlot([e.x, e.y, e.z], seq);
        const ours = mat3ToEuler([], m, seq);
        for (let n = 0; n < 3; n++) expect(angleDiff(theirs[n], ours[n])).toBeLessThan(1e-8);
      }),
      FC_PARAMS,
    );
  });

  it.each(INTRINSIC)('%s at exact lock: both zero the third angle and agree', (seq) => {
    for (const b of [HALF_PI, -HALF_PI]) {
      const m = mat([0.7, b, -1.1], seq);
      const e = new Euler().setFromRotationMatrix(toMatrix4(m), threeOrder(seq));
      const theirs = bySlot([e.x, e.y, e.z], seq);
      expect(theirs[2]).toBe(0);
      const ours = mat3ToEuler([], m, seq);
      for (let n = 0; n < 3; n++) expect(angleDiff(theirs[n], ours[n])).toBeLessThan(1e-12);
    }
  });

  it.each(INTRINSIC)('%s near lock: three snaps the third angle to 0 and loses accuracy; we do not', (seq) => {
    const a = [0.7, HALF_PI - 1e-4, -1.1];
    const m = mat(a, seq);
    const e = new Euler().setFromRotationMatrix(toMatrix4(m), threeOrder(seq));
    const theirs = bySlot([e.x, e.y, e.z], seq);
    expect(theirs[2]).toBe(0);
    expect(maxAbsDiff(mat(theirs, seq), m)).toBeGreaterThan(EPS32);
    const ours = mat3ToEuler([], m, seq);
    expectClose(ours, a, 1e-9);
    expectClose(mat(ours, seq), m);
  });
});

// ---------------------------------------------------------------------------
// Cross-check with gl-matrix 3.4 quat.fromEuler(out, x, y, z, order).
//
// What the source (node_modules/gl-matrix/esm/quat.js) does, verified below:
// - x, y, z are DEGREES, named by axis (not by position in the order);
// - its lowercase order strings are INTRINSIC (its JSDoc says "intrinsic
//   order"): 'xyz' builds qx·qy·qz, i.e. our 'XYZ' with [x, y, z] — the
//   opposite of SciPy's lowercase = extrinsic, which this module follows;
//   equivalently gl 'abc' is our extrinsic 'cba' with the angles reversed;
// - the default order (glMatrix.ANGLE_ORDER) is 'zyx' = qz·qy·qx = our
//   intrinsic 'ZYX' with [z, y, x] = our extrinsic 'xyz' with [x, y, z]
//   ("roll x first, then pitch y, then yaw z about the fixed axes").

describe(`cross-check with gl-matrix quat.fromEuler (seed ${SEED})`, () => {
  const GL_ORDERS = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'] as const;
  const deg = 180 / PI;

  it(`gl order 'abc' (degrees, by axis) = our intrinsic 'ABC' = our extrinsic 'cba' (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.constantFrom(...GL_ORDERS), triple, (order, a) => {
        const upper = order.toUpperCase() as EulerSequence;
        const [x, y, z] = byAxis(a, upper);
        const g = glQuat.fromEuler(new Float64Array(4) as unknown as glQuat, x * deg, y * deg, z * deg, order);
        const g4 = [g[0], g[1], g[2], g[3]];
        expect(equalsRotation(g4, eulerToQuat([], a, upper), EPS64)).toBe(true);
        const rev = order.split('').reverse().join('') as EulerSequence;
        expect(equalsRotation(g4, eulerToQuat([], [a[2], a[1], a[0]], rev), EPS64)).toBe(true);
      }),
      FC_PARAMS,
    );
  });

  it("gl's default order is 'zyx' = our extrinsic 'xyz'; gl's lowercase 'xyz' is NOT our extrinsic 'xyz'", () => {
    const [x, y, z] = [0.3, -0.5, 1.1];
    const gDefault = glQuat.fromEuler(new Float64Array(4) as unknown as glQuat, x * deg, y * deg, z * deg);
    expect(equalsRotation([gDefault[0], gDefault[1], gDefault[2], gDefault[3]], eulerToQuat([], [x, y, z], 'xyz'), EPS64)).toBe(true);
    const gXyz = glQuat.fromEuler(new Float64Array(4) as unknown as glQuat, x * deg, y * deg, z * deg, 'xyz');
    expect(equalsRotation([gXyz[0], gXyz[1], gXyz[2], gXyz[3]], eulerToQuat([], [x, y, z], 'xyz'), 1e-3)).toBe(false);
    expect(equalsRotation([gXyz[0], gXyz[1], gXyz[2], gXyz[3]], eulerToQuat([], [x, y, z], 'XYZ'), EPS64)).toBe(true);
  });
});

// ---------------------------------------------------------------------------
// Aliasing, fresh out, inputs unchanged (wgpu-matrix style).

describe('aliasing and inputs', () => {
  const a = [0.4, -0.9, 2.2];
  const b = [-1.3, 0.6, 0.1];

  it('writes into a fresh out (plain array or Float64Array) and returns it; inputs unchanged', () => {
    for (const seq of EULER_SEQUENCES) {
      const aCopy = a.slice();
      const m = mat(a, seq);
      const mCopy = m.slice();
      const q = eulerToQuat([], a, seq);
      const qCopy = q.slice();
      for (const make of [() => new Float64Array(9), () => new Array<number>(9).fill(0)]) {
        let out = make();
        expect(eulerToMat3(out, a, seq)).toBe(out);
        expectClose(out, m, 0);
        out = make();
        expect(mat3ToEuler(out, m, seq)).toBe(out);
        out = make();
        expect(quatToEuler(out, q, seq)).toBe(out);
        out = make();
        expect(gimbalAxes(out, a, seq)).toBe(out);
        out = make();
        expect(eulerToQuat(out, a, seq)).toBe(out);
        out = make();
        expect(lockCompensation(out, a, seq, 0.3)).toBe(out);
        out = make();
        expect(eulerPathPoint(out, a, b, seq, 0.3, [1, 2, 3])).toBe(out);
      }
      degreesOfFreedom(a, seq);
      lockedAxisPair(a, seq);
      expect(a).toEqual(aCopy);
      expect(m).toEqual(mCopy);
      expect(q).toEqual(qCopy);
    }
    const out = [0, 0, 0];
    expect(interpolateEuler(out, a, b, 0.3)).toBe(out);
    expect(a).toEqual([0.4, -0.9, 2.2]);
    expect(b).toEqual([-1.3, 0.6, 0.1]);
  });

  it('interpolateEuler: out may alias a0 or a1', () => {
    const expected = interpolateEuler([], a, b, 0.3);
    const x = a.slice();
    expect(interpolateEuler(x, x, b, 0.3)).toBe(x);
    expect(x).toEqual(expected);
    const y = b.slice();
    expect(interpolateEuler(y, a, y, 0.3)).toBe(y);
    expect(y).toEqual(expected);
  });

  it('lockCompensation: out may alias angles', () => {
    for (const seq of EULER_SEQUENCES) {
      const expected = lockCompensation([], a, seq, 0.7);
      const x = a.slice();
      expect(lockCompensation(x, x, seq, 0.7)).toBe(x);
      expect(x).toEqual(expected);
    }
  });

  it('eulerPathPoint: out may alias p', () => {
    const p = [0.5, -1, 2];
    const expected = eulerPathPoint([], a, b, 'yzx', 0.6, p);
    expect(eulerPathPoint(p, a, b, 'yzx', 0.6, p)).toBe(p);
    expect(p).toEqual(expected);
  });

  it('mat3ToEuler: out may alias m (m is read completely first)', () => {
    for (const seq of EULER_SEQUENCES) {
      const m = mat(a, seq);
      const expected = mat3ToEuler([], m, seq);
      const alias = m.slice();
      mat3ToEuler(alias, alias, seq);
      expect(alias.slice(0, 3)).toEqual(expected);
    }
  });
});
