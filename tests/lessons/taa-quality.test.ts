/**
 * The TAA lesson's quality table (lessons/taa/quality.ts): one table on a
 * fixed state, checked against qualityAt and against what the lesson claims.
 */
import { describe, expect, it } from 'vitest';
import { TAA_MODES } from '../../src/core/taa';
import { qualityAt } from '../../lessons/taa/model';
import { psnrCell, psnrTable, QUALITY_MOTIONS } from '../../lessons/taa/quality';

const state = { alpha: 0.1, speed: 2, jitter: true, t: 2.5 };
const table = psnrTable(state);
const row = (key: string) => {
  const r = table.rows.find((x) => x.key === key);
  if (!r) throw new Error(`no row ${key}`);
  return r;
};
const CHECKS = ['rgb-clamp', 'ycocg-clamp', 'ycocg-clip', 'variance-clip'] as const;

describe('psnrTable', () => {
  it('has a row per mode in order, then the raw frame, each with a finite value per motion', () => {
    expect(table.rows.map((r) => r.key)).toEqual([...TAA_MODES, 'raw']);
    for (const r of table.rows) {
      expect(r.label.length).toBeGreaterThan(0);
      for (const m of QUALITY_MOTIONS) expect(Number.isFinite(r.db[m])).toBe(true);
    }
  });

  it('each cell is qualityAt of that mode and motion; the raw row is qualityAt’s raw', () => {
    for (const motion of QUALITY_MOTIONS) {
      const q = qualityAt({ ...state, motion, mode: 'ycocg-clip' });
      expect(row('ycocg-clip').db[motion]).toBeCloseTo(q.resolved, 10);
      expect(row('raw').db[motion]).toBeCloseTo(q.raw, 10);
    }
    expect(row('none').db.object).toBeCloseTo(qualityAt({ ...state, motion: 'object', mode: 'none' }).resolved, 10);
    expect(psnrCell(state, 'pan', 'rgb-clamp').resolved).toBe(row('rgb-clamp').db.pan);
  });

  it('still and jittered: every history check beats the one-sample frame by several dB', () => {
    for (const k of CHECKS) expect(row(k).db.static).toBeGreaterThan(row('raw').db.static + 6);
  });

  it('a moving disc: no rejection is worse than a clip (its trail)', () => {
    expect(row('none').db.object).toBeLessThan(row('ycocg-clip').db.object);
    expect(row('none').db.object).toBeLessThan(row('variance-clip').db.object);
  });

  it('at t = 0 there is no history: every mode equals the raw frame', () => {
    const first = psnrCell({ ...state, t: 0 }, 'object', 'none');
    expect(first.resolved).toBe(first.raw);
  });

  it('bad input is a clear error, not a table of NaN', () => {
    expect(() => psnrTable({ ...state, alpha: 1.5 })).toThrow(/alpha/);
    expect(() => psnrTable({ ...state, alpha: NaN })).toThrow(/alpha/);
    expect(() => psnrTable({ ...state, speed: -1 })).toThrow(/speed/);
    expect(() => psnrTable({ ...state, t: Infinity })).toThrow(/t must/);
    expect(() => psnrCell(state, 'sideways' as never, 'none')).toThrow(/motion/);
  });
});
