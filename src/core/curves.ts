/**
 * Piecewise curves through keyframes: cubic Hermite segments written as cubic
 * Bézier segments, Catmull–Rom tangents, and a timing (easing) curve.
 *
 * - Segment i between keys (tᵢ, vᵢ) and (tᵢ₊₁, vᵢ₊₁), of duration h, is the
 *   cubic Bézier with control points
 *     vᵢ,  vᵢ + h·outᵢ/3,  vᵢ₊₁ − h·inᵢ₊₁/3,  vᵢ₊₁
 *   ({@link segmentHandles}), i.e. the Hermite cubic with end velocities outᵢ
 *   and inᵢ₊₁ (value units per time unit) ({@link sampleHermite}).
 * - The join at a key is C⁰ (continuous position) always, and C¹ (continuous
 *   velocity) when inᵢ = outᵢ: then the two handles at the key are collinear
 *   with the key, at distances proportional to the two segments' durations.
 * - Catmull–Rom picks outᵢ = inᵢ = (vᵢ₊₁ − vᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁), the slope of
 *   the chord through the two neighbours ({@link catmullRomTangents}).
 * - A timing curve maps the fraction of a segment's time to the fraction of
 *   its progress, the CSS / animation-tool cubic-bezier(x1, y1, x2, y2)
 *   ({@link cubicBezierTiming}).
 *
 * Conventions as in interpolation.ts: flat arrays with `stride` numbers per
 * key, results written into `out` (first parameter) and returned, inputs never
 * modified, Float64, no allocation.
 */
import { keyframeIndex, type OutArray } from './interpolation';

/**
 * Catmull–Rom tangents for keys at arbitrary times: at an interior key the
 * slope of the chord through its two neighbours,
 * mᵢ = (vᵢ₊₁ − vᵢ₋₁) / (tᵢ₊₁ − tᵢ₋₁); at the first and last key the slope of
 * the one segment there. For keys one time unit apart this is the classic
 * (Pᵢ₊₁ − Pᵢ₋₁)/2 (three.js's CatmullRomCurve3, type 'catmullrom', tension ½).
 *
 * - A neighbour pair at the same time (a jump) gives a zero tangent there
 *   rather than dividing by zero; so does a single key.
 *
 * @param out receives n · stride tangents (value units per time unit); must not alias values
 * @param times n key times, non-decreasing
 * @param values n · stride key values
 * @param stride numbers per key, ≥ 1
 * @returns out
 */
export function catmullRomTangents<T extends OutArray>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  stride: number,
): T {
  const n = times.length;
  for (let i = 0; i < n; i++) {
    // Neighbours, or the key itself at an end (a one-sided slope).
    const a = i > 0 ? i - 1 : 0;
    const b = i < n - 1 ? i + 1 : n - 1;
    const dt = times[b] - times[a];
    for (let k = 0; k < stride; k++) {
      // Zero span (one key, or coincident times): no slope to take.
      out[i * stride + k] = dt > 0 ? (values[b * stride + k] - values[a * stride + k]) / dt : 0;
    }
  }
  return out;
}

/**
 * The four Bézier control points of segment i (from key i to key i + 1):
 * vᵢ, vᵢ + h·outᵢ/3, vᵢ₊₁ − h·inᵢ₊₁/3, vᵢ₊₁ with h = tᵢ₊₁ − tᵢ. These are the
 * handles an animation tool draws at each key.
 *
 * @param out receives 4 · stride numbers; must not alias the inputs
 * @param times key times, non-decreasing
 * @param values key values, stride per key
 * @param tangentsIn incoming velocity at each key (stride per key)
 * @param tangentsOut outgoing velocity at each key (the same array for C¹ joins)
 * @param stride numbers per key, ≥ 1
 * @param i segment index in [0, n − 2]
 * @returns out
 */
export function segmentHandles<T extends OutArray>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  tangentsIn: ArrayLike<number>,
  tangentsOut: ArrayLike<number>,
  stride: number,
  i: number,
): T {
  const h3 = (times[i + 1] - times[i]) / 3;
  const a = i * stride;
  const b = a + stride;
  for (let k = 0; k < stride; k++) {
    out[k] = values[a + k];
    out[stride + k] = values[a + k] + h3 * tangentsOut[a + k];
    out[2 * stride + k] = values[b + k] - h3 * tangentsIn[b + k];
    out[3 * stride + k] = values[b + k];
  }
  return out;
}

/**
 * The piecewise cubic through the keys at time t: on the segment around t
 * ({@link keyframeIndex}), the cubic Bézier of {@link segmentHandles}
 * evaluated by de Casteljau at s = (t − tᵢ)/(tᵢ₊₁ − tᵢ). It passes through every
 * key; its velocity at a key is inᵢ from the left and outᵢ from the right.
 *
 * - Outside the key range the first / last value is held (as sampleLinear).
 * - Coincident key times are a jump: at that time the later key's value.
 * - One key: that key's value at every t. NaN t gives NaN.
 *
 * Aliasing: out must not alias the inputs. O(log n + stride), no allocation.
 *
 * @param out receives stride numbers
 * @param times n ≥ 1 key times, non-decreasing (not checked per call)
 * @param values n · stride key values
 * @param tangentsIn n · stride incoming velocities (value units per time unit)
 * @param tangentsOut n · stride outgoing velocities; pass tangentsIn again for C¹
 * @param stride numbers per key, ≥ 1
 * @param t query time
 * @returns out
 * @throws RangeError when there are no keys
 */
