/**
 * Euler angles (Tait–Bryan sequences) and gimbal lock, as the lesson explains them.
 *
 * A rotation sequence is a 3-letter string as in SciPy's `Rotation.from_euler`:
 * - lowercase letters rotate about the fixed (world) axes: **extrinsic**;
 * - uppercase letters rotate about the moving (body) axes: **intrinsic**.
 *
 * Only the six Tait–Bryan orders (three different axes) are supported, in each
 * case: 'xyz' 'xzy' 'yxz' 'yzx' 'zxy' 'zyx' and 'XYZ' 'XZY' 'YXZ' 'YZX' 'ZXY' 'ZYX'.
 * `angles[i]` (radians) is the angle about the axis named by `seq[i]`.
 *
 * - Extrinsic 'xyz' with angles (a, b, c): R = Rz(c)·Ry(b)·Rx(a): x is applied first.
 * - Intrinsic 'XYZ' with angles (a, b, c): R = Rx(a)·Ry(b)·Rz(c): rotate about x,
 *   then about the new y, then about the newest z.
 *
 * So extrinsic 'ijk' with (a, b, c) is the same rotation as intrinsic 'KJI' with
 * (c, b, a). Every function below first reduces a sequence to its intrinsic form
 * R = R_i(α)·R_j(β)·R_k(γ) (i, j, k distinct axis indices) and works there.
 *
 * The middle angle β is the one that can lock: at β = ±π/2 the first and the
 * third rotation axes coincide (gimbal lock) and only α ± γ is determined.
 *
 * Conventions shared with the rest of src/core (see quaternion.ts): quaternions
 * are `[x, y, z, w]`; 3×3 matrices are column-major like gl-matrix `mat3`
 * (element (row r, column c) is `m[c * 3 + r]`); rotations are right-handed
 * (positive angles turn counter-clockwise looking down the axis towards the
 * origin). Style (gl-matrix): every function writes into the `out` parameter
 * that comes first and returns it; inputs are read-only; nothing allocates
 * (module-level scratch). Float64 throughout.
 */

import { fromAxisAngle, multiply, toMat3, type Mat3, type Quat, type Vec3 } from './quaternion';
import { EPS_INPUT } from './tolerance';

/** One of the twelve supported Tait–Bryan sequences (lowercase extrinsic, uppercase intrinsic). */
export type EulerSequence =
  | 'xyz'
  | 'xzy'
  | 'yxz'
  | 'yzx'
  | 'zxy'
  | 'zyx'
  | 'XYZ'
  | 'XZY'
  | 'YXZ'
  | 'YZX'
  | 'ZXY'
  | 'ZYX';

/** Axis index: 0 = x, 1 = y, 2 = z. */
export type AxisIndex = 0 | 1 | 2;

/** An angle triple written by a function (radians). */
export type EulerAngles = Float64Array | number[];

/** All twelve supported sequences: the six extrinsic ones, then the six intrinsic ones. */
export const EULER_SEQUENCES: readonly EulerSequence[] = Object.freeze([
  'xyz',
  'xzy',
  'yxz',
  'yzx',
  'zxy',
  'zyx',
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
] as const);

/**
 * Gimbal-lock threshold of {@link mat3ToEuler} (dimensionless, relative):
 * the matrix is treated as locked when cos β, measured as hypot(R[i][i], R[i][j]),
 * is at most `GIMBAL_LOCK_EPS` times the length of row i (1 for a rotation).
 *
 * Why 1e-12: a matrix built at exactly β = ±π/2 in Float64 (from angles or from
 * a quaternion) has cos β of order 1e-16…1e-15, so it is caught with a 1000×
 * margin. Declaring "locked" drops the true third angle, which costs up to
 * about 2·cos β in the matrix, so the threshold also bounds that error
 * (≤ 2e-12, far below the tests' EPS64 = 1e-9; a threshold of 1e-9 would not
 * be). Above it the solution is exact to round-off however close to the lock
 * (the first angle absorbs the error of the third, see the derivation below).
 * This is a numerical threshold, not the UI's notion of "near lock": see the
 * `tolerance` of {@link degreesOfFreedom} for that.
 */
export const GIMBAL_LOCK_EPS = 1e-12;

