/**
 * The TAA lesson's GPU resolve (src/render/gpu/resolve.frag.glsl) against
 * its CPU reference resolve() in src/core/taa.ts: the kit page
 * (e2e/kit/resolve.ts) gets the same seeded current, history and velocity
 * images as the CPU, in the core's order (row 0 at the top); it flips them
 * to GL's order, resolves and flips the float readback back.
 *
 * The inputs cover every branch: flat blocks (a zero-extent box, so a clip
 * goes to the centre), pixels whose previous position is off the frame (no
 * history), histories inside and outside the box, fractional velocities.
 *
 * Tolerances (max abs error, GPU in float32 vs CPU in Float64, values in [−1, 3]):
 *   float target  TOL32 = 1e-5 (float32 rounding of a few dozen operations on values below 4)
 *   half target   |cpu| · 2⁻¹¹ + TOL32 (round to nearest, 11-bit significand)
 */
import type { Page } from '@playwright/test';
import { createRandom } from '../src/core/random';
import { TAA_MODES, resolve, type TaaMode } from '../src/core/taa';
import type { KitResolve, ResolveInput } from './kit/resolve';
import { expect, test } from './helpers';

const URL = 'e2e/kit/resolve.html';
const SEED = 20261216;
const W = 24;
const H = 16;
const TOL32 = 1e-5;
const HALF_REL = 2 ** -11;

/** Seeded inputs, rounded to float32 (what the textures hold). */
function inputs(seed: number): { current: Float32Array; history: Float32Array; velocity: Float32Array } {
  const r = createRandom(seed);
  const current = new Float32Array(W * H * 4);
  const history = new Float32Array(W * H * 4);
  const velocity = new Float32Array(W * H * 2);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = 4 * (y * W + x);
      // A flat block in the left third: its neighbourhood box has zero extent.
      const flat = x < W / 3;
      for (let c = 0; c < 4; c++) {
        current[k + c] = flat ? [0.25, 0.5, 0.75, 1][c] : r.range(0, 1);
        history[k + c] = r.range(-0.5, 2);
      }
      // A third of the histories sit exactly on the current colour (inside every box).
      if (r.next() < 0.3) for (let c = 0; c < 4; c++) history[k + c] = current[k + c];
      const v = 2 * (y * W + x);
      const still = r.next() < 0.25;
      velocity[v] = still ? 0 : r.range(-4, 4);
      velocity[v + 1] = still ? 0 : r.range(-4, 4);
    }
  }
  return { current, history, velocity };
}

async function openKit(page: Page): Promise<KitResolve['renderable']> {
  await page.goto(URL);
  await page.waitForFunction(() => window.__kitResolve !== undefined);
  return page.evaluate(() => window.__kitResolve!.renderable);
}

test('TAA lesson resolve: GPU against CPU in five modes (seed ' + SEED + ')', async ({ page }) => {
  const renderable = await openKit(page);
  expect(renderable).toContain('float');
  const base = await page.evaluate(() => window.__kitResolve!.memory());
  const { current, history, velocity } = inputs(SEED);
  const alpha = 0.125;
  const gamma = 1;
  const cases: { mode: TaaMode; precision: 'float' | 'half' }[] = [
    ...TAA_MODES.map((mode) => ({ mode, precision: 'float' as const })),
    { mode: 'ycocg-clip', precision: 'half' },
  ];
  for (const c of cases) {
    const cpu = new Float64Array(W * H * 4);
    const mask = new Uint8Array(W * H);
    resolve(cpu, current, history, velocity, W, H, alpha, c.mode, gamma, mask);
    // Every branch is taken: history kept, moved by the mode (not under 'none'), absent.
    const counts = [0, 0, 0];
    for (const m of mask) counts[m]++;
    expect(counts[0], `${c.mode}: pixels whose history was kept`).toBeGreaterThan(20);
    expect(counts[2], `${c.mode}: pixels without history`).toBeGreaterThan(5);
    if (c.mode !== 'none') expect(counts[1], `${c.mode}: pixels whose history was moved`).toBeGreaterThan(20);
    const input: ResolveInput = {
      width: W,
      height: H,
      current: Array.from(current),
      history: Array.from(history),
      velocity: Array.from(velocity),
      alpha,
      mode: c.mode,
      gamma,
      precision: c.precision,
    };
    const run = await page.evaluate((i) => window.__kitResolve!.run(i), input);
    expect(run.precision).toBe(c.precision);
    expect(run.output).toHaveLength(W * H * 4);
    let maxAbs = 0;
    let excess = -Infinity;
    let at = -1;
    for (let i = 0; i < cpu.length; i++) {
      const d = Math.abs(run.output[i] - cpu[i]);
      const allowed = c.precision === 'float' ? TOL32 : Math.abs(cpu[i]) * HALF_REL + TOL32;
      if (d > maxAbs) maxAbs = d;
      if (d - allowed > excess) {
        excess = d - allowed;
        at = i;
      }
    }
    const px = at >> 2;
    console.log(`resolve ${c.mode} (${c.precision}): max abs error GPU vs CPU ${maxAbs.toExponential(2)}; mask kept/moved/none ${counts.join('/')}`);
    expect(excess, `${c.mode} ${c.precision}: worst at pixel (${px % W}, ${Math.floor(px / W)}) channel ${at & 3}`).toBeLessThanOrEqual(0);
  }
  expect(await page.evaluate(() => window.__kitResolve!.memory())).toEqual(base);
});
