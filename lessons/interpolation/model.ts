/**
 * From the lesson's parameters to the arrays the core functions take.
 * Shared by the scenes and the plots so both show the same numbers.
 */
import {
  arcLengthTableInto,
  bezier,
  createArcLengthTable,
  curveLength,
  tAtArcLength,
  type ArcLengthTable,
} from '../../src/core/interpolation';
import type { Params } from './lesson';

export const MAX_DEGREE = 6;

export type KeyParams = Pick<Params, 'keys'>;
export type CurveParams = Pick<Params, 'degree' | 'ctrl'>;

/** Key times and 2D values as flat arrays (stride 2), written into the given buffers. */
export function keyArrays(p: KeyParams, times: Float64Array, values: Float64Array): number {
  const n = Math.min(p.keys.length, times.length);
  for (let i = 0; i < n; i++) {
    times[i] = p.keys[i][0];
    values[2 * i] = p.keys[i][1];
    values[2 * i + 1] = p.keys[i][2];
  }
  return n;
}

/**
 * The control points of the curve of degree n: the start P0, the attractors
 * P1 … P(n−1), and the end, which is always the last point of the list (so
 * changing the degree adds or removes attractors, never moves the end).
 */
export function controlPoints(p: CurveParams, out: Float64Array): Float64Array {
  const n = Math.round(p.degree);
  const last = p.ctrl.length - 1;
  for (let i = 0; i <= n; i++) {
    const src = i === n ? p.ctrl[last] : p.ctrl[i];
    out[2 * i] = src[0];
    out[2 * i + 1] = src[1];
  }
  return out.subarray(0, 2 * (n + 1));
}

/** Which rows of the control-point list the degree uses. */
export function activeControlRows(p: CurveParams): boolean[] {
  const n = Math.round(p.degree);
  return p.ctrl.map((_, i) => i < n || i === p.ctrl.length - 1);
}

/** A reusable arc-length table resized only when the sample count changes. */
export class ArcLength {
  table: ArcLengthTable = createArcLengthTable(16);

  update(points: ArrayLike<number>, samples: number): ArcLengthTable {
    const m = Math.max(1, Math.round(samples));
    if (this.table.t.length !== m + 1) this.table = createArcLengthTable(m);
    return arcLengthTableInto(this.table, points, 2);
  }

  /** The curve parameter at time u in [0,1]: u itself, or the t at arc length u·L at constant speed. */
  parameterAt(u: number, constantSpeed: boolean): number {
    return constantSpeed ? tAtArcLength(this.table, u * curveLength(this.table)) : u;
  }
}

const sample = new Float64Array(2);

/**
 * The 2D Bézier curve of `points` at `count` ≥ 2 equal steps of t from 0 to 1,
 * as x, y pairs written into out (length ≥ 2·count).
 */
export function sampleCurve(out: Float64Array, points: ArrayLike<number>, count: number): Float64Array {
  for (let k = 0; k < count; k++) {
    bezier(sample, points, 2, k / (count - 1));
    out[2 * k] = sample[0];
    out[2 * k + 1] = sample[1];
  }
  return out;
}
