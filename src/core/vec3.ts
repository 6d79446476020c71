/**
 * 3-vectors `[x, y, z]`: points and directions in world or object space.
 *
 * Style (gl-matrix `vec3`): every function is pure except that it writes into
 * the `out` parameter that comes first and is returned; inputs are read-only
 * and may alias `out`; nothing allocates except `create` and `fromValues`.
 * Core math is Float64 (plain arrays or Float64Array). Matrices are 4×4
 * column-major as in ./mat4 (element row r, column c is `m[c * 4 + r]`);
 * quaternions are `[x, y, z, w]` as in ./quaternion.
 */

import { rotatePoint, type Vec3 } from './quaternion';
import { EPS64, SAFE_SQ_MAX, SAFE_SQ_MIN } from './tolerance';

export type { Vec3 };

/** Creates the zero vector (new Float64Array). */
export function create(): Float64Array {
  return new Float64Array(3);
}

/** Creates the vector `[x, y, z]` (new Float64Array). */
export function fromValues(x: number, y: number, z: number): Float64Array {
  const out = new Float64Array(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** Sets the components of out. Returns out. */
export function set(out: Vec3, x: number, y: number, z: number): Vec3 {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** Copies a into out. Returns out. */
export function copy(out: Vec3, a: ArrayLike<number>): Vec3 {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/** a + b. Returns out. */
export function add(out: Vec3, a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

/** a − b (the vector from b to a). Returns out. */
export function sub(out: Vec3, a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/** k · a for the real number k. Returns out. */
export function scale(out: Vec3, a: ArrayLike<number>, k: number): Vec3 {
  out[0] = a[0] * k;
  out[1] = a[1] * k;
  out[2] = a[2] * k;
  return out;
}

/** a + k · b, e.g. an Euler step p + dt · v. Returns out. */
export function scaleAndAdd(out: Vec3, a: ArrayLike<number>, b: ArrayLike<number>, k: number): Vec3 {
  out[0] = a[0] + b[0] * k;
  out[1] = a[1] + b[1] * k;
  out[2] = a[2] + b[2] * k;
  return out;
}

/** −a. Returns out. */
export function negate(out: Vec3, a: ArrayLike<number>): Vec3 {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  return out;
}

/** Dot product a·b = |a| |b| cos(angle between them). */
export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * Cross product a × b: perpendicular to a and b, right-handed (x × y = z),
 * of length |a| |b| sin(angle). out may alias a or b. Returns out.
 */
export function cross(out: Vec3, a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}

/** √(x² + y² + z²) without spurious overflow or underflow of the squares. */
function hypot3(x: number, y: number, z: number): number {
  const l2 = x * x + y * y + z * z;
  if (l2 > SAFE_SQ_MIN && l2 < SAFE_SQ_MAX) return Math.sqrt(l2);
  // Numerical branch: squares under/overflow; also 0, NaN and ∞ land here.
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(m > 0 && m < Infinity)) return m; // 0, ∞ or NaN
  const a = x / m;
  const b = y / m;
  const c = z / m;
  return m * Math.sqrt(a * a + b * b + c * c);
}

/** Squared length |a|² = a·a (may under/overflow for extreme a; no square root). */
export function squaredLength(a: ArrayLike<number>): number {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  return x * x + y * y + z * z;
}

/** Length |a|, accurate for tiny and huge vectors too. */
export function length(a: ArrayLike<number>): number {
  return hypot3(a[0], a[1], a[2]);
}

/** Squared distance |a − b|² (no square root; compare with a squared radius). */
export function squaredDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const x = a[0] - b[0];
  const y = a[1] - b[1];
  const z = a[2] - b[2];
  return x * x + y * y + z * z;
}

/** Distance |a − b| between the points a and b. */
export function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return hypot3(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/**
 * a / |a|: the unit vector in the direction of a, accurate for tiny and huge
 * vectors too. The zero vector has no direction: the result is the zero
 * vector (documented, no throw and no NaN, so per-frame code can test
 * `squaredLength(out) === 0`). NaN or infinite components give NaN
 * components. Returns out.
 */
export function normalize(out: Vec3, a: ArrayLike<number>): Vec3 {
  let x = a[0];
  let y = a[1];
  let z = a[2];
  let l2 = x * x + y * y + z * z;
  if (!(l2 > SAFE_SQ_MIN && l2 < SAFE_SQ_MAX)) {
    // Numerical branch: zero, tiny or huge a, or NaN/∞ components.
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0) return set(out, 0, 0, 0); // zero vector: no direction
    if (!(m < Infinity)) return set(out, NaN, NaN, NaN); // NaN or ∞
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z; // in [1, 3]: safe
  }
  const k = 1 / Math.sqrt(l2);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  return out;
}

/**
 * Linear interpolation (1 − t)·a + t·b, t usually in [0, 1] (other t
 * extrapolate). Written in this form so t = 0 gives a and t = 1 gives b
 * exactly. out may alias a or b. Returns out.
 */
export function lerp(out: Vec3, a: ArrayLike<number>, b: ArrayLike<number>, t: number): Vec3 {
  const u = 1 - t;
  out[0] = u * a[0] + t * b[0];
  out[1] = u * a[1] + t * b[1];
  out[2] = u * a[2] + t * b[2];
  return out;
}

/**
 * Transforms the point a by the 4×4 column-major matrix m: (x, y, z, 1) ↦ m ·
 * (x, y, z, 1), then divides by the resulting w (perspective divide). For an
 * affine m (last row 0 0 0 1) w is 1 and the divide is skipped. A point with
 * w = 0 (on the camera plane of a perspective projection) goes to infinity:
 * the components are ±Infinity or NaN. out may alias a. Returns out.
 */
export function transformMat4(out: Vec3, a: ArrayLike<number>, m: ArrayLike<number>): Vec3 {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const rx = m[0] * x + m[4] * y + m[8] * z + m[12];
  const ry = m[1] * x + m[5] * y + m[9] * z + m[13];
  const rz = m[2] * x + m[6] * y + m[10] * z + m[14];
  if (w === 1) {
    // Affine fast path: no divide, and exact.
    out[0] = rx;
    out[1] = ry;
    out[2] = rz;
    return out;
  }
  const k = 1 / w;
  out[0] = rx * k;
  out[1] = ry * k;
  out[2] = rz * k;
  return out;
}

/**
 * Transforms the direction a by the 4×4 column-major matrix m: (x, y, z, 0)
 * ↦ m · (x, y, z, 0), i.e. the upper-left 3×3 only (no translation, no
 * divide). Right for displacements and tangents; a surface normal needs the
 * inverse transpose instead when m scales unevenly. out may alias a. Returns out.
 */
export function transformMat4Direction(out: Vec3, a: ArrayLike<number>, m: ArrayLike<number>): Vec3 {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/**
 * Rotates a by the unit quaternion q (`[x, y, z, w]`): q a q⁻¹, as
 * {@link rotatePoint} in ./quaternion (argument order of gl-matrix
 * `vec3.transformQuat`). q must be unit length. out may alias a. Returns out.
 */
export function transformQuat(out: Vec3, a: ArrayLike<number>, q: ArrayLike<number>): Vec3 {
  return rotatePoint(out, q, a);
}

/**
 * Whether a and b are equal within eps per component, relative for large
 * values: |aᵢ − bᵢ| ≤ eps · max(1, |aᵢ|, |bᵢ|) (as gl-matrix `equals`).
 * eps defaults to {@link EPS64}. NaN and infinite components never compare
 * equal.
 */
export function equals(a: ArrayLike<number>, b: ArrayLike<number>, eps: number = EPS64): boolean {
  for (let i = 0; i < 3; i++) {
    const x = a[i];
    const y = b[i];
    if (!(Math.abs(x - y) <= eps * Math.max(1, Math.abs(x), Math.abs(y)))) return false;
  }
  return true;
}
