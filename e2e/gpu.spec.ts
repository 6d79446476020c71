/**
 * GPU passes against their CPU reference: the kit page (e2e/kit/gpu.ts) runs
 * the TAA resolve (src/render/gpu/taa.frag.glsl) and the jittered ping-pong
 * chain on seeded inputs and reads the targets back as floats; the same
 * inputs go through src/core/taa.ts and src/core/jitter.ts here in Node.
 *
 * Tolerances (max abs error, GPU vs CPU in Float64):
 *   float32 targets  EPS32 = 1e-5 (float32 rounding of a few operations)
 *   jittered scene   |∇colour| · √2/32 + EPS32 (vertices snapped to the 1/16 px grid GL ES 3 allows)
 *   half targets     |cpu| · 2⁻¹¹ + EPS32 (round to nearest, 11-bit significand)
 *   8-bit targets    0.5 / 255 + EPS32 after clamping to [0, 1]
 */
import type { Page } from '@playwright/test';
import { jitterOffset } from '../src/core/jitter';
import { createRandom } from '../src/core/random';
import { taaResolve } from '../src/core/taa';
import { EPS32 } from '../src/core/tolerance';
import type { ChainInput, KitGpu } from './kit/gpu';
import { expect, test } from './helpers';

const URL = 'e2e/kit/gpu.html';
const SEED = 20261214;
/** Half of a half-float ulp, relative: 2⁻¹¹. */
const HALF_REL = 2 ** -11;
const W = 32;
const H = 24;

async function openKit(page: Page): Promise<KitGpu['renderable']> {
  await page.goto(URL);
  await page.waitForFunction(() => window.__kit !== undefined);
  return page.evaluate(() => window.__kit!.renderable);
}

/** Seeded RGBA image, rounded to float32 (what the DataTexture holds). */
function image(seed: number, lo: number, hi: number): number[] {
  const r = createRandom(seed);
  return Array.from(Float32Array.from({ length: W * H * 4 }, () => r.range(lo, hi)));
}

/** Largest |gpu − cpu| − allowed(cpu); ≤ 0 means every value is within its bound. */
function worst(gpu: ArrayLike<number>, cpu: ArrayLike<number>, allowed: (v: number) => number): { excess: number; maxAbs: number } {
  let excess = -Infinity;
  let maxAbs = 0;
  for (let i = 0; i < cpu.length; i++) {
    const d = Math.abs(gpu[i] - cpu[i]);
    maxAbs = Math.max(maxAbs, d);
    excess = Math.max(excess, d - allowed(cpu[i]));
  }
  return { excess, maxAbs };
}