/** A sequence taken apart: what every function below needs to know about it. */
export interface SequenceInfo {
  /** The sequence string itself. */
  readonly seq: EulerSequence;
  /** true for uppercase (moving axes), false for lowercase (fixed axes). */
  readonly intrinsic: boolean;
  /** Axis index of each angle slot as written: `axes[n]` is the axis of `angles[n]`. */
  readonly axes: readonly [AxisIndex, AxisIndex, AxisIndex];
  /**
   * +1 when the axes as written are a cyclic (even) permutation of x, y, z
   * (xyz, yzx, zxy), −1 for the odd ones (xzy, yxz, zyx). Case-independent.
   */
  readonly parity: 1 | -1;
  /**
   * The intrinsic form R = R_i(α)·R_j(β)·R_k(γ): `[i, j, k]`. Equal to `axes`
   * for intrinsic sequences, `axes` reversed for extrinsic ones.
   */
  readonly intrinsicAxes: readonly [AxisIndex, AxisIndex, AxisIndex];
  /** Parity of `intrinsicAxes` (reversing three axes is one swap, so it flips for extrinsic). */
  readonly intrinsicParity: 1 | -1;
}

// One frozen SequenceInfo per sequence, built once, so lookups never allocate.
const INFO: Record<string, SequenceInfo> = Object.create(null);
for (const seq of EULER_SEQUENCES) {
  const lower = seq.toLowerCase();
  const axes = [lower.charCodeAt(0) - 120, lower.charCodeAt(1) - 120, lower.charCodeAt(2) - 120] as [
    AxisIndex,
    AxisIndex,
    AxisIndex,
  ];
  const intrinsic = seq !== lower;
  // Cyclic permutations of (0, 1, 2) are exactly those with axes[1] = axes[0] + 1 (mod 3).
  const parity: 1 | -1 = (axes[0] + 1) % 3 === axes[1] ? 1 : -1;
  const intrinsicAxes = (intrinsic ? axes.slice() : axes.slice().reverse()) as [AxisIndex, AxisIndex, AxisIndex];
  INFO[seq] = Object.freeze({
    seq,
    intrinsic,
    axes: Object.freeze(axes),
    parity,
    intrinsicAxes: Object.freeze(intrinsicAxes),
    intrinsicParity: intrinsic ? parity : (-parity as 1 | -1),
  });
}

/** Whether s is one of the twelve supported sequences (exact spelling, case matters). */
export function isEulerSequence(s: unknown): s is EulerSequence {
  return typeof s === 'string' && INFO[s] !== undefined;
}

/**
 * Takes a sequence apart (see {@link SequenceInfo}); the result is a shared,
 * frozen object (no allocation).
 *
 * @throws RangeError naming the problem for anything but the twelve
 *   Tait–Bryan sequences: empty or not 3 letters, letters other than x/y/z,
 *   mixed case, an axis repeated back to back ('xxy': two turns about one axis
 *   are one turn, so only two angles), or a proper Euler sequence ('xyx',
 *   first axis = last axis: valid in SciPy, not supported here).
 */
export function parseSequence(s: string): SequenceInfo {
  const info = typeof s === 'string' ? INFO[s] : undefined;
  if (info !== undefined) return info;
  throw new RangeError(describeBadSequence(s));
}

// The error message of parseSequence: the first thing wrong with s.
function describeBadSequence(s: unknown): string {
  const supported = `supported: ${EULER_SEQUENCES.join(', ')}`;
  if (typeof s !== 'string') return `Euler sequence must be a string, got ${typeof s} (${supported})`;
  const shown = JSON.stringify(s);
  if (s.length === 0) return `Euler sequence is empty: it must be 3 axis letters (${supported})`;
  if (s.length !== 3) return `Euler sequence ${shown} must be exactly 3 axis letters, got ${s.length} (${supported})`;
  for (const ch of s) {
    if (!'xyzXYZ'.includes(ch)) {
      return `Euler sequence ${shown} has the unknown axis ${JSON.stringify(ch)}: use x, y, z (${supported})`;
    }
  }
  if (s !== s.toLowerCase() && s !== s.toUpperCase()) {
    return (
      `Euler sequence ${shown} mixes cases: use all lowercase (extrinsic, fixed axes) ` +
      `or all uppercase (intrinsic, moving axes) (${supported})`
    );
  }
  const l = s.toLowerCase();
  if (l[0] === l[1] || l[1] === l[2]) {
    return (
      `Euler sequence ${shown} repeats an axis back to back: two turns about the same axis ` +
      `are one turn, so it has only two angles (${supported})`
    );
  }
  // Only first = last remains (the letters are x/y/z, no neighbours equal).
  return (
    `Euler sequence ${shown} is a proper Euler sequence (first axis = last axis); ` +
    `proper Euler angles are not supported, only Tait–Bryan sequences with three different axes (${supported})`
  );
}

