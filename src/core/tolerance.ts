/**
 * Tolerances shared by the core modules and the tests: one place, never
 * scattered literals. All are dimensionless unless stated.
 *
 * Thresholds that belong to one algorithm and are justified next to it
 * (e.g. `GIMBAL_LOCK_EPS` in euler.ts, `SLERP_NLERP_THRESHOLD` in slerp.ts)
 * stay in their module; what several modules mean in the same way lives here.
 */

/**
 * Float64 round-off after a handful of operations on values of order 1: the
 * default of equality checks (`vec3.equals`, `mat4.equals`,
 * `quaternion.equalsRotation`) and of "is this length zero" decisions on
 * unit-scale data.
 */
export const EPS64 = 1e-9;

/**
 * Float32 round-off on values of order 1 (data that went through the GPU or a
 * Float32Array), or Float64 after long iterative chains.
 */
export const EPS32 = 1e-5;

/**
 * Tolerance on inputs that may come from Float32 storage, user interfaces or
 * earlier computations (a rotation matrix that is orthogonal "enough", an
 * angle "at" gimbal lock). Looser than {@link EPS64}, tighter than a visible
 * difference.
 */
export const EPS_INPUT = 1e-6;

/**
 * Squared norms strictly inside (SAFE_SQ_MIN, SAFE_SQ_MAX) are far from Float64
 * overflow (≈ 1.8e308) and from its denormals (below ≈ 2.2e-308), so their
 * square root and reciprocal are accurate. Outside (or for 0, NaN, ∞),
 * functions take a rescaled slow path: divide by the largest |component|
 * before squaring.
 */
export const SAFE_SQ_MIN = 1e-280;
/** Upper end of the safe range of squared norms; see {@link SAFE_SQ_MIN}. */
export const SAFE_SQ_MAX = 1e280;
