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
 *
 * The second test checks the lesson's world drawn on the GPU (TaaScenePass:
 * jittered colour pass, velocity pass from the matrices) against
 * renderFrame() in lessons/taa/model.ts, and the whole pipeline (scene pass →
 * resolve over the replay of one t) against runReplay(). A point-sampled
 * shape edge decides a pixel by which side of it the sample falls: float32
 * positions (and the rasteriser's sub-pixel grid) may put a sample lying
 * within a hair of an edge on the other side, so such a pixel may differ
 * when the CPU colour a BOUNDARY step away from the sample equals the GPU's.
 */
import type { Page } from '@playwright/test';
import { createRandom } from '../src/core/random';
import { TAA_MODES, resolve, type TaaMode } from '../src/core/taa';
import { colourAtPoint, DISC_R, DISC_Y, discXAt, frameAt, H as FH, jitterAt, panAt, renderFrame, runReplay, W as FW, type ResolveParams, type WorldParams } from '../lessons/taa/model';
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

/** Float32 bytes from the kit page's base64. */
function floats(b64: string): Float32Array {
  const bytes = Uint8Array.from(Buffer.from(b64, 'base64'));
  return new Float32Array(bytes.buffer);
}

function errors(a: ArrayLike<number>, b: ArrayLike<number>): { mean: number; max: number; over: number } {
  let sum = 0;
  let max = 0;
  let over = 0;
  for (let i = 0; i < b.length; i++) {
    const d = Math.abs(a[i] - b[i]);
    sum += d;
    max = Math.max(max, d);
    if (d > 1e-2) over++;
  }
  return { mean: sum / b.length, max, over };
}

/** How near (px) a sample may lie to a shape's edge for its pixel to be called a boundary pixel. */
const BOUNDARY = 0.01;
const COLOUR_TOL = 1e-3;
/**
 * The GPU resolve of the GPU's own frames against the core resolve of the
 * same frames: float history TOL32 (as above); half history: each frame
 * rounds the history (values in [0, 1]) by at most 2⁻¹², and the blend keeps
 * (1 − α) of the error so far, so the error stays below 2⁻¹²/α where the
 * check never enlarges a difference ('none', the clamps: both 1-Lipschitz per
 * channel). A clip is not: it moves the history along the line to the box
 * centre, and in a box thin in one channel a small change across the wide
 * channels changes that line's scale, so it gets twice the bound (measured
 * 1.2× over 44 frames of the swinging disc).
 */
const sameTolerance = (history: 'float' | 'half', alpha: number, mode: TaaMode) =>
  history === 'float' ? TOL32 : (mode === 'ycocg-clip' || mode === 'variance-clip' ? 2 : 1) * 2 ** -12 / alpha + TOL32;
/**
 * Mean abs error of the whole pipeline against runReplay: everything but the
 * edge ties (under 1 % of the pixels a frame, each off by up to a colour's
 * full contrast, weighted α and spread by the reprojection) is within the
 * bound above; measured 8.9e-4 with a half history.
 */
const MEAN_TOL = 2e-3;
const VELOCITY_TOL = 1e-4;
const STEPS = [
  [BOUNDARY, 0],
  [-BOUNDARY, 0],
  [0, BOUNDARY],
  [0, -BOUNDARY],
];

function sameColour(a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): boolean {
  for (let c = 0; c < 4; c++) if (!(Math.abs(a[i + c] - b[j + c]) <= COLOUR_TOL)) return false;
  return true;
}

/** The CPU velocity at screen point (sx, sy) of frame n: the disc's motion inside it, the wall's outside. */
function velocityAt(p: WorldParams, n: number, sx: number, sy: number): number {
  const ex = sx - discXAt(p, n);
  const ey = sy - DISC_Y;
  return ex * ex + ey * ey < DISC_R * DISC_R ? discXAt(p, n) - discXAt(p, n - 1) : -(panAt(p, n) - panAt(p, n - 1));
}

test('TAA lesson scene on the GPU: jittered colour and matrix velocity against renderFrame, and the whole pipeline against runReplay', async ({ page }) => {
  await openKit(page);
  const base = await page.evaluate(() => window.__kitResolve!.memory());
  const worlds: WorldParams[] = [
    { motion: 'static', speed: 2, jitter: true },
    { motion: 'pan', speed: 2.25, jitter: true },
    { motion: 'object', speed: 2, jitter: true },
  ];
  const frames = [0, 75, 78, 239];
  const cpu = new Float32Array(4 * FW * FH);
  const cpuVelocity = new Float32Array(2 * FW * FH);
  const at = new Float32Array(4);
  const jit = new Float64Array(2);

  await test.step('colour and velocity of each motion, jittered, against renderFrame', async () => {
    for (const world of worlds) {
      const run = await page.evaluate(({ w, f }) => window.__kitResolve!.frames(w, f), { w: world, f: frames });
      if (world === worlds[0]) console.log(`rasteriser sub-pixel bits: ${run.subpixelBits}`);
      for (const encoded of run.frames) {
        const fr = { n: encoded.n, colour: floats(encoded.colour), velocity: floats(encoded.velocity) };
        renderFrame(cpu, cpuVelocity, world, fr.n);
        jitterAt(jit, world, fr.n);
        let edge = 0;
        let unexplained = '';
        for (let y = 0; y < FH && !unexplained; y++) {
          for (let x = 0; x < FW; x++) {
            const k = 4 * (y * FW + x);
            if (sameColour(fr.colour, k, cpu, k)) continue;
            const sx = x + 0.5 + jit[0];
            const sy = y + 0.5 + jit[1];
            const near = STEPS.some(([ox, oy]) => sameColour(fr.colour, k, colourAtPoint(at, world, fr.n, sx + ox, sy + oy), 0));
            if (!near) {
              unexplained = `pixel (${x}, ${y}): GPU ${Array.from(fr.colour.slice(k, k + 4), (v) => v.toFixed(4))}, CPU ${Array.from(cpu.slice(k, k + 4), (v) => v.toFixed(4))}`;
              break;
            }
            edge++;
          }
        }
        expect(unexplained, `${world.motion} frame ${fr.n} (${run.precision} colour): a pixel off every edge differs`).toBe('');
        console.log(`scene ${world.motion} frame ${fr.n} (${run.precision}): ${edge} of ${FW * FH} pixels differ, each with a sample within ${BOUNDARY} px of an edge`);
        expect(edge, `${world.motion} frame ${fr.n}: edge pixels`).toBeLessThan(0.01 * FW * FH);

        // The velocity, at the unjittered centres.
        expect(fr.velocity, 'the velocity pass renders to a float target').toHaveLength(2 * FW * FH);
        const tol = (v: number) => (run.precision === 'float' ? VELOCITY_TOL : Math.abs(v) * 2 ** -11 + VELOCITY_TOL);
        let maxErr = 0;
        let discEdge = 0;
        let wrong = '';
        for (let i = 0; i < FW * FH; i++) {
          const x = i % FW;
          const y = Math.floor(i / FW);
          const dy = Math.abs(fr.velocity[2 * i + 1]);
          if (!(dy <= tol(0))) wrong ||= `pixel (${x}, ${y}): vy ${fr.velocity[2 * i + 1]}`;
          const e = Math.abs(fr.velocity[2 * i] - cpuVelocity[2 * i]);
          if (e <= tol(cpuVelocity[2 * i])) {
            maxErr = Math.max(maxErr, e, dy);
            continue;
          }
          const near = STEPS.some(([ox, oy]) => Math.abs(fr.velocity[2 * i] - velocityAt(world, fr.n, x + 0.5 + ox, y + 0.5 + oy)) <= tol(cpuVelocity[2 * i]));
          if (near) discEdge++;
          else wrong ||= `pixel (${x}, ${y}): GPU vx ${fr.velocity[2 * i]}, CPU ${cpuVelocity[2 * i]}`;
        }
        expect(wrong, `${world.motion} frame ${fr.n}: velocity off the disc's edge`).toBe('');
        console.log(`velocity ${world.motion} frame ${fr.n}: max error ${maxErr.toExponential(2)} px, ${discEdge} pixels on the disc's edge differ`);
        expect(discEdge).toBeLessThan(0.01 * FW * FH);
      }
    }
  });

  await test.step('scene pass and resolve over the replay of one t against runReplay', async () => {
    const cases: { p: ResolveParams; history: 'half' | 'float' }[] = [
      { p: { motion: 'object', speed: 2, jitter: true, mode: 'ycocg-clip', alpha: 0.1, t: 2.5 }, history: 'half' },
      { p: { motion: 'object', speed: 2, jitter: true, mode: 'none', alpha: 0.1, t: 2.5 }, history: 'half' },
      { p: { motion: 'pan', speed: 2.25, jitter: true, mode: 'ycocg-clip', alpha: 0.1, t: 2.5 }, history: 'float' },
    ];
    for (const c of cases) {
      const run = await page.evaluate(({ p, h }) => window.__kitResolve!.pipeline(p, h), { p: c.p, h: c.history });
      const output = floats(run.output);
      const r = runReplay(c.p);
      expect([run.first, run.last]).toEqual([r.first, r.last]);
      expect(run.last).toBe(frameAt(c.p.t));
      expect(run.precision).toBe(c.history);
      // The core resolve of the GPU's own frames: what the GPU resolve should give up to its history's precision.
      const same = new Float64Array(4 * FW * FH);
      const other = new Float64Array(4 * FW * FH);
      let hist = same;
      let out = other;
      let ties = 0;
      const cpuColour = new Float32Array(4 * FW * FH);
      const cpuVelocity = new Float32Array(2 * FW * FH);
      for (let k = 0; k < run.frames.length; k++) {
        const colour = floats(run.frames[k].colour);
        const velocity = floats(run.frames[k].velocity);
        renderFrame(cpuColour, cpuVelocity, c.p, r.first + k);
        for (let i = 0; i < colour.length; i += 4) if (!sameColour(colour, i, cpuColour, i)) ties++;
        if (k === 0) {
          out.set(colour);
        } else {
          resolve(out, colour, hist, velocity, FW, FH, c.p.alpha, c.p.mode);
        }
        const t = hist;
        hist = out;
        out = t;
      }
      const cpuSame = hist;
      const vsSame = errors(output, cpuSame);
      const vsReplay = errors(output, r.resolved);
      const inputs = errors(cpuSame, r.resolved);
      const name = `pipeline ${c.p.motion} ${c.p.mode} (${run.precision} history, frames ${run.first}–${run.last})`;
      console.log(
        `${name}: against the core resolve of the GPU's frames mean ${vsSame.mean.toExponential(2)}, max ${vsSame.max.toExponential(2)}; ` +
          `against runReplay mean ${vsReplay.mean.toExponential(2)}, max ${vsReplay.max.toExponential(2)}, ${vsReplay.over} channel values off by > 1e-2 ` +
          `(the frames alone, resolved on the CPU: ${inputs.over}; ${ties} edge-tie pixels over the ${run.frames.length} frames)`,
      );
      expect(vsSame.max, `${name}: the GPU resolve of its own frames`).toBeLessThan(sameTolerance(c.history, c.p.alpha, c.p.mode));
      // So every value off by more than 1e-2 from runReplay is off because its frames' edge ties are.
      expect(vsReplay.mean, `${name}: mean abs error against runReplay`).toBeLessThan(MEAN_TOL);
      expect(ties, `${name}: edge-tie pixels`).toBeLessThan(0.01 * FW * FH * run.frames.length);
    }
  });
  expect(await page.evaluate(() => window.__kitResolve!.memory())).toEqual(base);
});