// Sequence lookup for the hot paths: a table hit, or parseSequence's RangeError.
function info(seq: EulerSequence): SequenceInfo {
  return INFO[seq] ?? parseSequence(seq);
}

// ---------------------------------------------------------------------------
// Small private helpers (column-major 3×3, angle wrapping).

const TWO_PI = 2 * Math.PI;

/**
 * Wraps an angle (radians) into (−π, π]. Exact for inputs already in range
 * (they are returned unchanged, except that −π becomes π and −0 becomes 0).
 */
function wrapAngle(x: number): number {
  if (x > Math.PI || x < -Math.PI) {
    // Out of range: reduce. Only reached for angles not produced by atan2.
    x -= TWO_PI * Math.round(x / TWO_PI);
  }
  // Boundary branch: atan2(−0, negative) = −π; the half-open range keeps π.
  if (x <= -Math.PI) x += TWO_PI;
  return x + 0; // −0 + 0 = +0
}

// out = a·b for column-major 3×3 (out may alias a or b).
function mat3Multiply(out: Mat3, a: ArrayLike<number>, b: ArrayLike<number>): Mat3 {
  const a00 = a[0], a10 = a[1], a20 = a[2];
  const a01 = a[3], a11 = a[4], a21 = a[5];
  const a02 = a[6], a12 = a[7], a22 = a[8];
  for (let c = 0; c < 3; c++) {
    const b0 = b[c * 3], b1 = b[c * 3 + 1], b2 = b[c * 3 + 2];
    out[c * 3] = a00 * b0 + a01 * b1 + a02 * b2;
    out[c * 3 + 1] = a10 * b0 + a11 * b1 + a12 * b2;
    out[c * 3 + 2] = a20 * b0 + a21 * b1 + a22 * b2;
  }
  return out;
}

// Module-level scratch (never escapes a call).
const S_M1 = new Float64Array(9);
const S_M2 = new Float64Array(9);
const S_M3 = new Float64Array(9);
const S_Q1 = new Float64Array(4);
const S_Q2 = new Float64Array(4);
const S_ANG = new Float64Array(3);

// ---------------------------------------------------------------------------
// Angles → rotation.

/**
 * Rotation matrix about one coordinate axis by `angle` (radians, any real),
 * right-handed, column-major. With (i, j, k) the axis and the next two
 * cyclically (x→y→z→x): R e_i = e_i, R e_j = cos·e_j + sin·e_k,
 * R e_k = −sin·e_j + cos·e_k. E.g. axis 0 gives
 *   [1 0 0; 0 cos −sin; 0 sin cos].
 * Returns out.
 */
export function axisRotationMat3(out: Mat3, axisIndex: AxisIndex, angle: number): Mat3 {
  if (axisIndex !== 0 && axisIndex !== 1 && axisIndex !== 2) {
    throw new RangeError(`axisRotationMat3: axisIndex must be 0, 1 or 2, got ${String(axisIndex)}`);
  }
  const i = axisIndex;
  const j = (i + 1) % 3;
  const k = (i + 2) % 3;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  for (let n = 0; n < 9; n++) out[n] = 0;
  out[i * 3 + i] = 1;
  out[j * 3 + j] = c; // (j, j)
  out[j * 3 + k] = s; // (k, j): e_j turns towards e_k
  out[k * 3 + j] = -s; // (j, k)
  out[k * 3 + k] = c; // (k, k)
  return out;
}

