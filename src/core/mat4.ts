/**
 * 4×4 matrices for affine transforms and projections, as WebGL uses them.
 *
 * Column-major like gl-matrix `mat4` and three.js `Matrix4.elements`:
 * `m[0..3]` is the first column, element (row r, column c) is `m[c * 4 + r]`,
 * and the translation is `m[12..14]`. Points are columns, transformed as
 * p' = M p, so in a product A·B the transform B applies first.
 *
 * Cameras follow WebGL and gl-matrix: a right-handed view space in which the
 * camera looks down −z with +y up, and clip space with x, y, z all in
 * [−1, 1] after the perspective divide (gl-matrix `perspectiveNO`/`orthoNO`,
 * three.js's default). Angles are radians.
 *
 * Style (gl-matrix): every function is pure except that it writes into the
 * `out` parameter that comes first and is returned; inputs are read-only and
 * may alias `out`; nothing allocates except `create`. Core math is Float64.
 */

import { fromAxisAngle, toMat3 } from './quaternion';
import { EPS64, SAFE_SQ_MAX, SAFE_SQ_MIN } from './tolerance';

/** A 4×4 column-major matrix written by a function (16 numbers). */
export type Mat4 = Float64Array | number[];
/** A 3-vector written by a function. */
type Vec3Out = Float64Array | number[];

/**
 * {@link invert} returns null when |det| ≤ SINGULAR_RELATIVE_DET · B, where B
 * is the same Laplace expansion of the determinant with every product and
 * difference replaced by the sum of absolute values. B bounds the round-off of
 * the computed det by about 9e-16 · B, so below this threshold (about 11× that)
 * the sign and size of det are noise: the matrix is singular to working
 * precision. B scales like det under scaling of any row or column, so the test
 * does not depend on units (a scale of 1e-6 or a translation of 1e20 passes).
 */
export const SINGULAR_RELATIVE_DET = 1e-14;

// Scratch for the rotation part (never escapes; no allocation per call).
const rot3 = new Float64Array(9);
const scratchQuat = new Float64Array(4);

/** Creates the identity matrix (new Float64Array). */
export function create(): Float64Array {
  const out = new Float64Array(16);
  out[0] = 1;
  out[5] = 1;
  out[10] = 1;
  out[15] = 1;
  return out;
}

/** Sets out to the identity. Returns out. */
export function identity(out: Mat4): Mat4 {
  for (let i = 0; i < 16; i++) out[i] = 0;
  out[0] = 1;
  out[5] = 1;
  out[10] = 1;
  out[15] = 1;
  return out;
}

/** Copies the 16 entries of a into out. Returns out. */
export function copy(out: Mat4, a: ArrayLike<number>): Mat4 {
  for (let i = 0; i < 16; i++) out[i] = a[i];
  return out;
}

/**
 * Matrix product a·b (b applies first, then a). out may alias a or b.
 * Returns out.
 */
export function multiply(out: Mat4, a: ArrayLike<number>, b: ArrayLike<number>): Mat4 {
  // a cached whole; b read one column at a time before that column of out is
  // written, so out === b is safe too.
  const a00 = a[0], a10 = a[1], a20 = a[2], a30 = a[3];
  const a01 = a[4], a11 = a[5], a21 = a[6], a31 = a[7];
  const a02 = a[8], a12 = a[9], a22 = a[10], a32 = a[11];
  const a03 = a[12], a13 = a[13], a23 = a[14], a33 = a[15];
  for (let c = 0; c < 16; c += 4) {
    const b0 = b[c];
    const b1 = b[c + 1];
    const b2 = b[c + 2];
    const b3 = b[c + 3];
    out[c] = a00 * b0 + a01 * b1 + a02 * b2 + a03 * b3;
    out[c + 1] = a10 * b0 + a11 * b1 + a12 * b2 + a13 * b3;
    out[c + 2] = a20 * b0 + a21 * b1 + a22 * b2 + a23 * b3;
    out[c + 3] = a30 * b0 + a31 * b1 + a32 * b2 + a33 * b3;
  }
  return out;
}

/** Transpose aᵀ (rows become columns). out may alias a. Returns out. */
export function transpose(out: Mat4, a: ArrayLike<number>): Mat4 {
  const a01 = a[4], a02 = a[8], a03 = a[12], a12 = a[9], a13 = a[13], a23 = a[14];
  const a10 = a[1], a20 = a[2], a30 = a[3], a21 = a[6], a31 = a[7], a32 = a[11];
  out[0] = a[0];
  out[5] = a[5];
  out[10] = a[10];
  out[15] = a[15];
  out[1] = a01;
  out[2] = a02;
  out[3] = a03;
  out[6] = a12;
  out[7] = a13;
  out[11] = a23;
  out[4] = a10;
  out[8] = a20;
  out[12] = a30;
  out[9] = a21;
  out[13] = a31;
  out[14] = a32;
  return out;
}

