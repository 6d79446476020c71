/**
 * The pure half of the e2e helpers: schema types as window.__lesson.schema
 * serializes them, value checks, and seeded randomness. No Playwright import,
 * so the Node unit tests (tests/ui/hostile.test.ts, tests/lessons/) share
 * them with the browser suites.
 */
import { createRandom, seedFromString } from '../src/core/random';

export type ParamSpec =
  | { type: 'range'; label: string; min: number; max: number; step: number; default: number; unit?: string }
  | { type: 'select'; label: string; options: Record<string, string>; default: string }
  | { type: 'checkbox'; label: string; default: boolean }
  | {
      type: 'points';
      label: string;
      axes: string[];
      min: number[];
      max: number[];
      step: number;
      minCount: number;
      maxCount: number;
      default: number[][];
      sortedAxis?: number;
    };
export type Schema = Record<string, ParamSpec>;
export type Params = Record<string, unknown>;

/** Tolerance for comparing parameter values read back from the page. */
export const EPS_PARAM = 1e-9;

// ---------------------------------------------------------------------------
// Values and the schema.

export function decimals(step: number): number {
  let d = 0;
  while (d < 10 && Math.abs(Math.round(step * 10 ** d) - step * 10 ** d) > 1e-9) d++;
  return d;
}

export function onStep(x: number, min: number, step: number): boolean {
  const k = (x - min) / step;
  return Math.abs(k - Math.round(k)) < 1e-6;
}

/** Why a value is not valid for its spec, or null when it is. */
export function invalidReason(spec: ParamSpec, v: unknown): string | null {
  switch (spec.type) {
    case 'range':
      if (typeof v !== 'number' || !Number.isFinite(v)) return `not a finite number: ${JSON.stringify(v)}`;
      if (v < spec.min - EPS_PARAM || v > spec.max + EPS_PARAM) return `${v} outside [${spec.min}, ${spec.max}]`;
      if (!onStep(v, spec.min, spec.step)) return `${v} not on the step ${spec.step}`;
      return null;
    case 'select':
      return typeof v === 'string' && Object.prototype.hasOwnProperty.call(spec.options, v) ? null : `not an option: ${JSON.stringify(v)}`;
    case 'checkbox':
      return typeof v === 'boolean' ? null : `not a boolean: ${JSON.stringify(v)}`;
    case 'points': {
      if (!Array.isArray(v)) return `not a list: ${JSON.stringify(v)}`;
      if (v.length < spec.minCount || v.length > spec.maxCount) return `${v.length} points, not ${spec.minCount}–${spec.maxCount}`;
      for (let i = 0; i < v.length; i++) {
        const p = v[i] as unknown;
        if (!Array.isArray(p) || p.length !== spec.axes.length) return `point ${i} is not ${spec.axes.length} numbers`;
        for (let d = 0; d < p.length; d++) {
          const c = p[d] as unknown;
          if (typeof c !== 'number' || !Number.isFinite(c)) return `point ${i} axis ${d} not finite: ${JSON.stringify(c)}`;
          if (c < spec.min[d] - EPS_PARAM || c > spec.max[d] + EPS_PARAM) return `point ${i} axis ${d} = ${c} outside [${spec.min[d]}, ${spec.max[d]}]`;
        }
        if (spec.sortedAxis !== undefined && i > 0 && (p[spec.sortedAxis] as number) < ((v[i - 1] as number[])[spec.sortedAxis] as number)) {
          return `point ${i} out of order on axis ${spec.sortedAxis}`;
        }
      }
      return null;
    }
  }
}

export function invalidParams(schema: Schema, values: Params): string[] {
  const out: string[] = [];
  for (const [k, spec] of Object.entries(schema)) {
    const why = invalidReason(spec, values[k]);
    if (why) out.push(`${k}: ${why}`);
  }
  for (const k of Object.keys(values)) if (!(k in schema)) out.push(`${k}: not in the schema`);
  return out;
}

export function sameValue(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= EPS_PARAM * Math.max(1, Math.abs(a));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => sameValue(x, b[i]));
  return a === b;
}

// ---------------------------------------------------------------------------
// Seeded randomness: the course's one generator (src/core/random.ts, mulberry32);
// the seed is in the test name, so a failure reproduces.

/** Numbers in [0, 1) from the course's generator seeded with seed. */
export function rng(seed: number): () => number {
  const r = createRandom(seed);
  return () => r.next();
}

/** A stable 32-bit seed from a string (FNV-1a), e.g. per lesson. */
export const seedOf = seedFromString;

export function pick<T>(r: () => number, list: readonly T[]): T {
  return list[Math.floor(r() * list.length)];
}
