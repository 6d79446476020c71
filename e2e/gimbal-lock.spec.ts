/**
 * What is special about the gimbal-lock lesson: the degrees-of-freedom
 * readout drops to 2 exactly at a middle angle of ±90°, and there the
 * compensation δ turns the rings (the pixels change) while the object keeps
 * its orientation (the page's own readout, computed from the quaternions the
 * scene uses, stays at 0.0°); away from the lock the same δ moves the object.
 * The generic suite covers loading, controls, URL state, embeds and leaks;
 * the rig's geometry (ringFrames against gimbalAxes) is a Node test,
 * tests/lessons/gimbal-lock.rig.test.ts.
 */
import type { Page } from '@playwright/test';
import { expect, frame, hashes, openLesson, resetToDefaults, test } from './helpers';

const URL = 'lessons/gimbal-lock/';
const SEQUENCES = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

/** The text of a figure's readout, by its label. */
async function readout(page: Page, figure: string, label: string): Promise<{ value: string; emphasis: boolean }> {
  return page.evaluate(
    ([fig, want]) => {
      for (const r of document.querySelectorAll(`figure[data-figure="${fig}"] .readout`)) {
        if (r.querySelector('dt')?.textContent === want) {
          return { value: r.querySelector('dd')?.textContent ?? '', emphasis: r.classList.contains('emphasis') };
        }
      }
      throw new Error(`figure ${fig} has no readout "${want}"`);
    },
    [figure, label] as const,
  );
}

async function set(page: Page, values: Record<string, unknown>): Promise<void> {
  await page.evaluate((v) => {
    for (const [k, x] of Object.entries(v)) window.__lesson!.setParam(k, x);
  }, values);
  await frame(page);
}

/** Degrees in a readout such as "12.3°". */
const degrees = (text: string) => {
  const m = /^(-?\d+(?:\.\d+)?)°$/.exec(text.trim());
  if (!m) throw new Error(`not an angle in degrees: ${JSON.stringify(text)}`);
  return Number(m[1]);
};

