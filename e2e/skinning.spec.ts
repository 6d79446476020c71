/**
 * What is special about the skinning lesson: a vertex's joints and convex
 * weights in the readouts, the standing rest pose leaking weights across
 * branches, method B's equal weights, picking a vertex by a click on the
 * skin, and the pose redrawing both figures.
 */
import type { Page } from '@playwright/test';
import { expect, frame, hashes, openLesson, params, readout, reveal, setParams, test } from './helpers';

const URL = 'lessons/skinning/';

/** The weights listed in the vertex readout ("chest 0.517 · pelvis 0.483" → [0.517, 0.483]) and their joints. */
async function influences(page: Page): Promise<{ joints: string[]; weights: number[] }> {
  const parts = (await readout(page, 'weights', 'its joints j(k)')).split(' · ');
  return {
    joints: parts.map((s) => s.replace(/ [0-9.]+$/, '')),
    weights: parts.map((s) => Number(s.slice(s.lastIndexOf(' ') + 1))),
  };
}

const leaks = async (page: Page) => Number((await readout(page, 'weights', 'across branches')).split(' ')[0]);

test.describe('lesson skinning', () => {
  test('convex weights per vertex, leaks in the standing rest pose, method B’s equal weights, picking a vertex by a click, the pose redrawing', async ({ page }) => {
    await test.step('the torso vertex under the arm: chest and pelvis when spread, the arm bone when standing', async () => {
      await openLesson(page, URL, { reveal: false });
      const spread = await influences(page);
      expect(spread.joints).toEqual(['chest', 'pelvis']);
      expect(spread.weights.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 3);
      expect(await readout(page, 'weights', 'Σ w_k')).toBe('1.000');
      const spreadLeaks = await leaks(page);
      await setParams(page, { restPose: 'standing' });
      const standing = await influences(page);
      expect(standing.joints[0]).toBe('left shoulder');
      expect(Number(await readout(page, 'weights', 'weight of the left shoulder here'))).toBeCloseTo(standing.weights[0], 3);
      expect(await leaks(page), 'the standing pose shares bones across branches').toBeGreaterThan(5 * spreadLeaks);
    });

    await test.step('method B with a wide envelope: every listed bone has the same weight, 1/count', async () => {
      await setParams(page, { restPose: 'spread', method: 'envelope', radius: 0.4 });
      const b = await influences(page);
      expect(b.weights.length).toBeGreaterThan(1);
      for (const w of b.weights) expect(w).toBeCloseTo(1 / b.weights.length, 3);
    });

    await test.step('a click on the skin picks the vertex under it, and a link restores it', async () => {
      await setParams(page, { method: 'nearest' });
      await reveal(page, 'weights');
      const before = (await params(page)).vertex;
      const canvas = page.locator('figure[data-figure="weights"] canvas');
      const box = (await canvas.boundingBox())!;
      // The rest view is the left half at every width; its middle is the body's centre, on the pelvis.
      await canvas.click({ position: { x: box.width / 4, y: box.height / 2 } });
      await frame(page);
      const picked = (await params(page)).vertex;
      expect(picked).not.toBe(before);
      expect(await readout(page, 'weights', `vertex ${picked} (torso)`)).toContain('pelvis');
      await expect.poll(() => page.evaluate(() => location.search)).toContain(`vertex=${picked}`);
      await openLesson(page, `${URL}?vertex=${picked}&restPose=standing`, { reveal: false });
      expect((await params(page)).vertex).toBe(picked);
      await expect(page.locator('figure[data-figure="weights"] select[data-param="restPose"]')).toHaveValue('standing');
    });

    await test.step('the pose redraws both figures; the joint choice recolours the heat map', async () => {
      await openLesson(page, URL);
      const a = await hashes(page, ['rigid', 'weights']);
      await setParams(page, { elbow: 120 });
      const b = await hashes(page, ['rigid', 'weights']);
      expect(b.rigid).not.toBe(a.rigid);
      expect(b.weights).not.toBe(a.weights);
      await setParams(page, { joint: 'leftElbow' });
      expect((await hashes(page, ['weights'])).weights).not.toBe(b.weights);
    });
  });
});
