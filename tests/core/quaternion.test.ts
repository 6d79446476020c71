import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import * as Q from '../../src/core/quaternion';
import { EPS32, EPS64, FC_PARAMS, SEED, expectClose, maxAbsDiff } from '../helpers/tolerance';
import { mulberry32 } from '../helpers/rng';
import { shoemake, unitQuatArb } from '../helpers/quat';

// ---------------------------------------------------------------- helpers

const SQRT1_2 = Math.SQRT1_2;

/** Arbitrary unit quaternion (fast-check biases towards 0/1, i.e. axis-aligned cases). */
const unitQuat = unitQuatArb;
const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point = fc.tuple(coord, coord, coord).map((p) => Float64Array.from(p));
/** Arbitrary quaternion of norm in [0.1, 10] (not unit). */
const anyQuat = fc
  .tuple(unitQuat, fc.double({ min: 0.1, max: 10, noNaN: true }))
  .map(([q, k]) => Q.scale(new Float64Array(4), q, k) as Float64Array);
const axisArb = fc
  .tuple(coord, coord, coord)
  .filter(([x, y, z]) => x * x + y * y + z * z > 1e-6)
  .map((p) => Float64Array.from(p));
const angleArb = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });

/** Oracle: q p q⁻¹ through Hamilton products of pure quaternions. */
function rotateByProducts(q: ArrayLike<number>, p: ArrayLike<number>): Float64Array {
  const pq = Q.fromValues(p[0], p[1], p[2], 0);
  const inv = Q.inverse(Q.create(), q);
  const r = Q.multiply(Q.create(), Q.multiply(Q.create(), q, pq), inv);
  return Float64Array.of(r[0], r[1], r[2]);
}

/** Column-major 3×3 product a·b (oracle). */
function mat3Mul(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = new Float64Array(9);
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += a[k * 3 + r] * b[c * 3 + k];
      out[c * 3 + r] = s;
    }
  return out;
}

function mat3Apply(m: ArrayLike<number>, p: ArrayLike<number>): Float64Array {
  return Float64Array.of(
    m[0] * p[0] + m[3] * p[1] + m[6] * p[2],
    m[1] * p[0] + m[4] * p[1] + m[7] * p[2],
    m[2] * p[0] + m[5] * p[1] + m[8] * p[2],
  );
}

/** Distance between rotations q ≡ −q, per component. */
function rotDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const neg = [-b[0], -b[1], -b[2], -b[3]];
  return Math.min(maxAbsDiff(a, b), maxAbsDiff(a, neg));
}

function halfTurn(axis: ArrayLike<number>): Float64Array {
  return Q.fromAxisAngle(Q.create(), axis, Math.PI) as Float64Array;
}

const rng = mulberry32(SEED);
function randomUnitQuat(): Float64Array {
  return shoemake(rng(), rng(), rng());
}

// ---------------------------------------------------------------- basics

describe('create / fromValues / identity / set / copy', () => {
  it('create() is a fresh Float64Array identity', () => {
    const a = Q.create();
    const b = Q.create();
    expect(a).toBeInstanceOf(Float64Array);
    expect(Array.from(a)).toEqual([0, 0, 0, 1]);
    expect(a).not.toBe(b);
  });
  it('fromValues keeps [x, y, z, w] order', () => {
    const q = Q.fromValues(1, 2, 3, 4);
    expect(q).toBeInstanceOf(Float64Array);
    expect(Array.from(q)).toEqual([1, 2, 3, 4]);
  });
  it('identity / set / copy write out and return it (plain array out too)', () => {
    const out = [9, 9, 9, 9];
    expect(Q.identity(out)).toBe(out);
    expect(out).toEqual([0, 0, 0, 1]);
    expect(Q.set(out, 1, 2, 3, 4)).toBe(out);
    expect(out).toEqual([1, 2, 3, 4]);
    const src = Q.fromValues(5, 6, 7, 8);
    const o2 = Q.create();
    expect(Q.copy(o2, src)).toBe(o2);
    expect(Array.from(o2)).toEqual([5, 6, 7, 8]);
    expect(Array.from(src)).toEqual([5, 6, 7, 8]);
    expect(Q.copy(src, src)).toBe(src);
    expect(Array.from(src)).toEqual([5, 6, 7, 8]);
  });
});

describe('add / scale', () => {
  it('add is component-wise, fresh out and aliased', () => {
    const a = Q.fromValues(1, 2, 3, 4);
    const b = Q.fromValues(10, 20, 30, 40);
    const out = Q.create();
    expect(Q.add(out, a, b)).toBe(out);
    expect(Array.from(out)).toEqual([11, 22, 33, 44]);
    expect(Array.from(a)).toEqual([1, 2, 3, 4]);
    expect(Array.from(b)).toEqual([10, 20, 30, 40]);
    Q.add(a, a, b);
    expect(Array.from(a)).toEqual([11, 22, 33, 44]);
    Q.add(b, a, b);
    expect(Array.from(b)).toEqual([21, 42, 63, 84]);
  });
  it('scale multiplies each component', () => {
    const q = Q.fromValues(1, -2, 3, -4);
    const out = Q.create();
    expect(Q.scale(out, q, -0.5)).toBe(out);
    expect(Array.from(out)).toEqual([-0.5, 1, -1.5, 2]);
    expect(Array.from(q)).toEqual([1, -2, 3, -4]);
    Q.scale(q, q, 2);
    expect(Array.from(q)).toEqual([2, -4, 6, -8]);
  });
});

// ---------------------------------------------------------------- axis-angle

