import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 as glMat4 } from 'gl-matrix';
import { Matrix4, OrthographicCamera, PerspectiveCamera, Quaternion, Vector3 } from 'three';
import * as M from '../../src/core/mat4';
import * as V from '../../src/core/vec3';
import * as Q from '../../src/core/quaternion';
import { EPS64, FC_PARAMS, SEED, expectClose, maxAbsDiff } from '../helpers/tolerance';
import { expectAliasSafe } from '../helpers/aliasing';

const f16 = () => new Float64Array(16);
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
/** Any 16 entries (fast-check biases towards 0 and the bounds: many singular matrices). */
const anyMat = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 16, maxLength: 16 }).map((m) => Float64Array.from(m));
const scaleComp = fc.double({ min: 0.1, max: 10, noNaN: true });
const scaleVec = fc.tuple(scaleComp, scaleComp, scaleComp).map((s) => Float64Array.from(s));
/** A well-conditioned affine matrix T·R·S (scales in [0.1, 10]). */
const trs = fc.tuple(unitQuat, vec, scaleVec).map(([q, t, s]) => M.fromRotationTranslationScale(f16(), q, t, s) as Float64Array);

/** Column-major 4×4 product by the definition (oracle). */
function mulOracle(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = f16();
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = s;
    }
  return out;
}

/** Largest |entry|, for tolerances relative to the size of a matrix. */
const size = (...ms: ArrayLike<number>[]) => Math.max(1, ...ms.flatMap((m) => Array.from(m, Math.abs)));
const I = M.create();

