/**
 * Kit test page for the TAA lesson's GPU passes (built only with
 * COURSE_KIT_PAGES=1), read back as floats and flipped to the core's order
 * (row 0 at the top, y down; a velocity's y negated) for
 * e2e/resolve-gpu.spec.ts to compare with the CPU:
 *   run       the resolve (resolve.frag.glsl) of given current, history and
 *             velocity images, against resolve() in src/core/taa.ts;
 *   frames    the lesson's world drawn by TaaScenePass (taa-scene.ts): the
 *             jittered colour and the velocity of some frames, against
 *             renderFrame() in lessons/taa/model.ts;
 *   pipeline  scene pass → ResolveChain over the replay of one t, against
 *             runReplay(...).resolved.
 * Everything made is disposed again.
 */
import type { TaaMode } from '../../src/core/taa';
import { createTarget, FloatReadback, renderablePrecisions, targetSupport, type TargetPrecision } from '../../src/render/gpu';
import { TaaScenePass } from '../../src/render/gpu/taa-scene';
import { RESOLVE_MODE_INDEX, ResolveChain, createResolvePass, flipRows, floatDataTexture } from '../../src/render/gpu/taa-lesson';
import { createFrameState, frameAt, frameStateAt, H, replayStart, W, WORLD, type ResolveParams, type WorldParams } from '../../lessons/taa/model';
import type { WebGLRenderTarget } from 'three';
import { kitRenderer } from './_renderer';

export interface ResolveInput {
  width: number;
  height: number;
  current: number[];
  history: number[];
  velocity: number[];
  alpha: number;
  mode: TaaMode;
  gamma: number;
  precision: TargetPrecision;
}

export interface SceneFrame {
  n: number;
  /** RGBA, core order, as base64 Float32 bytes. */
  colour: string;
  /** (dx, dy) per pixel, core order (y down), as base64 Float32 bytes; empty when the velocity pass has no float target. */
  velocity: string;
}

export interface KitResolve {
  renderable: TargetPrecision[];
  memory(): { geometries: number; textures: number; programs: number };
  run(input: ResolveInput): { precision: TargetPrecision; output: number[] };
  frames(world: WorldParams, frames: number[]): { precision: TargetPrecision; subpixelBits: number; frames: SceneFrame[] };
  /** `output` (the last resolved frame, RGBA, core order) and `frames` (each replayed frame's GPU colour and velocity, core order, for a CPU resolve of the same inputs) as base64 Float32 bytes. */
  pipeline(
    p: ResolveParams,
    history: TargetPrecision,
  ): { precision: TargetPrecision; first: number; last: number; output: string; frames: { colour: string; velocity: string }[] };
}

declare global {
  interface Window {
    __kitResolve?: KitResolve;
  }
}

const renderer = kitRenderer();
const readback = new FloatReadback();

const rgba = new Float32Array(4 * W * H);
const rg = new Float32Array(2 * W * H);

/** A velocity target read back, core order (a new array). */
function readVelocity(target: WebGLRenderTarget): Float32Array {
  // RGBA/FLOAT is the read every float colour buffer accepts, RG ones included.
  const gl = renderer.getContext();
  renderer.setRenderTarget(target);
  gl.readPixels(0, 0, W, H, gl.RGBA, gl.FLOAT, rgba);
  renderer.setRenderTarget(null);
  for (let i = 0; i < W * H; i++) {
    rg[2 * i] = rgba[4 * i];
    rg[2 * i + 1] = rgba[4 * i + 1];
  }
  return flipRows(new Float32Array(2 * W * H), rg, W, H, 2, true);
}

/** Float32 bytes as base64: 32 frames as JSON numbers would be tens of megabytes. */
function base64(a: Float32Array): string {
  const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

window.__kitResolve = {
  renderable: renderablePrecisions(renderer),
  memory: () => ({ ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 }),
  run({ width, height, current, history, velocity, alpha, mode, gamma, precision }) {
    const n = width * height;
    const cur = floatDataTexture(flipRows(new Float32Array(4 * n), current, width, height, 4), width, height, 4);
    const hist = floatDataTexture(flipRows(new Float32Array(4 * n), history, width, height, 4), width, height, 4);
    const vel = floatDataTexture(flipRows(new Float32Array(2 * n), velocity, width, height, 2, true), width, height, 2);
    const support = targetSupport(renderer, precision);
    const target = createTarget(width, height, support.precision);
    const pass = createResolvePass();
    const u = pass.uniforms;
    u.currentFrame.value = cur;
    u.history.value = hist;
    u.velocity.value = vel;
    u.alpha.value = alpha;
    u.mode.value = RESOLVE_MODE_INDEX[mode];
    u.gamma.value = gamma;
    pass.render(renderer, target);
    const output = Array.from(flipRows(new Float32Array(4 * n), readback.read(renderer, target), width, height, 4));
    pass.dispose();
    target.dispose();
    cur.dispose();
    hist.dispose();
    vel.dispose();
    return { precision: support.precision, output };
  },
  frames(world, frames) {
    const pass = new TaaScenePass(renderer, WORLD);
    const state = createFrameState();
    const out: SceneFrame[] = [];
    for (const n of frames) {
      pass.setFrame(frameStateAt(state, world, n));
      pass.render(renderer);
      const colour = base64(flipRows(new Float32Array(4 * W * H), readback.read(renderer, pass.colour), W, H, 4));
      const velocity = pass.velocity ? base64(readVelocity(pass.velocity)) : '';
      out.push({ n, colour, velocity });
    }
    const precision = pass.support.precision;
    pass.dispose();
    return { precision, subpixelBits: renderer.getContext().getParameter(renderer.getContext().SUBPIXEL_BITS) as number, frames: out };
  },
  pipeline(p, history) {
    const pass = new TaaScenePass(renderer, WORLD);
    const precision = targetSupport(renderer, history).precision;
    const chain = new ResolveChain(W, H, precision);
    const state = createFrameState();
    const last = frameAt(p.t);
    const first = replayStart(last);
    const frames: { colour: string; velocity: string }[] = [];
    for (let n = first; n <= last; n++) {
      pass.setFrame(frameStateAt(state, p, n));
      pass.render(renderer);
      frames.push({
        colour: base64(flipRows(new Float32Array(4 * W * H), readback.read(renderer, pass.colour), W, H, 4)),
        velocity: base64(readVelocity(pass.velocity!)),
      });
      chain.resolveTextures(renderer, pass.colour.texture, pass.velocity!.texture, p.alpha, p.mode, 1);
    }
    const output = base64(flipRows(new Float32Array(4 * W * H), readback.read(renderer, chain.history.previous), W, H, 4));
    chain.dispose();
    pass.dispose();
    return { precision, first, last, output, frames };
  },
};