describe('fromAxisAngle', () => {
  it('is (cos θ/2, sin θ/2 n), not the slides’ swapped (sin θ/2, cos θ/2 n)', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    expectClose(q, [0, 0, SQRT1_2, SQRT1_2]);
    const r = Q.fromAxisAngle(Q.create(), [1, 0, 0], Math.PI / 3);
    expectClose(r, [0.5, 0, 0, Math.cos(Math.PI / 6)]);
    expect(r[3]).toBeGreaterThan(r[0]); // the scalar part is the cosine
  });
  it('normalizes the axis', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 5, 0], 1);
    expectClose(q, [0, Math.sin(0.5), 0, Math.cos(0.5)]);
    const tiny = Q.fromAxisAngle(Q.create(), [1e-200, 0, 0], 1);
    expectClose(tiny, [Math.sin(0.5), 0, 0, Math.cos(0.5)]);
    const huge = Q.fromAxisAngle(Q.create(), [0, 0, 1e200], 1);
    expectClose(huge, [0, 0, Math.sin(0.5), Math.cos(0.5)]);
  });
  it('zero axis → identity (documented)', () => {
    expect(Array.from(Q.fromAxisAngle(Q.create(), [0, 0, 0], 1.3))).toEqual([0, 0, 0, 1]);
  });
  it('angle 0 → identity, angle 2π → −identity (same rotation)', () => {
    expectClose(Q.fromAxisAngle(Q.create(), [1, 2, 3], 0), [0, 0, 0, 1]);
    expectClose(Q.fromAxisAngle(Q.create(), [1, 2, 3], 2 * Math.PI), [0, 0, 0, -1]);
  });
  it('does not modify the axis; plain array out', () => {
    const axis = [1, 2, 3];
    const out: number[] = [0, 0, 0, 0];
    expect(Q.fromAxisAngle(out, axis, 0.7)).toBe(out);
    expect(axis).toEqual([1, 2, 3]);
    expect(Q.norm(out)).toBeCloseTo(1, 14);
  });
  it(`property (seed ${SEED}): matches gl-matrix setAxisAngle and three setFromAxisAngle`, () => {
    fc.assert(
      fc.property(axisArb, angleArb, (axis, angle) => {
        const ours = Q.fromAxisAngle(Q.create(), axis, angle);
        const n = glVec3.normalize(new Float64Array(3), axis);
        const gl = glQuat.setAxisAngle(new Float64Array(4), n, angle);
        const th = new Quaternion().setFromAxisAngle(new Vector3(n[0], n[1], n[2]), angle);
        expectClose(ours, gl, EPS64);
        expectClose(ours, [th.x, th.y, th.z, th.w], EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('toAxisAngle', () => {
  it('known rotation: 90° about z', () => {
    const axis = new Float64Array(3);
    const angle = Q.toAxisAngle(axis, [0, 0, SQRT1_2, SQRT1_2]);
    expect(angle).toBeCloseTo(Math.PI / 2, 14);
    expectClose(axis, [0, 0, 1]);
  });
  it('identity and −identity → angle 0, axis (1, 0, 0)', () => {
    const axis = [7, 7, 7];
    expect(Q.toAxisAngle(axis, [0, 0, 0, 1])).toBe(0);
    expect(axis).toEqual([1, 0, 0]);
    const axis2 = [7, 7, 7];
    expect(Q.toAxisAngle(axis2, [0, 0, 0, -1])).toBe(0);
    expect(axis2).toEqual([1, 0, 0]);
  });
  it('w < 0 gives an angle above π; half-turn gives π', () => {
    const axis = new Float64Array(3);
    const q = Q.fromAxisAngle(Q.create(), [0, 1, 0], 1.5 * Math.PI);
    expect(Q.toAxisAngle(axis, q)).toBeCloseTo(1.5 * Math.PI, 13);
    expectClose(axis, [0, 1, 0]);
    expect(Q.toAxisAngle(axis, [0, 0, 1, 0])).toBeCloseTo(Math.PI, 15);
    expectClose(axis, [0, 0, 1]);
  });
  it('non-unit and tiny quaternions give the same axis and angle', () => {
    const axis = new Float64Array(3);
    const q = Q.fromAxisAngle(Q.create(), [1, -2, 2], 0.8);
    const a1 = Q.toAxisAngle(axis, Q.scale(Q.create(), q, 7));
    expect(a1).toBeCloseTo(0.8, 14);
    expectClose(axis, [1 / 3, -2 / 3, 2 / 3]);
    const a2 = Q.toAxisAngle(axis, Q.scale(Q.create(), q, 1e-200));
    expect(a2).toBeCloseTo(0.8, 14);
    expectClose(axis, [1 / 3, -2 / 3, 2 / 3]);
  });
  it('a very small angle keeps its digits (atan2 form)', () => {
    const axis = new Float64Array(3);
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], 1e-12);
    expect(Q.toAxisAngle(axis, q) / 1e-12).toBeCloseTo(1, 12);
  });
  it('zero and NaN quaternions throw RangeError', () => {
    const axis = new Float64Array(3);
    expect(() => Q.toAxisAngle(axis, [0, 0, 0, 0])).toThrow(RangeError);
    expect(() => Q.toAxisAngle(axis, [0, 0, 0, 0])).toThrow(/zero quaternion/);
    expect(() => Q.toAxisAngle(axis, [NaN, 0, 0, 1])).toThrow(/NaN/);
    expect(() => Q.toAxisAngle(axis, [Infinity, 0, 0, 1])).toThrow(/infinite/);
  });
  it(`property (seed ${SEED}): inverts fromAxisAngle for θ in (0, 2π), range [0, 2π), agrees with gl-matrix getAxisAngle`, () => {
    fc.assert(
      fc.property(
        axisArb,
        fc.double({ min: 1e-3, max: 2 * Math.PI - 1e-3, noNaN: true }),
        unitQuat,
        (axis, angle, r) => {
          const q = Q.fromAxisAngle(Q.create(), axis, angle);
          const outAxis = new Float64Array(3);
          const back = Q.toAxisAngle(outAxis, q);
          expect(Math.abs(back - angle)).toBeLessThan(EPS64);
          const n = glVec3.normalize(new Float64Array(3), axis);
          expectClose(outAxis, n, EPS64);
          // Any unit quaternion: range, and rebuilding gives it back.
          const a2 = Q.toAxisAngle(outAxis, r);
          expect(a2).toBeGreaterThanOrEqual(0);
          expect(a2).toBeLessThan(2 * Math.PI);
          expectClose(Q.fromAxisAngle(Q.create(), outAxis, a2), r, EPS64);
          const glAxis = new Float64Array(3);
          const glAngle = glQuat.getAxisAngle(glAxis, q);
          expect(Math.abs(glAngle - angle)).toBeLessThan(EPS32);
          expectClose(glAxis, n, EPS32);
        },
      ),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- products

describe('multiply', () => {
  const i = [1, 0, 0, 0];
  const j = [0, 1, 0, 0];
  const k = [0, 0, 1, 0];
  const one = [0, 0, 0, 1];
  it('Hamilton’s rules: i² = j² = k² = ijk = −1, ij = k, ji = −k', () => {
    const out = Q.create();
    for (const u of [i, j, k]) expect(Array.from(Q.multiply(out, u, u))).toEqual([0, 0, 0, -1]);
    expect(Array.from(Q.multiply(out, i, j))).toEqual([0, 0, 1, 0]);
    expect(Array.from(Q.multiply(out, j, i))).toEqual([0, 0, -1, 0]);
    expect(Array.from(Q.multiply(out, j, k))).toEqual([1, 0, 0, 0]);
    expect(Array.from(Q.multiply(out, k, i))).toEqual([0, 1, 0, 0]);
    Q.multiply(out, Q.multiply(Q.create(), i, j), k);
    expect(Array.from(out)).toEqual([0, 0, 0, -1]);
    expect(Array.from(Q.multiply(out, one, [1, 2, 3, 4]))).toEqual([1, 2, 3, 4]);
  });
  it('the slides’ formula (s1s2 − v1·v2, s1v2 + s2v1 + v1×v2) on numbers', () => {
    // q1 = (s1, v1) = (1, (2, 3, 4)), q2 = (5, (6, 7, 8))
    // s = 5 − (12 + 21 + 32) = −60; v = 1·(6,7,8) + 5·(2,3,4) + (2,3,4)×(6,7,8)
    //   = (6,7,8) + (10,15,20) + (−4, 8, −4) = (12, 30, 24)
    const out = Q.multiply(Q.create(), [2, 3, 4, 1], [6, 7, 8, 5]);
    expect(Array.from(out)).toEqual([12, 30, 24, -60]);
  });
  it('b is applied first: multiply(qz, qx) rotates about x then z', () => {
    const qx = Q.fromAxisAngle(Q.create(), [1, 0, 0], Math.PI / 2);
    const qz = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    const both = Q.multiply(Q.create(), qz, qx);
    // y → (about x) z → (about z) z
    expectClose(Q.rotatePoint(new Float64Array(3), both, [0, 1, 0]), [0, 0, 1]);
    // x → (about x) x → (about z) y
    expectClose(Q.rotatePoint(new Float64Array(3), both, [1, 0, 0]), [0, 1, 0]);
  });
  it('aliasing: out === a, out === b, out === a === b; inputs unchanged', () => {
    const a0 = randomUnitQuat();
    const b0 = randomUnitQuat();
    const expected = Q.multiply(Q.create(), a0, b0);
    const a = Float64Array.from(a0);
    const b = Float64Array.from(b0);
    Q.multiply(a, a, b);
    expectClose(a, expected, 0);
    expectClose(b, b0, 0);
    const a2 = Float64Array.from(a0);
    const b2 = Float64Array.from(b0);
    Q.multiply(b2, a2, b2);
    expectClose(b2, expected, 0);
    expectClose(a2, a0, 0);
    const sq = Q.multiply(Q.create(), a0, a0);
    const a3 = Float64Array.from(a0);
    Q.multiply(a3, a3, a3);
    expectClose(a3, sq, 0);
  });
  it(`property (seed ${SEED}): matches gl-matrix quat.multiply and three multiplyQuaternions`, () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const ours = Q.multiply(Q.create(), a, b);
        const gl = glQuat.multiply(new Float64Array(4), a, b);
        const th = new Quaternion().multiplyQuaternions(
          new Quaternion(a[0], a[1], a[2], a[3]),
          new Quaternion(b[0], b[1], b[2], b[3]),
        );
        expectClose(ours, gl, EPS64 * 100);
        expectClose(ours, [th.x, th.y, th.z, th.w], EPS64 * 100);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): |q1 q2| = |q1||q2|; unit × unit stays unit`, () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, unitQuat, unitQuat, (a, b, u, v) => {
        const p = Q.multiply(Q.create(), a, b);
        expect(Math.abs(Q.norm(p) - Q.norm(a) * Q.norm(b))).toBeLessThan(EPS64 * 100);
        expect(Math.abs(Q.norm(Q.multiply(Q.create(), u, v)) - 1)).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): conj(q1 q2) = conj(q2) conj(q1); associative`, () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (a, b, c) => {
        const lhs = Q.conjugate(Q.create(), Q.multiply(Q.create(), a, b));
        const rhs = Q.multiply(Q.create(), Q.conjugate(Q.create(), b), Q.conjugate(Q.create(), a));
        expectClose(lhs, rhs, EPS64 * 100);
        const ab_c = Q.multiply(Q.create(), Q.multiply(Q.create(), a, b), c);
        const a_bc = Q.multiply(Q.create(), a, Q.multiply(Q.create(), b, c));
        expectClose(ab_c, a_bc, EPS64 * 1e4);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): composition rotatePoint(q2 q1, p) = rotatePoint(q2, rotatePoint(q1, p))`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, point, (q1, q2, p) => {
        const q21 = Q.multiply(Q.create(), q2, q1);
        const lhs = Q.rotatePoint(new Float64Array(3), q21, p);
        const rhs = Q.rotatePoint(new Float64Array(3), q2, Q.rotatePoint(new Float64Array(3), q1, p));
        expectClose(lhs, rhs, EPS64 * 10);
      }),
      FC_PARAMS,
    );
  });
});

describe('conjugate / inverse', () => {
  it('conjugate negates v; fresh out and aliased', () => {
    const q = Q.fromValues(1, 2, 3, 4);
    const out = Q.create();
    expect(Q.conjugate(out, q)).toBe(out);
    expect(Array.from(out)).toEqual([-1, -2, -3, 4]);
    expect(Array.from(q)).toEqual([1, 2, 3, 4]);
    Q.conjugate(q, q);
    expect(Array.from(q)).toEqual([-1, -2, -3, 4]);
  });
  it('inverse is q̄/|q|²', () => {
    const out = Q.inverse(Q.create(), [1, 2, 3, 4]);
    expectClose(out, [-1 / 30, -2 / 30, -3 / 30, 4 / 30]);
  });
  it('inverse of a unit quaternion is its conjugate', () => {
    const q = randomUnitQuat();
    expectClose(Q.inverse(Q.create(), q), Q.conjugate(Q.create(), q), EPS64);
  });
  it('inverse of tiny and huge quaternions (|q|² under/overflows)', () => {
    for (const k of [1e-170, 1e-300, 1e170, 1e300]) {
      const q = Q.scale(Q.create(), [1, 2, 3, 4], k);
      const inv = Q.inverse(Q.create(), q);
      const expected = [-1 / 30 / k, -2 / 30 / k, -3 / 30 / k, 4 / 30 / k];
      for (let c = 0; c < 4; c++) expect(inv[c] / expected[c]).toBeCloseTo(1, 12);
    }
  });
  it('zero quaternion → RangeError with a clear message; NaN/∞ → RangeError', () => {
    expect(() => Q.inverse(Q.create(), [0, 0, 0, 0])).toThrow(RangeError);
    expect(() => Q.inverse(Q.create(), [0, 0, 0, 0])).toThrow(/inverse: the zero quaternion has no inverse/);
    expect(() => Q.inverse(Q.create(), [0, NaN, 0, 1])).toThrow(/NaN/);
    expect(() => Q.inverse(Q.create(), [0, 0, -Infinity, 1])).toThrow(/infinite/);
  });
  it('aliasing out === q', () => {
    const q = Q.fromValues(1, 2, 3, 4);
    Q.inverse(q, q);
    expectClose(q, [-1 / 30, -2 / 30, -3 / 30, 4 / 30]);
  });
  it(`property (seed ${SEED}): q q⁻¹ = q⁻¹ q = identity`, () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const inv = Q.inverse(Q.create(), q);
        expectClose(Q.multiply(Q.create(), q, inv), [0, 0, 0, 1], EPS64);
        expectClose(Q.multiply(Q.create(), inv, q), [0, 0, 0, 1], EPS64);
        const gl = glQuat.invert(new Float64Array(4), q);
        expectClose(inv, gl, EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('norm / squaredNorm / normalize / dot', () => {
  it('known values', () => {
    expect(Q.squaredNorm([1, 2, 2, 4])).toBe(25);
    expect(Q.norm([1, 2, 2, 4])).toBe(5);
    expect(Q.norm([0, 0, 0, 0])).toBe(0);
    expect(Q.dot([1, 2, 3, 4], [5, 6, 7, 8])).toBe(70);
  });
  it('norm does not under/overflow; NaN and ∞ propagate', () => {
    expect(Q.norm([3e-200, 0, 4e-200, 0]) / 5e-200).toBeCloseTo(1, 14);
    expect(Q.norm([3e200, 0, 4e200, 0]) / 5e200).toBeCloseTo(1, 14);
    expect(Q.norm([NaN, 0, 0, 1])).toBeNaN();
    expect(Q.norm([Infinity, 0, 0, 1])).toBe(Infinity);
  });
  it('normalize gives q/|q|, also for tiny and huge q', () => {
    expectClose(Q.normalize(Q.create(), [1, 2, 2, 4]), [0.2, 0.4, 0.4, 0.8]);
    expectClose(Q.normalize(Q.create(), [1e-300, 2e-300, 2e-300, 4e-300]), [0.2, 0.4, 0.4, 0.8]);
    expectClose(Q.normalize(Q.create(), [1e300, 2e300, 2e300, 4e300]), [0.2, 0.4, 0.4, 0.8]);
  });
  it('normalize: zero → RangeError with a clear message; NaN → RangeError', () => {
    expect(() => Q.normalize(Q.create(), [0, 0, 0, 0])).toThrow(RangeError);
    expect(() => Q.normalize(Q.create(), [0, 0, 0, 0])).toThrow(/normalize: the zero quaternion/);
    expect(() => Q.normalize(Q.create(), [NaN, 1, 0, 0])).toThrow(/NaN/);
  });
  it('normalize aliasing and input unchanged', () => {
    const q = Q.fromValues(0, 3, 0, 4);
    const out = Q.create();
    Q.normalize(out, q);
    expect(Array.from(q)).toEqual([0, 3, 0, 4]);
    Q.normalize(q, q);
    expectClose(q, out, 0);
  });
  it(`property (seed ${SEED}): normalize makes unit norm and keeps direction; matches gl-matrix`, () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const n = Q.normalize(Q.create(), q);
        expect(Math.abs(Q.norm(n) - 1)).toBeLessThan(EPS64);
        expect(Math.abs(Q.dot(n, q) - Q.norm(q))).toBeLessThan(EPS64 * 10);
        expectClose(n, glQuat.normalize(new Float64Array(4), q), EPS64);
        expect(Math.abs(Q.squaredNorm(q) - Q.norm(q) ** 2)).toBeLessThan(EPS64 * 100);
      }),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- rotating points

describe('rotatePoint', () => {
  it('90° about z takes x to y, y to −x, keeps z', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    const out = new Float64Array(3);
    expect(Q.rotatePoint(out, q, [1, 0, 0])).toBe(out);
    expectClose(out, [0, 1, 0]);
    expectClose(Q.rotatePoint(out, q, [0, 1, 0]), [-1, 0, 0]);
    expectClose(Q.rotatePoint(out, q, [0, 0, 2]), [0, 0, 2]);
  });
  it('half-turn about (1,1,0)/√2 swaps x and y', () => {
    const q = halfTurn([1, 1, 0]);
    expectClose(Q.rotatePoint(new Float64Array(3), q, [1, 0, 0]), [0, 1, 0]);
    expectClose(Q.rotatePoint(new Float64Array(3), q, [0, 0, 1]), [0, 0, -1]);
  });
  it('aliasing out === p; q unchanged', () => {
    const q = randomUnitQuat();
    const q0 = Float64Array.from(q);
    const p = Float64Array.of(1, -2, 3);
    const expected = Q.rotatePoint(new Float64Array(3), q, p);
    Q.rotatePoint(p, q, p);
    expectClose(p, expected, 0);
    expectClose(q, q0, 0);
  });
  it(`property (seed ${SEED}): equals q p q⁻¹, q and −q alike, keeps length; matches gl-matrix and three`, () => {
    fc.assert(
      fc.property(unitQuat, point, (q, p) => {
        const ours = Q.rotatePoint(new Float64Array(3), q, p);
        expectClose(ours, rotateByProducts(q, p), EPS64 * 10);
        const neg = Q.scale(Q.create(), q, -1);
        expectClose(Q.rotatePoint(new Float64Array(3), neg, p), ours, EPS64 * 10);
        expect(Math.abs(Math.hypot(ours[0], ours[1], ours[2]) - Math.hypot(p[0], p[1], p[2]))).toBeLessThan(
          EPS64 * 10,
        );
        expectClose(ours, glVec3.transformQuat(new Float64Array(3), p, q), EPS64 * 10);
        const v = new Vector3(p[0], p[1], p[2]).applyQuaternion(new Quaternion(q[0], q[1], q[2], q[3]));
        expectClose(ours, [v.x, v.y, v.z], EPS64 * 10);
      }),
      FC_PARAMS,
    );
  });
});

describe('rotationTerms', () => {
  it('the three terms for 90° about z applied to (1, 0, 1)', () => {
    // s = v_z = 1/√2: s² − v·v = 0; 2 v (v·p) = 2·(0,0,½)... = (0, 0, 1); 2 s v×p = (0, 1, 0)
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    const A = new Float64Array(3);
    const B = new Float64Array(3);
    const C = new Float64Array(3);
    expect(Q.rotationTerms(A, B, C, q, [1, 0, 1])).toBe(A);
    expectClose(A, [0, 0, 0]);
    expectClose(B, [0, 0, 1]);
    expectClose(C, [0, 1, 0]);
  });
  it('outputs may alias p', () => {
    const q = randomUnitQuat();
    const p = Float64Array.of(0.3, -1, 2);
    const A = new Float64Array(3);
    const B = new Float64Array(3);
    const C = new Float64Array(3);
    Q.rotationTerms(A, B, C, q, p);
    const pa = Float64Array.from(p);
    Q.rotationTerms(pa, B, C, q, pa);
    expectClose(pa, A, 0);
    const pc = Float64Array.from(p);
    const A2 = new Float64Array(3);
    Q.rotationTerms(A2, B, pc, q, pc);
    expectClose(A2, A, 0);
  });
  it(`property (seed ${SEED}): the terms sum to rotatePoint (and to |q|² R p for non-unit q)`, () => {
    fc.assert(
      fc.property(unitQuat, point, fc.double({ min: 0.1, max: 10, noNaN: true }), (q, p, k) => {
        const A = new Float64Array(3);
        const B = new Float64Array(3);
        const C = new Float64Array(3);
        Q.rotationTerms(A, B, C, q, p);
        const sum = [A[0] + B[0] + C[0], A[1] + B[1] + C[1], A[2] + B[2] + C[2]];
        const r = Q.rotatePoint(new Float64Array(3), q, p);
        expectClose(sum, r, EPS64 * 10);
        // B is along the axis, C is perpendicular to both the axis and p
        expect(Math.abs(B[0] * q[1] - B[1] * q[0]) + Math.abs(B[1] * q[2] - B[2] * q[1])).toBeLessThan(EPS64 * 10);
        expect(Math.abs(C[0] * p[0] + C[1] * p[1] + C[2] * p[2])).toBeLessThan(EPS64 * 10);
        const qk = Q.scale(Q.create(), q, k);
        Q.rotationTerms(A, B, C, qk, p);
        const sumK = [A[0] + B[0] + C[0], A[1] + B[1] + C[1], A[2] + B[2] + C[2]];
        expectClose(sumK, [r[0] * k * k, r[1] * k * k, r[2] * k * k], EPS64 * 1000);
      }),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- matrices

describe('toMat3', () => {
  it('90° about z is column-major [[0,−1,0],[1,0,0],[0,0,1]]', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    const m = new Float64Array(9);
    expect(Q.toMat3(m, q)).toBe(m);
    // first column = image of x = (0, 1, 0)
    expectClose(m, [0, 1, 0, -1, 0, 0, 0, 0, 1]);
  });
  it('identity and −identity give the identity matrix', () => {
    expectClose(Q.toMat3(new Float64Array(9), [0, 0, 0, 1]), [1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
    expectClose(Q.toMat3(new Float64Array(9), [0, 0, 0, -1]), [1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
  });
  it('does not modify q; plain array out', () => {
    const q = randomUnitQuat();
    const q0 = Float64Array.from(q);
    const m: number[] = new Array(9).fill(0);
    expect(Q.toMat3(m, q)).toBe(m);
    expectClose(q, q0, 0);
  });
  it(`property (seed ${SEED}): M p = rotatePoint(q, p); rotation matrix; matches gl-matrix mat3.fromQuat and three makeRotationFromQuaternion`, () => {
    fc.assert(
      fc.property(unitQuat, point, (q, p) => {
        const m = Q.toMat3(new Float64Array(9), q);
        expectClose(mat3Apply(m, p), Q.rotatePoint(new Float64Array(3), q, p), EPS64 * 10);
        expect(Q.isRotationMatrix(m, EPS64)).toBe(true);
        expectClose(m, glMat3.fromQuat(new Float64Array(9), q), EPS64);
        const m4 = new Matrix4().makeRotationFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]));
        const e = m4.elements;
        expectClose(m, [e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]], EPS64);
        expectClose(Q.toMat3(new Float64Array(9), Q.scale(Q.create(), q, -1)), m, EPS64);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): toMat3(q2 q1) = toMat3(q2) · toMat3(q1)`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (q1, q2) => {
        const lhs = Q.toMat3(new Float64Array(9), Q.multiply(Q.create(), q2, q1));
        const rhs = mat3Mul(Q.toMat3(new Float64Array(9), q2), Q.toMat3(new Float64Array(9), q1));
        expectClose(lhs, rhs, EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('isRotationMatrix', () => {
  it('accepts rotations, rejects reflections, scalings, shears and NaN', () => {
    expect(Q.isRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(true);
    expect(Q.isRotationMatrix(Q.toMat3(new Float64Array(9), randomUnitQuat()))).toBe(true);
    expect(Q.isRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(false); // reflection, det −1
    expect(Q.isRotationMatrix([-1, 0, 0, 0, -1, 0, 0, 0, -1])).toBe(false); // point reflection
    expect(Q.isRotationMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2])).toBe(false);
    expect(Q.isRotationMatrix([1, 0, 0, 0.1, 1, 0, 0, 0, 1])).toBe(false);
    expect(Q.isRotationMatrix([NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(false);
    expect(Q.isRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toBe(false);
    expect(Q.isRotationMatrix([0, 0, 0, 0, 0, 0, 0, 0, 0])).toBe(false);
  });
  it('tolerance decides for a slightly perturbed rotation', () => {
    const m = Float64Array.from(Q.toMat3(new Float64Array(9), randomUnitQuat()));
    m[4] += 1e-7;
    expect(Q.isRotationMatrix(m)).toBe(true); // default 1e-6
    expect(Q.isRotationMatrix(m, 1e-9)).toBe(false);
  });
});

describe('fromMat3 (Shepperd)', () => {
  const halfTurnAxes: [string, number[]][] = [
    ['x', [1, 0, 0]],
    ['y', [0, 1, 0]],
    ['z', [0, 0, 1]],
    ['random axis', [0.3, -0.8, 0.52]],
    ['(1,1,1)', [1, 1, 1]],
  ];
  for (const [name, axis] of halfTurnAxes) {
    it(`half-turn about ${name}`, () => {
      const q = halfTurn(axis);
      const m = Q.toMat3(new Float64Array(9), q);
      const back = Q.fromMat3(Q.create(), m);
      expect(back.every((c) => Number.isFinite(c))).toBe(true);
      expect(rotDiff(back, q)).toBeLessThan(EPS64);
      expect(back[3]).toBeGreaterThanOrEqual(0);
      expect(Math.abs(Q.norm(back) - 1)).toBeLessThan(EPS64);
    });
  }
  it('exact half-turn matrices diag(1,−1,−1), diag(−1,1,−1), diag(−1,−1,1)', () => {
    expectClose(Q.fromMat3(Q.create(), [1, 0, 0, 0, -1, 0, 0, 0, -1]), [1, 0, 0, 0], 0);
    expectClose(Q.fromMat3(Q.create(), [-1, 0, 0, 0, 1, 0, 0, 0, -1]), [0, 1, 0, 0], 0);
    expectClose(Q.fromMat3(Q.create(), [-1, 0, 0, 0, -1, 0, 0, 0, 1]), [0, 0, 1, 0], 0);
  });
  it('identity and 90° about z', () => {
    expectClose(Q.fromMat3(Q.create(), [1, 0, 0, 0, 1, 0, 0, 0, 1]), [0, 0, 0, 1], 0);
    expectClose(Q.fromMat3(Q.create(), [0, 1, 0, -1, 0, 0, 0, 0, 1]), [0, 0, SQRT1_2, SQRT1_2], EPS64);
  });
  it('nearly half-turns (π − 1e-9) about y and z stay accurate', () => {
    for (const axis of [
      [0, 1, 0],
      [0, 0, 1],
    ]) {
      const q = Q.fromAxisAngle(Q.create(), axis, Math.PI - 1e-9);
      const back = Q.fromMat3(Q.create(), Q.toMat3(new Float64Array(9), q));
      expect(rotDiff(back, q)).toBeLessThan(EPS64);
    }
  });
  it('non-rotation matrices → RangeError with a clear message', () => {
    const bad = [
      [1, 0, 0, 0, 1, 0, 0, 0, -1],
      [2, 0, 0, 0, 2, 0, 0, 0, 2],
      [0, 0, 0, 0, 0, 0, 0, 0, 0],
      [1, 0, 0, 0.5, 1, 0, 0, 0, 1],
      [NaN, 0, 0, 0, 1, 0, 0, 0, 1],
      [1, 0, 0, 0, Infinity, 0, 0, 0, 1],
    ];
    for (const m of bad) {
      expect(() => Q.fromMat3(Q.create(), m)).toThrow(RangeError);
      expect(() => Q.fromMat3(Q.create(), m)).toThrow(/fromMat3: not a rotation matrix/);
    }
  });
  it('a matrix that is a rotation within tol gives a unit quaternion; tol is honoured', () => {
    const q = randomUnitQuat();
    const m = Float64Array.from(Q.toMat3(new Float64Array(9), q));
    m[0] += 2e-7;
    m[5] -= 2e-7;
    const back = Q.fromMat3(Q.create(), m);
    expect(Math.abs(Q.norm(back) - 1)).toBeLessThan(EPS64);
    expect(rotDiff(back, q)).toBeLessThan(1e-6);
    expect(() => Q.fromMat3(Q.create(), m, 1e-9)).toThrow(RangeError);
  });
  it('the tolerance boundary: identity with m22 = 1 + 0.9 tol passes, 1 + 1.5 tol throws', () => {
    const tol = Q.ROTATION_MATRIX_TOLERANCE;
    const inside = [1, 0, 0, 0, 1, 0, 0, 0, 1 + 0.9 * tol];
    const outside = [1, 0, 0, 0, 1, 0, 0, 0, 1 + 1.5 * tol];
    expect(Q.isRotationMatrix(inside)).toBe(true);
    expectClose(Q.fromMat3(Q.create(), inside), [0, 0, 0, 1], EPS64);
    expect(Q.isRotationMatrix(outside)).toBe(false);
    expect(() => Q.fromMat3(Q.create(), outside)).toThrow(RangeError);
  });
  it(`property (seed ${SEED}): fromMat3 throws exactly when isRotationMatrix says no (perturbed rotations)`, () => {
    fc.assert(
      fc.property(
        unitQuat,
        fc.integer({ min: 0, max: 8 }),
        fc.integer({ min: -300, max: 300 }).map((k) => k * 1e-8), // uniform in ±3e-6 (3× the default tol)
        (q, idx, delta) => {
          const m = Float64Array.from(Q.toMat3(new Float64Array(9), q));
          m[idx] += delta;
          const ok = Q.isRotationMatrix(m);
          if (ok) {
            const back = Q.fromMat3(Q.create(), m);
            expect(Math.abs(Q.norm(back) - 1)).toBeLessThan(EPS64);
            expect(rotDiff(back, q)).toBeLessThan(1e-5);
          } else {
            expect(() => Q.fromMat3(Q.create(), m)).toThrow(RangeError);
          }
        },
      ),
      FC_PARAMS,
    );
  });
  it('does not modify the matrix; plain array out', () => {
    const m = Array.from(Q.toMat3(new Float64Array(9), randomUnitQuat()));
    const m0 = m.slice();
    const out: number[] = [0, 0, 0, 0];
    expect(Q.fromMat3(out, m)).toBe(out);
    expect(m).toEqual(m0);
  });
  it(`property (seed ${SEED}): matrix → quaternion → matrix round trip; quaternion → matrix → quaternion up to sign with w ≥ 0`, () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = Q.toMat3(new Float64Array(9), q);
        const back = Q.fromMat3(Q.create(), m);
        expect(back[3]).toBeGreaterThanOrEqual(0);
        expect(rotDiff(back, q)).toBeLessThan(EPS64);
        expectClose(Q.toMat3(new Float64Array(9), back), m, EPS64);
        expectClose(Q.fromMat3Unchecked(Q.create(), m), back, EPS64);
        // Other array kinds go through a scratch copy: the same bits, and the matrix untouched.
        for (const other of [Array.from(m), Float32Array.from(m)]) {
          const before = Array.from(other);
          const f64 = Float64Array.from(other);
          expect(Array.from(Q.fromMat3Unchecked(Q.create(), other))).toEqual(Array.from(Q.fromMat3Unchecked(Q.create(), f64)));
          expect(Array.from(Q.fromMat3(Q.create(), other, 1e-6))).toEqual(Array.from(Q.fromMat3(Q.create(), f64, 1e-6)));
          expect(Array.from(other)).toEqual(before);
        }
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): half-turns about random axes`, () => {
    fc.assert(
      fc.property(axisArb, (axis) => {
        const q = halfTurn(axis);
        const back = Q.fromMat3(Q.create(), Q.toMat3(new Float64Array(9), q));
        expect(rotDiff(back, q)).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): agrees with gl-matrix quat.fromMat3 and three setFromRotationMatrix (up to sign)`, () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = Q.toMat3(new Float64Array(9), q);
        const ours = Q.fromMat3(Q.create(), m);
        const gl = glQuat.fromMat3(new Float64Array(4), m);
        expect(rotDiff(ours, gl)).toBeLessThan(EPS64);
        const m4 = new Matrix4().setFromMatrix3(new Matrix3().fromArray(Array.from(m)));
        const th = new Quaternion().setFromRotationMatrix(m4);
        expect(rotDiff(ours, [th.x, th.y, th.z, th.w])).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('shepperdCandidates', () => {
  it('identity: only 4s² = 4, index 3 (s)', () => {
    const out = [9, 9, 9, 9];
    expect(Q.shepperdCandidates(out, [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(3);
    expect(out).toEqual([0, 0, 0, 4]);
  });
  it('exact half-turns about x, y, z pick x, y, z', () => {
    const out = Q.create();
    expect(Q.shepperdCandidates(out, [1, 0, 0, 0, -1, 0, 0, 0, -1])).toBe(0);
    expectClose(out, [4, 0, 0, 0], 0);
    expect(Q.shepperdCandidates(out, [-1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(1);
    expectClose(out, [0, 4, 0, 0], 0);
    expect(Q.shepperdCandidates(out, [-1, 0, 0, 0, -1, 0, 0, 0, 1])).toBe(2);
    expectClose(out, [0, 0, 4, 0], 0);
  });
  it('ties go to s, then x, then y: half-turn about (1,1,1) picks x', () => {
    const m = Q.toMat3(new Float64Array(9), halfTurn([1, 1, 1]));
    const out = Q.create();
    expect(Q.shepperdCandidates(out, m)).toBe(0);
    expectClose(out, [4 / 3, 4 / 3, 4 / 3, 0], EPS64);
  });
  it(`property (seed ${SEED}): candidates are 4q_i², sum to 4; the chosen one is the largest and ≥ 1`, () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = Q.toMat3(new Float64Array(9), q);
        const out = Q.create();
        const k = Q.shepperdCandidates(out, m);
        expectClose(out, [4 * q[0] * q[0], 4 * q[1] * q[1], 4 * q[2] * q[2], 4 * q[3] * q[3]], EPS64);
        expect(Math.abs(out[0] + out[1] + out[2] + out[3] - 4)).toBeLessThan(EPS64);
        expect(out[k]).toBeGreaterThanOrEqual(1 - EPS64);
        for (let i = 0; i < 4; i++) expect(out[k]).toBeGreaterThanOrEqual(out[i] - EPS64);
        // fromMat3 divides by the chosen component, so it is the one ≥ ½ in the result.
        expect(Math.abs(Q.fromMat3(Q.create(), m)[k])).toBeGreaterThanOrEqual(0.5 - EPS64);
      }),
      FC_PARAMS,
    );
  });
  it('does not modify m; plain array out is returned through its index', () => {
    const m = Array.from(Q.toMat3(new Float64Array(9), randomUnitQuat()));
    const m0 = m.slice();
    const out: number[] = [0, 0, 0, 0];
    const k = Q.shepperdCandidates(out, m);
    expect(k).toBeGreaterThanOrEqual(0);
    expect(k).toBeLessThanOrEqual(3);
    expect(m).toEqual(m0);
    expect(out.every((c) => Number.isFinite(c))).toBe(true);
  });
});

describe('fromMat3Slides (the slides’ flawed method, kept for teaching)', () => {
  it('agrees with fromMat3 for an ordinary rotation', () => {
    const q = Q.fromAxisAngle(Q.create(), [1, 2, 3], 1.1);
    const m = Q.toMat3(new Float64Array(9), q);
    expectClose(Q.fromMat3Slides(Q.create(), m), Q.fromMat3(Q.create(), m), EPS64);
  });
  it('half-turn about x: the fallback works (x = 1)', () => {
    const m = Q.toMat3(new Float64Array(9), halfTurn([1, 0, 0]));
    expect(rotDiff(Q.fromMat3Slides(Q.create(), m), [1, 0, 0, 0])).toBeLessThan(EPS64);
  });
  for (const [name, axis] of [
    ['y', [0, 1, 0]],
    ['z', [0, 0, 1]],
  ] as const) {
    it(`half-turn about ${name}: x = 0, division by zero → non-finite (while fromMat3 is right)`, () => {
      const q = halfTurn(axis);
      const m = Q.toMat3(new Float64Array(9), q);
      const slides = Q.fromMat3Slides(Q.create(), m);
      expect(slides.some((c) => !Number.isFinite(c))).toBe(true);
      const exact = name === 'y' ? [-1, 0, 0, 0, 1, 0, 0, 0, -1] : [-1, 0, 0, 0, -1, 0, 0, 0, 1];
      expect(Q.fromMat3Slides(Q.create(), exact).some((c) => !Number.isFinite(c))).toBe(true);
      expect(rotDiff(Q.fromMat3(Q.create(), m), q)).toBeLessThan(EPS64);
    });
  }
  it('half-turn about a random axis works (x ≠ 0)', () => {
    const q = halfTurn([0.3, -0.8, 0.52]);
    const m = Q.toMat3(new Float64Array(9), q);
    expect(rotDiff(Q.fromMat3Slides(Q.create(), m), q)).toBeLessThan(EPS64);
  });
  it('never throws, even for a non-rotation; does not modify m', () => {
    const m = [2, 0, 0, 0, 2, 0, 0, 0, 2];
    expect(() => Q.fromMat3Slides(Q.create(), m)).not.toThrow();
    expect(() => Q.fromMat3Slides(Q.create(), [NaN, 0, 0, 0, 1, 0, 0, 0, 1])).not.toThrow();
    expect(m).toEqual([2, 0, 0, 0, 2, 0, 0, 0, 2]);
  });
});

// ---------------------------------------------------------------- comparisons

describe('equalsRotation', () => {
  it('q ≡ −q; distinct rotations differ; eps is honoured; NaN never equal', () => {
    const q = randomUnitQuat();
    const neg = Q.scale(Q.create(), q, -1);
    expect(Q.equalsRotation(q, q)).toBe(true);
    expect(Q.equalsRotation(q, neg)).toBe(true);
    const off = Float64Array.from(q);
    off[0] += 1e-6;
    expect(Q.equalsRotation(q, off)).toBe(false);
    expect(Q.equalsRotation(q, off, 1e-5)).toBe(true);
    expect(Q.equalsRotation([0, 0, 0, 1], [1, 0, 0, 0])).toBe(false);
    expect(Q.equalsRotation([NaN, 0, 0, 1], [NaN, 0, 0, 1])).toBe(false);
  });
});

describe('angleBetween', () => {
  it('known angles', () => {
    const id = [0, 0, 0, 1];
    const qx = Q.fromAxisAngle(Q.create(), [1, 0, 0], Math.PI / 2);
    expect(Q.angleBetween(id, qx)).toBeCloseTo(Math.PI / 2, 14);
    expect(Q.angleBetween(id, Q.scale(Q.create(), qx, -1))).toBeCloseTo(Math.PI / 2, 14);
    expect(Q.angleBetween(qx, qx)).toBe(0);
    expect(Q.angleBetween(qx, Q.scale(Q.create(), qx, -1))).toBe(0);
    expect(Q.angleBetween(id, [1, 0, 0, 0])).toBeCloseTo(Math.PI, 14);
    // 3π/2 one way is π/2 the other way
    expect(Q.angleBetween(id, Q.fromAxisAngle(Q.create(), [0, 1, 0], 1.5 * Math.PI))).toBeCloseTo(Math.PI / 2, 14);
  });
  it('tiny angles keep their digits (where 2 acos would give ~1e-8 noise)', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 1, 0], 1e-10);
    expect(Q.angleBetween([0, 0, 0, 1], q) / 1e-10).toBeCloseTo(1, 8);
  });
  it(`property (seed ${SEED}): = 2 acos(|a·b|) clamped, in [0, π], symmetric; = angle of a⁻¹b`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const ang = Q.angleBetween(a, b);
        expect(ang).toBeGreaterThanOrEqual(0);
        expect(ang).toBeLessThanOrEqual(Math.PI);
        const ref = 2 * Math.acos(Math.min(1, Math.abs(Q.dot(a, b))));
        expect(Math.abs(ang - ref)).toBeLessThan(1e-7); // acos near 1 is the less accurate one
        expect(Math.abs(Q.angleBetween(b, a) - ang)).toBeLessThan(EPS64);
        const rel = Q.multiply(Q.create(), Q.conjugate(Q.create(), a), b);
        const relAngle = Q.toAxisAngle(new Float64Array(3), rel);
        expect(Math.abs(Math.min(relAngle, 2 * Math.PI - relAngle) - ang)).toBeLessThan(1e-7);
        expect(Math.abs(ang - glQuat.getAngle(a, b))).toBeLessThan(1e-6);
      }),
      FC_PARAMS,
    );
  });
});