describe('mat4: fixed cases', () => {
  it('create and identity give I; copy copies', () => {
    expect(Array.from(M.create())).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(Array.from(M.identity(new Array(16).fill(7)))).toEqual(Array.from(I));
    const a = Array.from({ length: 16 }, (_, i) => i + 0.5);
    expect(M.copy(f16(), a)).toEqual(Float64Array.from(a));
  });

  it('is column-major: the translation sits in entries 12..14', () => {
    const t = M.fromTranslation(f16(), [1, 2, 3]);
    expect(Array.from(t)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]);
    expect(Array.from(M.getTranslation([0, 0, 0], t))).toEqual([1, 2, 3]);
  });

  it('multiply applies the right factor first: T·S scales then translates', () => {
    const ts = M.multiply(f16(), M.fromTranslation(f16(), [1, 0, 0]), M.fromScaling(f16(), [2, 2, 2]));
    expect(Array.from(V.transformMat4([0, 0, 0], [1, 1, 1], ts))).toEqual([3, 2, 2]);
    const st = M.multiply(f16(), M.fromScaling(f16(), [2, 2, 2]), M.fromTranslation(f16(), [1, 0, 0]));
    expect(Array.from(V.transformMat4([0, 0, 0], [1, 1, 1], st))).toEqual([4, 2, 2]);
  });

  it('determinant: 1 for I and rotations, the volume scale for scalings, negative for reflections', () => {
    expect(M.determinant(I)).toBe(1);
    expect(M.determinant(M.fromScaling(f16(), [2, 3, 4]))).toBe(24);
    expect(M.determinant(M.fromScaling(f16(), [-1, 1, 1]))).toBe(-1);
    const r = M.fromRotation(f16(), [1, 2, 3], 0.7);
    expect(Math.abs(M.determinant(r) - 1)).toBeLessThanOrEqual(EPS64);
  });

  it('invert of a rigid transform [R t] is [Rᵀ −Rᵀt]', () => {
    const q = Q.fromAxisAngle(Q.create(), [1, -1, 2], 1.1);
    const t = [3, -4, 5];
    const inv = M.invert(f16(), M.fromRotationTranslation(f16(), q, t));
    expect(inv).not.toBeNull();
    const rt = M.transpose(f16(), M.fromQuat(f16(), q));
    const minusRtT = V.transformMat4Direction([0, 0, 0], V.negate([0, 0, 0], t), rt);
    expectClose(inv!, M.multiply(f16(), M.fromTranslation(f16(), minusRtT), rt));
  });

  it('invert returns null (out untouched) for singular, NaN and infinite matrices', () => {
    const out = new Float64Array(16).fill(42);
    expect(M.invert(out, new Float64Array(16))).toBeNull();
    expect(M.invert(out, M.fromScaling(f16(), [1, 0, 1]))).toBeNull();
    const nan = M.create();
    nan[5] = NaN;
    expect(M.invert(out, nan)).toBeNull();
    const inf = M.create();
    inf[12] = Infinity;
    expect(M.invert(out, inf)).toBeNull();
    expect(Array.from(out)).toEqual(new Array(16).fill(42));
  });

  it('invert returns null where det is round-off noise (gl-matrix returns a garbage inverse)', () => {
    // Column 3 = column 0 + column 1, rounded: singular but for round-off, so
    // det comes out as a tiny nonzero number of no meaning.
    const c0 = [0.1, 0.7, 0.3, 0.31];
    const c1 = [0.2, 0.9, 0.4, 0.17];
    const c2 = [0.11, 0.37, 1.9, 0.05];
    const a = Float64Array.from([...c0, ...c1, ...c2, ...c0.map((x, i) => x + c1[i])]);
    const det = M.determinant(a);
    expect(det).not.toBe(0); // round-off, not an exact zero…
    expect(Math.abs(det)).toBeLessThan(1e-15); // …of the size of the noise
    expect(M.invert(f16(), a)).toBeNull();
    const g = glMat4.invert(f16(), a);
    expect(g).not.toBeNull();
    expect(maxAbsDiff(mulOracle(a, g!), I)).toBeGreaterThan(1e-3); // not an inverse at all
  });

  it('invert is unit-independent: a scale of 1e-6 and a translation of 1e20 invert accurately', () => {
    const small = M.fromScaling(f16(), [1e-6, 2e-6, 4e-6]);
    expect(M.equals(M.invert(f16(), small)!, M.fromScaling(f16(), [1e6, 5e5, 2.5e5]), 1e-15)).toBe(true);
    const far = M.fromTranslation(f16(), [1e20, -3e20, 5]);
    expect(Array.from(M.invert(f16(), far)!)).toEqual(Array.from(M.fromTranslation(f16(), [-1e20, 3e20, -5])));
  });

  it('transpose swaps rows and columns', () => {
    const a = Array.from({ length: 16 }, (_, i) => i);
    const t = M.transpose(f16(), a);
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) expect(t[c * 4 + r]).toBe(a[r * 4 + c]);
  });

  it('fromQuat of a quarter turn about z sends x to y; fromRotation agrees', () => {
    const q = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    expectClose(V.transformMat4([0, 0, 0], [1, 0, 0], M.fromQuat(f16(), q)), [0, 1, 0]);
    expectClose(M.fromRotation(f16(), [0, 0, 2], Math.PI / 2), M.fromQuat(f16(), q));
    expect(Array.from(M.fromRotation(f16(), [0, 0, 0], 1))).toEqual(Array.from(I)); // zero axis → identity
  });

  it('translate and scale act in the local frame (post-multiplied)', () => {
    const r = M.fromRotation(f16(), [0, 0, 1], Math.PI / 2);
    const rt = M.translate(f16(), r, [1, 0, 0]);
    expectClose(M.getTranslation([0, 0, 0], rt), [0, 1, 0]);
    const rs = M.scale(f16(), r, [2, 3, 4]);
    expectClose(M.getScaling([0, 0, 0], rs), [2, 3, 4]);
  });

  it('perspective maps the near and far planes to clip z = −1 and +1; far = ∞ is the limit', () => {
    const p = M.perspective(f16(), 1.2, 1.6, 0.5, 50);
    expectClose(V.transformMat4([0, 0, 0], [0, 0, -0.5], p), [0, 0, -1]);
    expectClose(V.transformMat4([0, 0, 0], [0, 0, -50], p), [0, 0, 1]);
    const top = Math.tan(0.6) * 7;
    expectClose(V.transformMat4([0, 0, 0], [1.6 * top, top, -7], p).slice(0, 2), [1, 1]);
    const inf = M.perspective(f16(), 1.2, 1.6, 0.5, Infinity);
    const huge = M.perspective(f16(), 1.2, 1.6, 0.5, 1e15);
    expectClose(inf, huge, 1e-12);
    expectClose(V.transformMat4([0, 0, 0], [0, 0, -0.5], inf), [0, 0, -1]);
  });

  it('ortho maps its box to the cube [−1, 1]³', () => {
    const o = M.ortho(f16(), -2, 6, -1, 3, 0.5, 10);
    expectClose(V.transformMat4([0, 0, 0], [-2, -1, -0.5], o), [-1, -1, -1]);
    expectClose(V.transformMat4([0, 0, 0], [6, 3, -10], o), [1, 1, 1]);
  });

  it('lookAt puts the eye at the origin and the target on −z, up in the upper half', () => {
    const v = M.lookAt(f16(), [3, 4, 5], [1, 1, 1], [0, 1, 0]);
    expectClose(V.transformMat4([0, 0, 0], [3, 4, 5], v), [0, 0, 0]);
    const d = Math.hypot(2, 3, 4);
    expectClose(V.transformMat4([0, 0, 0], [1, 1, 1], v), [0, 0, -d]);
    expect(V.transformMat4Direction([0, 0, 0], [0, 1, 0], v)[1]).toBeGreaterThan(0);
    expect(V.transformMat4Direction([0, 0, 0], [0, 1, 0], v)[0]).toBeCloseTo(0, 15);
  });

  it('lookAt degenerate cases are documented, finite, and rigid', () => {
    const rigid = (v: ArrayLike<number>) => {
      expect(Array.from(v).every(Number.isFinite)).toBe(true);
      const r = Float64Array.from(v);
      r[12] = r[13] = r[14] = 0;
      expectClose(M.multiply(f16(), M.transpose(f16(), r), r), I);
      expect(Math.abs(M.determinant(r) - 1)).toBeLessThanOrEqual(EPS64);
    };
    // eye = center: looks down world −z (the rotation is I, the eye still moves to 0).
    const same = M.lookAt(f16(), [1, 2, 3], [1, 2, 3], [0, 1, 0]);
    expectClose(same, M.fromTranslation(f16(), [-1, -2, -3]));
    // Looking straight down with up = +y: up falls back to +x (least aligned with z).
    const down = M.lookAt(f16(), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    rigid(down);
    expectClose(V.transformMat4Direction([0, 0, 0], [1, 0, 0], down), [0, 1, 0]);
    // gl-matrix collapses the x axis to 0 here: not a rotation.
    const g = glMat4.lookAt(f16(), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    expect(Math.abs(glMat4.determinant(g))).toBeLessThan(0.5);
    rigid(M.lookAt(f16(), [1, 1, 1], [2, 3, 4], [0, 0, 0])); // zero up
    rigid(M.lookAt(f16(), [0, 0, 0], [1e-200, 2e-200, 0], [0, 0, 1])); // tiny view vector
  });

  it('equals is relative per entry and false for NaN', () => {
    const a = M.create();
    const b = M.create();
    b[3] = 5e-10;
    expect(M.equals(a, b)).toBe(true);
    b[3] = 2e-9;
    expect(M.equals(a, b)).toBe(false);
    a[12] = b[12] = 1e8;
    b[3] = 0;
    b[12] = 1e8 + 0.01;
    expect(M.equals(a, b)).toBe(true);
    b[12] = NaN;
    expect(M.equals(a, b)).toBe(false);
  });
});