/**
 * Determinant of a, by the Laplace expansion in 2×2 minors of columns 0–1 and
 * columns 2–3 (as gl-matrix). It is the volume scale of the transform: 1 for
 * rotations, sx·sy·sz for scalings, negative for reflections.
 */
export function determinant(a: ArrayLike<number>): number {
  // aRC names the entry in row R, column C (a[4C + R]).
  const a00 = a[0], a10 = a[1], a20 = a[2], a30 = a[3];
  const a01 = a[4], a11 = a[5], a21 = a[6], a31 = a[7];
  const a02 = a[8], a12 = a[9], a22 = a[10], a32 = a[11];
  const a03 = a[12], a13 = a[13], a23 = a[14], a33 = a[15];
  // Minors of columns 0–1 (rows i, j) and of columns 2–3.
  const b00 = a00 * a11 - a10 * a01;
  const b01 = a00 * a21 - a20 * a01;
  const b02 = a00 * a31 - a30 * a01;
  const b03 = a10 * a21 - a20 * a11;
  const b04 = a10 * a31 - a30 * a11;
  const b05 = a20 * a31 - a30 * a21;
  const b06 = a02 * a13 - a12 * a03;
  const b07 = a02 * a23 - a22 * a03;
  const b08 = a02 * a33 - a32 * a03;
  const b09 = a12 * a23 - a22 * a13;
  const b10 = a12 * a33 - a32 * a13;
  const b11 = a22 * a33 - a32 * a23;
  return b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
}

/**
 * Inverse a⁻¹ (so a·a⁻¹ = I) by cofactors, as gl-matrix. Returns out, or null
 * (out untouched) when a is singular to working precision (see
 * {@link SINGULAR_RELATIVE_DET}), which includes det = 0 and NaN or infinite
 * entries. For a rigid transform [R t] the inverse is [Rᵀ −Rᵀt]; this general
 * form is exact enough for it too. out may alias a.
 */
export function invert(out: Mat4, a: ArrayLike<number>): Mat4 | null {
  const a00 = a[0], a10 = a[1], a20 = a[2], a30 = a[3];
  const a01 = a[4], a11 = a[5], a21 = a[6], a31 = a[7];
  const a02 = a[8], a12 = a[9], a22 = a[10], a32 = a[11];
  const a03 = a[12], a13 = a[13], a23 = a[14], a33 = a[15];
  const b00 = a00 * a11 - a10 * a01;
  const b01 = a00 * a21 - a20 * a01;
  const b02 = a00 * a31 - a30 * a01;
  const b03 = a10 * a21 - a20 * a11;
  const b04 = a10 * a31 - a30 * a11;
  const b05 = a20 * a31 - a30 * a21;
  const b06 = a02 * a13 - a12 * a03;
  const b07 = a02 * a23 - a22 * a03;
  const b08 = a02 * a33 - a32 * a03;
  const b09 = a12 * a23 - a22 * a13;
  const b10 = a12 * a33 - a32 * a13;
  const b11 = a22 * a33 - a32 * a23;
  const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  // The same expansion in absolute values: the scale of det's round-off.
  const bound =
    (Math.abs(a00 * a11) + Math.abs(a10 * a01)) * (Math.abs(a22 * a33) + Math.abs(a32 * a23)) +
    (Math.abs(a00 * a21) + Math.abs(a20 * a01)) * (Math.abs(a12 * a33) + Math.abs(a32 * a13)) +
    (Math.abs(a00 * a31) + Math.abs(a30 * a01)) * (Math.abs(a12 * a23) + Math.abs(a22 * a13)) +
    (Math.abs(a10 * a21) + Math.abs(a20 * a11)) * (Math.abs(a02 * a33) + Math.abs(a32 * a03)) +
    (Math.abs(a10 * a31) + Math.abs(a30 * a11)) * (Math.abs(a02 * a23) + Math.abs(a22 * a03)) +
    (Math.abs(a20 * a31) + Math.abs(a30 * a21)) * (Math.abs(a02 * a13) + Math.abs(a12 * a03));
  // Numerical branch: det within its own round-off (or 0, NaN, ∞) → singular.
  if (!(Math.abs(det) > SINGULAR_RELATIVE_DET * bound)) return null;
  const k = 1 / det;
  out[0] = (a11 * b11 - a21 * b10 + a31 * b09) * k;
  out[1] = (a20 * b10 - a10 * b11 - a30 * b09) * k;
  out[2] = (a13 * b05 - a23 * b04 + a33 * b03) * k;
  out[3] = (a22 * b04 - a12 * b05 - a32 * b03) * k;
  out[4] = (a21 * b08 - a01 * b11 - a31 * b07) * k;
  out[5] = (a00 * b11 - a20 * b08 + a30 * b07) * k;
  out[6] = (a23 * b02 - a03 * b05 - a33 * b01) * k;
  out[7] = (a02 * b05 - a22 * b02 + a32 * b01) * k;
  out[8] = (a01 * b10 - a11 * b08 + a31 * b06) * k;
  out[9] = (a10 * b08 - a00 * b10 - a30 * b06) * k;
  out[10] = (a03 * b04 - a13 * b02 + a33 * b00) * k;
  out[11] = (a12 * b02 - a02 * b04 - a32 * b00) * k;
  out[12] = (a11 * b07 - a01 * b09 - a21 * b06) * k;
  out[13] = (a00 * b09 - a10 * b07 + a20 * b06) * k;
  out[14] = (a13 * b01 - a03 * b03 - a23 * b00) * k;
  out[15] = (a02 * b03 - a12 * b01 + a22 * b00) * k;
  return out;
}