/**
 * Rotation matrix of the Euler angles `angles` (radians, any reals) in the
 * sequence `seq` (see the module comment): intrinsic 'IJK' gives
 * R_i(a0)·R_j(a1)·R_k(a2), extrinsic 'ijk' gives R_k(a2)·R_j(a1)·R_i(a0).
 * Column-major. Returns out.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function eulerToMat3(out: Mat3, angles: ArrayLike<number>, seq: EulerSequence): Mat3 {
  const { axes, intrinsic } = info(seq);
  axisRotationMat3(S_M1, axes[0], angles[0]);
  axisRotationMat3(S_M2, axes[1], angles[1]);
  axisRotationMat3(S_M3, axes[2], angles[2]);
  if (intrinsic) {
    // Moving axes: each later rotation is applied in the already-rotated frame,
    // i.e. multiplied on the right.
    mat3Multiply(S_M1, S_M1, S_M2);
    mat3Multiply(S_M1, S_M1, S_M3);
  } else {
    // Fixed axes: each later rotation is applied on top, i.e. on the left.
    mat3Multiply(S_M3, S_M3, S_M2);
    mat3Multiply(S_M1, S_M3, S_M1);
  }
  for (let n = 0; n < 9; n++) out[n] = S_M1[n];
  return out;
}

const BASIS: readonly (readonly number[])[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * Unit quaternion `[x, y, z, w]` of the Euler angles (radians) in `seq`: the
 * same product as {@link eulerToMat3} with each axis rotation written as
 * (cos θ/2, sin θ/2 · e_axis). The sign is whatever that product gives
 * (w may be negative); it is deterministic, and toMat3 of it equals
 * eulerToMat3. Returns out.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function eulerToQuat(out: Quat, angles: ArrayLike<number>, seq: EulerSequence): Quat {
  const { axes, intrinsic } = info(seq);
  // Intrinsic: q = q0·q1·q2. Extrinsic: q = q2·q1·q0. Either way accumulate
  // by right-multiplying, starting from the leftmost factor.
  const first = intrinsic ? 0 : 2;
  const step = intrinsic ? 1 : -1;
  fromAxisAngle(S_Q1, BASIS[axes[first]], angles[first]);
  for (let n = 1; n < 3; n++) {
    const slot = first + step * n;
    fromAxisAngle(S_Q2, BASIS[axes[slot]], angles[slot]);
    multiply(S_Q1, S_Q1, S_Q2);
  }
  out[0] = S_Q1[0];
  out[1] = S_Q1[1];
  out[2] = S_Q1[2];
  out[3] = S_Q1[3];
  return out;
}

// ---------------------------------------------------------------------------
// Rotation → angles.

/*
 * The general Tait–Bryan solution (Shoemake, "Euler angle conversion", Graphics
 * Gems IV; the same idea as Eigen's `eulerAngles`), derived once for any axes.
 *
 * Let R = R_i(α)·R_j(β)·R_k(γ) with i, j, k distinct and e = ε_ijk = ±1 their
 * parity (+1 for xyz, yzx, zxy). A right-handed turn about axis n moves e_p
 * towards e_n × e_p, and e_i × e_j = e·e_k, e_j × e_k = e·e_i, e_k × e_i = e·e_j.
 * Writing R[r][c] for row r, column c:
 *
 *   row i of R:   R[i][k] = e·sin β,  R[i][i] = cos β cos γ,  R[i][j] = −e·cos β sin γ
 *   column k:     R[k][k] = cos α cos β,  R[j][k] = −e·sin α cos β
 *
 * (for 'XYZ', e = 1: R[0][2] = sin β, R[0][0] = cos β cos γ, R[0][1] = −cos β sin γ,
 * the familiar entries). Hence
 *
 *   β = atan2(e·R[i][k], hypot(R[i][i], R[i][j]))      ∈ [−π/2, π/2] (cos β ≥ 0 chosen)
 *   γ = atan2(−e·R[i][j], R[i][i])                      when cos β > 0
 *
 * and, instead of reading α off column k (ill-conditioned near the lock, where
 * that column's entries are all ≈ 0), take α from N = R·R_k(γ)ᵀ = R_i(α)·R_j(β),
 * whose column j is R_i(α) e_j = cos α e_j + e·sin α e_k:
 *
 *   N[:, j] = cos γ R[:, j] + e·sin γ R[:, i],   α = atan2(e·N[k][j], N[j][j]).
 *
 * This α absorbs any error of γ, so the angles reproduce R to round-off even
 * just outside the lock threshold.
 *
 * Gimbal lock (cos β ≈ 0, sin β = s = ±1): R_i(α)R_j(β)R_k(γ) depends on α and
 * γ only through α + σγ with σ = e·s; e.g. N[:, j] with γ = 0 gives
 * R[j][j] = cos(α + σγ), R[k][j] = e·sin(α + σγ). Choose γ = 0 and the formula
 * for α above gives the whole turn α = atan2(e·R[k][j], R[j][j]).
 *
 * Extrinsic sequences: 'ijk' with (a, b, c) is R = R_k(c) R_j(b) R_i(a), so
 * Rᵀ = R_i(−a) R_j(−b) R_k(−c): the intrinsic 'IJK' decomposition of Rᵀ, negated.
 * Its lock choice (third angle −c = 0) is again "third angle of the sequence as
 * written = 0, the turn in the first", as specified.
 */