export function sampleHermite<T extends OutArray>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  tangentsIn: ArrayLike<number>,
  tangentsOut: ArrayLike<number>,
  stride: number,
  t: number,
): T {
  const n = times.length;
  if (n === 0) throw new RangeError('sampleHermite needs at least one key');
  // Hold the first value before the range (and with one key), the last after it.
  if (n === 1 || t < times[0] || t >= times[n - 1]) {
    const from = n === 1 || t < times[0] ? 0 : (n - 1) * stride;
    for (let k = 0; k < stride; k++) out[k] = values[from + k];
    return out;
  }
  // NaN t: every comparison above is false, so it arrives here; keep NaN.
  const i = keyframeIndex(times, t);
  const h = times[i + 1] - times[i];
  // Zero-length segment (invalid keys only): the later key, no division.
  const s = h > 0 ? (t - times[i]) / h : 1;
  const u = 1 - s;
  const h3 = h / 3;
  const a = i * stride;
  const b = a + stride;
  for (let k = 0; k < stride; k++) {
    const p0 = values[a + k];
    const p3 = values[b + k];
    const p1 = p0 + h3 * tangentsOut[a + k];
    const p2 = p3 - h3 * tangentsIn[b + k];
    // de Casteljau, the same lerps as interpolation.bezier for degree 3.
    const q0 = u * p0 + s * p1;
    const q1 = u * p1 + s * p2;
    const q2 = u * p2 + s * p3;
    const r0 = u * q0 + s * q1;
    const r1 = u * q1 + s * q2;
    out[k] = u * r0 + s * r1;
  }
  return out;
}

/** Cubic Bézier from 0 to 1 with inner control values a, b, at parameter u. */
function unitCubic(a: number, b: number, u: number): number {
  const v = 1 - u;
  return 3 * v * v * u * a + 3 * v * u * u * b + u * u * u;
}

/**
 * A timing (easing) curve, as CSS `cubic-bezier(x1, y1, x2, y2)` and the graph
 * editors of animation tools define it: the 2D cubic Bézier from (0, 0) through
 * handles (x1, y1), (x2, y2) to (1, 1), read as progress y against time x.
 * Solves x(u) = x for u (Newton steps, then bisection if Newton leaves the
 * bracket or stalls), returns y(u).
 *
 * - x is clamped to [0, 1]; y(0) = 0 and y(1) = 1 exactly.
 * - x1 and x2 are clamped to [0, 1], which keeps x(u) non-decreasing so each
 *   time has one progress. y1, y2 may leave [0, 1] (overshoot).
 * - x(u) matches x to 1e-14; the progress is then within 1e-7 at worst (where
 *   x(u) is flat, a tiny error in x moves u much more), usually 1e-12. NaN gives NaN.
 *
 * @param x1 first handle's time, in [0, 1]
 * @param y1 first handle's progress
 * @param x2 second handle's time, in [0, 1]
 * @param y2 second handle's progress
 * @param x fraction of the time, in [0, 1]
 * @returns fraction of the progress (in [0, 1] when y1, y2 are)
 */
export function cubicBezierTiming(x1: number, y1: number, x2: number, y2: number, x: number): number {
  if (x !== x) return NaN;
  // Exact ends, and clamping outside the unit interval.
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const a = x1 < 0 ? 0 : x1 > 1 ? 1 : x1;
  const b = x2 < 0 ? 0 : x2 > 1 ? 1 : x2;
  // x(u) is non-decreasing with x(0) = 0 < x < 1 = x(1): keep a bracket.
  let lo = 0;
  let hi = 1;
  let u = x;
  for (let iter = 0; iter < 8; iter++) {
    const err = unitCubic(a, b, u) - x;
    if (Math.abs(err) < 1e-14) return unitCubic(y1, y2, u);
    if (err > 0) hi = u;
    else lo = u;
    const v = 1 - u;
    const dx = 3 * v * v * a + 6 * v * u * (b - a) + 3 * u * u * (1 - b);
    const next = u - err / dx;
    // Newton left the bracket (or dx = 0 at a flat spot): bisect instead.
    u = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  // Slow convergence (a flat x(u), e.g. x1 = x2 = 0 near u = 0): bisection.
  for (let iter = 0; iter < 60 && hi - lo > 1e-13; iter++) {
    u = 0.5 * (lo + hi);
    if (unitCubic(a, b, u) > x) hi = u;
    else lo = u;
  }
  return unitCubic(y1, y2, 0.5 * (lo + hi));
}