/** The translation by v: identity with v in the last column. Returns out. */
export function fromTranslation(out: Mat4, v: ArrayLike<number>): Mat4 {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  identity(out);
  out[12] = x;
  out[13] = y;
  out[14] = z;
  return out;
}

/** The scaling by s = (sx, sy, sz) along the axes (diagonal matrix). Returns out. */
export function fromScaling(out: Mat4, s: ArrayLike<number>): Mat4 {
  const x = s[0];
  const y = s[1];
  const z = s[2];
  identity(out);
  out[0] = x;
  out[5] = y;
  out[10] = z;
  return out;
}

/**
 * The affine matrix T(t)·R(q)·S(s): scale by s along the axes, then rotate by
 * the unit quaternion q (`[x, y, z, w]`), then translate by t — the usual
 * "position, orientation, scale" of an object (three.js `Matrix4.compose`).
 * The rotation part is {@link toMat3} of ./quaternion, column c scaled by s[c].
 * q must be unit length. Returns out.
 */
export function fromRotationTranslationScale(
  out: Mat4,
  q: ArrayLike<number>,
  t: ArrayLike<number>,
  s: ArrayLike<number>,
): Mat4 {
  const tx = t[0];
  const ty = t[1];
  const tz = t[2];
  const sx = s[0];
  const sy = s[1];
  const sz = s[2];
  toMat3(rot3, q);
  out[0] = rot3[0] * sx;
  out[1] = rot3[1] * sx;
  out[2] = rot3[2] * sx;
  out[3] = 0;
  out[4] = rot3[3] * sy;
  out[5] = rot3[4] * sy;
  out[6] = rot3[5] * sy;
  out[7] = 0;
  out[8] = rot3[6] * sz;
  out[9] = rot3[7] * sz;
  out[10] = rot3[8] * sz;
  out[11] = 0;
  out[12] = tx;
  out[13] = ty;
  out[14] = tz;
  out[15] = 1;
  return out;
}

/** T(t)·R(q) for a unit quaternion q: rotate, then translate. Returns out. */
export function fromRotationTranslation(out: Mat4, q: ArrayLike<number>, t: ArrayLike<number>): Mat4 {
  const tx = t[0];
  const ty = t[1];
  const tz = t[2];
  fromQuat(out, q);
  out[12] = tx;
  out[13] = ty;
  out[14] = tz;
  return out;
}

