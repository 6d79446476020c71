/**
 * Kit test page for the TAA lesson's resolve (built only with
 * COURSE_KIT_PAGES=1): takes current, history and velocity images in the
 * core's order (row 0 at the top, y down), flips them to GL's order (rows
 * reversed, vy negated), runs src/render/gpu/resolve.frag.glsl and flips the
 * float readback back, for e2e/resolve-gpu.spec.ts to compare with resolve()
 * in src/core/taa.ts. Everything made is disposed again.
 */
import type { TaaMode } from '../../src/core/taa';
import { createTarget, FloatReadback, renderablePrecisions, targetSupport, type TargetPrecision } from '../../src/render/gpu';
import { RESOLVE_MODE_INDEX, createResolvePass, flipRows, floatDataTexture } from '../../src/render/gpu/taa-lesson';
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

export interface KitResolve {
  renderable: TargetPrecision[];
  memory(): { geometries: number; textures: number; programs: number };
  run(input: ResolveInput): { precision: TargetPrecision; output: number[] };
}

declare global {
  interface Window {
    __kitResolve?: KitResolve;
  }
}

const renderer = kitRenderer();
const readback = new FloatReadback();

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
};