describe(`mat4: properties (fast-check seed ${SEED})`, () => {
  it('multiply matches the definition (oracle) and is associative', () => {
    fc.assert(
      fc.property(anyMat, anyMat, anyMat, (a, b, c) => {
        const ab = M.multiply(f16(), a, b);
        expectClose(ab, mulOracle(a, b), EPS64 * size(a) * size(b));
        const l = M.multiply(f16(), ab, c);
        const r = M.multiply(f16(), a, M.multiply(f16(), b, c));
        expectClose(l, r, EPS64 * size(a) * size(b) * size(c));
      }),
      FC_PARAMS,
    );
  });

  it('invert(a)·a = a·invert(a) = I for well-conditioned T·R·S; det(a⁻¹) = 1/det(a)', () => {
    fc.assert(
      fc.property(trs, (a) => {
        const inv = M.invert(f16(), a);
        expect(inv).not.toBeNull();
        const tol = 1e3 * EPS64 * size(a);
        expectClose(M.multiply(f16(), inv!, a), I, tol);
        expectClose(M.multiply(f16(), a, inv!), I, tol);
        expect(Math.abs(M.determinant(inv!) * M.determinant(a) - 1)).toBeLessThanOrEqual(1e3 * EPS64);
      }),
      FC_PARAMS,
    );
  });

  it('det(a·b) = det(a)·det(b), det(aᵀ) = det(a), transpose is an involution', () => {
    fc.assert(
      fc.property(anyMat, anyMat, (a, b) => {
        const s = size(a) ** 4 * size(b) ** 4;
        expect(Math.abs(M.determinant(M.multiply(f16(), a, b)) - M.determinant(a) * M.determinant(b))).toBeLessThanOrEqual(1e3 * EPS64 * s);
        expect(Math.abs(M.determinant(M.transpose(f16(), a)) - M.determinant(a))).toBeLessThanOrEqual(EPS64 * size(a) ** 4);
        expect(Array.from(M.transpose(f16(), M.transpose(f16(), a)))).toEqual(Array.from(a));
      }),
      FC_PARAMS,
    );
  });

  it('fromRotationTranslationScale = T(t)·R(q)·S(s), and getTranslation/getScaling recover t and s', () => {
    fc.assert(
      fc.property(unitQuat, vec, scaleVec, (q, t, s) => {
        const m = M.fromRotationTranslationScale(f16(), q, t, s);
        const prod = M.multiply(f16(), M.fromTranslation(f16(), t), M.multiply(f16(), M.fromQuat(f16(), q), M.fromScaling(f16(), s)));
        expectClose(m, prod, EPS64 * size(t, s));
        expectClose(M.getTranslation([0, 0, 0], m), t, 0);
        expectClose(M.getScaling([0, 0, 0], m), s, EPS64 * size(s));
        expectClose(M.fromRotationTranslation(f16(), q, t), M.fromRotationTranslationScale(f16(), q, t, [1, 1, 1]), 0);
        expectClose(M.translate(f16(), M.fromQuat(f16(), q), t), M.fromRotationTranslation(f16(), q, V.transformQuat([0, 0, 0], t, q)), EPS64 * size(t));
      }),
      FC_PARAMS,
    );
  });

  it('lookAt is rigid and sends the eye to 0 and the target onto −z', () => {
    fc.assert(
      fc.property(vec, vec, vec, (eye, center, up) => {
        const v = M.lookAt(f16(), eye, center, up);
        const r = Float64Array.from(v);
        r[12] = r[13] = r[14] = 0;
        expectClose(M.multiply(f16(), M.transpose(f16(), r), r), I, 10 * EPS64);
        expect(Math.abs(M.determinant(r) - 1)).toBeLessThanOrEqual(10 * EPS64);
        const tol = 10 * EPS64 * size(eye, center);
        expectClose(V.transformMat4([0, 0, 0], eye, v), [0, 0, 0], tol);
        const c = V.transformMat4([0, 0, 0], center, v);
        expectClose([c[0], c[1]], [0, 0], tol);
        expect(c[2]).toBeLessThanOrEqual(tol);
      }),
      FC_PARAMS,
    );
  });
});