/**
 * Euler angles (radians) of the rotation matrix m (3×3 column-major,
 * orthonormal with det +1; not checked) in the sequence `seq`, such that
 * `eulerToMat3(·, out, seq)` reproduces m to round-off.
 *
 * Ranges: the middle angle out[1] ∈ [−π/2, π/2]; out[0], out[2] ∈ (−π, π]
 * (π, never −π). Away from gimbal lock the triple is unique in these ranges.
 *
 * Gimbal lock: when cos(middle) ≤ {@link GIMBAL_LOCK_EPS} relative (see there),
 * the first and third axes coincide and only a combination of out[0] and out[2]
 * is determined; then out[2] = 0 exactly and out[0] carries the whole turn.
 *
 * m is copied to scratch before out is written, so out may alias m (the
 * angles then overwrite m[0..2]). Returns out.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function mat3ToEuler(out: EulerAngles, m: ArrayLike<number>, seq: EulerSequence): EulerAngles {
  const { intrinsic, axes, parity } = info(seq);
  // R (row r, column c) into scratch as R[c*3 + r]; for an extrinsic sequence
  // use Rᵀ instead (see the derivation above), with the axes as written.
  const R = S_M1;
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) R[c * 3 + r] = intrinsic ? m[c * 3 + r] : m[r * 3 + c];
  }
  // Intrinsic form to solve: for an intrinsic seq its own axes on R, for an
  // extrinsic one the written axes on Rᵀ. In both cases: the axes as written.
  const i = axes[0];
  const j = axes[1];
  const k = axes[2];
  const e = parity; // parity of (i, j, k) = parity of the letters as written
  const Rii = R[i * 3 + i];
  const Rij = R[j * 3 + i];
  const Rik = R[k * 3 + i];
  const cosB = Math.hypot(Rii, Rij);
  const beta = Math.atan2(e * Rik, cosB);
  let gamma: number;
  if (cosB > GIMBAL_LOCK_EPS * Math.hypot(cosB, Rik)) {
    // Regular case: row i gives γ.
    gamma = Math.atan2(-e * Rij, Rii);
  } else {
    // Gimbal lock: γ is not determined on its own; choose 0, α takes the turn.
    gamma = 0;
  }
  const cg = Math.cos(gamma);
  const sg = Math.sin(gamma);
  // Column j of N = R·R_k(γ)ᵀ = R_i(α)·R_j(β).
  const Njj = cg * R[j * 3 + j] + e * sg * R[i * 3 + j];
  const Nkj = cg * R[j * 3 + k] + e * sg * R[i * 3 + k];
  const alpha = Math.atan2(e * Nkj, Njj);
  if (intrinsic) {
    out[0] = wrapAngle(alpha);
    out[1] = beta + 0;
    out[2] = wrapAngle(gamma);
  } else {
    // Rᵀ = R_i(−a)R_j(−b)R_k(−c): negate back.
    out[0] = wrapAngle(-alpha);
    out[1] = -beta + 0;
    out[2] = wrapAngle(-gamma);
  }
  return out;
}

/**
 * Euler angles (radians) of the unit quaternion q `[x, y, z, w]` in `seq`:
 * the angles of its rotation matrix (toMat3), with the ranges and the lock
 * rule of {@link mat3ToEuler}. q and −q give the same angles.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function quatToEuler(out: EulerAngles, q: ArrayLike<number>, seq: EulerSequence): EulerAngles {
  toMat3(S_M2, q);
  return mat3ToEuler(out, S_M2, seq);
}

// ---------------------------------------------------------------------------
// Gimbal lock.

/**
 * Number of independent rotation directions the gimbal of these angles still
 * has: 2 when the middle angle is at a lock, |cos(angles[1])| ≤ tolerance
 * (i.e. angles[1] within about `tolerance` radians of ±π/2 modulo 2π), else 3.
 * `tolerance` is dimensionless, default {@link EPS_INPUT} (1e-6).
 *
 * @throws RangeError for an unsupported sequence.
 */
