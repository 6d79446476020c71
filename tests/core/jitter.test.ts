import fc from 'fast-check';
import { OrthographicCamera, PerspectiveCamera, Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import { halton, JITTER_CYCLE, jitterOffset, jitterProjection } from '../../src/core/jitter';
import { EPS64, expectClose, FC_PARAMS, SEED } from '../helpers/tolerance';

describe('halton', () => {
  it('gives the radical inverses written out by hand', () => {
    expect([1, 2, 3, 4, 5, 6, 7].map((i) => halton(i, 2))).toEqual([0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875]);
    expectClose([1, 2, 3, 4, 5].map((i) => halton(i, 3)), [1 / 3, 2 / 3, 1 / 9, 4 / 9, 7 / 9], EPS64);
    expect(halton(0, 2)).toBe(0);
  });
  it(`puts exactly one of the first b^k values in each interval of width b^-k (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.constantFrom(2, 3, 5), fc.integer({ min: 1, max: 5 }), fc.integer({ min: 0, max: 50 }), (b, k, start) => {
        // Any b^k consecutive indices form a stratified set (a property of the van der Corput sequence).
        const n = b ** k;
        const hits = new Array(n).fill(0);
        for (let i = start; i < start + n; i++) {
          const v = halton(i, b);
          expect(v).toBeGreaterThanOrEqual(0);
          expect(v).toBeLessThan(1);
          hits[Math.floor(v * n + 1e-9)]++;
        }
        expect(hits.every((h) => h === 1)).toBe(true);
      }),
      { ...FC_PARAMS, numRuns: 60 },
    );
  });
});

describe('jitterOffset', () => {
  it('stays inside the pixel, repeats with the cycle and is centred on average', () => {
    const a = [0, 0];
    const b = [0, 0];
    let sx = 0;
    let sy = 0;
    for (let f = 0; f < JITTER_CYCLE; f++) {
      jitterOffset(a, f);
      expect(Math.abs(a[0])).toBeLessThan(0.5);
      expect(Math.abs(a[1])).toBeLessThan(0.5);
      jitterOffset(b, f + 3 * JITTER_CYCLE);
      expect(b).toEqual(a);
      sx += a[0];
      sy += a[1];
    }
    // 8 Halton samples: the mean is within 1/16 pixel of the centre (not exactly 0).
    expect(Math.abs(sx / JITTER_CYCLE)).toBeLessThan(1 / 16);
    expect(Math.abs(sy / JITTER_CYCLE)).toBeLessThan(1 / 16);
    expect(jitterOffset([0, 0], 0)).toEqual([0, 1 / 3 - 0.5]);
  });
  it('gives distinct offsets within one cycle', () => {
    const seen = new Set<string>();
    for (let f = 0; f < JITTER_CYCLE; f++) seen.add(jitterOffset([0, 0], f).join());
    expect(seen.size).toBe(JITTER_CYCLE);
  });
});

/** Window position in pixels of world point p seen through projection m (view = identity). */
function toWindow(m: ArrayLike<number>, p: number[], width: number, height: number): [number, number] {
  const v = new Vector4(p[0], p[1], p[2], 1).applyMatrix4({ elements: Array.from(m) } as never);
  return [((v.x / v.w + 1) / 2) * width, ((v.y / v.w + 1) / 2) * height];
}

describe('jitterProjection', () => {
  const W = 640;
  const H = 360;
  it(`moves every projected point by (dx, dy) pixels, perspective and orthographic (seed ${SEED})`, () => {
    const persp = new PerspectiveCamera(50, W / H, 0.1, 100).projectionMatrix.elements;
    const ortho = new OrthographicCamera(-3, 3, 2, -2, 0.1, 10).projectionMatrix.elements;
    fc.assert(
      fc.property(
        fc.double({ min: -0.5, max: 0.5, noNaN: true }),
        fc.double({ min: -0.5, max: 0.5, noNaN: true }),
        fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -9, max: -1, noNaN: true })),
        (dx, dy, p) => {
          for (const m of [persp, ortho]) {
            const [x0, y0] = toWindow(m, p, W, H);
            const [x1, y1] = toWindow(jitterProjection(new Float64Array(16), m, dx, dy, W, H), p, W, H);
            expectClose([x1 - x0, y1 - y0], [dx, dy], 1e-7);
          }
        },
      ),
      FC_PARAMS,
    );
  });
  it('matches three.js setViewOffset (a window moved by −dx, +dy in its y-down pixels)', () => {
    for (const [dx, dy] of [
      [0.25, -1 / 3],
      [-0.375, 0.4],
    ]) {
      const cam = new PerspectiveCamera(60, W / H, 0.5, 50);
      const ours = jitterProjection(new Float64Array(16), cam.projectionMatrix.elements, dx, dy, W, H);
      cam.setViewOffset(W, H, -dx, dy, W, H);
      expectClose(ours, cam.projectionMatrix.elements, EPS64);
      const o = new OrthographicCamera(-4, 4, 3, -3, 0.1, 10);
      const oursO = jitterProjection(new Float64Array(16), o.projectionMatrix.elements, dx, dy, W, H);
      o.setViewOffset(W, H, -dx, dy, W, H);
      expectClose(oursO, o.projectionMatrix.elements, EPS64);
    }
  });
  it('is the identity for a zero offset; out may alias the input, which is otherwise unchanged', () => {
    const m = new PerspectiveCamera(45, 1.5, 0.1, 10).projectionMatrix.elements.slice();
    const copy = m.slice();
    expect(Array.from(jitterProjection(new Float64Array(16), m, 0, 0, W, H))).toEqual(copy);
    const fresh = jitterProjection(new Float64Array(16), m, 0.3, -0.2, W, H);
    expect(m).toEqual(copy);
    const aliased = jitterProjection(m, m, 0.3, -0.2, W, H);
    expect(aliased).toBe(m);
    expect(Array.from(m)).toEqual(Array.from(fresh));
  });
});
