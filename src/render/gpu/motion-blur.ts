/**
 * Motion blur by accumulation on the GPU: n passes of accumulate.frag.glsl
 * into an RGBA32F target, pass k adding the coverage at each pixel's time k
 * divided by n. Half floats would round the sum at 64 samples (11 bits), so
 * the sum is kept in 32-bit floats. Adding into a float target by blending
 * needs EXT_float_blend; without it the passes ping-pong between two targets,
 * each reading the sum so far.
 */
import {
  AddEquation,
  Color,
  CustomBlending,
  DataTexture,
  FloatType,
  NearestFilter,
  NoBlending,
  OneFactor,
  RedFormat,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import fragmentShader from './accumulate.frag.glsl?raw';
import { FullscreenPass } from './pass';
import { createTarget, targetSupport, type TargetPrecision } from './targets';

/** 'blend': additive blending into one target; 'ping-pong': two targets, each pass reading the other. */
export type AccumulationMode = 'blend' | 'ping-pong';

/** Whether this renderer can blend into 32-bit float targets. */
export function floatBlendSupported(renderer: WebGLRenderer): boolean {
  return renderer.extensions.has('EXT_float_blend');
}

export interface BarMotion {
  left: number;
  width: number;
  travel: number;
  pixel: 'box' | 'point';
}

const clearColor = new Color();

export class BarAccumulation {
  readonly mode: AccumulationMode;
  readonly precision: TargetPrecision;
  /** A sentence when the target is not 32-bit float, else null. */
  readonly fallback: string | null;
  private readonly targets: WebGLRenderTarget[];
  private readonly times: DataTexture;
  private readonly timeData: Float32Array;
  private readonly pass: FullscreenPass;
  private result: WebGLRenderTarget;

  /**
   * @param mode forced ('blend' needs EXT_float_blend), or chosen from the renderer when undefined
   */
  constructor(
    renderer: WebGLRenderer,
    readonly width: number,
    readonly height: number,
    readonly maxSamples: number,
    mode?: AccumulationMode,
  ) {
    const support = targetSupport(renderer, 'float');
    this.precision = support.precision;
    this.fallback = support.fallback;
    // Blending into half floats needs no extension; into 32-bit floats it does.
    this.mode = mode ?? (this.precision !== 'float' || floatBlendSupported(renderer) ? 'blend' : 'ping-pong');
    this.targets = [createTarget(width, height, this.precision)];
    if (this.mode === 'ping-pong') this.targets.push(createTarget(width, height, this.precision));
    this.result = this.targets[0];
    this.timeData = new Float32Array(width * height * maxSamples);
    this.times = new DataTexture(this.timeData, width, height * maxSamples, RedFormat, FloatType);
    this.times.minFilter = this.times.magFilter = NearestFilter;
    this.times.generateMipmaps = false;
    this.pass = new FullscreenPass(
      fragmentShader,
      {
        sampleTimes: { value: this.times },
        previousSum: { value: null },
        usePrevious: { value: false },
        sampleIndex: { value: 0 },
        imageHeight: { value: height },
        invSamples: { value: 1 },
        barLeft: { value: 0 },
        barWidth: { value: 1 },
        travel: { value: 0 },
        pointPixel: { value: false },
      },
      'MotionBlurAccumulate',
    );
    const m = this.pass.material;
    if (this.mode === 'blend') {
      m.blending = CustomBlending;
      m.blendEquation = m.blendEquationAlpha = AddEquation;
      m.blendSrc = m.blendDst = m.blendSrcAlpha = m.blendDstAlpha = OneFactor;
    } else m.blending = NoBlending;
  }

  /**
   * Sets the sample times: time k of pixel (x, y), y from the top, at
   * times[(k·height + y)·width + x] (model.ts's fillSampleTimes). Rows are
   * flipped here to GL's order (row 0 at the bottom).
   */
  setTimes(times: ArrayLike<number>, n: number): void {
    const { width: w, height: h } = this;
    for (let k = 0; k < n; k++)
      for (let y = 0; y < h; y++) {
        const src = (k * h + y) * w;
        const dst = (k * h + (h - 1 - y)) * w;
        for (let x = 0; x < w; x++) this.timeData[dst + x] = times[src + x];
      }
    this.times.needsUpdate = true;
  }

  /** Runs n passes; the mean coverage is then in `target` (RGB; alpha sums to 1). */
  run(renderer: WebGLRenderer, n: number, bar: BarMotion): WebGLRenderTarget {
    const u = this.pass.uniforms;
    u.invSamples.value = 1 / n;
    u.barLeft.value = bar.left;
    u.barWidth.value = bar.width;
    u.travel.value = bar.travel;
    u.pointPixel.value = bar.pixel === 'point';
    const previous = renderer.getRenderTarget();
    const clearAlpha = renderer.getClearAlpha();
    renderer.getClearColor(clearColor);
    renderer.setClearColor(0x000000, 0);
    if (this.mode === 'blend') {
      renderer.setRenderTarget(this.targets[0]);
      renderer.clear(true, false, false);
      u.usePrevious.value = false;
      for (let k = 0; k < n; k++) {
        u.sampleIndex.value = k;
        this.pass.render(renderer, this.targets[0]);
      }
      this.result = this.targets[0];
    } else {
      for (let k = 0; k < n; k++) {
        const into = this.targets[k % 2];
        u.sampleIndex.value = k;
        u.usePrevious.value = k > 0;
        u.previousSum.value = this.targets[(k + 1) % 2].texture;
        this.pass.render(renderer, into);
        this.result = into;
      }
    }
    renderer.setClearColor(clearColor, clearAlpha);
    renderer.setRenderTarget(previous);
    return this.result;
  }

  /** The target holding the last result. */
  get target(): WebGLRenderTarget {
    return this.result;
  }

  dispose(): void {
    for (const t of this.targets) t.dispose();
    this.times.dispose();
    this.pass.dispose();
  }
}
