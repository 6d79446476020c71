/**
 * Bench page for issue 11 (built only with COURSE_KIT_PAGES=1; driven by
 * scripts/bench-taa.mjs, never by a test):
 *
 *   - the TAA lesson's resolve pass (src/render/gpu/resolve.frag.glsl) against
 *     a plain copy pass (copy.frag.glsl) at one size: N draws into a half-float
 *     target (the lesson's history precision), then a 1 × 1 readPixels that
 *     waits for all of them (software GL has no timer queries);
 *   - three.js's TAARenderPass on the still world of the TAA lesson: it
 *     accumulates jittered frames with equal weights and has no motion
 *     vectors, so a still scene is where it applies. Its frame after 32
 *     frames is read back, flipped to the core's order (row 0 at the top) and
 *     measured against the lesson's 64-sample reference (referenceFrame), next
 *     to our chain (the same scene jittered by Halton 2, 3 and resolved with
 *     α on the GPU) and the raw frame.
 *
 * The still world is the lesson's own GPU scene (src/render/gpu/taa-scene.ts,
 * TaaScenePass), whose `scene` and `camera` TAARenderPass renders directly.
 */
import { Uniform, type Texture, type WebGLRenderTarget } from 'three';
import { TAARenderPass } from 'three/examples/jsm/postprocessing/TAARenderPass.js';
import { createRandom } from '../../src/core/random';
import { psnr, TAA_MODES, type TaaMode } from '../../src/core/taa';
import { createTarget, FloatReadback, FullscreenPass, targetSupport, type TargetPrecision } from '../../src/render/gpu';
import copyShader from '../../src/render/gpu/copy.frag.glsl?raw';
import { createResolvePass, flipRows, floatDataTexture, RESOLVE_MODE_INDEX, ResolveChain } from '../../src/render/gpu/taa-lesson';
import { TaaScenePass } from '../../src/render/gpu/taa-scene';
import { createFrameState, frameAt, frameStateAt, H, JITTER_POSITIONS, referenceFrame, renderFrame, REPLAY, replayStart, W, WORLD } from '../../lessons/taa/model';
import { psnrTable } from '../../lessons/taa/quality';
import { kitRenderer } from './_renderer';

export type TimedPass = 'copy' | TaaMode;

export interface StillResult {
  /** PSNR (dB) against the 64-sample reference of the still frame. */
  db: Record<string, number>;
  /** The same for the CPU path of the lesson (psnrTable, 'static' column), by row key (a mode or 'raw'). */
  cpu: Record<string, number>;
  /** TAARenderPass accumulating through motion, and ours (CPU psnrTable, 'ycocg-clip') for the same motion. */
  moving: { motion: 'pan' | 'object'; taa: number; ours?: number }[];
  /** ms per frame over `frames` frames, one readback at the end. */
  msPerFrame: Record<string, number>;
  frames: number;
  precision: TargetPrecision;
}

export interface BenchTaa {
  renderer: string;
  /** Allocates inputs and targets of one size; compiles both programs. */
  setup(width: number, height: number): TargetPrecision;
  /** Total ms for `draws` draws of the pass, then one 1 × 1 readback. */
  time(pass: TimedPass, draws: number): number;
  teardown(): void;
  still(p: { alpha: number; speed: number; t: number }): StillResult;
}

declare global {
  interface Window {
    __benchTaa?: BenchTaa;
  }
}

const renderer = kitRenderer();
const gl = renderer.getContext() as WebGL2RenderingContext;
const pixel = new Float32Array(4);

/** Waits until every queued draw into `target` is done: a 1 × 1 float read. */
function sync(target: WebGLRenderTarget): void {
  const previous = renderer.getRenderTarget();
  renderer.setRenderTarget(target);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, pixel);
  renderer.setRenderTarget(previous);
}

// ---------------------------------------------------------------- resolve against copy

interface Timing {
  out: WebGLRenderTarget;
  history: WebGLRenderTarget;
  textures: Texture[];
  copy: FullscreenPass<{ source: Uniform<Texture | null> }>;
  resolve: ReturnType<typeof createResolvePass>;
}
let timing: Timing | null = null;

