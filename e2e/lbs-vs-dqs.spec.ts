/**
 * What is special about the lbs-vs-dqs lesson: the joint radius of the
 * twisted limb, read three ways (the formula √(1 − 2w(1−w)(1 − cos θ)), the
 * CPU-skinned mesh, the GPU-skinned mesh read back from a float target in
 * the figure itself) and agreeing; DQS's jump past 180°; the elbow's
 * volumes; the Show select redrawing and restoring from the URL.
 */
import type { Page } from '@playwright/test';
import { DEG } from '../src/core/angles';
import { lbsRadiusRatio } from '../src/core/skinning';
import { measure } from '../lessons/lbs-vs-dqs/model';
import { expect, frame, hashes, num, openLesson, params, readout, reveal, setParams, test } from './helpers';

const URL = 'lessons/lbs-vs-dqs/';

/** The GPU numbers in a figure's view headings: joint r′/r and max |GPU − CPU| per visible view, in order. */
async function gpu(page: Page, figure: string): Promise<{ title: string; radius: number; error: number }[]> {
  const boxes = page.locator(`figure[data-figure="${figure}"] .figure-heading:not([hidden])`);
  const out = [];
  for (const text of await boxes.allInnerTexts()) {
    const m = /GPU: joint r′\/r = ([\d.]+) · max \|GPU − CPU\| = ([\d.e+−-]+)/.exec(text);
    expect(m, `GPU note in "${text}"`).not.toBeNull();
    out.push({ title: text.split('\n')[0], radius: Number(m![1]), error: Number(m![2].replace('−', '-')) });
  }
  return out;
}

test.describe('lesson lbs-vs-dqs', () => {
  test('candy wrapper: formula, CPU and GPU radii agree; DQS jumps past 180°; the elbow’s volumes; Show restores from the URL (one page, then the link)', async ({ page }) => {
    test.setTimeout(test.info().timeout * 2);

    await test.step('at the default twist (170°) formula, CPU mesh and GPU pixels give the same joint radius', async () => {
      await openLesson(page, URL, { reveal: false });
      await reveal(page, 'twist');
      const formula = lbsRadiusRatio(0.5, 170 * DEG);
      expect(num(await readout(page, 'twist', 'LBS r′/r, formula'))).toBeCloseTo(formula, 3);
      expect(num(await readout(page, 'twist', 'LBS r′/r, measured (CPU)'))).toBeCloseTo(formula, 3);
      expect(num(await readout(page, 'twist', 'DQS r′/r, measured (CPU)'))).toBeCloseTo(1, 3);
      const [lbs, dqs] = await gpu(page, 'twist');
      expect(lbs.title).toContain('LBS');
      expect(lbs.radius).toBeCloseTo(formula, 3);
      expect(dqs.radius).toBeCloseTo(1, 3);
      // The figure compares its own GPU readback with src/core on the same Float32 bones.
      for (const v of [lbs, dqs]) expect(v.error, `${v.title}: max |GPU − CPU|`).toBeLessThan(1e-5);
    });

    await test.step('179° and 181°: LBS pinches alike, DQS turns the joint ring +89.5° then −89.5°', async () => {
      const seen: Record<number, string> = {};
      for (const twist of [179, 181]) {
        await setParams(page, { twist });
        expect(num(await readout(page, 'twist', 'LBS r′/r, measured (CPU)'))).toBeCloseTo(lbsRadiusRatio(0.5, 179 * DEG), 3);
        expect(num(await readout(page, 'twist', 'DQS turns the joint ring by'))).toBeCloseTo(twist === 179 ? 89.5 : -89.5, 1);
        const [lbs, dqs] = await gpu(page, 'twist');
        expect(lbs.radius).toBeCloseTo(0.009, 3);
        expect(dqs.radius).toBeCloseTo(1, 3);
        for (const v of [lbs, dqs]) expect(v.error).toBeLessThan(1e-5);
        seen[twist] = (await hashes(page, ['twist'])).twist;
      }
      expect(seen[179], 'the DQS limb flips its twist between 179° and 181°').not.toBe(seen[181]);
    });

    await test.step('the elbow: LBS loses volume and thins at the joint, DQS keeps both', async () => {
      await reveal(page, 'elbow');
      await setParams(page, { elbow: 90 });
      // The same limb skinned here in Node by src/core.
      const m = measure(1.6, 0, 90);
      expect(m.lbs.volume).toBeLessThan(0.96);
      expect(m.dqs.volume).toBeGreaterThan(0.999);
      expect(num(await readout(page, 'elbow', 'LBS volume / rest'))).toBeCloseTo(m.lbs.volume, 3);
      expect(num(await readout(page, 'elbow', 'DQS volume / rest'))).toBeCloseTo(m.dqs.volume, 3);
      // Bent, the LBS joint ring is an ellipse with half-axes 1 and cos 45°: its mean radius lies between.
      expect(m.lbs.radius).toBeGreaterThan(Math.SQRT1_2);
      expect(m.lbs.radius).toBeLessThan(1);
      expect(num(await readout(page, 'elbow', 'LBS joint r′/r'))).toBeCloseTo(m.lbs.radius, 3);
      const [lbs, dqs] = await gpu(page, 'elbow');
      expect(lbs.radius).toBeCloseTo(m.lbs.radius, 3);
      expect(dqs.radius).toBeCloseTo(1, 3);
    });

    await test.step('Show: one method at a time changes the picture, and a link restores it', async () => {
      await reveal(page, 'twist');
      await setParams(page, { twist: 120 });
      const both = (await hashes(page, ['twist'])).twist;
      await page.locator('figure[data-figure="twist"] select[data-param="show"]').selectOption('dqs');
      await frame(page);
      expect((await params(page)).show).toBe('dqs');
      const only = await gpu(page, 'twist');
      expect(only.map((v) => v.title)).toEqual([expect.stringContaining('DQS')]);
      const dqsOnly = (await hashes(page, ['twist'])).twist;
      expect(dqsOnly).not.toBe(both);
      await expect.poll(() => page.evaluate(() => location.search)).toContain('show=dqs');
      const link = await page.evaluate(() => location.href);
      await openLesson(page, link, { reveal: false });
      await reveal(page, 'twist');
      expect((await params(page)).show).toBe('dqs');
      expect((await params(page)).twist).toBe(120);
      expect((await hashes(page, ['twist'])).twist).toBe(dqsOnly);
    });
  });
});