test.describe('GPU passes match their CPU reference', () => {
  test(`TAA resolve: float, half and 8-bit targets (seed ${SEED})`, async ({ page }) => {
    const renderable = await openKit(page);
    // SwiftShader and every desktop GPU have EXT_color_buffer_float; say so loudly if not.
    expect(renderable, 'renderable target precisions (float needs EXT_color_buffer_float)').toContain('float');
    const base = await page.evaluate(() => window.__kit!.memory());
    const current = image(SEED, -0.5, 2);
    const history = image(SEED + 1, -1, 3);
    const alpha = 0.125;
    const cpu = taaResolve(new Float64Array(W * H * 4), current, history, W, H, alpha);
    // The clamp must matter in this input, or the test would not test it.
    const unclamped = history.map((h, i) => h * (1 - alpha) + current[i] * alpha);
    expect(unclamped.filter((v, i) => Math.abs(v - cpu[i]) > 0.01).length).toBeGreaterThan(cpu.length / 4);

    const cases = [
      { precision: 'float', allowed: () => EPS32, expected: cpu },
      { precision: 'half', allowed: (v: number) => Math.abs(v) * HALF_REL + EPS32, expected: cpu },
      { precision: 'byte', allowed: () => 0.5 / 255 + EPS32, expected: cpu.map((v) => Math.min(1, Math.max(0, v))) },
    ] as const;
    for (const c of cases) {
      const run = await page.evaluate((input) => window.__kit!.runPass(input), { width: W, height: H, current, history, alpha, precision: c.precision });
      expect(run.precision).toBe(c.precision);
      expect(run.output).toHaveLength(W * H * 4);
      const { excess, maxAbs } = worst(run.output, c.expected, c.allowed);
      console.log(`TAA resolve ${c.precision}: max abs error GPU vs CPU ${maxAbs.toExponential(2)}`);
      expect(excess, `${c.precision}: max abs error ${maxAbs}`).toBeLessThanOrEqual(0);
    }
    expect(await page.evaluate(() => window.__kit!.memory())).toEqual(base);
  });

  test('jittered ping-pong chain: eight frames, then a resize restarts the history', async ({ page }) => {
    await openKit(page);
    const base = await page.evaluate(() => window.__kit!.memory());
    const input: ChainInput = {
      width: W,
      height: H,
      frames: 8,
      alpha: 0.25,
      precision: 'float',
      // Edges along small integer directions (4,1), (−1,1), (−2,−3): pixel centres lie at
      // few distinct distances from them, and this offset (found by a search) keeps
      // every centre of every jittered frame ≥ 0.04 px from every edge.
      corners: [4, 3, 28, 9, 16, 21].map((c, i) => c + (i % 2 ? 217 / 288 : 1 / 9)),
      colors: [1.7, 0.1, 0.4, 1, 0.2, 1.3, 0.05, 0.8, 0.5, 0.3, 1.9, 0.6],
    };
    const { corners: v, colors } = input;
    const offset = [0, 0];
    /** The triangle seen by pixel (x, y) when the image moves by (dx, dy): sampled at the pixel centre − d. */
    const raster = (dx: number, dy: number, w = W, h = H) => {
      const out = new Float64Array(w * h * 4);
      let margin = Infinity;
      const area = (v[2] - v[0]) * (v[5] - v[1]) - (v[4] - v[0]) * (v[3] - v[1]);
      for (let y = 0; y < h; y++) {
        for (let x = 0; x < w; x++) {
          const px = x + 0.5 - dx;
          const py = y + 0.5 - dy;
          // Barycentric weights from the edge functions.
          const l: number[] = [];
          for (let e = 0; e < 3; e++) {
            const [a, b] = [(e + 1) % 3, (e + 2) % 3];
            const ef = (v[2 * b] - v[2 * a]) * (py - v[2 * a + 1]) - (v[2 * b + 1] - v[2 * a + 1]) * (px - v[2 * a]);
            l.push(ef / area);
            margin = Math.min(margin, Math.abs(ef) / Math.hypot(v[2 * b] - v[2 * a], v[2 * b + 1] - v[2 * a + 1]));
          }
          if (l.every((t) => t >= 0)) for (let c = 0; c < 4; c++) out[4 * (y * w + x) + c] = l[0] * colors[c] + l[1] * colors[4 + c] + l[2] * colors[8 + c];
        }
      }
      return { out, margin };
    };

    // Rasterizers snap vertices to a sub-pixel grid: GL ES 3.0 guarantees 4 bits (1/16 px), so a
    // jittered corner may move by up to 1/32 px in x and y, and an interpolated colour by up to
    // |∇colour| · √2/32. That bounds the jittered scene; a wrong jitter (sign, scale) is ~0.5 px.
    const area = (v[2] - v[0]) * (v[5] - v[1]) - (v[4] - v[0]) * (v[3] - v[1]);
    const gradient = [0, 1, 2, 3].map((c) => {
      const [c0, c1, c2] = [colors[c], colors[4 + c], colors[8 + c]];
      const gx = ((c1 - c0) * (v[5] - v[1]) - (c2 - c0) * (v[3] - v[1])) / area;
      const gy = ((c2 - c0) * (v[2] - v[0]) - (c1 - c0) * (v[4] - v[0])) / area;
      return Math.hypot(gx, gy);
    });
    const SNAP = Math.SQRT2 / 32;
    const rasterBound = Math.max(...gradient) * SNAP + EPS32;

    const run = await page.evaluate((i) => window.__kit!.runChain(i), input);
    expect(run.precision).toBe('float');
    const history = new Float64Array(W * H * 4);
    let maxCurrent = 0;
    let maxHistory = 0;
    for (let f = 0; f < input.frames; f++) {
      jitterOffset(offset, f);
      expect(run.offsets[f]).toEqual(offset);
      const { out: current, margin } = raster(offset[0], offset[1]);
      // Every pixel centre ≥ 1/32 px from every edge, so that snapping does not flip a pixel's coverage.
      expect(margin, `frame ${f}: a pixel centre lies on an edge`).toBeGreaterThan(1 / 32);
      const dc = worst(run.currents[f], current, () => rasterBound);
      maxCurrent = Math.max(maxCurrent, dc.maxAbs);
      expect(dc.excess, `frame ${f}: jittered scene, max abs error ${dc.maxAbs} (bound ${rasterBound})`).toBeLessThanOrEqual(0);
      // The blend itself, on the frame the GPU drew: float32 round-off only.
      taaResolve(history, run.currents[f], history, W, H, f === 0 ? 1 : input.alpha);
      const dh = worst(run.histories[f], history, () => EPS32);
      maxHistory = Math.max(maxHistory, dh.maxAbs);
      expect(dh.excess, `frame ${f}: history, max abs error ${dh.maxAbs}`).toBeLessThanOrEqual(0);
    }
    console.log(
      `TAA chain float, 8 frames: jittered scene max abs error ${maxCurrent.toExponential(2)} (bound ${rasterBound.toExponential(2)}), ` +
        `history ${maxHistory.toExponential(2)} (bound ${EPS32})`,
    );
    // The jitter changed the picture (else the comparison above would prove nothing about it).
    expect(run.currents[1].some((x, i) => Math.abs(x - run.currents[0][i]) > 0.05)).toBe(true);

    const r = run.resized;
    expect([r.frame, r.width, r.height]).toEqual([0, W + 2, H + 1]);
    // First frame after the resize: the history is the new frame itself.
    expect(r.history).toEqual(r.current);
    jitterOffset(offset, 0);
    expect(worst(r.current, raster(offset[0], offset[1], W + 2, H + 1).out, () => rasterBound).excess).toBeLessThanOrEqual(0);
    expect(await page.evaluate(() => window.__kit!.memory())).toEqual(base);
  });
});
