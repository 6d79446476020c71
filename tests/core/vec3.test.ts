import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 as glMat4, vec3 as glVec3 } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3 } from 'three';
import * as V from '../../src/core/vec3';
import * as M from '../../src/core/mat4';
import * as Q from '../../src/core/quaternion';
import { EPS64, FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';
import { expectAliasSafe } from '../helpers/aliasing';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec = fc.tuple(coord, coord, coord).map((p) => Float64Array.from(p));
const unit01 = fc.double({ min: 0, max: 1, noNaN: true });
/** Uniform unit quaternion (Shoemake) from three numbers in [0, 1]. */
const unitQuat = fc.tuple(unit01, unit01, unit01).map(([u1, u2, u3]) => {
  const r1 = Math.sqrt(1 - u1);
  const r2 = Math.sqrt(u1);
  const t1 = 2 * Math.PI * u2;
  const t2 = 2 * Math.PI * u3;
  return Q.fromValues(r1 * Math.sin(t1), r1 * Math.cos(t1), r2 * Math.sin(t2), r2 * Math.cos(t2));
});
const mat = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 16, maxLength: 16 }).map((m) => Float64Array.from(m));
const real = fc.double({ min: -10, max: 10, noNaN: true });

/** Tolerance relative to the size of the values compared. */
const rel = (...xs: ArrayLike<number>[]) => EPS64 * Math.max(1, ...xs.flatMap((x) => Array.from(x, Math.abs)));

