/** The pure parts of a figure's computation on demand (src/ui/compute.ts): what it read, when it is stale, what it says. */
import { describe, expect, it } from 'vitest';
import { changedKeys, checkTable, computedText, defaultSummary, recordingCopy, staleText } from '../../src/ui/compute';
import type { Schema } from '../../src/ui/params';

const schema = {
  alpha: { type: 'range', label: 'Weight α', min: 0, max: 1, step: 0.01, default: 0.1 },
  mode: { type: 'select', label: 'Mode', options: { a: 'Mode A', b: 'Mode B' }, default: 'a' },
  jitter: { type: 'checkbox', label: 'Jitter', default: true },
  keys: { type: 'points', label: 'Keys', axes: ['t', 'v'], min: [0, 0], max: [1, 1], step: 0.1, minCount: 1, maxCount: 4, default: [[0, 0]] },
} as const satisfies Schema;
const values = () => ({ alpha: 0.1, mode: 'a', jitter: true, keys: [[0, 0], [0.5, 1]] });

describe('recordingCopy', () => {
  it('records the schema keys a run reads, and nothing else', () => {
    const v = values();
    const r = recordingCopy(v, schema);
    void r.params.alpha;
    void (r.params as Record<string, unknown>).then;
    void r.params.keys;
    expect([...r.used].sort()).toEqual(['alpha', 'keys']);
  });

  it('is a frozen copy: later edits of the page’s values do not reach the run, and the run cannot write', () => {
    const v = values();
    const r = recordingCopy(v, schema);
    v.alpha = 0.5;
    v.keys[1][0] = 0.9;
    expect(r.params.alpha).toBe(0.1);
    expect(r.params.keys[1][0]).toBe(0.5);
    expect(() => {
      (r.params as { alpha: number }).alpha = 2;
    }).toThrow(TypeError);
  });

  it('a run that spreads the parameters has read all of them', () => {
    const r = recordingCopy(values(), schema);
    void { ...r.params };
    expect([...r.used].sort()).toEqual(['alpha', 'jitter', 'keys', 'mode']);
  });
});

describe('changedKeys', () => {
  const used = new Set(['alpha', 'keys']);
  it('lists only the keys the run read that differ now, in schema order, point lists compared by value', () => {
    const seen = values();
    expect(changedKeys(schema, used, seen, values())).toEqual([]);
    expect(changedKeys(schema, used, seen, { ...values(), mode: 'b', jitter: false })).toEqual([]);
    expect(changedKeys(schema, used, seen, { ...values(), keys: [[0, 0], [0.5, 0.9]], alpha: 0.2 })).toEqual(['alpha', 'keys']);
    expect(changedKeys(schema, used, seen, { ...values(), keys: [[0, 0]] })).toEqual(['keys']);
  });
  it('back to the values it saw: fresh again', () => {
    const seen = values();
    const now = { ...values(), alpha: 0.3 };
    expect(changedKeys(schema, used, seen, now)).toEqual(['alpha']);
    now.alpha = 0.1;
    expect(changedKeys(schema, used, seen, now)).toEqual([]);
  });
});

describe('what the status says', () => {
  it('the default summary names each parameter read with its shown value', () => {
    expect(defaultSummary(schema, new Set(['jitter', 'alpha', 'mode']), values())).toBe('Weight α 0.10, Mode Mode A, Jitter on');
    expect(defaultSummary(schema, new Set(), values())).toMatch(/parameters/);
  });
  it('computed, then stale with what changed', () => {
    expect(computedText('α = 0.10')).toBe('Computed for α = 0.10.');
    expect(staleText('α = 0.10', ['Weight α'])).toMatch(/^Computed for α = 0\.10; Weight α has changed since: press/);
    expect(staleText('x', ['A', 'B', 'C'])).toMatch(/A, B and C have changed/);
    expect(staleText('x', [])).toMatch(/the parameters have changed/);
  });
});

describe('checkTable', () => {
  const good = { caption: 'PSNR', columns: ['mode', 'still', 'moving'], rows: [{ header: 'none', cells: ['1.00', { text: '2.00', emphasis: true }] }] };
  it('passes a well-formed table through', () => {
    expect(checkTable(good)).toBe(good);
    expect(checkTable({ ...good, note: 'n' }).note).toBe('n');
  });
  it('a malformed table is a clear error, not a broken page', () => {
    expect(() => checkTable(undefined)).toThrow(/no table: got undefined/);
    expect(() => checkTable(null)).toThrow(/got null/);
    expect(() => checkTable({ ...good, caption: '' })).toThrow(/caption/);
    expect(() => checkTable({ ...good, columns: ['only'] })).toThrow(/columns/);
    expect(() => checkTable({ ...good, rows: [] })).toThrow(/no rows/);
    expect(() => checkTable({ ...good, rows: [{ header: 'x', cells: ['1'] }] })).toThrow(/row 1 has 1 cells for 2 columns/);
    expect(() => checkTable({ ...good, rows: [{ header: 'x', cells: ['1', 2] }] })).toThrow(/not text/);
    expect(() => checkTable({ ...good, rows: [{ cells: ['1', '2'] }] })).toThrow(/no header/);
  });
});