describe(`mat4: cross-check with gl-matrix and three.js (fast-check seed ${SEED})`, () => {
  it('multiply, transpose, determinant and invert match gl-matrix on any matrices', () => {
    fc.assert(
      fc.property(anyMat, anyMat, (a, b) => {
        expect(Array.from(M.multiply(f16(), a, b))).toEqual(Array.from(glMat4.multiply(f16(), a, b)));
        expect(Array.from(M.transpose(f16(), a))).toEqual(Array.from(glMat4.transpose(f16(), a)));
        // gl-matrix expands the determinant differently: equal up to round-off.
        expect(Math.abs(M.determinant(a) - glMat4.determinant(a))).toBeLessThanOrEqual(EPS64 * size(a) ** 4);
        // The same cofactor formula: bit-identical wherever ours inverts.
        const ours = M.invert(f16(), a);
        const gl = glMat4.invert(f16(), a);
        if (gl === null) expect(ours).toBeNull();
        if (ours !== null) expect(Array.from(ours)).toEqual(Array.from(gl!));
      }),
      FC_PARAMS,
    );
  });

  it('invert matches three.js Matrix4.invert (another formula) on well-conditioned matrices', () => {
    fc.assert(
      fc.property(trs, anyMat, (a, n) => {
        // A well-conditioned, not affine matrix: T·R·S plus a small projective row.
        const m = Float64Array.from(a);
        m[3] = n[0] * 0.01;
        m[7] = n[1] * 0.01;
        m[11] = n[2] * 0.01;
        const ours = M.invert(f16(), m);
        expect(ours).not.toBeNull();
        const three = new Matrix4().fromArray(Array.from(m)).invert().elements;
        expectClose(ours!, three, 1e4 * EPS64 * size(three));
      }),
      FC_PARAMS,
    );
  });

  it('fromQuat, fromRotationTranslationScale, translate, scale, getScaling match gl-matrix and three.js compose', () => {
    fc.assert(
      fc.property(unitQuat, vec, scaleVec, trs, (q, t, s, a) => {
        expectClose(M.fromQuat(f16(), q), glMat4.fromQuat(f16(), q), EPS64);
        const m = M.fromRotationTranslationScale(f16(), q, t, s);
        expectClose(m, glMat4.fromRotationTranslationScale(f16(), q, t, s), EPS64 * size(s));
        const c = new Matrix4().compose(new Vector3(t[0], t[1], t[2]), new Quaternion(q[0], q[1], q[2], q[3]), new Vector3(s[0], s[1], s[2]));
        expectClose(m, c.elements, EPS64 * size(s));
        expectClose(M.translate(f16(), a, t), glMat4.translate(f16(), a, t), EPS64 * size(a, t));
        expectClose(M.scale(f16(), a, s), glMat4.scale(f16(), a, s), 0);
        expectClose(M.getScaling([0, 0, 0], a), glMat4.getScaling(new Float64Array(3), a), EPS64 * size(a));
      }),
      FC_PARAMS,
    );
  });

  it('lookAt matches gl-matrix and three.js camera.matrixWorldInverse away from degenerate inputs', () => {
    fc.assert(
      fc.property(vec, vec, vec, (eye, center, up) => {
        const d = V.sub([0, 0, 0], eye, center);
        const dl = V.length(d);
        const ul = V.length(up);
        fc.pre(dl > 0.1 && ul > 0.1 && V.length(V.cross([0, 0, 0], d, up)) > 0.1 * dl * ul);
        const v = M.lookAt(f16(), eye, center, up);
        const tol = 100 * EPS64 * size(eye, center);
        expectClose(v, glMat4.lookAt(f16(), eye, center, up), tol);
        const cam = new PerspectiveCamera();
        cam.position.set(eye[0], eye[1], eye[2]);
        cam.up.set(up[0], up[1], up[2]);
        cam.lookAt(center[0], center[1], center[2]);
        cam.updateMatrixWorld(true);
        expectClose(v, cam.matrixWorldInverse.elements, 1e3 * tol);
      }),
      FC_PARAMS,
    );
  });

  it('perspective and ortho match gl-matrix and three.js cameras', () => {
    const fov = fc.double({ min: 0.1, max: 3, noNaN: true });
    const aspect = fc.double({ min: 0.2, max: 5, noNaN: true });
    const near = fc.double({ min: 0.01, max: 10, noNaN: true });
    const depth = fc.double({ min: 0.1, max: 1000, noNaN: true });
    fc.assert(
      fc.property(fov, aspect, near, depth, (f, a, n, dz) => {
        const fa = n + dz;
        const p = M.perspective(f16(), f, a, n, fa);
        expectClose(p, glMat4.perspective(f16(), f, a, n, fa), EPS64 * size(p));
        const cam = new PerspectiveCamera((f * 180) / Math.PI, a, n, fa);
        expectClose(p, cam.projectionMatrix.elements, 1e3 * EPS64 * size(p));
        expectClose(M.perspective(f16(), f, a, n, Infinity), glMat4.perspective(f16(), f, a, n, Infinity), EPS64 * size(p));
        const o = M.ortho(f16(), -a, a, -1, 1, n, fa);
        expectClose(o, glMat4.ortho(f16(), -a, a, -1, 1, n, fa), EPS64 * size(o));
        const oc = new OrthographicCamera(-a, a, 1, -1, n, fa);
        expectClose(o, oc.projectionMatrix.elements, 1e3 * EPS64 * size(o));
      }),
      FC_PARAMS,
    );
  });
});