function setup(width: number, height: number): TargetPrecision {
  teardown();
  const r = createRandom(20261216);
  const n = width * height;
  const current = new Float32Array(4 * n);
  const hist = new Float32Array(4 * n);
  const velocity = new Float32Array(2 * n);
  for (let i = 0; i < 4 * n; i++) {
    current[i] = r.range(0, 1);
    hist[i] = r.range(0, 1);
  }
  // Velocities up to 3 px: the history is read between texels, and some of it off the frame.
  for (let i = 0; i < 2 * n; i++) velocity[i] = r.next() < 0.3 ? 0 : r.range(-3, 3);
  const precision = targetSupport(renderer, 'half').precision;
  const curTex = floatDataTexture(current, width, height, 4);
  const histTex = floatDataTexture(hist, width, height, 4);
  const velTex = floatDataTexture(velocity, width, height, 2);
  const out = createTarget(width, height, precision);
  const history = createTarget(width, height, precision);
  const copy = new FullscreenPass(copyShader, { source: new Uniform<Texture | null>(histTex) }, 'BenchCopy');
  // The history lives in a half-float target, as in the lesson: copy the seeded one there.
  copy.render(renderer, history);
  copy.uniforms.source.value = curTex;
  const resolve = createResolvePass();
  resolve.uniforms.currentFrame.value = curTex;
  resolve.uniforms.history.value = history.texture;
  resolve.uniforms.velocity.value = velTex;
  resolve.uniforms.alpha.value = 0.1;
  resolve.uniforms.gamma.value = 1;
  timing = { out, history, textures: [curTex, histTex, velTex], copy, resolve };
  // Compile both programs and touch every mode once before anything is timed.
  copy.render(renderer, out);
  for (const m of TAA_MODES) {
    resolve.uniforms.mode.value = RESOLVE_MODE_INDEX[m];
    resolve.render(renderer, out);
  }
  sync(out);
  return precision;
}

function time(pass: TimedPass, draws: number): number {
  if (!timing) throw new Error('bench-taa: call setup(width, height) first');
  const { out, copy, resolve } = timing;
  if (pass !== 'copy') resolve.uniforms.mode.value = RESOLVE_MODE_INDEX[pass];
  sync(out);
  const t0 = performance.now();
  if (pass === 'copy') for (let i = 0; i < draws; i++) copy.render(renderer, out);
  else for (let i = 0; i < draws; i++) resolve.render(renderer, out);
  sync(out);
  return performance.now() - t0;
}

function teardown(): void {
  if (!timing) return;
  timing.out.dispose();
  timing.history.dispose();
  for (const t of timing.textures) t.dispose();
  timing.copy.dispose();
  timing.resolve.dispose();
  timing = null;
}

// ---------------------------------------------------------------- the still world: three.js's TAARenderPass against ours

/** The fastest of three timed calls of `run` (ms): on a shared machine other load only adds time. */
function fastest(run: () => void): number {
  let best = Infinity;
  for (let i = 0; i < 3; i++) {
    const t0 = performance.now();
    run();
    best = Math.min(best, performance.now() - t0);
  }
  return best;
}

const readback = new FloatReadback();

/** Reads a target (GL order) into the core's order (row 0 at the top); a fresh array. */
function readCore(target: WebGLRenderTarget): Float32Array {
  return flipRows(new Float32Array(4 * W * H), readback.read(renderer, target), W, H, 4);
}

