/**
 * Quaternions for rotations, as the lesson explains them.
 *
 * Memory layout is `[x, y, z, w]` (as gl-matrix and three.js); the lesson
 * writes a quaternion as q = (s, v) with s = w the scalar part and
 * v = (x, y, z) the vector part. The unit quaternion of a rotation by θ
 * (radians) about the unit axis n is q = (cos θ/2, sin θ/2 · n).
 *
 * Matrices are 3×3 column-major like gl-matrix `mat3`: `m[0..2]` is the first
 * column, element (row r, column c) is `m[c * 3 + r]`.
 *
 * Style (gl-matrix): every function is pure except that it writes into the
 * `out` parameter that comes first and is returned; inputs are read-only and
 * may alias `out`; nothing allocates. Core math is Float64.
 */

import { EPS64, EPS_INPUT, SAFE_SQ_MAX, SAFE_SQ_MIN } from './tolerance';

/** A quaternion `[x, y, z, w]` written by a function (Float64 storage). */
export type Quat = Float64Array | number[];
/** A 3-vector `[x, y, z]` written by a function. */
export type Vec3 = Float64Array | number[];
/** A 3×3 column-major matrix written by a function. */
export type Mat3 = Float64Array | number[];

/**
 * Default tolerance of {@link isRotationMatrix} and {@link fromMat3}: the
 * largest allowed |MᵀM − I| entry and |det M − 1| (dimensionless).
 */
export const ROTATION_MATRIX_TOLERANCE = EPS_INPUT;

/**
 * Default tolerance of {@link equalsRotation}, per component (dimensionless).
 */
export const EQUALS_EPSILON = EPS64;

/**
 * Threshold under which {@link fromMat3Slides} treats s = ½√(trace + 1) as
 * "near zero" and switches to the slides' fallback.
 */
export const SLIDES_NEAR_ZERO_S = 1e-6;

// Squared norms inside (SQ_MIN, SQ_MAX) are safe to square-root and divide by
// (see tolerance.ts); outside, functions take a rescaled slow path.
const SQ_MIN = SAFE_SQ_MIN;
const SQ_MAX = SAFE_SQ_MAX;

/** Creates the identity quaternion `[0, 0, 0, 1]` (new Float64Array). */
export function create(): Float64Array {
  const out = new Float64Array(4);
  out[3] = 1;
  return out;
}

