/**
 * What is special about the kinematic chain lesson: the tip from the product
 * M₀M₁M₂M₃ · 0 against the slides' recursion (the readouts state both), the
 * skinning matrix of a joint that is the identity until a joint above it
 * turns, and a joint's matrices restored from a URL.
 */
import { expect, hashes, openLesson, params, readout, setParams, test } from './helpers';

const URL = 'lessons/skeleton/';
const IDENTITY = ['  1.00  0.00  0.00  0.00', '  0.00  1.00  0.00  0.00', '  0.00  0.00  1.00  0.00', '  0.00  0.00  0.00  1.00'].join('\n');

test.describe('lesson skeleton', () => {
  test('the chain’s tip against the slides’ form, C_j of a joint above and below a turned one, a joint restored from its URL', async ({ page }) => {
    await test.step('θ₀ = θ₁ = 90°: the tip is at (−1.4, 1); the slides’ recursion leaves it at (2.4, 0), as if nothing turned', async () => {
      await openLesson(page, `${URL}?theta0=90&theta1=90&theta2=0`, { reveal: false });
      expect(await readout(page, 'chain', 'tip p₃', false)).toBe('(−1.40, 1.00)');
      expect(await readout(page, 'chain', 'slides’ recursion: M₃', false)).toBe('(2.40, 0.00)');
      expect(await readout(page, 'chain', 'distance between them', false)).toBe(Math.hypot(3.8, 1).toFixed(3));
      // Only the root turned: the recursion never applies R₀, so its tip stays on the x axis.
      await setParams(page, { theta1: 0 });
      expect(await readout(page, 'chain', 'tip p₃', false)).toBe('(0.00, 2.40)');
      expect(await readout(page, 'chain', 'slides’ recursion: M₃', false)).toBe('(2.40, 0.00)');
      await setParams(page, { theta0: 0 });
      expect(await readout(page, 'chain', 'distance between them', false)).toBe('0.000');
      await expect(page.locator('figure[data-figure="chain"] .readout.emphasis')).toHaveCount(0);
      const on = (await hashes(page, ['chain'])).chain;
      await setParams(page, { theta2: 40 });
      const turned = (await hashes(page, ['chain'])).chain;
      expect(turned, 'turning θ₂ redraws the chain').not.toBe(on);
      await setParams(page, { slideForm: false });
      expect((await hashes(page, ['chain'])).chain, 'hiding the slides’ form redraws').not.toBe(turned);
    });

    await test.step('C_j is the identity at rest and for a joint outside the turned subtree; the turned joint’s C_j is not', async () => {
      await openLesson(page, `${URL}?chest=0&shoulder=0&elbow=0&hip=0&knee=0&neck=0&joint=leftElbow`, { reveal: false });
      expect(await readout(page, 'tree', 'C₅ = M_Global(5)', false)).toBe(IDENTITY);
      const before = (await hashes(page, ['tree'])).tree;
      await setParams(page, { chest: 30 });
      expect(await readout(page, 'tree', 'C₅ = M_Global(5)', false)).not.toBe(IDENTITY);
      // The rest frame of a level arm is a quarter turn, and M_Init does not change when the chest turns.
      expect(await readout(page, 'tree', 'M_Init(5) (bind pose)', false)).toContain('−1.00  0.00  0.00  1.45');
      expect((await hashes(page, ['tree'])).tree, 'the chest turns the upper body').not.toBe(before);
      await setParams(page, { joint: 'leftKnee' });
      expect(await readout(page, 'tree', 'C₁₁ = M_Global(11)', false)).toBe(IDENTITY);
    });

    await test.step('a link restores the joint and the pose', async () => {
      await openLesson(page, `${URL}?joint=rightKnee&knee=90&chest=0&hip=0`, { reveal: false });
      expect((await params(page)).joint).toBe('rightKnee');
      await expect(page.locator('figure[data-figure="tree"] select[data-param="joint"]')).toHaveValue('rightKnee');
      // The knee swings 90° about its own x: its local matrix's rotation block is a quarter turn about x.
      const local = await readout(page, 'tree', 'M′₁₄ (local', false);
      expect(local.split('\n')[1]).toBe('  0.00  0.00 −1.00  0.43');
    });
  });
});
