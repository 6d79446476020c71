/**
 * What is special about the kinematic chain lesson: the tip from the product
 * M₀M₁M₂M₃ · 0 against the slides' recursion (the readouts state both), the
 * skinning matrix of a joint that is the identity until a joint above it
 * turns, and a joint's matrices restored from a URL.
 */
import type { Page } from '@playwright/test';
import { expect, frame, hashes, openLesson, params, test } from './helpers';

const URL = 'lessons/skeleton/';
const IDENTITY = ['  1.00  0.00  0.00  0.00', '  0.00  1.00  0.00  0.00', '  0.00  0.00  1.00  0.00', '  0.00  0.00  0.00  1.00'].join('\n');

async function readout(page: Page, figure: string, label: string): Promise<string> {
  const item = page.locator(`figure[data-figure="${figure}"] .readout`).filter({ has: page.locator('dt', { hasText: label }) });
  await expect(item, `${figure}: readout "${label}"`).toHaveCount(1);
  return (await item.locator('dd').textContent()) ?? '';
}

async function set(page: Page, values: Record<string, unknown>): Promise<void> {
  await page.evaluate((v) => {
    for (const [k, x] of Object.entries(v)) window.__lesson!.setParam(k, x);
  }, values);
  await frame(page);
}

test.describe('lesson skeleton', () => {
  test('the chain’s tip against the slides’ form, C_j of a joint above and below a turned one, a joint restored from its URL', async ({ page }) => {
    await test.step('θ₀ = θ₁ = 90°: the tip is at (−1.4, 1); the slides’ recursion leaves it at (2.4, 0), as if nothing turned', async () => {
      await openLesson(page, `${URL}?theta0=90&theta1=90&theta2=0`, { reveal: false });
      expect(await readout(page, 'chain', 'tip p₃')).toBe('(−1.40, 1.00)');
      expect(await readout(page, 'chain', 'slides’ recursion: M₃')).toBe('(2.40, 0.00)');
      expect(await readout(page, 'chain', 'distance between them')).toBe(Math.hypot(3.8, 1).toFixed(3));
      // Only the root turned: the recursion never applies R₀, so its tip stays on the x axis.
      await set(page, { theta1: 0 });
      expect(await readout(page, 'chain', 'tip p₃')).toBe('(0.00, 2.40)');
      expect(await readout(page, 'chain', 'slides’ recursion: M₃')).toBe('(2.40, 0.00)');
      await set(page, { theta0: 0 });
      expect(await readout(page, 'chain', 'distance between them')).toBe('0.000');
      await expect(page.locator('figure[data-figure="chain"] .readout.emphasis')).toHaveCount(0);
      const on = (await hashes(page, ['chain'])).chain;
      await set(page, { theta2: 40 });
      const turned = (await hashes(page, ['chain'])).chain;
      expect(turned, 'turning θ₂ redraws the chain').not.toBe(on);
      await set(page, { slideForm: false });
      expect((await hashes(page, ['chain'])).chain, 'hiding the slides’ form redraws').not.toBe(turned);
    });

    await test.step('C_j is the identity at rest and for a joint outside the turned subtree; the turned joint’s C_j is not', async () => {
      await openLesson(page, `${URL}?chest=0&shoulder=0&elbow=0&hip=0&knee=0&neck=0&joint=leftElbow`, { reveal: false });
      expect(await readout(page, 'tree', 'C₅ = M_Global(5)')).toBe(IDENTITY);
      const before = (await hashes(page, ['tree'])).tree;
      await set(page, { chest: 30 });
      expect(await readout(page, 'tree', 'C₅ = M_Global(5)')).not.toBe(IDENTITY);
      // The rest frame of a level arm is a quarter turn, and M_Init does not change when the chest turns.
      expect(await readout(page, 'tree', 'M_Init(5) (bind pose)')).toContain('−1.00  0.00  0.00  1.45');
      expect((await hashes(page, ['tree'])).tree, 'the chest turns the upper body').not.toBe(before);
      await set(page, { joint: 'leftKnee' });
      expect(await readout(page, 'tree', 'C₁₁ = M_Global(11)')).toBe(IDENTITY);
    });

    await test.step('a link restores the joint and the pose', async () => {
      await openLesson(page, `${URL}?joint=rightKnee&knee=90&chest=0&hip=0`, { reveal: false });
      expect((await params(page)).joint).toBe('rightKnee');
      await expect(page.locator('figure[data-figure="tree"] select[data-param="joint"]')).toHaveValue('rightKnee');
      // The knee swings 90° about its own x: its local matrix's rotation block is a quarter turn about x.
      const local = await readout(page, 'tree', 'M′₁₄ (local');
      expect(local.split('\n')[1]).toBe('  0.00  0.00 −1.00  0.43');
    });
  });
});
