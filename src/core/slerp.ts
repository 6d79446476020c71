/**
 * Interpolating rotations: linear (lerp), normalized linear (nlerp) and
 * spherical linear (slerp) interpolation of quaternions, plus the quantities
 * the lesson plots (angle turned, angular speed, norm of the interpolant) and
 * the coordinates for the 2D figure of the great arc against the chord.
 *
 * Quaternions are `[x, y, z, w]`; see ./quaternion for conventions. All
 * functions write into `out` (first) and return it; inputs may alias out;
 * nothing allocates.
 *
 * Two angles must not be confused. The 4D angle between unit quaternions a
 * and b is ω = arccos(a·b). The rotation angle between the orientations they
 * represent is 2ω (after taking the shorter arc, ω ≤ π/2, so 2ω ≤ π). The
 * slides write ω = θ/2 with θ "the angle between the two directions": θ is
 * the rotation angle between the two orientations, not an angle between
 * direction vectors in 3D.
 */

import { angleBetween, type Quat } from './quaternion';
import { EPS64, SAFE_SQ_MAX, SAFE_SQ_MIN } from './tolerance';

/** The three interpolation schemes the lesson compares. */
export type InterpolationMethod = 'lerp' | 'nlerp' | 'slerp';

/**
 * slerp falls back to nlerp when a·b > 1 − SLERP_NLERP_THRESHOLD, i.e. when
 * ω < ≈ 1.41e-3 rad: a safety margin before the rounded a·b reaches 1 and the
 * weights become 0/0 (above it the textbook weights are still accurate, since
 * they tend to 1 − t and t and an error in ω barely moves them). There
 * nlerp's point is off slerp's by at most ≈ 4.5e-11 rad along the arc
 * (max over t of |atan2(t sin ω, 1 − t + t cos ω) − tω|).
 */
export const SLERP_NLERP_THRESHOLD = 1e-6;

/**
 * Below this length, the component of b orthogonal to a (unit inputs) is
 * treated as zero: a and b are (anti)parallel and the plane through them is
 * not unique, so a documented perpendicular a·k (see {@link slerp}) is used.
 */
export const PARALLEL_EPSILON = EPS64;

// Scratch for angleTurned (never escapes; no allocation per call).
const scratch = new Float64Array(4);

/**
 * Raw linear interpolation (1 − t)·a + t·b of the components: the chord
 * between a and b in 4D, NOT normalized (its norm shrinks in the middle).
 * t in [0, 1] (other values extrapolate). Exact at t = 0 and t = 1 for finite
 * inputs. out may alias a or b. Returns out.
 */
export function lerp(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>, t: number): Quat {
  const u = 1 - t;
  out[0] = u * a[0] + t * b[0];
  out[1] = u * a[1] + t * b[1];
  out[2] = u * a[2] + t * b[2];
  out[3] = u * a[3] + t * b[3];
  return out;
}