/** The rotation matrix of the unit quaternion q ({@link toMat3} in a 4×4). Returns out. */
export function fromQuat(out: Mat4, q: ArrayLike<number>): Mat4 {
  toMat3(rot3, q);
  out[0] = rot3[0];
  out[1] = rot3[1];
  out[2] = rot3[2];
  out[3] = 0;
  out[4] = rot3[3];
  out[5] = rot3[4];
  out[6] = rot3[5];
  out[7] = 0;
  out[8] = rot3[6];
  out[9] = rot3[7];
  out[10] = rot3[8];
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * The rotation by `angle` (radians, counter-clockwise looking down the axis
 * towards the origin) about `axis` (any length; a zero axis gives the
 * identity, as {@link fromAxisAngle}). Returns out.
 */
export function fromRotation(out: Mat4, axis: ArrayLike<number>, angle: number): Mat4 {
  return fromQuat(out, fromAxisAngle(scratchQuat, axis, angle));
}

/**
 * a·T(v): translates in a's local frame (v applies before a), as gl-matrix
 * `mat4.translate`. out may alias a. Returns out.
 */
export function translate(out: Mat4, a: ArrayLike<number>, v: ArrayLike<number>): Mat4 {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  // Only the last column changes: a·(x, y, z, 1).
  const t0 = a[0] * x + a[4] * y + a[8] * z + a[12];
  const t1 = a[1] * x + a[5] * y + a[9] * z + a[13];
  const t2 = a[2] * x + a[6] * y + a[10] * z + a[14];
  const t3 = a[3] * x + a[7] * y + a[11] * z + a[15];
  if (out !== a) for (let i = 0; i < 12; i++) out[i] = a[i];
  out[12] = t0;
  out[13] = t1;
  out[14] = t2;
  out[15] = t3;
  return out;
}

/** a·S(s): scales column c of a by s[c] (s applies before a). out may alias a. Returns out. */
export function scale(out: Mat4, a: ArrayLike<number>, s: ArrayLike<number>): Mat4 {
  const x = s[0];
  const y = s[1];
  const z = s[2];
  for (let r = 0; r < 4; r++) {
    out[r] = a[r] * x;
    out[4 + r] = a[4 + r] * y;
    out[8 + r] = a[8 + r] * z;
    out[12 + r] = a[12 + r];
  }
  return out;
}

/** The translation part m[12..14] of an affine matrix, into out. Returns out. */
export function getTranslation(out: Vec3Out, m: ArrayLike<number>): Vec3Out {
  out[0] = m[12];
  out[1] = m[13];
  out[2] = m[14];
  return out;
}

/**
 * The scale factors of an affine T·R·S matrix: the lengths of its first three
 * columns (always ≥ 0; a reflection shows only in the determinant's sign).
 * Returns out.
 */
export function getScaling(out: Vec3Out, m: ArrayLike<number>): Vec3Out {
  const a = Math.hypot(m[0], m[1], m[2]);
  const b = Math.hypot(m[4], m[5], m[6]);
  const c = Math.hypot(m[8], m[9], m[10]);
  out[0] = a;
  out[1] = b;
  out[2] = c;
  return out;
}

/**
 * Writes (x, y, z)/|(x, y, z)| into out[o..o+2] and returns true, or returns
 * false (out untouched) when the vector is zero or not finite. Rescales tiny
 * and huge vectors before squaring.
 */
function unitInto(out: Float64Array, o: number, x: number, y: number, z: number): boolean {
  let l2 = x * x + y * y + z * z;
  if (!(l2 > SAFE_SQ_MIN && l2 < SAFE_SQ_MAX)) {
    // Numerical branch: zero, tiny, huge or non-finite.
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (!(m > 0 && m < Infinity)) return false;
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z;
  }
  const k = 1 / Math.sqrt(l2);
  out[o] = x * k;
  out[o + 1] = y * k;
  out[o + 2] = z * k;
  return true;
}

// Camera basis for lookAt: x (right) at 0, y (up) at 3, z (backwards) at 6.
const basis = new Float64Array(9);

/**
 * The view matrix (world → camera) of a camera at `eye` looking at `center`
 * with `up` giving the screen's up direction, as gl-matrix `mat4.lookAt`:
 * camera z = (eye − center)/|…| (the camera looks down −z), x = up × z
 * normalized, y = z × x; the rows of the rotation are x, y, z and the
 * translation is −(x·eye, y·eye, z·eye). It is the inverse of the camera's
 * world matrix (three.js `camera.matrixWorldInverse`).
 *
 * Degenerate inputs get a documented result instead of NaN:
 * - eye = center: no view direction; the camera looks down world −z;
 * - up zero or parallel to the view direction (|up × z| ≤ EPS64 |up|): up is
 *   replaced by the world axis least aligned with z (x, y, z in that order on
 *   ties) instead of collapsing to a zero x axis; e.g. looking straight down
 *   with up = +y uses up = +x.
 * Returns out.
 */
export function lookAt(out: Mat4, eye: ArrayLike<number>, center: ArrayLike<number>, up: ArrayLike<number>): Mat4 {
  const ex = eye[0];
  const ey = eye[1];
  const ez = eye[2];
  if (!unitInto(basis, 6, ex - center[0], ey - center[1], ez - center[2])) {
    // eye = center (or non-finite): keep the default view direction −z.
    basis[6] = 0;
    basis[7] = 0;
    basis[8] = 1;
  }
  const zx = basis[6];
  const zy = basis[7];
  const zz = basis[8];
  let ux = up[0];
  let uy = up[1];
  let uz = up[2];
  // x = up × z, accepted when |x| > EPS64 |up| (sin of the angle between them).
  let ok = unitInto(basis, 3, ux, uy, uz); // the unit up, in the y slot for now
  if (ok) {
    ux = basis[3];
    uy = basis[4];
    uz = basis[5];
    const cx = uy * zz - uz * zy;
    const cy = uz * zx - ux * zz;
    const cz = ux * zy - uy * zx;
    ok = cx * cx + cy * cy + cz * cz > EPS64 * EPS64 && unitInto(basis, 0, cx, cy, cz);
  }
  if (!ok) {
    // Numerical branch: up is zero or (anti)parallel to z. Use the world axis
    // least aligned with z as up; its cross product with z has length ≥ √(2/3).
    const ax = Math.abs(zx);
    const ay = Math.abs(zy);
    const az = Math.abs(zz);
    ux = ax <= ay && ax <= az ? 1 : 0;
    uy = ux === 0 && ay <= az ? 1 : 0;
    uz = ux === 0 && uy === 0 ? 1 : 0;
    unitInto(basis, 0, uy * zz - uz * zy, uz * zx - ux * zz, ux * zy - uy * zx);
  }
  const xx = basis[0];
  const xy = basis[1];
  const xz = basis[2];
  // y = z × x (unit, since z ⟂ x are unit).
  const yx = zy * xz - zz * xy;
  const yy = zz * xx - zx * xz;
  const yz = zx * xy - zy * xx;
  out[0] = xx;
  out[1] = yx;
  out[2] = zx;
  out[3] = 0;
  out[4] = xy;
  out[5] = yy;
  out[6] = zy;
  out[7] = 0;
  out[8] = xz;
  out[9] = yz;
  out[10] = zz;
  out[11] = 0;
  out[12] = -(xx * ex + xy * ey + xz * ez);
  out[13] = -(yx * ex + yy * ey + yz * ez);
  out[14] = -(zx * ex + zy * ey + zz * ez);
  out[15] = 1;
  return out;
}

/**
 * Perspective projection (view → clip) for a vertical field of view `fovy`
 * (radians, in (0, π)), `aspect` = width / height, and the near and far
 * distances in front of the camera (0 < near < far; far = Infinity gives the
 * infinite-far-plane limit). View-space z = −near maps to clip z = −1 and
 * z = −far to +1 after the divide by w = −z (WebGL, gl-matrix
 * `perspectiveNO`, three.js `PerspectiveCamera`). Returns out.
 */
export function perspective(out: Mat4, fovy: number, aspect: number, near: number, far: number): Mat4 {
  const f = 1 / Math.tan(fovy / 2);
  for (let i = 0; i < 16; i++) out[i] = 0;
  out[0] = f / aspect;
  out[5] = f;
  out[11] = -1;
  if (far === Infinity) {
    // Limit far → ∞ of the finite form below.
    out[10] = -1;
    out[14] = -2 * near;
  } else {
    const nf = 1 / (near - far);
    out[10] = (far + near) * nf;
    out[14] = 2 * far * near * nf;
  }
  return out;
}

/**
 * Orthographic projection (view → clip) of the box left..right, bottom..top
 * (view-space x and y) and near..far (distances in front of the camera, view
 * z = −near ↦ −1, z = −far ↦ +1), as gl-matrix `orthoNO`. Needs left ≠ right,
 * bottom ≠ top, near ≠ far. Returns out.
 */
export function ortho(
  out: Mat4,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Mat4 {
  const lr = 1 / (left - right);
  const bt = 1 / (bottom - top);
  const nf = 1 / (near - far);
  for (let i = 0; i < 16; i++) out[i] = 0;
  out[0] = -2 * lr;
  out[5] = -2 * bt;
  out[10] = 2 * nf;
  out[12] = (left + right) * lr;
  out[13] = (top + bottom) * bt;
  out[14] = (far + near) * nf;
  out[15] = 1;
  return out;
}

/**
 * Whether a and b are equal within eps per entry, relative for large values:
 * |aᵢ − bᵢ| ≤ eps · max(1, |aᵢ|, |bᵢ|) (as gl-matrix `equals`). eps defaults
 * to {@link EPS64}. NaN and infinite entries never compare equal.
 */
export function equals(a: ArrayLike<number>, b: ArrayLike<number>, eps: number = EPS64): boolean {
  for (let i = 0; i < 16; i++) {
    const x = a[i];
    const y = b[i];
    if (!(Math.abs(x - y) <= eps * Math.max(1, Math.abs(x), Math.abs(y)))) return false;
  }
  return true;
}
