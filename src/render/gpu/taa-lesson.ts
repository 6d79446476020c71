/**
 * The TAA lesson's GPU resolve (resolve.frag.glsl, CPU reference resolve() in
 * src/core/taa.ts) and the pieces around it: float textures for a frame and
 * its velocity made on the CPU (or a GPU scene pass's targets, taa-scene.ts),
 * a half-float history ping-pong, and the flip
 * between the core's image order (row 0 at the top, y down) and GL's (row 0
 * at the bottom, y up). No allocation per frame.
 */
import {
  DataTexture,
  FloatType,
  NearestFilter,
  RGBAFormat,
  RGFormat,
  Uniform,
  type Texture,
  type WebGLRenderTarget,
  type WebGLRenderer,
} from 'three';
import type { TaaMode } from '../../core/taa';
import { PingPong } from './chain';
import { FullscreenPass } from './pass';
import type { TargetPrecision } from './targets';
import resolveShader from './resolve.frag.glsl?raw';

/** The shader's `mode` integer of each core mode. */
export const RESOLVE_MODE_INDEX: Readonly<Record<TaaMode, number>> = {
  none: 0,
  'rgb-clamp': 1,
  'ycocg-clamp': 2,
  'ycocg-clip': 3,
  'variance-clip': 4,
};

export type ResolveUniforms = {
  currentFrame: Uniform<Texture | null>;
  history: Uniform<Texture | null>;
  velocity: Uniform<Texture | null>;
  alpha: Uniform<number>;
  mode: Uniform<number>;
  gamma: Uniform<number>;
};

/** The five-mode resolve as a fullscreen pass (the target must match the inputs' size). */
export function createResolvePass(): FullscreenPass<ResolveUniforms> {
  return new FullscreenPass<ResolveUniforms>(
    resolveShader,
    {
      currentFrame: new Uniform(null),
      history: new Uniform(null),
      velocity: new Uniform(null),
      alpha: new Uniform(1),
      mode: new Uniform(0),
      gamma: new Uniform(1),
    },
    'TaaLessonResolve',
  );
}

/** A float texture of `channels` (4: RGBA, 2: RG) per texel, nearest, no mipmaps. */
export function floatDataTexture(data: Float32Array, width: number, height: number, channels: 2 | 4): DataTexture {
  const t = new DataTexture(data, width, height, channels === 4 ? RGBAFormat : RGFormat, FloatType);
  t.minFilter = t.magFilter = NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

/**
 * Copies an image between the core's order (row 0 at the top) and GL's (row
 * 0 at the bottom): rows reversed; with `flipY` the 2nd channel is negated
 * (a velocity's y). The same call goes either way. out must not alias src.
 */
export function flipRows(out: Float32Array, src: ArrayLike<number>, width: number, height: number, channels: number, flipY = false): Float32Array {
  const row = width * channels;
  for (let y = 0; y < height; y++) {
    const a = y * row;
    const b = (height - 1 - y) * row;
    for (let i = 0; i < row; i++) out[b + i] = src[a + i];
    if (flipY) for (let i = 1; i < row; i += channels) out[b + i] = -out[b + i];
  }
  return out;
}

/**
 * Runs frames through the resolve into a history ping-pong. Two ways in:
 * `resolveTextures()` takes a current frame and a velocity already on the GPU
 * (a scene pass's targets, GL order: no upload); `frame()` uploads
 * `current` and `velocity` written on the CPU (GL order) and resolves those.
 * Either way it resolves against the history into the other history target
 * and swaps. The first frame after `reset()` has no history and is taken
 * whole (alpha 1, no check).
 */
export class ResolveChain {
  readonly width: number;
  readonly height: number;
  readonly current: Float32Array;
  readonly velocity: Float32Array;
  readonly history: PingPong;
  readonly pass = createResolvePass();
  private readonly currentTexture: DataTexture;
  private readonly velocityTexture: DataTexture;
  private frames = 0;

  constructor(width: number, height: number, precision: TargetPrecision) {
    this.width = width;
    this.height = height;
    this.current = new Float32Array(width * height * 4);
    this.velocity = new Float32Array(width * height * 2);
    this.currentTexture = floatDataTexture(this.current, width, height, 4);
    this.velocityTexture = floatDataTexture(this.velocity, width, height, 2);
    this.history = new PingPong(width, height, precision);
  }

  reset(): void {
    this.frames = 0;
  }

  /** The texture of `current`, marked for upload (call after writing the array). */
  uploadCurrent(): Texture {
    this.currentTexture.needsUpdate = true;
    return this.currentTexture;
  }

  /** The texture of `velocity`, marked for upload (call after writing the array). */
  uploadVelocity(): Texture {
    this.velocityTexture.needsUpdate = true;
    return this.velocityTexture;
  }

  /** Resolves `current` and `velocity` (already written, GL order) after uploading them; returns the new history. */
  frame(renderer: WebGLRenderer, alpha: number, mode: TaaMode, gamma: number): WebGLRenderTarget {
    return this.resolveTextures(renderer, this.uploadCurrent(), this.uploadVelocity(), alpha, mode, gamma);
  }

  /**
   * Resolves textures already on the GPU, width × height, GL order: `current`
   * RGBA, `velocity` with (dx, dy) in its first two channels. Returns the new
   * history. They must not be a history target of this chain.
   */
  resolveTextures(renderer: WebGLRenderer, current: Texture, velocity: Texture, alpha: number, mode: TaaMode, gamma: number): WebGLRenderTarget {
    const u = this.pass.uniforms;
    u.currentFrame.value = current;
    u.velocity.value = velocity;
    u.history.value = this.history.previous.texture;
    u.alpha.value = this.frames === 0 ? 1 : alpha;
    u.mode.value = this.frames === 0 ? 0 : RESOLVE_MODE_INDEX[mode];
    u.gamma.value = gamma;
    this.pass.render(renderer, this.history.next);
    this.history.swap();
    this.frames++;
    return this.history.previous;
  }

  dispose(): void {
    this.pass.dispose();
    this.history.dispose();
    this.currentTexture.dispose();
    this.velocityTexture.dispose();
  }
}
