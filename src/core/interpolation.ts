/**
 * Interpolation: keyframes, Bézier curves and arc length.
 *
 * The lesson's formulas, one function each:
 *
 * - linear keyframes: v = v0 (1 − s) + v1 s, with s = (t − t0) / (t1 − t0)
 *   ({@link lerp}, {@link keyframeIndex}, {@link sampleLinear});
 * - Bézier curves: Bⁿ(t) = Σ Bᵢⁿ(t) vᵢ, e.g. B²(t) = (1−t)² v0 + 2t(1−t) v1 + t² v2,
 *   evaluated by repeated linear interpolation (de Casteljau)
 *   ({@link bezier}, {@link bernstein}, {@link deCasteljauLevels}, {@link bezierDerivative});
 * - arc length: s(t) = ∫₀ᵗ |B'(u)| du, tabulated by chord lengths and inverted
 *   to move at constant speed ({@link arcLengthTable}, {@link tAtArcLength}).
 *
 * The arm of "choosing the animation variable" is figure-only math and lives in
 * lessons/interpolation/model.ts; piecewise curves are in curves.ts.
 *
 * Conventions (gl-matrix style): points and values are flat arrays with
 * `stride` numbers per key or control point (stride 2 for 2D points, 3 for 3D,
 * 1 for a scalar channel). Functions that produce a vector write it into `out`
 * (first parameter) and return `out`; inputs are never modified. Float64
 * throughout. No per-call allocation except where a JSDoc says so.
 */

/** A writable numeric array for results: Float64Array (preferred) or a plain array. */
export type OutArray = Float64Array | number[];

/** A cumulative arc-length table: `t[k]` parameters and `s[k]` lengths from B(0) to B(t[k]). */
export interface ArcLengthTable {
  /** Curve parameters, increasing from t[0] = 0 to t[last] = 1. */
  t: Float64Array;
  /** Cumulative chord length in the curve's units, s[0] = 0, non-decreasing. */
  s: Float64Array;
}

// ---------------------------------------------------------------------------
// Module scratch. JavaScript runs one call at a time and none of these
// functions calls back into user code, so sharing these buffers is safe. They
// grow (rarely, only when a larger curve shows up) and are then reused, so
// steady-state calls allocate nothing.

let scratch = new Float64Array(64);
let pointA = new Float64Array(4);
let pointB = new Float64Array(4);

function scratchOf(size: number): Float64Array {
  // Growth branch: double so a slowly growing degree does not reallocate each call.
  if (scratch.length < size) scratch = new Float64Array(Math.max(size, 2 * scratch.length));
  return scratch;
}

function pointBuffers(stride: number): void {
  // Growth branch for the two point buffers used by arc-length sampling and speedAt.
  if (pointA.length < stride) {
    pointA = new Float64Array(stride);
    pointB = new Float64Array(stride);
  }
}

/** Number of control points in a flat array; throws when there is none. */
function pointCount(points: ArrayLike<number>, stride: number): number {
  const count = Math.floor(points.length / stride);
  // Guard: stride must be a positive integer and there must be at least one point.
  if (!(count >= 1 && stride >= 1 && stride % 1 === 0)) throwNoPoint(points, stride);
  return count;
}

// Kept out of pointCount so the hot check stays small enough to inline.
function throwNoPoint(points: ArrayLike<number>, stride: number): never {
  throw new RangeError(`need at least one point of stride ${stride} (got ${points.length} numbers)`);
}

// ---------------------------------------------------------------------------
// Linear interpolation and keyframes

/**
 * Linear interpolation v = a (1 − s) + b s.
 *
 * Written in the two-product form of the formula, so it is exact at both ends:
 * lerp(a, b, 0) === a and lerp(a, b, 1) === b for finite a, b. (The shorter
 * a + (b − a) s is exact at s = 0 only.) Between the ends the result is within
 * rounding (a few ulps) of the exact value, but it is not guaranteed to be
 * monotone in s or to stay inside [min(a,b), max(a,b)] to the last ulp.
 * s outside [0, 1] extrapolates along the same line.
 *
 * @param a value at s = 0
 * @param b value at s = 1
 * @param s interpolation parameter, usually in [0, 1] (unitless)
 * @returns the interpolated value, in the units of a and b
 */
export function lerp(a: number, b: number, s: number): number {
  return (1 - s) * a + s * b;
}

