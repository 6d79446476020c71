/**
 * Motion blur as a post-process on the GPU (velocity-blur.frag.glsl, CPU
 * reference velocityBlur() in src/core/sampling.ts): a sharp RGBA float
 * texture and an RG float velocity texture, made here from images in the
 * core's order (row 0 at the top, y down) and flipped to GL's, blurred into
 * a float target. No allocation per run.
 */
import { Uniform, type DataTexture, type Texture, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import { FullscreenPass } from './pass';
import { flipRows, floatDataTexture } from './taa-lesson';
import { createTarget, targetSupport, type TargetPrecision } from './targets';
import blurShader from './velocity-blur.frag.glsl?raw';

export type VelocityBlurUniforms = {
  sharpFrame: Uniform<Texture | null>;
  velocity: Uniform<Texture | null>;
};

/** The gather blur as a fullscreen pass (the target must match the inputs' size). */
export function createVelocityBlurPass(): FullscreenPass<VelocityBlurUniforms> {
  return new FullscreenPass<VelocityBlurUniforms>(blurShader, { sharpFrame: new Uniform(null), velocity: new Uniform(null) }, 'VelocityBlur');
}

/** One image through the pass: its input textures, the pass and its target. */
export class VelocityBlur {
  readonly precision: TargetPrecision;
  /** A sentence when the target is not 32-bit float, else null. */
  readonly fallback: string | null;
  readonly target: WebGLRenderTarget;
  /** The inputs in GL's order: RGBA, and (vx, vy) with y up. */
  readonly sharp: Float32Array;
  readonly velocity: Float32Array;
  private readonly sharpTexture: DataTexture;
  private readonly velocityTexture: DataTexture;
  private readonly pass = createVelocityBlurPass();

  constructor(
    renderer: WebGLRenderer,
    readonly width: number,
    readonly height: number,
    precision: TargetPrecision = 'float',
  ) {
    const support = targetSupport(renderer, precision);
    this.precision = support.precision;
    this.fallback = support.fallback;
    this.target = createTarget(width, height, this.precision);
    this.sharp = new Float32Array(4 * width * height);
    this.velocity = new Float32Array(2 * width * height);
    this.sharpTexture = floatDataTexture(this.sharp, width, height, 4);
    this.velocityTexture = floatDataTexture(this.velocity, width, height, 2);
    this.pass.uniforms.sharpFrame.value = this.sharpTexture;
    this.pass.uniforms.velocity.value = this.velocityTexture;
  }

  /**
   * Sets the inputs from images in the core's order: `sharp` with 4 channels
   * (RGBA) or 1 (grey, drawn as (g, g, g, 1)), `velocity` 2 per pixel, y down.
   */
  setInputs(sharp: ArrayLike<number>, velocity: ArrayLike<number>, channels: 1 | 4 = 4): void {
    const { width: w, height: h } = this;
    if (channels === 4) flipRows(this.sharp, sharp, w, h, 4);
    else
      for (let y = 0; y < h; y++)
        for (let x = 0; x < w; x++) {
          const g = sharp[y * w + x];
          const o = 4 * ((h - 1 - y) * w + x);
          this.sharp[o] = this.sharp[o + 1] = this.sharp[o + 2] = g;
          this.sharp[o + 3] = 1;
        }
    flipRows(this.velocity, velocity, w, h, 2, true);
    this.sharpTexture.needsUpdate = true;
    this.velocityTexture.needsUpdate = true;
  }

  /** Runs the pass into `target` (GL's order) and returns it. */
  run(renderer: WebGLRenderer): WebGLRenderTarget {
    this.pass.render(renderer, this.target);
    return this.target;
  }

  dispose(): void {
    this.pass.dispose();
    this.target.dispose();
    this.sharpTexture.dispose();
    this.velocityTexture.dispose();
  }
}
