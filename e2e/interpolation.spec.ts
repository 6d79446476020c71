/**
 * What is special about the interpolation lesson: speed is flat only with
 * arc length on, kinked handles make the piecewise joins C⁰, coincident key
 * times are a jump, the degree shows only its attractors, the arm shrinks only
 * when its endpoint is interpolated, keyframes can be dragged on the canvas
 * (in both figures that show them), and keys can be added and removed.
 */
import { expect, openLesson, params, reveal, test } from './helpers';

const LESSON = 'lessons/interpolation/';

/** The min and max speed the arc-length plot's text alternative reports. */
async function speedRange(page: import('@playwright/test').Page): Promise<[number, number]> {
  // Plots are made when their figure mounts.
  await reveal(page, 'arclength');
  const text = await page.locator('[data-plot="arc-speed"] .plot-summary').textContent();
  const nums = (text ?? '').match(/-?\d+\.\d+/g)?.map(Number) ?? [];
  expect(nums.length, `plot summary "${text}"`).toBeGreaterThanOrEqual(2);
  return [nums[0], nums[1]];
}

test('the interpolation lesson’s own cases, each opened from its own URL on one page', async ({ page, guard }) => {
  test.setTimeout(test.info().timeout * 2);
  await test.step('speed is flat only when moving by arc length', async () => {
    await openLesson(page, `${LESSON}?samples=200`, { reveal: false });
    const [lo, hi] = await speedRange(page);
    expect((hi - lo) / hi).toBeGreaterThan(0.3);
    await page.evaluate(() => window.__lesson!.setParam('constantSpeed', true));
    const [lo2, hi2] = await speedRange(page);
    expect((hi2 - lo2) / hi2).toBeLessThan(0.05);
    // The piecewise figure, on the same page load: turned handles break the C¹ joins.
    await reveal(page, 'piecewise');
    const joins = page.locator('#figure-piecewise .readout dd').nth(1);
    await expect(joins).toHaveText('C¹');
    await page.evaluate(() => window.__lesson!.setParam('kink', 30));
    await expect(joins).toHaveText('C⁰');
    await expect(page.locator('[data-plot="piecewise-velocity"] .plot-summary')).toContainText('jumps at every inner key');
    await page.evaluate(() => window.__lesson!.setParam('ease', 'easeInOut'));
    await expect(page.locator('[data-plot="piecewise-velocity"] .plot-summary')).toContainText('falls to zero');
    // The chord plot reports the shortfall of the table in use.
    await expect(page.locator('[data-plot="arc-chords"] .plot-summary')).toContainText('with 200 chords it is 0.00 % short');
  });

  await test.step('coincident key times are a jump, not an error', async () => {
    await openLesson(page, `${LESSON}?keys=0,0,0;0.5,-0.5,0.5;0.5,0.5,-0.5;1,0,0&t=0.5`);
    expect(await page.locator('.notice').count()).toBe(0);
    // At the shared time the later key holds.
    await expect(page.locator('#figure-keyframes .readout dd').first()).toHaveText('(0.50, −0.50)'); // readouts use the true minus sign (src/ui/format.ts)
    await page.evaluate(() => window.__lesson!.setParam('t', 0.499));
    await expect(page.locator('#figure-keyframes .readout dd').first()).toHaveText('(−0.50, 0.50)');
    guard.expectClean();
  });

  await test.step('the degree shows only the attractors it uses', async () => {
    await openLesson(page, `${LESSON}?degree=2`, { reveal: false });
    const rows = page.locator('#figure-bezier .points-row');
    await expect(rows).toHaveCount(7);
    await expect(page.locator('#figure-bezier .points-row:visible')).toHaveCount(3);
    await page.evaluate(() => window.__lesson!.setParam('degree', 5));
    await expect(page.locator('#figure-bezier .points-row:visible')).toHaveCount(6);
  });

  await test.step('interpolating the endpoint shrinks the arm; the angle does not', async () => {
    await openLesson(page, `${LESSON}?armFrom=0&armTo=180&t=0.5`, { reveal: false });
    const length = page.locator('#figure-arm .readout dd');
    await expect(length).toHaveText('0.00');
    await expect(page.locator('#figure-arm .readout')).toHaveClass(/emphasis/);
    await page.evaluate(() => window.__lesson!.setParam('armMode', 'angle'));
    await expect(length).toHaveText('1.00');
  });

  await test.step('a keyframe dragged on the canvas moves, and the URL keeps it; Add key and Remove key by keyboard, within 2–6 keys', async () => {
    await openLesson(page, LESSON, { reveal: false });
    await reveal(page, 'keyframes');
    const before = (await params(page)).keys as number[][];
    const canvas = page.locator('#figure-keyframes .figure-stage canvas');
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    // Key 2 in world coordinates → pixels of the space view (top part of the canvas).
    const spot = await page.evaluate(() => {
      const c = document.querySelector('#figure-keyframes .figure-stage canvas')!.getBoundingClientRect();
      const th = Math.round(Math.min(90, Math.max(56, c.height * 0.2)));
      const h = c.height - th;
      const upp = Math.max(2.2 / c.width, 2.2 / h);
      const k = window.__lesson!.params.keys as number[][];
      return { x: c.width / 2 + k[1][1] / upp, y: h / 2 - k[1][2] / upp };
    });
    await page.mouse.move(box.x + spot.x, box.y + spot.y);
    await page.mouse.down();
    await page.mouse.move(box.x + spot.x + 40, box.y + spot.y + 30, { steps: 4 });
    await page.mouse.up();
    const after = (await params(page)).keys as number[][];
    expect(after[1][1]).toBeGreaterThan(before[1][1] + 0.05);
    expect(after[1][2]).toBeLessThan(before[1][2] - 0.05);
    await expect.poll(() => page.evaluate(() => location.search)).toContain('keys=');

    // The piecewise figure edits the same list: drag key 3 there.
    await reveal(page, 'piecewise');
    const pwCanvas = page.locator('#figure-piecewise .figure-stage canvas');
    const pwBox = (await pwCanvas.boundingBox())!;
    const pwSpot = await page.evaluate(() => {
      const c = document.querySelector('#figure-piecewise .figure-stage canvas')!.getBoundingClientRect();
      // The path view: the left 64 % when the canvas is wide (scene-piecewise.ts layout), else the top 64 %.
      const wide = c.width >= 1.3 * c.height;
      const w = wide ? Math.round(c.width * 0.64) - 2 : c.width;
      const h = wide ? c.height : Math.round(c.height * 0.64) - 2;
      const upp = Math.max(2.2 / w, 2.2 / h);
      const k = window.__lesson!.params.keys as number[][];
      return { x: w / 2 + k[2][1] / upp, y: h / 2 - k[2][2] / upp };
    });
    const mid = (await params(page)).keys as number[][];
    await page.mouse.move(pwBox.x + pwSpot.x, pwBox.y + pwSpot.y);
    await page.mouse.down();
    await page.mouse.move(pwBox.x + pwSpot.x - 30, pwBox.y + pwSpot.y + 30, { steps: 4 });
    await page.mouse.up();
    const moved = (await params(page)).keys as number[][];
    expect(moved[2][1]).toBeLessThan(mid[2][1] - 0.05);
    expect(moved[2][0]).toBe(mid[2][0]);

    // On the same page: Add key and Remove key, by keyboard, within 2–6 keys, and the URL keeps it.
    await page.evaluate(() => window.__lesson!.setParam('keys', (window.__lesson!.schema.keys as { default: unknown }).default));

    const fig = page.locator('#figure-keyframes');
    const add = fig.locator('[data-points-add="keys"]'), remove = fig.locator('[data-points-remove="keys"]');
    await add.focus();
    await page.keyboard.press('Enter');
    // The new key falls halfway across the longest gap in time (0.2 to 0.75).
    expect(((await params(page)).keys as number[][]).map((k) => k[0])).toEqual([0, 0.2, 0.48, 0.75, 1]);
    await expect(fig.locator('.points-row')).toHaveCount(5);
    await expect.poll(() => page.evaluate(() => location.search)).toContain('0.48,');
    await page.keyboard.press('Enter');
    await page.keyboard.press('Enter');
    expect(((await params(page)).keys as number[][]).length).toBe(6);
    await expect(add).toHaveAttribute('aria-disabled', 'true');
    await expect(add).toBeFocused();
    await remove.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('Enter');
    expect(((await params(page)).keys as number[][]).length).toBe(2);
    await expect(remove).toHaveAttribute('aria-disabled', 'true');
    await expect(remove).toHaveText('Remove key 2');
    await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('keys'))).toBe('0,-0.85,-0.55;0.2,-0.45,0.6');
    await page.reload();
    await page.waitForFunction(() => !!window.__lesson);
    expect(((await params(page)).keys as number[][]).length).toBe(2);
  });
});
