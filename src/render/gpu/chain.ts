/**
 * The pass chain of temporal anti-aliasing: each frame the scene is drawn
 * with a sub-pixel jitter into `current`, then the history blend
 * (taa.frag.glsl, CPU reference src/core/taa.ts) reads `current` and the
 * previous history and writes the next one: two history targets that swap
 * roles every frame (ping-pong), because a pass cannot read the target it
 * writes. No allocation per frame; a resize or reset starts a new history.
 *
 * The stage it runs on should have antialias off (the jitter does the
 * antialiasing; MSAA on the canvas does not reach render targets anyway).
 */
import { Uniform, type Camera, type Object3D, type Texture, type WebGLRenderTarget, type WebGLRenderer } from 'three';
import { JITTER_CYCLE, jitterOffset } from '../../core/jitter';
import { CameraJitter } from './jitter';
import { FullscreenPass } from './pass';
import { createTarget, targetSupport, type TargetPrecision, type TargetSupport } from './targets';
import copyShader from './copy.frag.glsl?raw';
import taaShader from './taa.frag.glsl?raw';

/** Two targets of one size: read the previous, write the next, swap. */
export class PingPong {
  private readonly targets: [WebGLRenderTarget, WebGLRenderTarget];
  private index = 0;

  constructor(width: number, height: number, precision: TargetPrecision) {
    this.targets = [createTarget(width, height, precision), createTarget(width, height, precision)];
  }
  /** The last one written. */
  get previous(): WebGLRenderTarget {
    return this.targets[this.index];
  }
  /** The one to write now. */
  get next(): WebGLRenderTarget {
    return this.targets[1 - this.index];
  }
  swap(): void {
    this.index = 1 - this.index;
  }
  setSize(width: number, height: number): void {
    for (const t of this.targets) t.setSize(width, height);
  }
  dispose(): void {
    for (const t of this.targets) t.dispose();
  }
}

export type TaaUniforms = { currentFrame: Uniform<Texture | null>; history: Uniform<Texture | null>; alpha: Uniform<number> };

/** The history blend as a pass of its own (the chain uses it; tests drive it directly). */
export function createTaaResolvePass(): FullscreenPass<TaaUniforms> {
  return new FullscreenPass<TaaUniforms>(
    taaShader,
    { currentFrame: new Uniform(null), history: new Uniform(null), alpha: new Uniform(1) },
    'TaaResolve',
  );
}

export interface TaaChainOptions {
  /** Render target precision wanted; the chain falls back when the browser lacks it (see `support`). */
  precision?: TargetPrecision;
  /** Weight of the new frame in the blend, in (0, 1]. */
  alpha?: number;
  /** Number of jitter offsets before they repeat. */
  cycle?: number;
}

export class TaaChain {
  readonly support: TargetSupport;
  /** The scene renders here, jittered, with a depth buffer. */
  readonly current: WebGLRenderTarget;
  readonly history: PingPong;
  readonly resolve = createTaaResolvePass();
  private readonly present = new FullscreenPass(copyShader, { source: new Uniform<Texture | null>(null) }, 'TaaPresent');
  private readonly jitter = new CameraJitter();
  /** The jitter of the last frame, in pixels. */
  readonly offset = new Float64Array(2);
  alpha: number;
  cycle: number;
  /** Frames blended since the last reset. */
  frame = 0;
  width: number;
  height: number;

  /** @param width, height in device pixels (the drawing buffer), as every pass works texel for texel */
  constructor(renderer: WebGLRenderer, width: number, height: number, options: TaaChainOptions = {}) {
    this.support = targetSupport(renderer, options.precision ?? 'half');
    this.width = Math.max(1, Math.floor(width));
    this.height = Math.max(1, Math.floor(height));
    this.current = createTarget(this.width, this.height, this.support.precision, true);
    this.history = new PingPong(this.width, this.height, this.support.precision);
    this.alpha = options.alpha ?? 0.1;
    this.cycle = options.cycle ?? JITTER_CYCLE;
  }

  /** Starts a new history: the next frame is taken as it is. */
  reset(): void {
    this.frame = 0;
  }

  /** Resizes every target; the old history no longer matches, so it restarts. */
  setSize(width: number, height: number): void {
    const w = Math.max(1, Math.floor(width));
    const h = Math.max(1, Math.floor(height));
    if (w === this.width && h === this.height) return;
    this.width = w;
    this.height = h;
    this.current.setSize(w, h);
    this.history.setSize(w, h);
    this.reset();
  }

  /**
   * One frame: jittered scene → current, blend → history.next, swap.
   * @returns the new history target (also `history.previous` after the swap)
   */
  render(renderer: WebGLRenderer, scene: Object3D, camera: Camera): WebGLRenderTarget {
    jitterOffset(this.offset, this.frame, this.cycle);
    const previous = renderer.getRenderTarget();
    this.jitter.apply(camera, this.offset[0], this.offset[1], this.width, this.height);
    renderer.setRenderTarget(this.current);
    try {
      renderer.render(scene, camera);
    } finally {
      this.jitter.restore();
      renderer.setRenderTarget(previous);
    }
    const u = this.resolve.uniforms;
    u.currentFrame.value = this.current.texture;
    u.history.value = this.history.previous.texture;
    // First frame: no history yet, take the new frame whole.
    u.alpha.value = this.frame === 0 ? 1 : this.alpha;
    this.resolve.render(renderer, this.history.next);
    this.history.swap();
    this.frame++;
    return this.history.previous;
  }

  /** Draws the latest history into `target` (null: the canvas, which must be width × height device pixels). */
  show(renderer: WebGLRenderer, target: WebGLRenderTarget | null = null): void {
    this.present.uniforms.source.value = this.history.previous.texture;
    this.present.render(renderer, target);
  }

  dispose(): void {
    this.jitter.restore();
    this.current.dispose();
    this.history.dispose();
    this.resolve.dispose();
    this.present.dispose();
  }
}
