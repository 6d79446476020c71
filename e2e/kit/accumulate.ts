/**
 * Kit test page for the motion-blur accumulation pass (built only with
 * COURSE_KIT_PAGES=1): runs src/render/gpu/motion-blur.ts on sample times
 * sent by e2e/accumulate-gpu.spec.ts, in both modes (additive blending and
 * ping-pong), and hands back the float readback with row 0 at the top, which
 * the spec compares with the CPU accumulation (lessons/motion-blur/model.ts).
 * It also runs the post-process blur (src/render/gpu/velocity-blur.ts) on a
 * sharp image and velocity in the core's order, for the spec to compare with
 * velocityBlur() in src/core/sampling.ts.
 */
import { FloatReadback } from '../../src/render/gpu';
import { BarAccumulation, floatBlendSupported, type AccumulationMode } from '../../src/render/gpu/motion-blur';
import { flipRows } from '../../src/render/gpu/taa-lesson';
import { VelocityBlur } from '../../src/render/gpu/velocity-blur';
import { kitRenderer } from './_renderer';

export interface AccumulateInput {
  width: number;
  height: number;
  n: number;
  /** Time k of pixel (x, y), y from the top, at (k·height + y)·width + x. */
  times: number[];
  left: number;
  barWidth: number;
  travel: number;
  pixel: 'box' | 'point';
  mode: AccumulationMode;
}

export interface VelocityBlurInput {
  width: number;
  height: number;
  /** RGBA, row 0 at the top. */
  sharp: number[];
  /** (vx, vy) per pixel in pixels, y down. */
  velocity: number[];
}

export interface KitAccumulate {
  floatBlend: boolean;
  memory(): { geometries: number; textures: number };
  run(input: AccumulateInput): { mode: AccumulationMode; precision: string; output: number[] };
  /** The post-process blur on the GPU; output RGBA, row 0 at the top. */
  velocityBlur(input: VelocityBlurInput): { precision: string; output: number[] };
}

declare global {
  interface Window {
    __kitAccumulate?: KitAccumulate;
  }
}

const renderer = kitRenderer();
const readback = new FloatReadback();

window.__kitAccumulate = {
  floatBlend: floatBlendSupported(renderer),
  memory: () => ({ ...renderer.info.memory }),
  run({ width, height, n, times, left, barWidth, travel, pixel, mode }) {
    const acc = new BarAccumulation(renderer, width, height, n, mode);
    acc.setTimes(times, n);
    const target = acc.run(renderer, n, { left, width: barWidth, travel, pixel });
    const gl = readback.read(renderer, target);
    // GL rows run from the bottom: flip to the image convention (row 0 at the top).
    const output = new Array<number>(width * height * 4);
    for (let y = 0; y < height; y++)
      for (let i = 0; i < width * 4; i++) output[y * width * 4 + i] = gl[(height - 1 - y) * width * 4 + i];
    const result = { mode: acc.mode, precision: acc.precision, output };
    acc.dispose();
    return result;
  },
  velocityBlur({ width, height, sharp, velocity }) {
    const blur = new VelocityBlur(renderer, width, height);
    blur.setInputs(sharp, velocity, 4);
    const target = blur.run(renderer);
    const output = Array.from(flipRows(new Float32Array(4 * width * height), readback.read(renderer, target), width, height, 4));
    const result = { precision: blur.precision, output };
    blur.dispose();
    return result;
  },
};
