/**
 * What is special about the collisions lesson: the tunnel's verdict follows
 * the phase and the method (and the arrow keys on its canvas), the slides'
 * rule misses where conservative advancement does not, the response keeps
 * momentum and keeps energy only at e = 1, and the pairs figure counts the
 * pairs the groups allow and restores its time from the URL.
 */
import { expect, frame, hashes, openLesson, params, readout, reveal, setParams, test } from './helpers';

const URL = 'lessons/collisions/';

/** The readout whose label starts with `label` (another label may contain it further on). */
const startsWith = (label: string) => new RegExp(`^${label.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}`);

test.describe('lesson collisions', () => {
  test('tunnelling by phase and method, the keys on the tunnel canvas, the slides’ rule against conservative advancement, the response, the pairs', async ({ page }) => {
    await test.step('the tunnel: the default phase jumps the wall, another phase or the sweep finds it', async () => {
      await openLesson(page, URL, { reveal: false });
      await reveal(page, 'tunnel');
      expect(await readout(page, 'tunnel', startsWith('discrete'))).toBe('missed: passed through the wall');
      expect(await readout(page, 'tunnel', startsWith('P(miss) of discrete testing'))).toBe('0.550');
      const missed = (await hashes(page, ['tunnel'])).tunnel;
      await setParams(page, { phase: 0.2 });
      // Frame 3 at x = −r + 0.2·v·Δt = 0.033 m, inside −0.1 … 0.2 m.
      expect(await readout(page, 'tunnel', startsWith('discrete'))).toBe('found at sample 3, t = 0.073 s');
      const found = (await hashes(page, ['tunnel'])).tunnel;
      expect(found).not.toBe(missed);
      await setParams(page, { phase: 0.6, method: 'continuous' });
      // The sweep finds the contact at t = 2Δt, whatever the phase.
      expect(await readout(page, 'tunnel', startsWith('continuous'))).toBe('found at time of impact, t = 0.067 s');
      await expect.poll(() => page.evaluate(() => location.search)).toContain('method=continuous');
    });

    await test.step('the arrow keys on the focused tunnel canvas shift the frames and change the speed', async () => {
      await setParams(page, { method: 'discrete' });
      const canvas = page.locator('figure[data-figure="tunnel"] [data-stage] canvas');
      await canvas.focus();
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowUp');
      await frame(page);
      const p = await params(page);
      expect(p.phase).toBeCloseTo(0.65, 9);
      expect(p.speed).toBeCloseTo(20.5, 9);
    });

    await test.step('the slides’ rule jumps the band at 20 m/s; conservative advancement finds the wall; at 10 m/s both do', async () => {
      await openLesson(page, `${URL}?speed=20`, { reveal: false });
      await reveal(page, 'adaptive');
      expect(await readout(page, 'adaptive', startsWith('slides’ rule'))).toBe('missed: passed through the wall, 5 samples');
      expect(await readout(page, 'adaptive', startsWith('conservative advancement'))).toBe('found at sample 3, t = 0.067 s, 3 samples');
      expect(await readout(page, 'adaptive', startsWith('the slides’ rule can miss above'))).toBe('15.0 m/s = (e + 2r + h)/Δt');
      await setParams(page, { speed: 10 });
      expect(await readout(page, 'adaptive', startsWith('slides’ rule'))).toMatch(/^found at sample \d+/);
    });

    await test.step('the response keeps momentum always and energy only at e = 1; moving apart, no impulse', async () => {
      await openLesson(page, `${URL}?restitution=1`, { reveal: false });
      await reveal(page, 'response');
      expect(await readout(page, 'response', startsWith('momentum before → after'))).toBe('1.00 → 1.00 kg·m/s');
      expect(await readout(page, 'response', startsWith('kinetic energy before → after'))).toBe('9.50 → 9.50 J');
      const elastic = (await hashes(page, ['response'])).response;
      await setParams(page, { restitution: 0.8 });
      expect(await readout(page, 'response', startsWith('kinetic energy before → after'))).toBe('9.50 → 6.13 J');
      expect(await readout(page, 'response', startsWith('momentum before → after'))).toBe('1.00 → 1.00 kg·m/s');
      expect((await hashes(page, ['response'])).response).not.toBe(elastic);
      await setParams(page, { v2: 5 });
      expect(await readout(page, 'response', startsWith('impulse J'))).toBe('none: the balls already move apart');
    });

    await test.step('the pairs: groups cut 435 pairs to 300; a time in the URL restores the picture', async () => {
      await openLesson(page, `${URL}?bodies=30&groups=across&pairsTime=5`, { reveal: false });
      await reveal(page, 'pairs');
      expect(await readout(page, 'pairs', startsWith('all pairs N(N−1)/2'))).toBe('435');
      expect(await readout(page, 'pairs', startsWith('pairs the groups allow'))).toBe('300');
      const tests = Number(await readout(page, 'pairs', startsWith('box tests sweep and prune made')));
      expect(tests).toBeLessThan(300);
      const at5 = (await hashes(page, ['pairs'])).pairs;
      await setParams(page, { pairsTime: 6 });
      expect((await hashes(page, ['pairs'])).pairs).not.toBe(at5);
      await openLesson(page, `${URL}?bodies=30&groups=across&pairsTime=5`, { reveal: false });
      expect((await hashes(page, ['pairs'])).pairs).toBe(at5);
    });
  });
});