/**
 * Checks key times for use with {@link keyframeIndex} and {@link sampleLinear}.
 * Those functions do not check per call (they run every frame); call this once
 * when the keys are created or edited.
 *
 * Valid: at least one time, every time finite, never decreasing (equal
 * neighbours are allowed and mean a jump, see {@link keyframeIndex}).
 * O(n).
 *
 * @param times key times in seconds (or any time unit)
 * @returns null when valid, otherwise a message naming the first problem
 */
export function validateKeyTimes(times: ArrayLike<number>): string | null {
  if (times.length === 0) return 'no key times: at least one key is required';
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i])) return `key time ${i} is not finite (${times[i]})`;
    if (i > 0 && times[i] < times[i - 1]) {
      return `key times decrease at index ${i}: ${times[i]} < ${times[i - 1]}`;
    }
  }
  return null;
}

/**
 * The segment of the key times that contains t: the index i with
 * times[i] ≤ t < times[i+1], found by binary search in O(log n).
 *
 * - Clamped outside the range: t < times[0] gives 0; t ≥ times[n−1] gives
 *   n − 2 (the last segment), for n ≥ 2. With n ≤ 1 the result is 0.
 * - Coincident key times (times[i] === times[i+1]) make a jump: for t equal
 *   to that time the result is the LAST key at that time, so just before t the
 *   old segment is used and at t the new one.
 * - NaN t gives 0.
 *
 * Assumes times never decrease (see {@link validateKeyTimes}; not checked here).
 *
 * @param times key times, non-decreasing
 * @param t query time, same unit as times
 * @returns segment index in [0, max(0, n − 2)]
 */
export function keyframeIndex(times: ArrayLike<number>, t: number): number {
  const n = times.length;
  // One key (or none): there is only "segment" 0.
  if (n < 2) return 0;
  // Clamp before the first key.
  if (t < times[0]) return 0;
  // Clamp at or after the last key: the last segment.
  if (t >= times[n - 1]) return n - 2;
  // Invariant: times[lo] <= t < times[hi]. Moving lo whenever times[mid] <= t
  // lands on the last of several equal key times.
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Piecewise linear keyframe interpolation: v = v_i (1 − s) + v_{i+1} s with
 * s = (t − t_i) / (t_{i+1} − t_i), for the segment i around t
 * ({@link keyframeIndex}).
 *
 * - Outside the key range the first / last value is held.
 * - At a key time the key's value is returned exactly; at coincident key times
 *   the later key's value (a jump).
 * - A zero-length segment never divides by zero: it gives the later key's value.
 * - One key: that key's value at every t.
 * - NaN t gives NaN components.
 *
 * Aliasing: out must not alias times. out === values is computed correctly
 * (each component reads its two key values before writing), but it overwrites
 * key 0, so it is rarely what you want.
 *
 * O(log n + stride), no allocation.
 *
 * @param out receives stride numbers
 * @param times n key times, non-decreasing (see {@link validateKeyTimes})
 * @param values n · stride numbers, key i at [i·stride, (i+1)·stride)
 * @param stride numbers per key, ≥ 1
 * @param t query time, same unit as times
 * @returns out
 * @throws RangeError when there are no keys
 */
export function sampleLinear<T extends OutArray>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  stride: number,
  t: number,
): T {
  const n = times.length;
  if (n === 0) throw new RangeError('sampleLinear needs at least one key');
  let from: number;
  if (n === 1 || t < times[0]) {
    // One key, or before the first key: hold the first value.
    from = 0;
  } else if (t >= times[n - 1]) {
    // At or after the last key: hold the last value.
    from = (n - 1) * stride;
  } else {
    const i = keyframeIndex(times, t);
    const t0 = times[i];
    const dt = times[i + 1] - t0;
    // Zero-length (or, with invalid keys, negative) segment: take the later
    // key instead of dividing by zero. With valid keys the search above never
    // returns such a segment inside the range; this is the safety net.
    const s = dt > 0 ? (t - t0) / dt : 1;
    const a = i * stride;
    const b = a + stride;
    for (let k = 0; k < stride; k++) out[k] = lerp(values[a + k], values[b + k], s);
    return out;
  }
  for (let k = 0; k < stride; k++) out[k] = values[from + k];
  return out;
}

// ---------------------------------------------------------------------------
// Bézier curves

