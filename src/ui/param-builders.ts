/**
 * Builders for the parameters every lesson repeats, so a range, a unit or a
 * convention is written once: angles in degrees, the course's azimuth /
 * elevation (src/core/angles.ts), animation time and a random seed.
 * Each returns a plain schema entry (src/ui/params.ts).
 */
import type { RangeParam } from './params';

type RangeOptions = Partial<Pick<RangeParam, 'min' | 'max' | 'step' | 'digits'>>;

/** An angle in degrees (default range −180°…180°, step 1°). */
export function angleParam(label: string, value: number, o: RangeOptions = {}): RangeParam {
  return { type: 'range', label, min: o.min ?? -180, max: o.max ?? 180, step: o.step ?? 1, default: value, unit: '°', ...(o.digits !== undefined ? { digits: o.digits } : {}) };
}

/** Azimuth of a direction: about +y, from +z towards +x (the course's convention), −180°…180°. */
export function azimuthParam(label: string, value: number, o: RangeOptions = {}): RangeParam {
  return angleParam(label, value, { min: -180, max: 180, ...o });
}

/** Elevation of a direction above the xz-plane, −90°…90°. */
export function elevationParam(label: string, value: number, o: RangeOptions = {}): RangeParam {
  return angleParam(label, value, { min: -90, max: 90, ...o });
}

/** Normalised animation time t ∈ [0, 1] (what Play advances). */
export function timeParam(label = 'Time t', value = 0, o: RangeOptions = {}): RangeParam {
  return { type: 'range', label, min: o.min ?? 0, max: o.max ?? 1, step: o.step ?? 0.001, default: value, digits: o.digits ?? 2 };
}

/** Simulation time in seconds (a link like ?t=3.2 restores the state after round(t/dt) steps). */
export function simTimeParam(label: string, max: number, value = 0, step = 0.01): RangeParam {
  return { type: 'range', label, min: 0, max, step, default: value, unit: ' s', digits: 2 };
}

/** The seed of a figure's random generator (src/core/random.ts): same seed, same pictures. */
export function seedParam(label = 'Random seed', value = 1): RangeParam {
  return { type: 'range', label, min: 1, max: 999, step: 1, default: value };
}