describe('mat4: aliasing (out === an input) and inputs unchanged', () => {
  const a = [1, 0.2, -0.3, 0.01, 0.4, 1.2, 0.1, -0.02, 0.3, -0.5, 0.9, 0.03, 2, -1, 3, 1.1];
  const b = [0.7, -0.1, 0.2, 0, 0.3, 0.8, -0.4, 0, 0.1, 0.5, 1.1, 0, -1, 2, 0.5, 1];
  const q = Q.normalize(Q.create(), [0.2, -0.5, 0.4, 0.7]);
  const v = [1.5, -2.5, 0.75];
  const cases: [string, (out: Float64Array, ...args: never[]) => unknown, unknown[]][] = [
    ['copy', M.copy, [a]],
    ['multiply', M.multiply, [a, b]],
    ['transpose', M.transpose, [a]],
    ['invert', M.invert, [a]],
    ['translate', M.translate, [a, v]],
    ['scale', M.scale, [a, v]],
    ['fromTranslation', M.fromTranslation, [v]],
    ['fromScaling', M.fromScaling, [v]],
    ['fromQuat', M.fromQuat, [q]],
    ['fromRotation', M.fromRotation, [v, 0.8]],
    ['fromRotationTranslation', M.fromRotationTranslation, [q, v]],
    ['fromRotationTranslationScale', M.fromRotationTranslationScale, [q, v, [2, 3, 0.5]]],
    ['lookAt', M.lookAt, [v, [0, 1, 0.5], [0, 1, 0]]],
  ];
  it.each(cases)('%s', (name, fn, args) => {
    expectAliasSafe(name, fn, args, 16);
  });

  it('multiply with out === a === b squares a', () => {
    const m = Float64Array.from(a);
    expect(Array.from(M.multiply(m, m, m))).toEqual(Array.from(M.multiply(f16(), a, a)));
  });

  it('getTranslation and getScaling return out and leave the matrix unchanged', () => {
    expectAliasSafe('getTranslation', M.getTranslation, [a], 3);
    expectAliasSafe('getScaling', M.getScaling, [a], 3);
  });
});