/** Writes the normalized chord (1 − t) a + t σ b; shared by nlerp and slerp. */
function nlerpSigned(
  out: Quat,
  ax: number,
  ay: number,
  az: number,
  aw: number,
  bx: number,
  by: number,
  bz: number,
  bw: number,
  t: number,
): Quat {
  const u = 1 - t;
  let x = u * ax + t * bx;
  let y = u * ay + t * by;
  let z = u * az + t * bz;
  let w = u * aw + t * bw;
  let n2 = x * x + y * y + z * z + w * w;
  if (!(n2 > SAFE_SQ_MIN && n2 < SAFE_SQ_MAX)) {
    // Numerical branch: a tiny, zero or huge chord (or NaN).
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
    if (m === 0) {
      // The chord passes through the origin (b = −a, t = ½): the direction is
      // undefined, but a and −a are the same orientation; return a.
      out[0] = ax;
      out[1] = ay;
      out[2] = az;
      out[3] = aw;
      return out;
    }
    if (!(m < Infinity)) {
      throw new RangeError('nlerp: the inputs have NaN or infinite components');
    }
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

/**
 * Normalized linear interpolation: the chord (1 − t) a + t b projected back
 * onto the unit sphere. Same path as slerp but not at constant speed (faster
 * in the middle). a, b unit quaternions; t in [0, 1].
 *
 * With shortestPath (default) b is replaced by −b when a·b < 0, so the
 * rotation takes the shorter way. Exact at t = 0 (returns a) and t = 1
 * (returns b, or −b when flipped). If the chord passes through the origin
 * (b = −a exactly, t = ½, shortestPath false) the direction is undefined and
 * a is returned (a and −a are the same orientation). out may alias a or b.
 * Returns out.
 *
 * @throws RangeError when an input has NaN or infinite components.
 */
export function nlerp(
  out: Quat,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortestPath = true,
): Quat {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  if (shortestPath && ax * bx + ay * by + az * bz + aw * bw < 0) {
    // Shorter arc: −b is the same orientation as b.
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  if (t === 0) {
    // Exact endpoint.
    out[0] = ax;
    out[1] = ay;
    out[2] = az;
    out[3] = aw;
    return out;
  }
  if (t === 1) {
    // Exact endpoint.
    out[0] = bx;
    out[1] = by;
    out[2] = bz;
    out[3] = bw;
    return out;
  }
  return nlerpSigned(out, ax, ay, az, aw, bx, by, bz, bw, t);
}

/**
 * Spherical linear interpolation along the great arc from a to b on the unit
 * sphere in 4D, at constant angular speed:
 *   slerp(a, b; t) = sin((1 − t) ω)/sin ω · a + sin(t ω)/sin ω · b,
 * with ω = arccos(a·b) the angle between the quaternions in 4D — half the
 * rotation angle between the orientations (the slides' ω = θ/2, θ being the
 * rotation angle between the two orientations). The orientation turns by 2ωt.
 *
 * a, b unit quaternions; t in [0, 1] (other values extrapolate along the
 * great circle). The result is unit to round-off.
 *
 * Numerical branches:
 * - shortestPath (default) and a·b < 0: b is replaced by −b (same
 *   orientation), so ω ≤ π/2 and the rotation takes the shorter way.
 * - a·b is clamped to [−1, 1] against round-off before arccos.
 * - t = 0 returns a exactly, t = 1 returns b (or −b when flipped) exactly.
 * - a·b > 1 − {@link SLERP_NLERP_THRESHOLD} (ω < ≈ 1.41e-3, sin ω tiny):
 *   nlerp, which agrees with slerp there to < 5e-11.
 * - a·b < −1 + {@link SLERP_NLERP_THRESHOLD} (only without shortestPath;
 *   nearly antipodal, ω ≈ π): the formula q(t) = cos(tω) a + sin(tω) e1 is
 *   used, e1 the unit component of b orthogonal to a and ω = atan2(|…|, a·b).
 *   When that component is shorter than {@link PARALLEL_EPSILON} (a = −b:
 *   every great arc through a and −a has length π, the arc is not unique)
 *   e1 = a·k = (a_y, −a_x, a_w, −a_z) and ω = π: the path is a followed by a
 *   full turn about a's local z axis, q(t) = a·(cos πt, sin πt · ẑ). Never NaN.
 *
 * out may alias a or b. Returns out.
 */
export function slerp(
  out: Quat,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortestPath = true,
): Quat {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  let d = ax * bx + ay * by + az * bz + aw * bw;
  if (shortestPath && d < 0) {
    // Shorter arc: −b is the same orientation as b.
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
    d = -d;
  }
  if (t === 0) {
    // Exact endpoint.
    out[0] = ax;
    out[1] = ay;
    out[2] = az;
    out[3] = aw;
    return out;
  }
  if (t === 1) {
    // Exact endpoint.
    out[0] = bx;
    out[1] = by;
    out[2] = bz;
    out[3] = bw;
    return out;
  }
  // Clamp against round-off (|a·b| may exceed 1 by an ulp).
  if (d > 1) d = 1;
  else if (d < -1) d = -1;
  if (d > 1 - SLERP_NLERP_THRESHOLD) {
    // Nearly parallel: keep clear of sin ω = 0 (0/0); nlerp is within 5e-11 rad here.
    return nlerpSigned(out, ax, ay, az, aw, bx, by, bz, bw, t);
  }
  if (d < SLERP_NLERP_THRESHOLD - 1) {
    // Nearly or exactly antipodal (no shortest-path flip): sin ω ≈ 0 again.
    return slerpAntipodal(out, ax, ay, az, aw, bx, by, bz, bw, d, t);
  }
  // The slides' formula.
  const omega = Math.acos(d);
  // sin ω = √(1 − d²) written as √((1 − d)(1 + d)): 1 − d is exact
  // (Sterbenz), so this keeps full precision near d = 1 and saves a sin().
  const sinOmega = Math.sqrt((1 - d) * (1 + d));
  const k0 = Math.sin((1 - t) * omega) / sinOmega;
  const k1 = Math.sin(t * omega) / sinOmega;
  out[0] = k0 * ax + k1 * bx;
  out[1] = k0 * ay + k1 * by;
  out[2] = k0 * az + k1 * bz;
  out[3] = k0 * aw + k1 * bw;
  return out;
}

/** slerp for a·b ≈ −1: cos(tω) a + sin(tω) e1 with a documented e1 when a = −b. */
function slerpAntipodal(
  out: Quat,
  ax: number,
  ay: number,
  az: number,
  aw: number,
  bx: number,
  by: number,
  bz: number,
  bw: number,
  d: number,
  t: number,
): Quat {
  // Component of b orthogonal to a.
  let ex = bx - d * ax;
  let ey = by - d * ay;
  let ez = bz - d * az;
  let ew = bw - d * aw;
  const rn = Math.sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  let omega: number;
  if (rn > PARALLEL_EPSILON) {
    ex /= rn;
    ey /= rn;
    ez /= rn;
    ew /= rn;
    omega = Math.atan2(rn, d);
  } else {
    // a = −b: the arc is not unique. Take e1 = a·k (a times the pure unit
    // quaternion k = (0, 0, 1, 0)), orthogonal to a, and ω = π.
    ex = ay;
    ey = -ax;
    ez = aw;
    ew = -az;
    omega = Math.PI;
  }
  const c = Math.cos(t * omega);
  const s = Math.sin(t * omega);
  out[0] = c * ax + s * ex;
  out[1] = c * ay + s * ey;
  out[2] = c * az + s * ez;
  out[3] = c * aw + s * ew;
  return out;
}

/**
 * The ω slerp uses: the 4D angle arccos(a·b) (dot clamped to [−1, 1]) between
 * unit quaternions a and b, after the shortest-path flip when shortestPath
 * (default): then ω ∈ [0, π/2], else ω ∈ [0, π]. The rotation angle between
 * the orientations is 2ω (with shortestPath).
 */
export function slerpOmega(a: ArrayLike<number>, b: ArrayLike<number>, shortestPath = true): number {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (shortestPath && d < 0) d = -d;
  if (d > 1) d = 1;
  else if (d < -1) d = -1;
  return Math.acos(d);
}

/**
 * Interpolates with the named method: 'lerp' (raw chord, not unit), 'nlerp'
 * or 'slerp'. With shortestPath (default) all three use −b when a·b < 0
 * (so the three curves share endpoints in the plots; plain {@link lerp} never
 * flips). Returns out.
 */
export function interpolate(
  out: Quat,
  method: InterpolationMethod,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortestPath = true,
): Quat {
  switch (method) {
    case 'slerp':
      return slerp(out, a, b, t, shortestPath);
    case 'nlerp':
      return nlerp(out, a, b, t, shortestPath);
    case 'lerp': {
      const sigma = shortestPath && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
      const u = 1 - t;
      const v = sigma * t;
      out[0] = u * a[0] + v * b[0];
      out[1] = u * a[1] + v * b[1];
      out[2] = u * a[2] + v * b[2];
      out[3] = u * a[3] + v * b[3];
      return out;
    }
    default:
      throw new RangeError(`interpolate: unknown method ${String(method)}`);
  }
}

/**
 * Rotation angle (radians, in [0, π]) between orientation a and the
 * normalized interpolant at t (lerp's chord normalized is nlerp's result).
 * For slerp with shortestPath this is 2ωt, linear in t. Without shortestPath
 * and a·b < 0 the path turns past π, where this angle (a distance between
 * orientations) folds back: 2π − (angle turned). a, b unit quaternions.
 */
export function angleTurned(
  method: InterpolationMethod,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortestPath = true,
): number {
  if (method === 'slerp') slerp(scratch, a, b, t, shortestPath);
  else nlerp(scratch, a, b, t, shortestPath); // lerp and nlerp point the same way
  return angleBetween(a, scratch);
}

/**
 * Angular speed d(angle)/dt (radians per unit t) of the orientation along the
 * interpolation at t, computed analytically for unit a, b (the derivative of
 * the unfolded angle 2φ(t), φ the 4D angle from a to the interpolant):
 * - slerp: 2ω, constant;
 * - nlerp and lerp (same directions): 2 sin ω / |(1 − t) a + t b|², lowest
 *   (2 sin ω) at the ends and highest (4 tan(ω/2) > 2ω) at t = ½.
 * ω as in {@link slerpOmega} (after the shortest-path flip). When sin ω = 0
 * (a = ±b) nlerp/lerp do not turn and 0 is returned.
 */
export function angularSpeed(
  method: InterpolationMethod,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortestPath = true,
): number {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (shortestPath && d < 0) d = -d;
  if (d > 1) d = 1;
  else if (d < -1) d = -1;
  if (method === 'slerp') return 2 * Math.acos(d);
  const sinOmega = Math.sqrt((1 - d) * (1 + d));
  if (sinOmega === 0) return 0; // a = ±b: the orientation does not change
  // |(1 − t) a + t b|² for unit a, b.
  const u = 1 - t;
  const c2 = u * u + 2 * u * t * d + t * t;
  return (2 * sinOmega) / c2;
}

/**
 * Coordinates (c0, c1) = (q·e0, q·e1) of q in the orthonormal basis of the
 * plane through the origin spanned by a and b, for the 2D figure of the great
 * arc (slerp) against the chord (lerp): e0 = a/|a|, e1 = the normalized
 * component of b orthogonal to e0. slerp's points lie on the unit circle
 * c0² + c1² = 1; q = b maps to (cos ω, sin ω).
 *
 * Degenerate case a ∥ b (a = ±b, the orthogonal component shorter than
 * {@link PARALLEL_EPSILON}·|b|): any perpendicular would do; e1 = e0·k =
 * (e0_y, −e0_x, e0_w, −e0_z), the same one slerp uses for a = −b, so that
 * arc lies in this plane. q outside the plane is projected onto it.
 * Returns out2.
 */
export function arcPlaneCoords(
  out2: Float64Array | number[],
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  q: ArrayLike<number>,
): Float64Array | number[] {
  let ax = a[0];
  let ay = a[1];
  let az = a[2];
  let aw = a[3];
  const an = Math.sqrt(ax * ax + ay * ay + az * az + aw * aw);
  ax /= an;
  ay /= an;
  az /= an;
  aw /= an;
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  const d = ax * bx + ay * by + az * bz + aw * bw;
  let ex = bx - d * ax;
  let ey = by - d * ay;
  let ez = bz - d * az;
  let ew = bw - d * aw;
  const rn = Math.sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  const bn = Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
  if (rn > PARALLEL_EPSILON * bn) {
    ex /= rn;
    ey /= rn;
    ez /= rn;
    ew /= rn;
  } else {
    // a ∥ b: the plane is not unique; use e0·k.
    ex = ay;
    ey = -ax;
    ez = aw;
    ew = -az;
  }
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  out2[0] = qx * ax + qy * ay + qz * az + qw * aw;
  out2[1] = qx * ex + qy * ey + qz * ez + qw * ew;
  return out2;
}

/**
 * The numerical branches of {@link slerp} (for 0 < t < 1; at t = 0 and t = 1
 * it returns the end points exactly, whatever the branch):
 * - 'great-arc': the slides' formula with sin ω in the denominator;
 * - 'nlerp-fallback': a·b > 1 − {@link SLERP_NLERP_THRESHOLD} after the
 *   shortest-path flip (ω < ≈ 1.41e-3 rad, a rotation under ≈ 0.16°): nlerp;
 * - 'near-antipodal': a·b < −1 + {@link SLERP_NLERP_THRESHOLD} (only without
 *   shortestPath): cos(tω) a + sin(tω) e1, e1 the unit component of b
 *   orthogonal to a;
 * - 'antipodal': as 'near-antipodal' but a = −b within
 *   {@link PARALLEL_EPSILON}: the arc is not unique and slerp uses the
 *   documented e1 = a·k (a full turn about a's local z axis).
 */
export type SlerpBranch = 'great-arc' | 'nlerp-fallback' | 'near-antipodal' | 'antipodal';

/**
 * Which branch {@link slerp}(out, a, b, t, shortestPath) takes for unit a, b
 * and 0 < t < 1 (see {@link SlerpBranch}), decided by the same tests on the
 * same numbers as slerp: the 4D dot a·b, negated when shortestPath and
 * a·b < 0, clamped to [−1, 1]; for the antipodal case, the length of the
 * component of b orthogonal to a. For the lesson's readout. Allocates nothing.
 */
export function slerpBranch(a: ArrayLike<number>, b: ArrayLike<number>, shortestPath = true): SlerpBranch {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let d = ax * b[0] + ay * b[1] + az * b[2] + aw * b[3];
  // Shorter arc: slerp uses −b, whose dot with a is −d (and never antipodal).
  if (shortestPath && d < 0) d = -d;
  if (d > 1) d = 1;
  else if (d < -1) d = -1;
  if (d > 1 - SLERP_NLERP_THRESHOLD) return 'nlerp-fallback';
  if (d >= SLERP_NLERP_THRESHOLD - 1) return 'great-arc';
  // Nearly antipodal (only reachable without the flip, so b is used as given).
  const ex = b[0] - d * ax;
  const ey = b[1] - d * ay;
  const ez = b[2] - d * az;
  const ew = b[3] - d * aw;
  return Math.sqrt(ex * ex + ey * ey + ez * ez + ew * ew) > PARALLEL_EPSILON ? 'near-antipodal' : 'antipodal';
}