/** Creates a quaternion `[x, y, z, w]` (new Float64Array); w is the scalar part s. */
export function fromValues(x: number, y: number, z: number, w: number): Float64Array {
  const out = new Float64Array(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/** Sets out to the identity rotation (s = 1, v = 0). Returns out. */
export function identity(out: Quat): Quat {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/** Sets the components of out; w is the scalar part s. Returns out. */
export function set(out: Quat, x: number, y: number, z: number, w: number): Quat {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/** Copies q into out. Returns out. */
export function copy(out: Quat, q: ArrayLike<number>): Quat {
  out[0] = q[0];
  out[1] = q[1];
  out[2] = q[2];
  out[3] = q[3];
  return out;
}

/** Component-wise sum a + b (not a rotation composition). Returns out. */
export function add(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  return out;
}

/** Scales every component of q by the real number k. Returns out. */
export function scale(out: Quat, q: ArrayLike<number>, k: number): Quat {
  out[0] = q[0] * k;
  out[1] = q[1] * k;
  out[2] = q[2] * k;
  out[3] = q[3] * k;
  return out;
}

/**
 * Unit quaternion of the rotation by `angle` (radians, any real; positive is
 * counter-clockwise looking down the axis towards the origin) about `axis`:
 * q = (cos(angle/2), sin(angle/2) · axis/|axis|).
 *
 * The axis need not be unit length: it is normalized here. A zero axis has
 * no direction, so the result is the identity (documented, no throw).
 * Returns out.
 */
export function fromAxisAngle(out: Quat, axis: ArrayLike<number>, angle: number): Quat {
  let ax = axis[0];
  let ay = axis[1];
  let az = axis[2];
  let l2 = ax * ax + ay * ay + az * az;
  if (!(l2 > SQ_MIN && l2 < SQ_MAX)) {
    // Numerical branch: a zero, tiny (squares underflow) or huge (squares
    // overflow) axis, or NaN. Rescale by the largest component first.
    const m = Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az));
    if (m === 0) return identity(out); // zero axis: no direction → identity
    ax /= m;
    ay /= m;
    az /= m;
    l2 = ax * ax + ay * ay + az * az; // NaN stays NaN and propagates
  }
  const half = 0.5 * angle;
  const k = Math.sin(half) / Math.sqrt(l2);
  out[0] = ax * k;
  out[1] = ay * k;
  out[2] = az * k;
  out[3] = Math.cos(half);
  return out;
}

/**
 * Axis and angle of the rotation q represents: writes the unit axis n into
 * outAxis and returns θ with q/|q| = (cos θ/2, sin θ/2 · n).
 *
 * θ is in [0, 2π): a quaternion with w < 0 gives θ > π (the same rotation as
 * 2π − θ about −n; q and −q are the same rotation). Computed as
 * θ = 2·atan2(|v|, s), accurate near 0 and π and valid for non-unit q.
 * When v = 0 (identity, or −identity) the axis is undefined: outAxis =
 * (1, 0, 0) and θ = 0.
 *
 * @throws RangeError when q is the zero quaternion or has NaN components.
 */
export function toAxisAngle(outAxis: Vec3, q: ArrayLike<number>): number {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  if (x !== x || y !== y || z !== z || w !== w) {
    throw new RangeError('toAxisAngle: the quaternion has NaN components');
  }
  let vx = x;
  let vy = y;
  let vz = z;
  let l2 = vx * vx + vy * vy + vz * vz;
  if (!(l2 > SQ_MIN && l2 < SQ_MAX)) {
    // Numerical branch: rescale tiny/huge vector parts before squaring.
    const m = Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz), Math.abs(w));
    if (m === 0) throw new RangeError('toAxisAngle: the zero quaternion is not a rotation');
    if (m === Infinity) throw new RangeError('toAxisAngle: the quaternion has infinite components');
    vx /= m;
    vy /= m;
    vz /= m;
    l2 = vx * vx + vy * vy + vz * vz;
    if (l2 === 0) {
      // Pure scalar quaternion: ± identity, axis undefined.
      outAxis[0] = 1;
      outAxis[1] = 0;
      outAxis[2] = 0;
      return 0;
    }
    const vl = Math.sqrt(l2);
    outAxis[0] = vx / vl;
    outAxis[1] = vy / vl;
    outAxis[2] = vz / vl;
    return 2 * Math.atan2(vl, w / m);
  }
  const vl = Math.sqrt(l2);
  outAxis[0] = vx / vl;
  outAxis[1] = vy / vl;
  outAxis[2] = vz / vl;
  return 2 * Math.atan2(vl, w);
}

/**
 * Hamilton product a·b, the slides' formula for q1 = (s1, v1), q2 = (s2, v2):
 * q1 q2 = (s1 s2 − v1·v2, s1 v2 + s2 v1 + v1 × v2).
 *
 * As a rotation, a·b applies b first, then a (like matrices: R(a b) = R(a) R(b)).
 * Not commutative. |a b| = |a| |b|. out may alias a or b. Returns out.
 */
export function multiply(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  out[0] = aw * bx + bw * ax + (ay * bz - az * by);
  out[1] = aw * by + bw * ay + (az * bx - ax * bz);
  out[2] = aw * bz + bw * az + (ax * by - ay * bx);
  out[3] = aw * bw - (ax * bx + ay * by + az * bz);
  return out;
}

/** Conjugate q̄ = (s, −v): the inverse rotation for a unit q. Returns out. */
export function conjugate(out: Quat, q: ArrayLike<number>): Quat {
  out[0] = -q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = q[3];
  return out;
}

