/**
 * What is special about the slerp lesson: the shortest-path toggle, the
 * readouts that state slerp's numbers (half the rotation at t = ½, lerp's
 * shrinking quaternion), and the branch readout (great arc, nlerp fallback
 * for q0 ≈ q1, the antipodal case without the flip).
 */
import { expect, frame, hashes, openLesson, params, readout, resetToDefaults, reveal, setParams, test } from './helpers';

const URL = 'lessons/slerp/';

/** The number at the start of a readout such as "85.0°". */
const degrees = (s: string) => Number.parseFloat(s.replace('−', '-'));

test.describe('lesson slerp', () => {
  test('shortest path, the half-way point, nlerp lag, lerp shrinking and the method checkboxes, each opened from its own URL on one page', async ({ page }) => {
    test.setTimeout(test.info().timeout * 2);
    await test.step('the shortest-path toggle changes the params, the path taken and the pixels', async () => {
      await openLesson(page, `${URL}?angle=250`, { reveal: false });
      expect((await params(page)).shortestPath).toBe(true);
      expect(await readout(page, 'cover', 'slerp heads for')).toContain('−q₁');
      expect(degrees(await readout(page, 'cover', 'ω used'))).toBeCloseTo(55, 2);
      expect(degrees(await readout(page, 'compare', 'slerp turns in all'))).toBeCloseTo(110, 1);
      const before = await hashes(page);

      await page.locator('figure[data-figure="cover"] .param-control[data-param="shortestPath"]').click();
      await frame(page);
      expect((await params(page)).shortestPath).toBe(false);
      expect(await readout(page, 'cover', 'slerp heads for')).toBe('q₁');
      // The long way: ω = 250°/2 and the object turns the full 250°.
      expect(degrees(await readout(page, 'cover', 'ω used'))).toBeCloseTo(125, 2);
      expect(degrees(await readout(page, 'compare', 'slerp turns in all'))).toBeCloseTo(250, 1);
      const after = await hashes(page);
      for (const id of ['arc', 'compare', 'cover']) expect(after[id], `figure ${id} redrawn for the long arc`).not.toBe(before[id]);
      // The control in the other figure that lists the parameter follows.
      await expect(page.locator('figure[data-figure="compare"] .param-control[data-param="shortestPath"]')).not.toBeChecked();
      await expect.poll(() => page.evaluate(() => location.search)).toContain('shortestPath=0');
    });

    await test.step('at t = 0.5 slerp has turned exactly half the total; nlerp catches up there too', async () => {
      await openLesson(page, `${URL}?t=0.5`, { reveal: false });
      for (const angle of [170, 100, 300]) {
        await setParams(page, { angle, shortestPath: angle < 180 });
        const total = degrees(await readout(page, 'compare', 'slerp turns in all'));
        expect(total).toBeCloseTo(angle, 1);
        const half = degrees(await readout(page, 'compare', 'slerp: angle from q₀'));
        expect(half).toBeCloseTo(total / 2, 1);
        expect(degrees(await readout(page, 'compare', 'nlerp: angle from q₀'))).toBeCloseTo(total / 2, 1);
      }
    });

    await test.step('away from the middle nlerp lags slerp: ω = 90°, t = ¼ gives 36.9° against 45°', async () => {
      await openLesson(page, `${URL}?angle=180&t=0.25`, { reveal: false });
      expect(degrees(await readout(page, 'compare', 'slerp: angle from q₀'))).toBeCloseTo(45, 1);
      expect(degrees(await readout(page, 'compare', 'nlerp: angle from q₀'))).toBeCloseTo(36.9, 1);
    });

    await test.step('lerp’s quaternion shrinks to cos(ω/2) halfway', async () => {
      await openLesson(page, `${URL}?angle=180&t=0.5`, { reveal: false });
      expect(Number(await readout(page, 'arc', '|lerp q(t)|'))).toBeCloseTo(Math.SQRT1_2, 3);
      await setParams(page, { t: 0 });
      expect(Number(await readout(page, 'arc', '|lerp q(t)|'))).toBeCloseTo(1, 3);
    });

    // One page without a query for both: the second starts from the defaults again.
    await test.step('the method checkboxes and the branch readout, on the default page', async () => {
      await openLesson(page, URL, { reveal: false });
      await test.step('each method checkbox hides its object and samples; all off still draws the circle', async () => {
        await reveal(page, 'arc');
        const base = (await hashes(page, ['arc'])).arc;
        const seen = new Set([base]);
        for (const name of ['showLerp', 'showNlerp', 'showSlerp']) {
          await setParams(page, { showLerp: true, showNlerp: true, showSlerp: true, [name]: false });
          const h = (await hashes(page, ['arc'])).arc;
          expect(seen.has(h), `${name} off gives a picture of its own`).toBe(false);
          seen.add(h);
        }
        await setParams(page, { showLerp: false, showNlerp: false, showSlerp: false });
        const snap = await page.evaluate(() => window.__lesson!.snapshot(['arc']).arc);
        expect(snap.nonBackground).toBeGreaterThan(0.01);
      });

      await test.step('the branch readout: great arc, the nlerp fallback when q0 ≈ q1, the antipodal case', async () => {
        await resetToDefaults(page);
        const branch = () => readout(page, 'cover', 'slerp branch');
        const emphasised = () => page.locator('figure[data-figure="cover"] .readout.emphasis').count();
        expect(await branch()).toBe('great arc');
        expect(await emphasised()).toBe(0);
        for (const angle of [0, 0.1]) {
          await setParams(page, { angle });
          expect(await branch(), `rotation ${angle}°`).toBe('nearly parallel: nlerp fallback');
          expect(await readout(page, 'arc', 'slerp branch')).toBe('nearly parallel: nlerp fallback');
          expect(await emphasised()).toBe(1);
        }
        // Just above the threshold (ω ≈ 0.081°, rotations of about 0.16°) the formula is used.
        await setParams(page, { angle: 0.2 });
        expect(await branch()).toBe('great arc');
        // A full turn is the identity: with the flip it falls back too; without it, q1 = −q0.
        await setParams(page, { angle: 360 });
        expect(await branch()).toBe('nearly parallel: nlerp fallback');
        await setParams(page, { shortestPath: false });
        expect(await branch()).toContain('antipodal: arc not unique');
        await setParams(page, { angle: 359.9 });
        expect(await branch()).toContain('nearly antipodal');
      });
    });
  });
});