describe('vec3: fixed cases', () => {
  it('create, fromValues, set, copy', () => {
    expect(Array.from(V.create())).toEqual([0, 0, 0]);
    expect(V.create()).toBeInstanceOf(Float64Array);
    expect(Array.from(V.fromValues(1, 2, 3))).toEqual([1, 2, 3]);
    expect(V.set([0, 0, 0], 4, 5, 6)).toEqual([4, 5, 6]);
    expect(V.copy([0, 0, 0], [7, 8, 9])).toEqual([7, 8, 9]);
  });

  it('add, sub, scale, scaleAndAdd, negate on exact values', () => {
    expect(V.add([0, 0, 0], [1, 2, 3], [10, 20, 30])).toEqual([11, 22, 33]);
    expect(V.sub([0, 0, 0], [1, 2, 3], [10, 20, 30])).toEqual([-9, -18, -27]);
    expect(V.scale([0, 0, 0], [1, -2, 3], 2)).toEqual([2, -4, 6]);
    expect(V.scaleAndAdd([0, 0, 0], [1, 1, 1], [1, 2, 3], 0.5)).toEqual([1.5, 2, 2.5]);
    expect(V.negate([0, 0, 0], [1, -2, 0])).toEqual([-1, 2, -0]);
  });

  it('cross is right-handed: x × y = z, y × z = x, z × x = y, and a × a = 0', () => {
    expect(V.cross([0, 0, 0], [1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(V.cross([0, 0, 0], [0, 1, 0], [0, 0, 1])).toEqual([1, 0, 0]);
    expect(V.cross([0, 0, 0], [0, 0, 1], [1, 0, 0])).toEqual([0, 1, 0]);
    expect(V.cross([0, 0, 0], [2, 3, 4], [2, 3, 4])).toEqual([0, 0, 0]);
  });

  it('length, distance and dot on a Pythagorean quadruple', () => {
    expect(V.length([3, 4, 12])).toBe(13);
    expect(V.squaredLength([3, 4, 12])).toBe(169);
    expect(V.distance([1, 1, 1], [4, 5, 13])).toBe(13);
    expect(V.squaredDistance([1, 1, 1], [4, 5, 13])).toBe(169);
    expect(V.dot([1, 2, 3], [4, -5, 6])).toBe(12);
  });

  it('length and normalize do not overflow or underflow (the squares would)', () => {
    expect(V.length([3e200, 4e200, 0]) / 5e200).toBeCloseTo(1, 14);
    expect(V.length([3e-200, 4e-200, 0]) / 5e-200).toBeCloseTo(1, 14);
    expectClose(V.normalize([0, 0, 0], [3e200, 0, 4e200]), [0.6, 0, 0.8]);
    expectClose(V.normalize([0, 0, 0], [3e-200, 0, 4e-200]), [0.6, 0, 0.8]);
    // The naive form gives ∞ and 0 here, so the branch is needed.
    expect(Math.sqrt(3e200 * 3e200)).toBe(Infinity);
  });

  it('normalize: the zero vector gives the zero vector (no NaN); NaN and ∞ give NaN', () => {
    expect(Array.from(V.normalize([9, 9, 9], [0, 0, 0]))).toEqual([0, 0, 0]);
    expect(Array.from(V.normalize([9, 9, 9], [-0, 0, -0]))).toEqual([0, 0, 0]);
    expect(V.normalize([0, 0, 0], [1, NaN, 0]).every(Number.isNaN)).toBe(true);
    expect(V.normalize([0, 0, 0], [Infinity, 0, 0]).every(Number.isNaN)).toBe(true);
    expect(V.length([0, 0, 0])).toBe(0);
    expect(V.length([Infinity, 1, 0])).toBe(Infinity);
    expect(V.length([NaN, 1, 0])).toBeNaN();
  });

  it('lerp is exact at t = 0 and t = 1, and the midpoint at t = ½', () => {
    const a = [0.1, 0.2, 0.3];
    const b = [0.7, -1.3, 1e5];
    expect(V.lerp([0, 0, 0], a, b, 0)).toEqual(a);
    expect(V.lerp([0, 0, 0], a, b, 1)).toEqual(b);
    expectClose(V.lerp([0, 0, 0], a, b, 0.5), [(0.1 + 0.7) / 2, (0.2 - 1.3) / 2, (0.3 + 1e5) / 2]);
  });

  it('transformMat4 translates points; transformMat4Direction ignores translation', () => {
    const t = M.fromTranslation(M.create(), [1, 2, 3]);
    expect(Array.from(V.transformMat4([0, 0, 0], [1, 1, 1], t))).toEqual([2, 3, 4]);
    expect(Array.from(V.transformMat4Direction([0, 0, 0], [1, 1, 1], t))).toEqual([1, 1, 1]);
  });

  it('transformMat4 divides by w: a perspective maps the near and far planes to clip z = −1 and +1', () => {
    const p = M.perspective(M.create(), Math.PI / 2, 1, 1, 10);
    expectClose(V.transformMat4([0, 0, 0], [0, 0, -1], p), [0, 0, -1]);
    expectClose(V.transformMat4([0, 0, 0], [0, 0, -10], p), [0, 0, 1]);
    // fov 90°: the top edge of the frustum, y = −z, maps to y = 1.
    expectClose(V.transformMat4([0, 0, 0], [0, 5, -5], p), [0, 1, (10 + 1) / 9 - (2 * 10) / (9 * 5)]);
    // A point on the camera plane (w = 0) goes to infinity.
    const r = V.transformMat4([0, 0, 0], [1, 0, 0], p);
    expect(Math.abs(r[0])).toBe(Infinity);
  });

  it('transformQuat turns x into y by a quarter turn about z', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    expectClose(V.transformQuat([0, 0, 0], [1, 0, 0], q), [0, 1, 0]);
  });

  it('equals is relative for large values, absolute near 0, false for NaN and ∞', () => {
    expect(V.equals([1, 2, 3], [1 + 5e-10, 2, 3])).toBe(true);
    expect(V.equals([1, 2, 3], [1 + 2e-9, 2, 3])).toBe(false);
    expect(V.equals([1e6, 0, 0], [1e6 + 5e-4, 0, 0])).toBe(true);
    expect(V.equals([1e6, 0, 0], [1e6 + 5e-3, 0, 0])).toBe(false);
    expect(V.equals([0, 0, 0], [0, 0, 1e-3], 1e-2)).toBe(true);
    expect(V.equals([NaN, 0, 0], [NaN, 0, 0])).toBe(false);
    expect(V.equals([Infinity, 0, 0], [Infinity, 0, 0])).toBe(false);
  });
});

describe(`vec3: properties (fast-check seed ${SEED})`, () => {
  it('a × b is perpendicular to a and b, and |a × b|² + (a·b)² = |a|²|b|² (Lagrange)', () => {
    fc.assert(
      fc.property(vec, vec, (a, b) => {
        const c = V.cross(V.create(), a, b);
        const la = V.squaredLength(a);
        const lb = V.squaredLength(b);
        const tol = EPS64 * Math.max(1, la * lb);
        expect(Math.abs(V.dot(c, a))).toBeLessThanOrEqual(tol);
        expect(Math.abs(V.dot(c, b))).toBeLessThanOrEqual(tol);
        expect(Math.abs(V.squaredLength(c) + V.dot(a, b) ** 2 - la * lb)).toBeLessThanOrEqual(tol);
      }),
      FC_PARAMS,
    );
  });

  it('normalize gives a unit vector along a (or zero for zero a)', () => {
    fc.assert(
      fc.property(vec, (a) => {
        const n = V.normalize(V.create(), a);
        // Exactly zero only: tiny vectors (whose squares underflow) still normalize.
        if (a.every((x) => x === 0)) {
          expect(Array.from(n)).toEqual([0, 0, 0]);
          return;
        }
        expect(Math.abs(V.length(n) - 1)).toBeLessThanOrEqual(EPS64);
        expectClose(V.scale(V.create(), n, V.length(a)), a, rel(a));
      }),
      FC_PARAMS,
    );
  });

  it('triangle inequality and symmetry of distance', () => {
    fc.assert(
      fc.property(vec, vec, vec, (a, b, c) => {
        expect(V.distance(a, b)).toBe(V.distance(b, a));
        expect(V.distance(a, c)).toBeLessThanOrEqual(V.distance(a, b) + V.distance(b, c) + rel(a, b, c));
      }),
      FC_PARAMS,
    );
  });

  it('transformQuat keeps lengths and agrees with the rotation matrix of q (fromQuat)', () => {
    fc.assert(
      fc.property(vec, unitQuat, (a, q) => {
        const r = V.transformQuat(V.create(), a, q);
        expect(Math.abs(V.length(r) - V.length(a))).toBeLessThanOrEqual(rel(a));
        expectClose(r, V.transformMat4(V.create(), a, M.fromQuat(M.create(), q)), rel(a));
      }),
      FC_PARAMS,
    );
  });

  it('transformMat4 of a product equals transforming twice (affine and projective)', () => {
    fc.assert(
      fc.property(vec, unitQuat, vec, (p, q, t) => {
        const a = M.fromRotationTranslation(M.create(), q, t);
        const proj = M.perspective(M.create(), 1, 1.5, 0.1, 100);
        const pa = V.transformMat4(V.create(), p, a);
        // Only points in front of the camera (w = −z > 0) are meaningful here.
        fc.pre(pa[2] < -0.5);
        const once = V.transformMat4(V.create(), p, M.multiply(M.create(), proj, a));
        const twice = V.transformMat4(V.create(), pa, proj);
        expectClose(once, twice, 1e3 * rel(p, t));
      }),
      FC_PARAMS,
    );
  });
});

describe(`vec3: cross-check with gl-matrix and three.js (fast-check seed ${SEED})`, () => {
  const f64 = () => new Float64Array(3);

  it('matches gl-matrix vec3 on random inputs', () => {
    fc.assert(
      fc.property(vec, vec, real, unitQuat, mat, (a, b, k, q, m) => {
        const tol = rel(a, b) * Math.max(1, Math.abs(k));
        expectClose(V.add(f64(), a, b), glVec3.add(f64(), a, b), 0);
        expectClose(V.sub(f64(), a, b), glVec3.subtract(f64(), a, b), 0);
        expectClose(V.scale(f64(), a, k), glVec3.scale(f64(), a, k), 0);
        expectClose(V.scaleAndAdd(f64(), a, b, k), glVec3.scaleAndAdd(f64(), a, b, k), 0);
        expectClose(V.cross(f64(), a, b), glVec3.cross(f64(), a, b), 0);
        expect(V.dot(a, b)).toBe(glVec3.dot(a, b));
        expect(Math.abs(V.length(a) - glVec3.length(a))).toBeLessThanOrEqual(tol);
        expect(Math.abs(V.distance(a, b) - glVec3.distance(a, b))).toBeLessThanOrEqual(tol);
        // gl-matrix squares without rescaling, so compare only where the squares are normal.
        if (V.squaredLength(a) > 1e-200) expectClose(V.normalize(f64(), a), glVec3.normalize(f64(), a), EPS64);
        expectClose(V.lerp(f64(), a, b, k), glVec3.lerp(f64(), a, b, k), tol);
        expectClose(V.transformQuat(f64(), a, q), glVec3.transformQuat(f64(), a, q), tol);
        const w = m[3] * a[0] + m[7] * a[1] + m[11] * a[2] + m[15];
        // gl-matrix replaces w = 0 by 1; away from 0 both divide by w.
        if (Math.abs(w) > 0.1) {
          const g = glVec3.transformMat4(f64(), a, m);
          expectClose(V.transformMat4(f64(), a, m), g, EPS64 * Math.max(1, ...Array.from(g, Math.abs)) * 1e3);
        }
        // Direction = transformMat4 of the matrix without translation and projective row.
        const m3 = Float64Array.from(m);
        m3.set([0, 0, 0, 1], 12);
        m3[3] = m3[7] = m3[11] = 0;
        expectClose(V.transformMat4Direction(f64(), a, m), glVec3.transformMat4(f64(), a, m3), 0);
      }),
      FC_PARAMS,
    );
  });

  it('matches three.js Vector3 (applyMatrix4, applyQuaternion, cross, normalize, lerp)', () => {
    fc.assert(
      fc.property(vec, vec, unitQuat, vec, (a, b, q, t) => {
        const tol = rel(a, b, t);
        const va = new Vector3(a[0], a[1], a[2]);
        const tq = new Quaternion(q[0], q[1], q[2], q[3]);
        const m = M.fromRotationTranslationScale(M.create(), q, t, [2, 0.5, 3]);
        const tm = new Matrix4().compose(new Vector3(t[0], t[1], t[2]), tq, new Vector3(2, 0.5, 3));
        expectClose(V.transformMat4(f64(), a, m), va.clone().applyMatrix4(tm).toArray(), tol * 10);
        expectClose(V.transformQuat(f64(), a, q), va.clone().applyQuaternion(tq).toArray(), tol);
        expectClose(V.cross(f64(), a, b), va.clone().cross(new Vector3(b[0], b[1], b[2])).toArray(), 0);
        if (V.squaredLength(a) > 1e-200) expectClose(V.normalize(f64(), a), va.clone().normalize().toArray(), EPS64);
        expectClose(V.lerp(f64(), a, b, 0.3), va.clone().lerp(new Vector3(b[0], b[1], b[2]), 0.3).toArray(), tol);
      }),
      FC_PARAMS,
    );
  });

  it('gl-matrix is the oracle for matrix-times-point too: vec3.transformMat4 ∘ glMat4.multiply', () => {
    fc.assert(
      fc.property(vec, unitQuat, vec, unitQuat, vec, (p, q1, t1, q2, t2) => {
        const a = glMat4.fromRotationTranslation(new Float64Array(16), q1, t1);
        const b = glMat4.fromRotationTranslation(new Float64Array(16), q2, t2);
        const ab = glMat4.multiply(new Float64Array(16), a, b);
        const viaB = V.transformMat4(f64(), p, b);
        expectClose(V.transformMat4(f64(), p, ab), V.transformMat4(f64(), viaB, a), 10 * rel(p, t1, t2));
      }),
      FC_PARAMS,
    );
  });
});

describe('vec3: aliasing (out === an input) and inputs unchanged', () => {
  const a = [0.3, -1.7, 2.9];
  const b = [-4.1, 0.6, 1.3];
  const m = [1, 2, 0.5, 0.01, -1, 0.3, 2, 0.02, 0.7, -0.2, 1.1, 0.03, 3, -2, 1, 1.5];
  const q = Q.normalize(Q.create(), [0.1, 0.7, -0.3, 0.6]);
  const cases: [string, (out: Float64Array, ...args: never[]) => unknown, unknown[]][] = [
    ['copy', V.copy, [a]],
    ['add', V.add, [a, b]],
    ['sub', V.sub, [a, b]],
    ['scale', V.scale, [a, 1.5]],
    ['scaleAndAdd', V.scaleAndAdd, [a, b, -0.5]],
    ['negate', V.negate, [a]],
    ['cross', V.cross, [a, b]],
    ['normalize', V.normalize, [a]],
    ['lerp', V.lerp, [a, b, 0.25]],
    ['transformMat4', V.transformMat4, [a, m]],
    ['transformMat4Direction', V.transformMat4Direction, [a, m]],
    ['transformQuat', V.transformQuat, [a, q]],
  ];
  it.each(cases)('%s', (name, fn, args) => {
    expectAliasSafe(name, fn, args, 3);
  });

  it('cross with out === a === b', () => {
    const v = Float64Array.of(1, 2, 3);
    expect(Array.from(V.cross(v, v, v))).toEqual([0, 0, 0]);
  });
});