/** Largest |component|, for rescaling in slow paths. */
function maxAbs4(x: number, y: number, z: number, w: number): number {
  return Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
}

/** Throws the RangeError of a quaternion that cannot be inverted or normalized. */
function rejectDegenerate(fn: string, x: number, y: number, z: number, w: number): never {
  if (x !== x || y !== y || z !== z || w !== w) {
    throw new RangeError(`${fn}: the quaternion has NaN components`);
  }
  if (x === 0 && y === 0 && z === 0 && w === 0) {
    throw new RangeError(`${fn}: the zero quaternion has no inverse and no direction`);
  }
  throw new RangeError(`${fn}: the quaternion has infinite components`);
}

/**
 * Multiplicative inverse q⁻¹ = q̄ / |q|², so q q⁻¹ = q⁻¹ q = identity. For a
 * unit q this equals the conjugate. Returns out.
 *
 * @throws RangeError for the zero quaternion (it has no inverse), and for NaN
 *   or infinite components.
 */
export function inverse(out: Quat, q: ArrayLike<number>): Quat {
  let x = q[0];
  let y = q[1];
  let z = q[2];
  let w = q[3];
  let n2 = x * x + y * y + z * z + w * w;
  let k: number;
  if (n2 > SQ_MIN && n2 < SQ_MAX) {
    k = 1 / n2;
  } else {
    // Numerical branch: |q|² underflows or overflows (or q is zero/NaN/∞).
    // q⁻¹ = (q/m)‾ / (m |q/m|²) with m the largest |component|.
    const m = maxAbs4(x, y, z, w);
    if (!(m > 0 && m < Infinity)) rejectDegenerate('inverse', x, y, z, w);
    x /= m;
    y /= m;
    z /= m;
    w /= m;
    n2 = x * x + y * y + z * z + w * w;
    k = 1 / (n2 * m);
  }
  out[0] = -x * k;
  out[1] = -y * k;
  out[2] = -z * k;
  out[3] = w * k;
  return out;
}

/** Squared Euclidean norm |q|² = s² + v·v (may under/overflow for extreme q). */
export function squaredNorm(q: ArrayLike<number>): number {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  return x * x + y * y + z * z + w * w;
}

/** Euclidean norm |q| = √(s² + v·v); safe from under/overflow. */
export function norm(q: ArrayLike<number>): number {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const n2 = x * x + y * y + z * z + w * w;
  if (n2 > SQ_MIN && n2 < SQ_MAX) return Math.sqrt(n2);
  // Numerical branch: squares under/overflow; also 0, NaN and ∞ land here.
  const m = maxAbs4(x, y, z, w);
  if (!(m > 0 && m < Infinity)) return m === 0 ? 0 : m; // 0, ∞ or NaN
  const a = x / m;
  const b = y / m;
  const c = z / m;
  const d = w / m;
  return m * Math.sqrt(a * a + b * b + c * c + d * d);
}

/**
 * q / |q|: the unit quaternion with the same direction in 4D (the same
 * rotation). Returns out.
 *
 * @throws RangeError for the zero quaternion (no direction), and for NaN or
 *   infinite components.
 */
export function normalize(out: Quat, q: ArrayLike<number>): Quat {
  let x = q[0];
  let y = q[1];
  let z = q[2];
  let w = q[3];
  let n2 = x * x + y * y + z * z + w * w;
  if (!(n2 > SQ_MIN && n2 < SQ_MAX)) {
    // Numerical branch: rescale before squaring (tiny or huge q), or reject.
    const m = maxAbs4(x, y, z, w);
    if (!(m > 0 && m < Infinity)) rejectDegenerate('normalize', x, y, z, w);
    x /= m;
    y /= m;
    z /= m;
    w /= m;
    n2 = x * x + y * y + z * z + w * w;
  }
  const k = 1 / Math.sqrt(n2);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = w * k;
  return out;
}