/**
 * The Bernstein basis polynomial Bᵢⁿ(t) = C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ, the weight
 * of control point i in a degree-n Bézier curve (e.g. for n = 2 the weights
 * (1−t)², 2t(1−t), t²). For display and tests; {@link bezier} does not use it.
 *
 * Returns 0 for i < 0 or i > n. Uses 0⁰ = 1, so B₀ⁿ(0) = Bₙⁿ(1) = 1.
 * O(n).
 *
 * @param n degree, a non-negative integer
 * @param i index, an integer
 * @param t curve parameter, usually in [0, 1]
 * @returns the weight (unitless)
 */
export function bernstein(n: number, i: number, t: number): number {
  // Outside 0..n the basis function is identically zero.
  if (i < 0 || i > n) return 0;
  // Binomial coefficient C(n, i) by the multiplicative formula, using the
  // smaller of i and n − i; each partial product is itself an integer.
  const k = Math.min(i, n - i);
  let c = 1;
  for (let j = 1; j <= k; j++) c = (c * (n - k + j)) / j;
  return c * Math.pow(t, i) * Math.pow(1 - t, n - i);
}

/**
 * A point on a Bézier curve of any degree, B(t) = Σ Bᵢⁿ(t) Pᵢ, evaluated by
 * de Casteljau's algorithm: replace the n + 1 points by the n points
 * lerp(Pᵢ, Pᵢ₊₁, t), and repeat until one point remains. Degree
 * n = floor(points.length / stride) − 1 (numbers after the last whole point are
 * ignored); degree 0 gives the single point, degree 1 the line segment.
 *
 * t in [0, 1] traces the curve from P₀ to Pₙ (B(0) = P₀ and B(1) = Pₙ exactly).
 * t outside [0, 1] extrapolates the same polynomial (allowed, but it leaves the
 * convex hull and loses de Casteljau's numerical robustness).
 *
 * Aliasing: out === points is supported (e.g. `bezier(pts, pts, 3, t)` writes
 * the result over P₀): every number an output component depends on is read
 * before that component is written. Other overlaps (out a view into the
 * middle of points) are not.
 * O(n² · stride); degrees 0–3 use no buffer at all, higher degrees a module
 * scratch buffer, so nothing is allocated once it has grown to the largest curve.
 *
 * @param out receives stride numbers
 * @param points (n + 1) · stride numbers, control point i at [i·stride, (i+1)·stride)
 * @param stride numbers per point, ≥ 1 (2 for 2D, 3 for 3D)
 * @param t curve parameter, usually in [0, 1]
 * @returns out
 * @throws RangeError when points holds no whole point or stride is not a positive integer
 */
export function bezier<T extends OutArray>(out: T, points: ArrayLike<number>, stride: number, t: number): T {
  // Cubics get kernels of their own per array kind (Float64Array, plain
  // arrays): one kernel shared by every kind, stride and degree sees so many
  // array shapes that its element loads turn megamorphic, about 10× slower
  // (bench/interpolation.bench.ts, "shared call sites"). Same lerps in the same
  // order, so every path gives the same bits. The checks are pointCount's.
  if (stride >= 1 && stride % 1 === 0) {
    if (points instanceof Float64Array && out instanceof Float64Array) {
      // A 3D cubic, the common case, unrolled: no loop over components (parity with three.js's getPoint).
      if (stride === 3 && points.length === 12) return bezierCubic3(out, points, t) as T;
      if (Math.floor(points.length / stride) === 4) return deCasteljau3F64(out, points, stride, t) as T;
    } else if (Array.isArray(points) && Array.isArray(out)) {
      if (stride === 3 && points.length === 12) return deCasteljau3xyzArray(out, points, t) as T;
      if (Math.floor(points.length / stride) === 4) return deCasteljau3Array(out, points, stride, t) as T;
    }
  }
  return deCasteljau(out, points, pointCount(points, stride), stride, t);
}

/**
 * de Casteljau on `count` points: writes the curve point into out. Degrees
 * 0 to 3 (the common ones) run level by level in local variables, one
 * component at a time; higher degrees reduce a copy in the module scratch.
 * All paths compute the same lerps in the same order, so they agree bit for
 * bit (and with {@link deCasteljauLevelsInto}). The dispatch is split into
 * small functions so the JIT can inline the common cases.
 *
 * Aliasing: component k reads only points[i·stride + k] before writing
 * out[k], so out may alias points.
 */
