import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createRandom } from '../../src/core/random';
import { neighbourhoodMinMax, taaResolve } from '../../src/core/taa';
import { EPS64, expectClose, FC_PARAMS, SEED } from '../helpers/tolerance';

function image(seed: number, w: number, h: number, lo = -0.5, hi = 2): Float64Array {
  const r = createRandom(seed);
  const a = new Float64Array(w * h * 4);
  for (let i = 0; i < a.length; i++) a[i] = r.range(lo, hi);
  return a;
}

/** Brute-force oracle: the 3×3 neighbours listed one by one, then the formula of the lesson. */
function oracle(current: ArrayLike<number>, history: ArrayLike<number>, w: number, h: number, alpha: number): number[] {
  const out: number[] = [];
  const at = (x: number, y: number, c: number) => current[4 * (Math.min(h - 1, Math.max(0, y)) * w + Math.min(w - 1, Math.max(0, x))) + c];
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      for (let c = 0; c < 4; c++) {
        const near: number[] = [];
        for (const dy of [-1, 0, 1]) for (const dx of [-1, 0, 1]) near.push(at(x + dx, y + dy, c));
        const hClamped = Math.min(Math.max(history[4 * (y * w + x) + c], Math.min(...near)), Math.max(...near));
        const cur = current[4 * (y * w + x) + c];
        out.push(hClamped + (cur - hClamped) * alpha);
      }
    }
  }
  return out;
}

const dims = fc.record({ w: fc.integer({ min: 1, max: 7 }), h: fc.integer({ min: 1, max: 6 }), seed: fc.integer({ min: 0, max: 1e6 }) });

describe('neighbourhoodMinMax', () => {
  it('repeats edge pixels: a 1×1 image is its own neighbourhood', () => {
    const lo = [0, 0, 0, 0];
    const hi = [0, 0, 0, 0];
    neighbourhoodMinMax(lo, hi, [0.1, -2, 3, 0.5], 1, 1, 0, 0);
    expect(lo).toEqual([0.1, -2, 3, 0.5]);
    expect(hi).toEqual([0.1, -2, 3, 0.5]);
  });
  it('sees only the 3×3 block: a spike two pixels away changes nothing', () => {
    const w = 5;
    const img = new Float64Array(w * w * 4).fill(0.25);
    img[4 * (0 * w + 4)] = 9;
    const lo = [0, 0, 0, 0];
    const hi = [0, 0, 0, 0];
    neighbourhoodMinMax(lo, hi, img, w, w, 1, 1);
    expect(hi[0]).toBe(0.25);
    neighbourhoodMinMax(lo, hi, img, w, w, 3, 1);
    expect(hi[0]).toBe(9);
  });
});

describe('taaResolve', () => {
  it(`matches the brute-force oracle on seeded images (seed ${SEED})`, () => {
    fc.assert(
      fc.property(dims, fc.double({ min: 0, max: 1, noNaN: true }), ({ w, h, seed }, alpha) => {
        const cur = image(seed, w, h);
        const hist = image(seed + 1, w, h, -3, 4);
        const out = taaResolve(new Float64Array(w * h * 4), cur, hist, w, h, alpha);
        expectClose(out, oracle(cur, hist, w, h, alpha), EPS64);
      }),
      FC_PARAMS,
    );
  });
  it('alpha = 1 gives the current frame exactly; alpha = 0 the clamped history', () => {
    const cur = image(3, 6, 4);
    const hist = image(4, 6, 4, -3, 4);
    expect(Array.from(taaResolve(new Float64Array(96), cur, hist, 6, 4, 1))).toEqual(Array.from(cur));
    const kept = taaResolve(new Float64Array(96), cur, hist, 6, 4, 0);
    const lo = [0, 0, 0, 0];
    const hi = [0, 0, 0, 0];
    for (let y = 0; y < 4; y++) {
      for (let x = 0; x < 6; x++) {
        neighbourhoodMinMax(lo, hi, cur, 6, 4, x, y);
        for (let c = 0; c < 4; c++) {
          const v = kept[4 * (y * 6 + x) + c];
          expect(v).toBeGreaterThanOrEqual(lo[c]);
          expect(v).toBeLessThanOrEqual(hi[c]);
        }
      }
    }
  });
  it('removes a ghost in one frame: over a flat current frame any history is clamped away', () => {
    const cur = new Float64Array(5 * 3 * 4).fill(0.7);
    const out = taaResolve(new Float64Array(60), cur, image(9, 5, 3, -10, 10), 5, 3, 0.1);
    expectClose(out, cur, EPS64);
  });
  it('converges to a still frame geometrically: the error shrinks by (1 − alpha) per frame', () => {
    const cur = image(11, 4, 4);
    const hist = taaResolve(new Float64Array(64), cur, image(12, 4, 4), 4, 4, 0); // clamped start
    const err0 = Math.max(...hist.map((v, i) => Math.abs(v - cur[i])));
    expect(err0).toBeGreaterThan(0.01);
    for (let n = 1; n <= 10; n++) {
      taaResolve(hist, cur, hist, 4, 4, 0.2);
      const err = Math.max(...hist.map((v, i) => Math.abs(v - cur[i])));
      expect(err).toBeLessThanOrEqual(err0 * 0.8 ** n + EPS64);
    }
  });
  it('out may alias the history, must not alias the current frame; inputs stay unchanged', () => {
    const cur = image(21, 5, 4);
    const hist = image(22, 5, 4, -3, 4);
    const curCopy = cur.slice();
    const histCopy = hist.slice();
    const fresh = taaResolve(new Float64Array(80), cur, hist, 5, 4, 0.3);
    expect(Array.from(cur)).toEqual(Array.from(curCopy));
    expect(Array.from(hist)).toEqual(Array.from(histCopy));
    const aliased = taaResolve(hist, cur, hist, 5, 4, 0.3);
    expect(aliased).toBe(hist);
    expect(Array.from(aliased)).toEqual(Array.from(fresh));
    expect(() => taaResolve(cur, cur, histCopy, 5, 4, 0.3)).toThrow(/must not be the current frame/);
  });
});