/** 4D dot product a·b = a.s b.s + a.v·b.v (cosine of the 4D angle for unit a, b). */
export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/**
 * Rotates the point p by the unit quaternion q: p' = q p q⁻¹ (p as the pure
 * quaternion (0, p)). Uses the fast form p' = p + 2s(v×p) + 2v×(v×p), i.e.
 * t = 2 v×p, p' = p + s t + v×t (15 multiplications).
 *
 * q must be unit length: for a non-unit q this is NOT q p q⁻¹ (normalize
 * first). q and −q give the same p'. out may alias p. Returns out.
 */
export function rotatePoint(out: Vec3, q: ArrayLike<number>, p: ArrayLike<number>): Vec3 {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const px = p[0];
  const py = p[1];
  const pz = p[2];
  // t = 2 (v × p)
  const tx = 2 * (qy * pz - qz * py);
  const ty = 2 * (qz * px - qx * pz);
  const tz = 2 * (qx * py - qy * px);
  // p' = p + s t + v × t
  out[0] = px + qw * tx + (qy * tz - qz * ty);
  out[1] = py + qw * ty + (qz * tx - qx * tz);
  out[2] = pz + qw * tz + (qx * ty - qy * tx);
  return out;
}

/**
 * The slides' expanded rotation q p q⁻¹ = (s² − v·v) p + 2 v (v·p) + 2 s (v×p),
 * split into its three terms so the lesson can draw each one:
 * outA = (s² − v·v) p (p shrunk/flipped along itself),
 * outB = 2 v (v·p) (along the axis),
 * outC = 2 s (v × p) (perpendicular to axis and p).
 * outA + outB + outC = rotatePoint(q, p) for a unit q (for a non-unit q the
 * sum is |q|² R p). The outputs may alias p but must be three distinct arrays.
 * Returns outA.
 */
export function rotationTerms(
  outA: Vec3,
  outB: Vec3,
  outC: Vec3,
  q: ArrayLike<number>,
  p: ArrayLike<number>,
): Vec3 {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const px = p[0];
  const py = p[1];
  const pz = p[2];
  const a = qw * qw - (qx * qx + qy * qy + qz * qz);
  const b = 2 * (qx * px + qy * py + qz * pz);
  const c = 2 * qw;
  outA[0] = a * px;
  outA[1] = a * py;
  outA[2] = a * pz;
  outB[0] = b * qx;
  outB[1] = b * qy;
  outB[2] = b * qz;
  outC[0] = c * (qy * pz - qz * py);
  outC[1] = c * (qz * px - qx * pz);
  outC[2] = c * (qx * py - qy * px);
  return outA;
}

/**
 * Rotation matrix of the unit quaternion q = (s, x, y, z), the slides' matrix
 *   [1 − 2y² − 2z²   2xy − 2sz       2xz + 2sy    ]
 *   [2xy + 2sz       1 − 2x² − 2z²   2yz − 2sx    ]
 *   [2xz − 2sy       2yz + 2sx       1 − 2x² − 2y²]
 * written column-major into out (out[c*3 + r] = row r, column c).
 * q must be unit length (a non-unit q gives a non-orthogonal matrix).
 * q and −q give the same matrix. Returns out.
 */
export function toMat3(out: Mat3, q: ArrayLike<number>): Mat3 {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const s = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const yy = y * y2;
  const zz = z * z2;
  const xy = x * y2;
  const xz = x * z2;
  const yz = y * z2;
  const sx = s * x2;
  const sy = s * y2;
  const sz = s * z2;
  // column 0
  out[0] = 1 - yy - zz;
  out[1] = xy + sz;
  out[2] = xz - sy;
  // column 1
  out[3] = xy - sz;
  out[4] = 1 - xx - zz;
  out[5] = yz + sx;
  // column 2
  out[6] = xz + sy;
  out[7] = yz - sx;
  out[8] = 1 - xx - yy;
  return out;
}