function deCasteljau<T extends OutArray>(
  out: T,
  points: ArrayLike<number>,
  count: number,
  stride: number,
  t: number,
): T {
  if (count === 4) return deCasteljau3(out, points, stride, t);
  if (count === 3) return deCasteljau2(out, points, stride, t);
  if (count === 2) return deCasteljau1(out, points, stride, t);
  if (count === 1) {
    // Degree 0: the single point.
    for (let k = 0; k < stride; k++) out[k] = points[k];
    return out;
  }
  return deCasteljauN(out, points, count, stride, t);
}

/** Degree 1: one lerp, the line segment from v0 to v1. */
function deCasteljau1<T extends OutArray>(out: T, points: ArrayLike<number>, stride: number, t: number): T {
  const u = 1 - t;
  for (let k = 0; k < stride; k++) out[k] = u * points[k] + t * points[stride + k];
  return out;
}

/** Degree 2: B²(t) = lerp(lerp(v0, v1, t), lerp(v1, v2, t), t). */
function deCasteljau2<T extends OutArray>(out: T, points: ArrayLike<number>, stride: number, t: number): T {
  const u = 1 - t;
  for (let k = 0; k < stride; k++) {
    const v0 = points[k];
    const v1 = points[stride + k];
    const v2 = points[2 * stride + k];
    const a = u * v0 + t * v1; // level 1
    const b = u * v1 + t * v2;
    out[k] = u * a + t * b; // level 2
  }
  return out;
}

/** Degree 3: levels of 3, 2 and 1 lerps. */
function deCasteljau3<T extends OutArray>(out: T, points: ArrayLike<number>, stride: number, t: number): T {
  const u = 1 - t;
  for (let k = 0; k < stride; k++) {
    const v0 = points[k];
    const v1 = points[stride + k];
    const v2 = points[2 * stride + k];
    const v3 = points[3 * stride + k];
    const a = u * v0 + t * v1; // level 1
    const b = u * v1 + t * v2;
    const c = u * v2 + t * v3;
    const ab = u * a + t * b; // level 2
    const bc = u * b + t * c;
    out[k] = u * ab + t * bc; // level 3
  }
  return out;
}

/** One component of a cubic: the lerps of {@link deCasteljau3}, in its order (the same bits). */
function cubicComponent(u: number, t: number, v0: number, v1: number, v2: number, v3: number): number {
  const a = u * v0 + t * v1; // level 1
  const b = u * v1 + t * v2;
  const c = u * v2 + t * v3;
  return u * (u * a + t * b) + t * (u * b + t * c); // levels 2 and 3
}

/**
 * A point on a cubic Bézier curve in 3D: what {@link bezier} computes for
 * four points of stride 3 in a Float64Array (the same bits), without its
 * dispatch over degrees, strides and array kinds, for hot loops that always
 * evaluate 3D cubics (as three.js's CubicBezierCurve3 does). No checks:
 * points must hold 12 numbers. out may alias points. Returns out.
 */
