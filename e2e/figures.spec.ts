/**
 * Kit spec: async figures (e2e/kit/figures.ts). A figure whose factory waits
 * for an asset shows a loading state, `__lesson.ready` waits for it, and a
 * factory that fails shows a message in its figure while the page stays.
 */
import { expect, snapshots, test } from './helpers';

test('async figures: loading state, ready waits for the asset, a failure shows a message', async ({ page, guard }) => {
  guard.disabled = true; // the broken figure logs its error: checked below
  await page.goto('e2e/kit/figures.html');
  const slow = page.locator('figure[data-figure="slow"]');
  await expect(slow.locator('.figure-status')).toHaveText('Loading the figure…');
  await expect(slow).toHaveClass(/figure-loading/);
  const early = await page.evaluate(() => Promise.race([window.__lesson!.ready.then(() => 'ready'), new Promise((r) => setTimeout(() => r('waiting'), 400))]));
  expect(early, '__lesson.ready must wait for the asset').toBe('waiting');

  await page.evaluate(() => window.__kitRelease!());
  await page.evaluate(() => window.__lesson!.ready);
  await expect(slow).not.toHaveClass(/figure-loading/);
  await expect(slow.locator('.figure-status')).toHaveText('');
  const snaps = await snapshots(page);
  expect(snaps.slow.nonBackground, 'the loaded figure drew').toBeGreaterThan(0.001); // five small discs

  const before = snaps.slow.hash;
  await page.evaluate(() => window.__lesson!.setParam('count', 9));
  expect((await snapshots(page)).slow.hash, 'the loaded figure follows its parameters').not.toBe(before);

  const broken = page.locator('figure[data-figure="broken"]');
  await expect(broken.locator('.figure-status')).toContainText('could not be loaded');
  await expect(broken.locator('.figure-status')).toContainText('the mesh file is missing');
  expect(guard.problems.filter((p) => !/the mesh file is missing/.test(p.text)), guard.format()).toEqual([]);
});

test('lazy figures: far ones mount when revealed; off-screen and unrelated figures do not render', async ({ page, guard }) => {
  guard.disabled = true; // the broken figure logs its error: checked at the end
  await page.goto('e2e/kit/figures.html');
  await page.evaluate(() => window.__kitRelease!());
  await page.evaluate(() => window.__lesson!.ready);
  const mounted = () => page.evaluate(() => window.__lesson!.mounted());
  expect(await mounted(), 'the far figure is not mounted at load').not.toContain('other');

  const renders = (id: string) => page.evaluate((f) => window.__lesson!.info().figures[f]?.frameMs.count ?? -1, id);
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.evaluate(() => window.__lesson!.setParam('size', 14));
  await page.evaluate(() => window.__lesson!.reveal('other'));
  expect(await mounted()).toContain('other');
  const big = (await page.evaluate(() => window.__lesson!.snapshot(['other']))).other;

  // A parameter the figure never reads does not redraw it.
  await settle();
  const before = await renders('other');
  await page.evaluate(() => window.__lesson!.setParam('count', 3));
  await settle();
  expect(await renders('other'), 'changing count (read only by "slow") rendered "other"').toBe(before);

  // Off screen, a change it reads waits; back on screen, it is drawn.
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle();
  await settle();
  const offBefore = await renders('other');
  await page.evaluate(() => window.__lesson!.setParam('size', 4));
  await settle();
  expect(await renders('other'), 'an off-screen figure rendered').toBe(offBefore);
  await page.evaluate(() => window.__lesson!.reveal('other'));
  await settle();
  expect(await renders('other'), 'back on screen, the figure drew the change').toBeGreaterThan(offBefore);
  const small = (await page.evaluate(() => window.__lesson!.snapshot(['other']))).other;
  expect(small.hash).not.toBe(big.hash);
  expect(small.nonBackground).toBeLessThan(big.nonBackground);
  expect(guard.problems.filter((p) => !/the mesh file is missing/.test(p.text)), guard.format()).toEqual([]);
});