/**
 * Squared residual of m (3×3 column-major) from the set of rotations: with
 * columns c0, c1, c2,
 *   (|c0|² − 1)² + (|c1|² − 1)² + (c0·c1)² + |c0 × c1 − c2|².
 * It is 0 exactly for rotations (c0, c1 orthonormal and c2 = c0 × c1, which
 * also rules out reflections, det = −1) and NaN when an entry is NaN or ∞.
 */
function rotationResidualSq(m: ArrayLike<number>): number {
  const a0 = m[0];
  const a1 = m[1];
  const a2 = m[2];
  const b0 = m[3];
  const b1 = m[4];
  const b2 = m[5];
  const ea = a0 * a0 + a1 * a1 + a2 * a2 - 1;
  const eb = b0 * b0 + b1 * b1 + b2 * b2 - 1;
  const eab = a0 * b0 + a1 * b1 + a2 * b2;
  const ec0 = a1 * b2 - a2 * b1 - m[6];
  const ec1 = a2 * b0 - a0 * b2 - m[7];
  const ec2 = a0 * b1 - a1 * b0 - m[8];
  return ea * ea + eb * eb + eab * eab + ec0 * ec0 + ec1 * ec1 + ec2 * ec2;
}

/**
 * Whether m (3×3 column-major) is a rotation matrix within tol: all entries
 * finite, the first two columns orthonormal and the third equal to their
 * cross product (so MᵀM = I and det M = +1, no reflection), measured as the
 * root-sum-square of the residuals |c0|² − 1, |c1|² − 1, c0·c1 and the three
 * components of c0 × c1 − c2 being at most tol. tol is dimensionless
 * (entries of a rotation are in [−1, 1]), default
 * {@link ROTATION_MATRIX_TOLERANCE}.
 */
export function isRotationMatrix(m: ArrayLike<number>, tol: number = ROTATION_MATRIX_TOLERANCE): boolean {
  // Written as "r <= tol²" so that NaN (from NaN or ∞ entries) fails.
  return rotationResidualSq(m) <= tol * tol;
}

/** Where {@link asFloat64Mat3} copies a matrix of another array kind. */
const MAT3_SCRATCH = new Float64Array(9);

/**
 * The matrix itself when it is a Float64Array, else its nine entries copied
 * into a scratch Float64Array: the conversions below then load from one
 * array kind only. Loads fed both Float64Array and number[] turn polymorphic,
 * about 1.4× slower (bench/rotation.bench.ts, "two array kinds"); the copy
 * costs less than that.
 */
function asFloat64Mat3(m: ArrayLike<number>): Float64Array {
  if (m instanceof Float64Array) return m;
  const c = MAT3_SCRATCH;
  c[0] = m[0];
  c[1] = m[1];
  c[2] = m[2];
  c[3] = m[3];
  c[4] = m[4];
  c[5] = m[5];
  c[6] = m[6];
  c[7] = m[7];
  c[8] = m[8];
  return c;
}

/**
 * Quaternion of a rotation matrix without checking it (Shepperd's method, see
 * {@link fromMat3}). For a rotation matrix the result is unit to round-off
 * and has w ≥ 0; for anything else it is meaningless. Use in hot paths where
 * the matrix is known to be a rotation. Returns out.
 */