export function bezierCubic3(out: Float64Array, p: Float64Array, t: number): Float64Array {
  const u = 1 - t;
  const x = cubicComponent(u, t, p[0], p[3], p[6], p[9]);
  const y = cubicComponent(u, t, p[1], p[4], p[7], p[10]);
  const z = cubicComponent(u, t, p[2], p[5], p[8], p[11]);
  // All reads before the writes: out may alias the points.
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** {@link bezierCubic3} for plain arrays: a kernel per kind measured faster than one shared by both (a Node loop: 15–21 ns against 21–31 ns). */
function deCasteljau3xyzArray(out: number[], p: readonly number[], t: number): number[] {
  const u = 1 - t;
  const x = cubicComponent(u, t, p[0], p[3], p[6], p[9]);
  const y = cubicComponent(u, t, p[1], p[4], p[7], p[10]);
  const z = cubicComponent(u, t, p[2], p[5], p[8], p[11]);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** {@link deCasteljau3} for Float64Array only, so its loads stay monomorphic (see {@link bezier}). */
function deCasteljau3F64(out: Float64Array, points: Float64Array, stride: number, t: number): Float64Array {
  const u = 1 - t;
  for (let k = 0; k < stride; k++) {
    const v0 = points[k];
    const v1 = points[stride + k];
    const v2 = points[2 * stride + k];
    const v3 = points[3 * stride + k];
    const a = u * v0 + t * v1; // level 1
    const b = u * v1 + t * v2;
    const c = u * v2 + t * v3;
    const ab = u * a + t * b; // level 2
    const bc = u * b + t * c;
    out[k] = u * ab + t * bc; // level 3
  }
  return out;
}

/** {@link deCasteljau3} for plain arrays only, so its loads stay monomorphic (see {@link bezier}). */
function deCasteljau3Array(out: number[], points: readonly number[], stride: number, t: number): number[] {
  const u = 1 - t;
  for (let k = 0; k < stride; k++) {
    const v0 = points[k];
    const v1 = points[stride + k];
    const v2 = points[2 * stride + k];
    const v3 = points[3 * stride + k];
    const a = u * v0 + t * v1; // level 1
    const b = u * v1 + t * v2;
    const c = u * v2 + t * v3;
    const ab = u * a + t * b; // level 2
    const bc = u * b + t * c;
    out[k] = u * ab + t * bc; // level 3
  }
  return out;
}

/**
 * Any degree: reduce a copy in the scratch buffer. Each level overwrites
 * point i with lerp(Pᵢ, Pᵢ₊₁, t), reading Pᵢ₊₁ before the same level
 * overwrites it; after count − 1 levels point 0 is B(t).
 */
function deCasteljauN<T extends OutArray>(
  out: T,
  points: ArrayLike<number>,
  count: number,
  stride: number,
  t: number,
): T {
  const u = 1 - t;
  const size = count * stride;
  const p = scratchOf(size);
  // Copy unless the points already are the scratch (bezierDerivative's differences).
  if (p !== points) for (let j = 0; j < size; j++) p[j] = points[j];
  for (let level = count - 1; level > 0; level--) {
    const end = level * stride;
    for (let j = 0; j < end; j++) p[j] = u * p[j] + t * p[j + stride];
  }
  for (let k = 0; k < stride; k++) out[k] = p[k];
  return out;
}

/**
 * Number of values {@link deCasteljauLevelsInto} writes for a curve of
 * `degree`: stride · (n + 1)(n + 2) / 2 (levels of n + 1, n, …, 1 points).
 *
 * @param degree n ≥ 0
 * @param stride numbers per point
 */
export function deCasteljauLevelsLength(degree: number, stride: number): number {
  return (stride * (degree + 1) * (degree + 2)) / 2;
}

/**
 * Offset of level r in the flat output of {@link deCasteljauLevelsInto}:
 * stride · (r (n + 1) − r (r − 1) / 2). Level r holds n + 1 − r points.
 *
 * @param degree n ≥ 0
 * @param level r in [0, n]
 * @param stride numbers per point
 */
export function deCasteljauLevelOffset(degree: number, level: number, stride: number): number {
  return stride * (level * (degree + 1) - (level * (level - 1)) / 2);
}

/**
 * All levels of de Casteljau's construction at parameter t, written flat into
 * out, for drawing the construction: level 0 (the control points), level 1
 * (n points lerp(Pᵢ, Pᵢ₊₁, t)), …, level n (the single curve point B(t)).
 * Level r starts at {@link deCasteljauLevelOffset}(n, r, stride).
 *
 * Per-frame use: no allocation. out must not overlap points.
 * O(n² · stride).
 *
 * @param out at least {@link deCasteljauLevelsLength}(n, stride) numbers
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @param t curve parameter, usually in [0, 1]
 * @returns out
 * @throws RangeError when points holds no whole point or out is too short
 */
export function deCasteljauLevelsInto<T extends OutArray>(
  out: T,
  points: ArrayLike<number>,
  stride: number,
  t: number,
): T {
  const count = pointCount(points, stride);
  const degree = count - 1;
  const needed = deCasteljauLevelsLength(degree, stride);
  // Guard: a short Float64Array would silently drop the last levels.
  if (out.length < needed && !Array.isArray(out)) {
    throw new RangeError(`deCasteljauLevelsInto: out needs ${needed} numbers, has ${out.length}`);
  }
  const size = count * stride;
  for (let j = 0; j < size; j++) out[j] = points[j];
  const u = 1 - t;
  let prev = 0; // start of the previous level
  let cur = size; // start of the level being written
  for (let level = 1; level <= degree; level++) {
    const end = (count - level) * stride;
    for (let j = 0; j < end; j++) out[cur + j] = u * out[prev + j] + t * out[prev + j + stride];
    prev = cur;
    cur += end;
  }
  return out;
}

/**
 * All levels of de Casteljau's construction at t, one Float64Array per level:
 * result[0] are the control points, result[r] the n + 1 − r points of level r,
 * result[n] the curve point B(t). Allocates (n + 1) arrays: for building a
 * figure once; per frame use {@link deCasteljauLevelsInto}.
 * O(n² · stride).
 *
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @param t curve parameter, usually in [0, 1]
 * @returns n + 1 arrays of stride · (n + 1 − r) numbers
 */
export function deCasteljauLevels(points: ArrayLike<number>, stride: number, t: number): Float64Array[] {
  const count = pointCount(points, stride);
  const degree = count - 1;
  const flat = deCasteljauLevelsInto(new Float64Array(deCasteljauLevelsLength(degree, stride)), points, stride, t);
  const levels: Float64Array[] = [];
  for (let r = 0; r <= degree; r++) {
    const start = deCasteljauLevelOffset(degree, r, stride);
    levels.push(flat.slice(start, start + (count - r) * stride));
  }
  return levels;
}

/**
 * The velocity of a Bézier curve, B'(t) = n Σ (Pᵢ₊₁ − Pᵢ) Bᵢⁿ⁻¹(t): the
 * derivative is itself a Bézier curve of degree n − 1 whose control points
 * are the differences of neighbouring control points, times n. Evaluated by
 * de Casteljau on those differences. Degree 0 gives the zero vector.
 *
 * Units: curve units per unit of t (multiply by dt/dtime for a speed in time).
 * out may alias points (the differences are built in scratch first).
 * O(n² · stride), no allocation.
 *
 * @param out receives stride numbers
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @param t curve parameter, usually in [0, 1]
 * @returns out
 */
export function bezierDerivative<T extends OutArray>(
  out: T,
  points: ArrayLike<number>,
  stride: number,
  t: number,
): T {
  const count = pointCount(points, stride);
  const degree = count - 1;
  // Degree 0: a constant curve does not move.
  if (degree === 0) {
    for (let k = 0; k < stride; k++) out[k] = 0;
    return out;
  }
  // The n difference points Pᵢ₊₁ − Pᵢ, built before out is written (so out
  // may alias points), then evaluated as a curve of degree n − 1 and scaled.
  const size = degree * stride;
  const q = scratchOf(size);
  for (let j = 0; j < size; j++) q[j] = points[j + stride] - points[j];
  deCasteljau(out, q, degree, stride, t);
  for (let k = 0; k < stride; k++) out[k] *= degree;
  return out;
}

/**
 * Speed |B'(t)| of a Bézier curve, in curve units per unit of t.
 * No allocation. O(n² · stride).
 *
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @param t curve parameter, usually in [0, 1]
 */
export function speedAt(points: ArrayLike<number>, stride: number, t: number): number {
  pointBuffers(stride);
  const v = bezierDerivative(pointA, points, stride, t);
  let sum = 0;
  for (let k = 0; k < stride; k++) sum += v[k] * v[k];
  return Math.sqrt(sum);
}

// ---------------------------------------------------------------------------
// Arc length

/**
 * Allocates an arc-length table of `samples` + 1 zeroed entries, to be filled
 * (t[k] = k / samples and s) by {@link arcLengthTableInto}. Allocate once,
 * refill per frame.
 *
 * @param samples number of chords, ≥ 1; a non-integer is floored
 * @throws RangeError when samples (after flooring) is < 1 or not finite
 */
export function createArcLengthTable(samples: number): ArcLengthTable {
  const m = Math.floor(samples);
  // Guard: at least one chord, and a finite count (NaN fails this test too).
  if (!(m >= 1) || !Number.isFinite(m)) throw new RangeError(`arc-length samples must be ≥ 1 (got ${samples})`);
  return { t: new Float64Array(m + 1), s: new Float64Array(m + 1) };
}

/**
 * Cumulative arc-length table of a Bézier curve: samples + 1 entries with t
 * uniform in [0, 1] and s[k] the length of the polyline through
 * B(t[0]), …, B(t[k]) (sum of chord lengths), so s[0] = 0 and s[samples]
 * estimates the total length.
 *
 * A chord is never longer than the arc it spans, so the estimate is a lower
 * bound that converges as O(1 / samples²) for a smooth curve. (Gauss–Legendre
 * quadrature of the speed |B'(t)| converges much faster; chords are what the
 * lesson explains and what three.js's Curve.getLengths uses.)
 *
 * Allocates the table; O(samples · n² · stride).
 *
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @param samples number of chords, ≥ 1; a non-integer is floored
 * @throws RangeError when samples (after flooring) is < 1 or not finite
 */
export function arcLengthTable(points: ArrayLike<number>, stride: number, samples: number): ArcLengthTable {
  return arcLengthTableInto(createArcLengthTable(samples), points, stride);
}

/**
 * Fills a preallocated arc-length table (see {@link arcLengthTable}); the
 * sample count is table.t.length − 1. For per-frame use when the control points
 * move: no allocation. Writes both table.t (uniform k / samples) and table.s.
 *
 * @param table t and s of equal length ≥ 2
 * @param points (n + 1) · stride numbers
 * @param stride numbers per point, ≥ 1
 * @returns table
 * @throws RangeError when the table has fewer than 2 entries or t and s differ in length
 */
export function arcLengthTableInto(table: ArcLengthTable, points: ArrayLike<number>, stride: number): ArcLengthTable {
  const { t, s } = table;
  const samples = t.length - 1;
  if (samples < 1 || s.length !== t.length) {
    throw new RangeError(`arc-length table needs t and s of equal length ≥ 2 (got ${t.length}, ${s.length})`);
  }
  pointBuffers(stride);
  let prev = bezier(pointA, points, stride, 0);
  let cur = pointB;
  t[0] = 0;
  s[0] = 0;
  for (let k = 1; k <= samples; k++) {
    const tk = k / samples;
    bezier(cur, points, stride, tk);
    let d2 = 0;
    for (let j = 0; j < stride; j++) {
      const d = cur[j] - prev[j];
      d2 += d * d;
    }
    t[k] = tk;
    s[k] = s[k - 1] + Math.sqrt(d2);
    // Swap the point buffers instead of copying.
    const tmp = prev;
    prev = cur;
    cur = tmp;
  }
  return table;
}

/**
 * Total length of the curve estimated by the table: its last s entry.
 *
 * @param table from {@link arcLengthTable}
 * @returns length in curve units, ≥ 0
 */
export function curveLength(table: ArcLengthTable): number {
  return table.s[table.s.length - 1];
}

/**
 * Arc-length reparameterization: the curve parameter t at which the distance
 * travelled along the curve from B(0) is s. Inverts the table by binary search
 * in table.s (O(log samples)) and linear interpolation within the bracket.
 * No allocation.
 *
 * - s is clamped to [0, total]; s ≤ 0 (and NaN) gives t[0] = 0.
 * - A curve of zero length (all s entries 0) gives 0, never NaN.
 * - Stationary stretches (equal neighbouring s entries) resolve to the
 *   smallest t reaching s: the search finds the first entry ≥ s, so the
 *   bracket (s[k−1] < s ≤ s[k]) always has positive width and nothing divides
 *   by zero.
 * - The result is non-decreasing in s, continuous, and tAtArcLength(total) = 1
 *   (for a table without a stationary end).
 *
 * @param table from {@link arcLengthTable}: s non-decreasing, t increasing
 * @param s distance along the curve, in curve units
 * @returns t in [0, 1]
 */
export function tAtArcLength(table: ArcLengthTable, s: number): number {
  const ts = table.t;
  const ss = table.s;
  const last = ss.length - 1;
  const total = ss[last];
  // At or before the start, NaN s, or a zero-length curve (total = 0): t = 0.
  if (!(s > 0) || !(total > 0)) return ts[0];
  // Clamp to the end of the curve.
  const target = s < total ? s : total;
  // Lower bound: first k with ss[k] >= target. ss[0] = 0 < target, so k >= 1.
  let lo = 0; // ss[lo] < target
  let hi = last; // ss[hi] >= target
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (ss[mid] < target) lo = mid;
    else hi = mid;
  }
  const s0 = ss[lo];
  const f = (target - s0) / (ss[hi] - s0); // denominator > 0 by the bracket
  const t0 = ts[lo];
  const t1 = ts[hi];
  // Exact end of the bracket (t0 + (t1 − t0) can round below or above t1).
  if (f >= 1) return t1;
  // Inside: t0 + f (t1 − t0) is monotone in f. The cap at t1 is a safety net
  // (not observed for f < 1) so monotonicity does not rest on a rounding argument.
  const t = t0 + f * (t1 - t0);
  return t < t1 ? t : t1;
}