test('the gimbal-lock lesson’s own cases: the embedded gimbal at lock, then the full page', async ({ page }) => {
  test.setTimeout(test.info().timeout * 3);
  // One embedded page for the three checks at lock: each step sets every angle it reads.
  // Embedded, only the gimbal figure is mounted, so each snapshot reads one canvas.
  await test.step('the embedded gimbal figure at lock: 2 degrees of freedom; δ turns the rings, not the object', async () => {
    await openLesson(page, `${URL}?embed=1&figure=gimbal`, { reveal: false });
    await test.step('the middle angle at ±90° leaves 2 degrees of freedom, anywhere else 3', async () => {
      expect(await readout(page, 'gimbal', 'degrees of freedom')).toEqual({ value: '3', emphasis: false });
      expect((await readout(page, 'gimbal', 'axes that coincide')).value).toBe('none');

      const before = await hashes(page);
      await set(page, { a2: 90 });
      expect(await readout(page, 'gimbal', 'degrees of freedom')).toEqual({ value: '2', emphasis: true });
      const pair = await readout(page, 'gimbal', 'axes that coincide');
      // The default order xyz is built with z outermost and x innermost.
      expect(pair).toEqual({ value: 'z (outer) and x (inner)', emphasis: true });
      expect((await hashes(page)).gimbal, 'the rig looks different at lock').not.toBe(before.gimbal);

      await set(page, { a2: -90 });
      expect((await readout(page, 'gimbal', 'degrees of freedom')).value).toBe('2');
      for (const a2 of [89, -89, 0]) {
        await set(page, { a2 });
        expect((await readout(page, 'gimbal', 'degrees of freedom')).value, `middle angle ${a2}°`).toBe('3');
      }
      // One click: the middle slider's ends are exactly the lock.
      const slider = page.locator('figure[data-figure="gimbal"] .param-control[data-param="a2"]');
      await slider.focus();
      await page.keyboard.press('End');
      await frame(page);
      expect((await page.evaluate(() => window.__lesson!.params)).a2).toBe(90);
      expect((await readout(page, 'gimbal', 'degrees of freedom')).value).toBe('2');
    });

    await test.step('at lock the compensation leaves the object where it is, for every order', async () => {
      for (const seq of SEQUENCES) {
        for (const a2 of [90, -90]) {
          // The same settings and readouts as set() and readout(), in one round trip per case.
          const r = await page.evaluate(
            async ({ seq, a2 }) => {
              const l = window.__lesson!;
              const read = (want: string) =>
                [...document.querySelectorAll('figure[data-figure="gimbal"] .readout')].find((e) => e.querySelector('dt')?.textContent === want)?.querySelector('dd')?.textContent ?? '';
              for (const [k, v] of Object.entries({ seq, a1: 30, a2, a3: 25, comp: 0 })) l.setParam(k, v);
              await l.frame();
              const dof = read('degrees of freedom');
              const moved: string[] = [];
              for (const comp of [40, -65]) {
                l.setParam('comp', comp);
                await l.frame();
                moved.push(read('δ moved the object by'));
              }
              return { dof, moved };
            },
            { seq, a2 },
          );
          expect(r.dof, `${seq} at ${a2}°`).toBe('2');
          for (const [i, comp] of [40, -65].entries()) {
            expect(degrees(r.moved[i]), `${seq} at ${a2}°, δ = ${comp}°: the object must not move`).toBe(0);
          }
        }
      }
    });

    await test.step('at lock the compensation still turns the rings (the pixels change)', async () => {
      for (const [seq, a2] of [['xyz', 90], ['XYZ', -90], ['zxy', 90]] as const) {
        await set(page, { seq, a1: 30, a2, a3: 25, comp: 0 });
        const still = (await hashes(page)).gimbal;
        await set(page, { comp: 40 });
        expect(degrees((await readout(page, 'gimbal', 'δ moved the object by')).value)).toBe(0);
        expect((await hashes(page)).gimbal, `${seq} at ${a2}°: δ must turn the rings`).not.toBe(still);
      }
    });
  });

  // One page at the default state for the checks that start from it; each step
  // starts from the defaults again, as a fresh load would.
  await test.step('the full page: Euler paths against slerp, and δ away from lock', async () => {
    await openLesson(page, URL, { reveal: false });

    await test.step('with the default keys the Euler path turns further than slerp, and the two objects differ midway', async () => {
      const euler = degrees((await readout(page, 'paths', 'Euler path turns in all')).value);
      const slerp = degrees((await readout(page, 'paths', 'slerp turns in all')).value);
      const between = degrees((await readout(page, 'paths', 'start → end (one turn)')).value);
      expect(slerp).toBeCloseTo(between, 0);
      expect(euler).toBeGreaterThan(slerp + 10);
      expect(degrees((await readout(page, 'paths', 'the two objects now differ by')).value)).toBeGreaterThan(10);
      // Both objects start and end together.
      for (const t of [0, 1]) {
        await set(page, { t });
        expect(degrees((await readout(page, 'paths', 'the two objects now differ by')).value), `t = ${t}`).toBe(0);
      }
    });

    await test.step('away from lock the same compensation moves the object', async () => {
      await resetToDefaults(page);
      for (const a2 of [35, 80, -60]) {
        await set(page, { seq: 'xyz', a2, comp: 0 });
        expect(degrees((await readout(page, 'gimbal', 'δ moved the object by')).value)).toBe(0);
        await set(page, { comp: 40 });
        const moved = degrees((await readout(page, 'gimbal', 'δ moved the object by')).value);
        expect(moved, `middle angle ${a2}°: δ = 40° must move the object`).toBeGreaterThan(1);
      }
    });

    await test.step('the compensated angles describe the same orientation: the slerp figure sees no turn between them', async () => {
      await resetToDefaults(page);
      // xyz at +90°: the compensation adds δ to the first and the third angle (lockCompensation).
      await set(page, { seq: 'xyz', from1: 30, from2: 90, from3: 25, to1: 70, to2: 90, to3: 65 });
      expect(degrees((await readout(page, 'paths', 'start → end (one turn)')).value)).toBe(0);
      await set(page, { to3: -15 });
      expect(degrees((await readout(page, 'paths', 'start → end (one turn)')).value)).toBeGreaterThan(1);
    });

    await test.step('interpolating 170° to −170° turns 340° by Euler angles and 20° by slerp', async () => {
      await resetToDefaults(page);
      await set(page, { seq: 'xyz', from1: 170, from2: 0, from3: 0, to1: -170, to2: 0, to3: 0 });
      expect(degrees((await readout(page, 'paths', 'Euler path turns in all')).value)).toBeCloseTo(340, 0);
      expect(degrees((await readout(page, 'paths', 'slerp turns in all')).value)).toBeCloseTo(20, 0);
      expect(degrees((await readout(page, 'paths', 'start → end (one turn)')).value)).toBeCloseTo(20, 0);
    });

    await test.step('another interpolation order keeps the two ends and slerp, and changes only the Euler path', async () => {
      await resetToDefaults(page);
      const read = async () => ({
        ends: (await readout(page, 'paths', 'start → end (one turn)')).value,
        slerp: (await readout(page, 'paths', 'slerp turns in all')).value,
        euler: (await readout(page, 'paths', 'Euler path turns in all')).value,
      });
      const before = await read();
      await set(page, { pathSeq: 'zyx' });
      const after = await read();
      expect(after.ends).toBe(before.ends);
      expect(after.slerp).toBe(before.slerp);
      expect(after.euler).not.toBe(before.euler);
      expect((await readout(page, 'paths', 'interpolated angles (zyx)')).value).toContain('→');
    });
  });
});