export function fromMat3Unchecked(out: Quat, matrix: ArrayLike<number>): Quat {
  const m = asFloat64Mat3(matrix);
  const m00 = m[0];
  const m10 = m[1];
  const m20 = m[2];
  const m01 = m[3];
  const m11 = m[4];
  const m21 = m[5];
  const m02 = m[6];
  const m12 = m[7];
  const m22 = m[8];
  const trace = m00 + m11 + m22;
  // Shepperd: the four candidates 4s², 4x², 4y², 4z² are
  // 1 + trace, 1 + m00 − m11 − m22, 1 − m00 + m11 − m22, 1 − m00 − m11 + m22.
  // They sum to 4, so the largest is ≥ 1 (its component ≥ ½): dividing by it
  // is always safe. Since 4x² = 1 + 2·m00 − trace (and alike for y, z),
  // 4s² ≥ 4x² ⟺ trace ≥ m00 and 4x² ≥ 4y² ⟺ m00 ≥ m11: compare those.
  let x: number;
  let y: number;
  let z: number;
  let s: number;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    // Branch s largest (rotation angle ≤ 2π/3): 4s² = 1 + trace ≥ 1.
    const r = Math.sqrt(1 + trace); // r = 2|s|
    const f = 0.5 / r; // 1 / (4 s)
    s = 0.5 * r;
    x = (m21 - m12) * f;
    y = (m02 - m20) * f;
    z = (m10 - m01) * f;
  } else if (m00 >= m11 && m00 >= m22) {
    // Branch x largest: 4x² = 1 + m00 − m11 − m22.
    const r = Math.sqrt(1 + m00 - m11 - m22);
    const f = 0.5 / r;
    x = 0.5 * r;
    y = (m01 + m10) * f;
    z = (m02 + m20) * f;
    s = (m21 - m12) * f;
  } else if (m11 >= m22) {
    // Branch y largest: 4y² = 1 − m00 + m11 − m22.
    const r = Math.sqrt(1 - m00 + m11 - m22);
    const f = 0.5 / r;
    y = 0.5 * r;
    x = (m01 + m10) * f;
    z = (m12 + m21) * f;
    s = (m02 - m20) * f;
  } else {
    // Branch z largest: 4z² = 1 − m00 − m11 + m22.
    const r = Math.sqrt(1 - m00 - m11 + m22);
    const f = 0.5 / r;
    z = 0.5 * r;
    x = (m02 + m20) * f;
    y = (m12 + m21) * f;
    s = (m10 - m01) * f;
  }
  // Sign convention: q and −q are the same rotation; return the one with w ≥ 0.
  if (s < 0) {
    x = -x;
    y = -y;
    z = -z;
    s = -s;
  }
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = s;
  return out;
}

/**
 * The four candidates of Shepperd's method, read off the diagonal of the
 * rotation matrix m (3×3 column-major), written into out in the quaternion
 * layout `[4x², 4y², 4z², 4s²]`:
 *   4s² = 1 + m00 + m11 + m22,   4x² = 1 + m00 − m11 − m22,
 *   4y² = 1 − m00 + m11 − m22,   4z² = 1 − m00 − m11 + m22.
 * For a rotation they are ≥ 0 (up to round-off) and sum to 4, so the largest
 * is ≥ 1. Returns the index (0 x, 1 y, 2 z, 3 s) of the candidate that
 * {@link fromMat3} and {@link fromMat3Unchecked} take the square root of and
 * divide by, decided by the same comparisons (ties go to s, then x, then y).
 * The slides' method uses out[3] (s) and, when it is near zero, out[0] (x),
 * whatever their size. For teaching and diagnostics; m is not validated.
 */
export function shepperdCandidates(out: Quat, m: ArrayLike<number>): number {
  const m00 = m[0];
  const m11 = m[4];
  const m22 = m[8];
  const trace = m00 + m11 + m22;
  out[0] = 1 + m00 - m11 - m22;
  out[1] = 1 - m00 + m11 - m22;
  out[2] = 1 - m00 - m11 + m22;
  out[3] = 1 + trace;
  // The branch order of fromMat3: s, then x, then y, else z.
  if (trace >= m00 && trace >= m11 && trace >= m22) return 3;
  if (m00 >= m11 && m00 >= m22) return 0;
  if (m11 >= m22) return 1;
  return 2;
}

