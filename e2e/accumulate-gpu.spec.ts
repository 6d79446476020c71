/**
 * The motion-blur accumulation on the GPU against its CPU reference: the kit
 * page (e2e/kit/accumulate.ts) runs src/render/gpu/accumulate.frag.glsl N
 * times into an RGBA32F target, by additive blending (EXT_float_blend) and
 * by ping-pong, on the sample times of lessons/motion-blur/model.ts; the same
 * times go through accumulateBar here in Node.
 *
 * Tolerance: EPS32 = 1e-5 per pixel for box pixels (float32 rounding of a
 * few operations per sample, N ≤ 64). A point pixel is a step: where the
 * moving edge lands within float32 rounding of a pixel centre the GPU and the
 * CPU may disagree by one whole sample (1/N); at most 2 of the 1152 pixels
 * may, and no pixel by more than 1/N + EPS32.
 */
import type { Page } from '@playwright/test';
import { EPS32 } from '../src/core/tolerance';
import { accumulateBar, BAR_LEFT, BAR_WIDTH, fillSampleTimes, IMAGE_H, STRIP_H, STRIP_W, STRIPS, type PixelModel, type TimeSharing } from '../lessons/motion-blur/model';
import type { AccumulationMode } from '../src/render/gpu/motion-blur';
import type { KitAccumulate } from './kit/accumulate';
import { expect, test } from './helpers';

const URL = 'e2e/kit/accumulate.html';
const SEED = 20261216;

async function openKit(page: Page): Promise<boolean> {
  await page.goto(URL);
  await page.waitForFunction(() => window.__kitAccumulate !== undefined);
  return page.evaluate(() => window.__kitAccumulate!.floatBlend);
}

test.describe('GPU passes match their CPU reference', () => {
  test(`motion-blur accumulation: blending and ping-pong, box and point pixels, 1 to 64 samples (seed ${SEED})`, async ({ page }) => {
    const floatBlend = await openKit(page);
    const base = await page.evaluate(() => window.__kitAccumulate!.memory());
    const modes: AccumulationMode[] = floatBlend ? ['blend', 'ping-pong'] : ['ping-pong'];
    test.info().annotations.push({ type: 'EXT_float_blend', description: String(floatBlend) });
    const cases: [number, TimeSharing, PixelModel, number][] = [
      [1, 'pixel', 'box', 7],
      [16, 'frame', 'box', 12],
      [64, 'pixel', 'box', 19.5],
      [64, 'pixel', 'point', 12],
    ];
    for (const mode of modes)
      for (const [n, sharing, pixel, travel] of cases) {
        await test.step(`${mode}, N = ${n}, times ${sharing}, ${pixel} pixels, travel ${travel} px`, async () => {
          const times = new Float32Array(n * STRIP_W * IMAGE_H);
          fillSampleTimes(times, n, STRIPS, STRIP_H, sharing, SEED + n, STRIP_W, IMAGE_H);
          const cpu = accumulateBar(new Float64Array(STRIP_W * IMAGE_H), times, n, STRIP_W, IMAGE_H, travel, pixel);
          const input = { width: STRIP_W, height: IMAGE_H, n, times: Array.from(times), left: BAR_LEFT, barWidth: BAR_WIDTH, travel, pixel, mode };
          const gpu: ReturnType<KitAccumulate['run']> = await page.evaluate((i) => window.__kitAccumulate!.run(i), input);
          expect(gpu.mode).toBe(mode);
          expect(gpu.precision, 'the accumulation runs in 32-bit floats').toBe('float');
          let off = 0;
          let worst = 0;
          let alphaWorst = 0;
          for (let i = 0; i < cpu.length; i++) {
            const d = Math.max(Math.abs(gpu.output[4 * i] - cpu[i]), Math.abs(gpu.output[4 * i + 1] - cpu[i]), Math.abs(gpu.output[4 * i + 2] - cpu[i]));
            worst = Math.max(worst, d);
            if (d > EPS32) off++;
            alphaWorst = Math.max(alphaWorst, Math.abs(gpu.output[4 * i + 3] - 1));
          }
          // Alpha sums 1/N per pass: it shows that every pass landed exactly once.
          expect(alphaWorst, 'alpha: Σ 1/N = 1').toBeLessThan(EPS32);
          if (pixel === 'box') expect(worst, 'max |GPU − CPU|').toBeLessThan(EPS32);
          else {
            expect(off, 'pixels where a sample fell on the other side of a pixel centre').toBeLessThanOrEqual(2);
            expect(worst).toBeLessThan(1 / n + EPS32);
          }
          // The picture is not trivial: the bar is there, and blurred.
          let lit = 0;
          for (let i = 0; i < cpu.length; i++) if (cpu[i] > 0.01) lit++;
          expect(lit).toBeGreaterThan(IMAGE_H * BAR_WIDTH);
        });
      }
    const after = await page.evaluate(() => window.__kitAccumulate!.memory());
    expect(after, 'every target, texture and geometry was disposed').toEqual(base);
  });
});
