/**
 * What is special about the BVH lesson: the tree's readouts follow the split
 * strategy and the leaf size; the traced queries count far fewer tests than
 * brute force and say whether the ring touches; the refit figure shows a tree
 * built curled swelling when the finger straightens; a link restores each state.
 */
import { expect, hashes, openLesson, readout, setParams, test } from './helpers';

const URL = 'lessons/bvh/';

/** The integers in a readout ("8 805 / 4 403" → [8805, 4403]; thin spaces group thousands). */
const ints = (s: string) => [...s.replace(/[\u2009 ](?=\d{3}\b)/g, '').matchAll(/\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));

test.describe('lesson bvh', () => {
  test('the tree follows strategy and leaf size, queries beat brute force, refit swells when built curled, links restore', async ({ page, context }) => {
    test.setTimeout(test.info().timeout * 2);

    // One page for all three steps: the build and query figures do not read t or restPose, so they open at their defaults.
    await openLesson(page, `${URL}?t=0.2&restPose=curled`, { reveal: false });

    await test.step('build: readouts of the default tree, then SAH and larger leaves change tree and pixels', async () => {
      expect(ints(await readout(page, 'build', 'triangles'))).toEqual([25600]);
      expect(ints(await readout(page, 'build', 'nodes / leaves'))).toEqual([8805, 4403]);
      expect(ints(await readout(page, 'build', 'tree depth'))).toEqual([16]);
      expect(await readout(page, 'build', 'build time (measured on this device)')).toMatch(/^\d+\.\d ms$/);
      const before = (await hashes(page, ['build'])).build;
      await setParams(page, { strategy: 'sah' });
      // SAH's tree is its own (a binary tree: 2·leaves − 1 nodes), and shallower than CENTER's 16 levels.
      const [sahNodes, sahLeaves] = ints(await readout(page, 'build', 'nodes / leaves'));
      expect(sahNodes).toBe(2 * sahLeaves - 1);
      expect(sahNodes).not.toBe(8805);
      expect(ints(await readout(page, 'build', 'tree depth'))[0]).toBeLessThan(16);
      const sah = (await hashes(page, ['build'])).build;
      expect(sah, 'SAH draws other boxes').not.toBe(before);
      await setParams(page, { leafSize: 32 });
      const [nodes, leaves] = ints(await readout(page, 'build', 'nodes / leaves'));
      expect(nodes).toBe(2 * leaves - 1);
      expect(leaves).toBeLessThan(sahLeaves);
      // Spheres around the same nodes hold more volume than the boxes.
      await setParams(page, { leafSize: 8, strategy: 'center', bounds: 'sphere' });
      const vol = await readout(page, 'build', 'volume of the 8 volumes drawn');
      const [boxV, sphereV, ratio] = ints(vol);
      expect(sphereV).toBeGreaterThan(boxV);
      expect(ratio).toBeCloseTo(2.49, 2);
    });

    await test.step('query: the ray and the ring test a few hundred boxes where brute force tests thousands or millions of triangles', async () => {
      await setParams(page, { strategy: 'center', leafSize: 8, bounds: 'box' });
      expect(await readout(page, 'query', 'first hit')).toMatch(/^t = \d\.\d{3}, triangle \d+$/);
      expect(ints(await readout(page, 'query', 'box tests'))).toEqual([27]);
      expect(ints(await readout(page, 'query', 'triangle tests'))).toEqual([19]);
      await setParams(page, { query: 'ring' });
      expect(await readout(page, 'query', 'ring touches the knot')).toBe('no');
      expect(ints(await readout(page, 'query', 'box-pair tests'))).toEqual([1249]);
      expect(ints(await readout(page, 'query', 'triangle-pair tests'))).toEqual([233]);
      expect(ints(await readout(page, 'query', 'brute force M₁·M₂')).at(-1)).toBe(25600 * 576);
      const apart = (await hashes(page, ['query'])).query;
      await setParams(page, { ringX: 1.2, ringY: 0 });
      expect(await readout(page, 'query', 'ring touches the knot')).toBe('yes');
      expect((await hashes(page, ['query'])).query, 'the ring moved and other boxes lit').not.toBe(apart);
      // The ray through the hole in the middle misses.
      await setParams(page, { query: 'ray', rayAz: 0, rayEl: 0 });
      expect(await readout(page, 'query', 'first hit')).toContain('misses');
      expect(ints(await readout(page, 'query', 'triangle tests'))).toEqual([0]);
    });

    await test.step('refit: built curled, the straightened finger’s boxes swell; built straight they do not; a link restores the picture', async () => {
      await page.evaluate(() => window.__lesson!.reveal('refit'));
      const [refitArea, rebuiltArea, areaRatio] = ints(await readout(page, 'refit', 'sum of box areas'));
      expect(refitArea).toBeGreaterThan(5 * rebuiltArea);
      expect(areaRatio).toBeGreaterThan(5);
      await expect(page.locator('figure[data-figure="refit"] .readout.emphasis')).toHaveCount(1);
      const [, , testsRatio] = ints(await readout(page, 'refit', 'box tests of 64'));
      expect(testsRatio).toBeGreaterThan(5);
      const curled = (await hashes(page, ['refit'])).refit;
      await setParams(page, { restPose: 'straight' });
      const [, , straightRatio] = ints(await readout(page, 'refit', 'sum of box areas'));
      expect(straightRatio).toBeLessThan(1.1);
      await expect(page.locator('figure[data-figure="refit"] .readout.emphasis')).toHaveCount(0);
      // Back to curled through the hook: the same pixels as the page opened from the link.
      await setParams(page, { restPose: 'curled', t: 0.7 });
      await setParams(page, { t: 0.2 });
      expect((await hashes(page, ['refit'])).refit).toBe(curled);
      const fresh = await context.newPage();
      await openLesson(fresh, `${URL}?t=0.2&restPose=curled`, { reveal: false });
      await fresh.evaluate(() => window.__lesson!.reveal('refit'));
      expect((await hashes(fresh, ['refit'])).refit).toBe(curled);
      await fresh.close();
    });
  });
});