function still(p: { alpha: number; speed: number; t: number }): StillResult {
  // The lesson's own GPU world (colour pass jittered like the model, velocity pass) and resolve chain.
  const scenePass = new TaaScenePass(renderer, WORLD);
  const velocity = scenePass.velocity;
  if (!velocity) throw new Error('bench-taa: this browser renders to no float target, and the velocity pass needs one');
  const { scene, camera } = scenePass;
  const chain = new ResolveChain(W, H, targetSupport(renderer, 'half').precision);
  const worldParams = { motion: 'static' as const, speed: p.speed, jitter: true };
  const ref = referenceFrame({ ...worldParams, t: p.t });
  // The frames the lesson replays for time t.
  const last = frameAt(p.t);
  const first = replayStart(last);
  const frames = last - first + 1;
  const state = createFrameState();
  const precision = scenePass.support.precision;
  const write = createTarget(W, H, precision);
  const read = createTarget(W, H, precision);
  const db: Record<string, number> = {};
  const msPerFrame: Record<string, number> = {};

  // Check: the GPU world's last frame, jittered, against the CPU model's.
  scenePass.setFrame(frameStateAt(state, worldParams, last));
  scenePass.render(renderer);
  const gpu = readCore(scenePass.colour);
  const cpu = new Float32Array(4 * W * H);
  renderFrame(cpu, null, worldParams, last);
  let differ = 0;
  for (let i = 0; i < W * H; i++) if (Math.abs(gpu[4 * i] - cpu[4 * i]) + Math.abs(gpu[4 * i + 1] - cpu[4 * i + 1]) + Math.abs(gpu[4 * i + 2] - cpu[4 * i + 2]) > 1e-3) differ++;
  db[`check: the GPU world (TaaScenePass) against the CPU model, frame ${last} jittered (∞ = identical; ${differ} of ${W * H} pixels differ)`] = psnr(gpu, cpu, W, H);
  db['raw frame: one jittered sample per pixel, no history [raw]'] = psnr(gpu, ref, W, H);

  // Ours: the lesson's chain over the replayed frames, each mode.
  for (const mode of TAA_MODES) {
    const run = () => {
      chain.reset();
      for (let k = first; k <= last; k++) {
        scenePass.setFrame(frameStateAt(state, worldParams, k));
        scenePass.render(renderer);
        chain.resolveTextures(renderer, scenePass.colour.texture, velocity.texture, p.alpha, mode, 1);
      }
      sync(chain.history.previous);
    };
    run();
    msPerFrame[`ours: TaaScenePass (jittered colour + velocity) + resolve \`${mode}\``] = fastest(run) / frames;
    db[`ours (the lesson's GPU chain): frames ${first} … ${last}, Halton ${JITTER_POSITIONS} positions, α ${p.alpha}, \`${mode}\`, half-float history [${mode}]`] = psnr(readCore(chain.history.previous), ref, W, H);
  }

  // three.js TAARenderPass on the same scene and camera: accumulate, one sample a frame (sampleLevel 0),
  // its fixed 32 jitter positions (1/16-px grid) over 32 frames, equal weights.
  scenePass.setFrame(frameStateAt(state, { ...worldParams, jitter: false }, last));
  const taa = new TAARenderPass(scene, camera, 0x000000, 0);
  taa.accumulate = true;
  taa.sampleLevel = 0;
  taa.render(renderer, write, read, 0, false);
  sync(write);
  const accumulate = () => {
    // Start from an empty accumulation (the field is missing from the types).
    (taa as unknown as { accumulateIndex: number }).accumulateIndex = -1;
    for (let f = 0; f < REPLAY; f++) taa.render(renderer, write, read, 1 / 30, false);
    sync(write);
  };
  msPerFrame['three.js TAARenderPass (accumulate, sampleLevel 0)'] = fastest(accumulate) / REPLAY;
  db[`three.js TAARenderPass, accumulate, ${REPLAY} frames × 1 sample (its 32 positions, equal weights)`] = psnr(readCore(write), ref, W, H);
  // Without accumulation the same pass is SSAA: 2^sampleLevel jittered renders in one frame.
  taa.accumulate = false;
  // 'unbiased' varies the weights to cancel 8-bit rounding; this output is float, so equal weights are the fair setting.
  taa.unbiased = false;
  for (const level of [3, 4]) {
    taa.sampleLevel = level;
    taa.render(renderer, write, read, 0, false);
    sync(write);
    const ssaa = () => {
      for (let f = 0; f < 4; f++) taa.render(renderer, write, read, 0, false);
      sync(write);
    };
    msPerFrame[`three.js TAARenderPass, accumulate off (SSAA), sampleLevel ${level}`] = fastest(ssaa) / 4;
    db[`three.js TAARenderPass, accumulate off (SSAA), ${2 ** level} samples in one frame`] = psnr(readCore(write), ref, W, H);
  }
  // Where it does not apply: the same accumulation while the world moves (no motion vectors, so
  // the 32 frames are averaged where they were drawn), against ours ('ycocg-clip', the lesson's default).
  taa.accumulate = true;
  taa.sampleLevel = 0;
  const moving: StillResult['moving'] = [];
  for (const motion of ['pan', 'object'] as const) {
    const wp = { motion, speed: p.speed, jitter: false };
    (taa as unknown as { accumulateIndex: number }).accumulateIndex = -1;
    for (let k = first; k <= last; k++) {
      scenePass.setFrame(frameStateAt(state, wp, k));
      taa.render(renderer, write, read, 1 / 30, false);
    }
    moving.push({ motion, taa: psnr(readCore(write), referenceFrame({ ...wp, jitter: true, t: p.t }), W, H) });
  }
  taa.dispose();
  write.dispose();
  read.dispose();
  chain.dispose();
  scenePass.dispose();
  const cpuRows: Record<string, number> = {};
  const table = psnrTable({ alpha: p.alpha, speed: p.speed, jitter: true, t: p.t }).rows;
  for (const r of table) cpuRows[r.key] = r.db.static;
  const clip = table.find((r) => r.key === 'ycocg-clip')!;
  for (const m of moving) m.ours = clip.db[m.motion];
  return { db, cpu: cpuRows, moving, msPerFrame, frames, precision };
}

window.__benchTaa = {
  // The unmasked name says whether this is SwiftShader (software) or a GPU.
  renderer: String(gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info')?.UNMASKED_RENDERER_WEBGL ?? gl.RENDERER)),
  setup,
  time,
  teardown,
  still,
};