export function degreesOfFreedom(angles: ArrayLike<number>, seq: EulerSequence, tolerance = EPS_INPUT): 2 | 3 {
  info(seq); // validates seq; every Tait–Bryan sequence locks on its middle angle
  return Math.abs(Math.cos(angles[1])) <= tolerance ? 2 : 3;
}

/**
 * World-space unit rotation axes of the three rings of a gimbal built for this
 * sequence, written into outAxes as 9 numbers: outer ring (0..2), middle ring
 * (3..5), inner ring (6..8).
 *
 * The outer ring is mounted on the fixed base, the middle ring inside it, the
 * inner ring (carrying the object) inside that; turning a ring turns
 * everything inside it. With the intrinsic form R = R_i(α)·R_j(β)·R_k(γ):
 *   outer axis  = e_i                     (a world axis, never moves)
 *   middle axis = R_i(α) e_j
 *   inner axis  = R_i(α) R_j(β) e_k = R e_k
 * and R = Rot(inner, γ)·Rot(middle, β)·Rot(outer, α).
 *
 * Which angle drives which ring:
 * - intrinsic 'IJK': outer = angles[0] about I, middle = angles[1], inner = angles[2] about K;
 * - extrinsic 'ijk' (= intrinsic 'KJI' with reversed angles): outer = angles[2]
 *   about world k, middle = angles[1], inner = angles[0] about the body's i axis
 *   (e.g. 'xyz': the z ring is outermost, the x ring innermost).
 *
 * At gimbal lock the outer and inner axes are parallel or antiparallel.
 * Returns outAxes.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function gimbalAxes(outAxes: Float64Array | number[], angles: ArrayLike<number>, seq: EulerSequence): Float64Array | number[] {
  const { intrinsic, intrinsicAxes, intrinsicParity: e } = info(seq);
  const [i, j, k] = intrinsicAxes;
  const alpha = intrinsic ? angles[0] : angles[2];
  const beta = angles[1];
  const ca = Math.cos(alpha);
  const sa = Math.sin(alpha);
  const cb = Math.cos(beta);
  const sb = Math.sin(beta);
  for (let n = 0; n < 9; n++) outAxes[n] = 0;
  // Outer: e_i.
  outAxes[i] = 1;
  // Middle: R_i(α) e_j = cos α e_j + e sin α e_k.
  outAxes[3 + j] = ca;
  outAxes[3 + k] = e * sa;
  // Inner: R_j(β) e_k = cos β e_k + e sin β e_i; then R_i(α) keeps e_i and
  // sends e_k to cos α e_k − e sin α e_j.
  outAxes[6 + i] = e * sb;
  outAxes[6 + j] = -e * sa * cb;
  outAxes[6 + k] = ca * cb;
  return outAxes;
}

// [outer, inner] angle slots per sequence kind, shared and frozen (no allocation).
const PAIR_INTRINSIC: readonly [number, number] = Object.freeze([0, 2] as [number, number]);
const PAIR_EXTRINSIC: readonly [number, number] = Object.freeze([2, 0] as [number, number]);

/**
 * The two rings that collapsed at gimbal lock, or null when not locked
 * (locked means {@link degreesOfFreedom} is 2 with the same tolerance).
 *
 * Returns `[outer, inner]` as indices into `angles` and `seq` (the angle slot
 * driving that ring, see {@link gimbalAxes}): `[0, 2]` for intrinsic
 * sequences, `[2, 0]` for extrinsic ones (e.g. 'XYZ' → X and Z rings,
 * 'xyz' → z ring outer, x ring inner). The result is a shared frozen tuple.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function lockedAxisPair(
  angles: ArrayLike<number>,
  seq: EulerSequence,
  tolerance = EPS_INPUT,
): readonly [number, number] | null {
  if (degreesOfFreedom(angles, seq, tolerance) === 3) return null;
  return info(seq).intrinsic ? PAIR_INTRINSIC : PAIR_EXTRINSIC;
}

/**
 * The gimbal-lock redundancy made explicit: returns the angles with the first
 * one changed by +delta and the third by −σ·delta (radians), which at lock
 * gives the same orientation.
 *
 * σ = ε·sign(sin(angles[1])) with ε the parity of the intrinsic form
 * (see {@link SequenceInfo.intrinsicParity}: the written parity for intrinsic
 * sequences, its opposite for extrinsic ones); sin = 0 counts as +.
 * Derivation: at sin β = s = ±1, R_i(α)R_j(β)R_k(γ) depends only on α + σγ,
 * σ = ε·s (see mat3ToEuler), and shifting α by δ, γ by −σδ keeps it. For an
 * extrinsic sequence the first slot is the intrinsic γ; α + σγ fixed is the same
 * as γ + σα fixed, so the rule reads identically on the written slots.
 * E.g. 'XYZ' at +π/2: (a + δ, b, c − δ); 'xyz' at +π/2: (a + δ, b, c + δ).
 *
 * Away from lock this changes the orientation (there is no redundancy to use).
 * Angles are not wrapped. out may alias angles. Returns out.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function lockCompensation(
  out: EulerAngles,
  angles: ArrayLike<number>,
  seq: EulerSequence,
  delta: number,
): EulerAngles {
  const { intrinsicParity } = info(seq);
  const s = Math.sin(angles[1]) < 0 ? -1 : 1;
  const sigma = intrinsicParity * s;
  const a0 = angles[0];
  const a1 = angles[1];
  const a2 = angles[2];
  out[0] = a0 + delta;
  out[1] = a1;
  out[2] = a2 - sigma * delta;
  return out;
}

// ---------------------------------------------------------------------------
// Interpolation (the naive way, for the lesson to criticise).

/**
 * Componentwise linear interpolation of two angle triples (radians):
 * out = a0 + t·(a1 − a0), t in [0, 1] (other t extrapolate).
 *
 * This is the naive Euler interpolation the lesson criticises: it does not
 * take the shorter way round (from 170° to −170° it turns 340° the long way;
 * no wrapping is done), its path depends on the sequence, and it neither has
 * constant angular speed nor follows the great arc that slerp gives.
 * out may alias a0 or a1. Returns out.
 */