/**
 * Unit quaternion of the rotation matrix m (3×3 column-major), robust for
 * every rotation including half-turns about any axis: Shepperd's method
 * computes the largest of the candidates 4s², 4x², 4y², 4z² from the
 * diagonal, takes its square root, and gets the other three components from
 * the off-diagonal sums/differences divided by it (never by a value near 0).
 *
 * The result has w ≥ 0 (of q and −q, the same rotation, the one with
 * non-negative scalar part) and is unit: it is normalized, so a matrix that
 * is a rotation only within tol still yields a unit quaternion (the
 * normalization is skipped when m is a rotation to ~1e-14, where the result
 * is already unit to that level). Returns out.
 *
 * @param tol tolerance passed to {@link isRotationMatrix}.
 * @throws RangeError when m is not a rotation matrix within tol (not
 *   orthogonal, det not 1 e.g. a reflection, or NaN/∞ entries).
 */
export function fromMat3(out: Quat, matrix: ArrayLike<number>, tol: number = ROTATION_MATRIX_TOLERANCE): Quat {
  const m = asFloat64Mat3(matrix);
  // One pass over the entries: validation and Shepperd's method share the
  // loads (written out rather than calling the two helpers: about 2× faster).
  const m00 = m[0];
  const m10 = m[1];
  const m20 = m[2];
  const m01 = m[3];
  const m11 = m[4];
  const m21 = m[5];
  const m02 = m[6];
  const m12 = m[7];
  const m22 = m[8];
  // Residual as in rotationResidualSq (columns c0 = m·0, c1 = m·1, c2 = m·2).
  const ea = m00 * m00 + m10 * m10 + m20 * m20 - 1;
  const eb = m01 * m01 + m11 * m11 + m21 * m21 - 1;
  const eab = m00 * m01 + m10 * m11 + m20 * m21;
  const ec0 = m10 * m21 - m20 * m11 - m02;
  const ec1 = m20 * m01 - m00 * m21 - m12;
  const ec2 = m00 * m11 - m10 * m01 - m22;
  const r = ea * ea + eb * eb + eab * eab + ec0 * ec0 + ec1 * ec1 + ec2 * ec2;
  if (!(r <= tol * tol)) {
    // Not a rotation (or NaN/∞ entries, for which r is NaN).
    throw new RangeError(
      `fromMat3: not a rotation matrix within tolerance ${tol} (it must be orthogonal with determinant +1 and finite entries)`,
    );
  }
  const trace = m00 + m11 + m22;
  let x: number;
  let y: number;
  let z: number;
  let s: number;
  // Shepperd: branch on the largest of 4s², 4x², 4y², 4z² (see fromMat3Unchecked).
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    // s largest
    const f = 0.5 / Math.sqrt(1 + trace); // 1 / (4s)
    s = 0.25 / f;
    x = (m21 - m12) * f;
    y = (m02 - m20) * f;
    z = (m10 - m01) * f;
  } else if (m00 >= m11 && m00 >= m22) {
    // x largest
    const f = 0.5 / Math.sqrt(1 + m00 - m11 - m22);
    x = 0.25 / f;
    y = (m01 + m10) * f;
    z = (m02 + m20) * f;
    s = (m21 - m12) * f;
  } else if (m11 >= m22) {
    // y largest
    const f = 0.5 / Math.sqrt(1 - m00 + m11 - m22);
    y = 0.25 / f;
    x = (m01 + m10) * f;
    z = (m12 + m21) * f;
    s = (m02 - m20) * f;
  } else {
    // z largest
    const f = 0.5 / Math.sqrt(1 - m00 - m11 + m22);
    z = 0.25 / f;
    x = (m02 + m20) * f;
    y = (m12 + m21) * f;
    s = (m10 - m01) * f;
  }
  // w ≥ 0 (q ≡ −q), and normalize away the residual of a matrix that is a
  // rotation only within tol. For a matrix that is a rotation to round-off
  // (r ≤ 1e-28, entries off by ≲ 1e-14) the result is already unit to that
  // level: skip the square root and division (the common, hot case).
  let k = r <= 1e-28 ? 1 : 1 / Math.sqrt(x * x + y * y + z * z + s * s);
  if (s < 0) k = -k;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = s * k;
  return out;
}

/**
 * FLAWED — kept for teaching. The slides' matrix → quaternion method exactly:
 *   s = ½√(m00 + m11 + m22 + 1),
 *   x = (m21 − m12)/4s, y = (m02 − m20)/4s, z = (m10 − m01)/4s,
 * and when s is near zero (s < {@link SLIDES_NEAR_ZERO_S}, or NaN because
 * round-off made trace + 1 negative) the slides' fallback
 *   x = ½√(m00 − m11 − m22 + 1),
 *   y = (m01 + m10)/4x, z = (m02 + m20)/4x, s = (m21 − m12)/4x.
 *
 * The fallback divides by x, which is also 0 for a half-turn about y or z:
 * the result then has NaN or ±Infinity components. Near such half-turns it
 * is finite but inaccurate. It returns the raw result and never throws or
 * validates. Use {@link fromMat3} for real work. Returns out.
 */
export function fromMat3Slides(out: Quat, m: ArrayLike<number>): Quat {
  const m00 = m[0];
  const m10 = m[1];
  const m20 = m[2];
  const m01 = m[3];
  const m11 = m[4];
  const m21 = m[5];
  const m02 = m[6];
  const m12 = m[7];
  const m22 = m[8];
  let s = 0.5 * Math.sqrt(m00 + m11 + m22 + 1);
  let x: number;
  let y: number;
  let z: number;
  if (s >= SLIDES_NEAR_ZERO_S) {
    // Slides, main formula.
    x = (m21 - m12) / (4 * s);
    y = (m02 - m20) / (4 * s);
    z = (m10 - m01) / (4 * s);
  } else {
    // Slides, fallback for s ≈ 0 (the flaw: x may be 0 too).
    x = 0.5 * Math.sqrt(m00 - m11 - m22 + 1);
    y = (m01 + m10) / (4 * x);
    z = (m02 + m20) / (4 * x);
    s = (m21 - m12) / (4 * x);
  }
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = s;
  return out;
}

/**
 * Whether a and b represent the same rotation within eps per component,
 * accounting for q ≡ −q: max_i |a_i − b_i| ≤ eps or max_i |a_i + b_i| ≤ eps.
 * Meant for unit quaternions (non-unit inputs are compared as given).
 * eps defaults to {@link EQUALS_EPSILON}. NaN never compares equal.
 */
export function equalsRotation(a: ArrayLike<number>, b: ArrayLike<number>, eps: number = EQUALS_EPSILON): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const same =
    Math.abs(a0 - b0) <= eps && Math.abs(a1 - b1) <= eps && Math.abs(a2 - b2) <= eps && Math.abs(a3 - b3) <= eps;
  if (same) return true;
  return Math.abs(a0 + b0) <= eps && Math.abs(a1 + b1) <= eps && Math.abs(a2 + b2) <= eps && Math.abs(a3 + b3) <= eps;
}

/**
 * Angle (radians, in [0, π]) of the rotation that takes orientation a to
 * orientation b, for unit a and b: 2·acos(|a·b|) (clamped), the same for
 * b and −b. Computed in the equivalent form 4·atan2(|a − σb|, |a + σb|) with
 * σ = sign(a·b), which stays accurate for tiny angles where acos loses half
 * the digits.
 */
export function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  let b0 = b[0];
  let b1 = b[1];
  let b2 = b[2];
  let b3 = b[3];
  if (a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3 < 0) {
    // Shorter arc: −b is the same orientation and closer to a in 4D.
    b0 = -b0;
    b1 = -b1;
    b2 = -b2;
    b3 = -b3;
  }
  const d0 = a0 - b0;
  const d1 = a1 - b1;
  const d2 = a2 - b2;
  const d3 = a3 - b3;
  const s0 = a0 + b0;
  const s1 = a1 + b1;
  const s2 = a2 + b2;
  const s3 = a3 + b3;
  // 4D angle between a and σb is ω = 2·atan2(|a − σb|, |a + σb|) ∈ [0, π/2];
  // the rotation angle is 2ω.
  const diff = Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
  const sum = Math.sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
  return 4 * Math.atan2(diff, sum);
}