export function interpolateEuler(
  out: EulerAngles,
  a0: ArrayLike<number>,
  a1: ArrayLike<number>,
  t: number,
): EulerAngles {
  const x0 = a0[0], y0 = a0[1], z0 = a0[2];
  const x1 = a1[0], y1 = a1[1], z1 = a1[2];
  out[0] = x0 + t * (x1 - x0);
  out[1] = y0 + t * (y1 - y0);
  out[2] = z0 + t * (z1 - z0);
  return out;
}

/**
 * The point p rotated by the orientation of {@link interpolateEuler}(a0, a1, t)
 * in sequence `seq`: R(t)·p. Sampling t over [0, 1] traces the (twisting)
 * path a marker on a sphere follows under naive Euler interpolation.
 * outVec3 may alias p. Returns outVec3.
 *
 * @throws RangeError for an unsupported sequence.
 */
export function eulerPathPoint(
  outVec3: Vec3,
  a0: ArrayLike<number>,
  a1: ArrayLike<number>,
  seq: EulerSequence,
  t: number,
  p: ArrayLike<number>,
): Vec3 {
  interpolateEuler(S_ANG, a0, a1, t);
  const R = eulerToMat3(S_M3, S_ANG, seq);
  const px = p[0], py = p[1], pz = p[2];
  outVec3[0] = R[0] * px + R[3] * py + R[6] * pz;
  outVec3[1] = R[1] * px + R[4] * py + R[7] * pz;
  outVec3[2] = R[2] * px + R[5] * py + R[8] * pz;
  return outVec3;
}
