/**
 * Float readback of a render target, for tests and probes: one reusable
 * buffer, RGBA floats in row order from the bottom row (GL's order, the same
 * as a DataTexture's data).
 */
import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import { precisionOf } from './targets';

export class FloatReadback {
  private floats = new Float32Array(0);
  private bytes = new Uint8Array(0);

  /**
   * Reads the whole target. The returned array is reused by the next call
   * (copy it to keep it); 8-bit targets are scaled to [0, 1].
   */
  read(renderer: WebGLRenderer, target: WebGLRenderTarget): Float32Array {
    const { width, height } = target;
    const n = width * height * 4;
    if (this.floats.length !== n) this.floats = new Float32Array(n);
    const precision = precisionOf(target);
    if (precision === 'float') {
      renderer.readRenderTargetPixels(target, 0, 0, width, height, this.floats);
    } else if (precision === 'half') {
      // three reads a half target as HALF_FLOAT into a Uint16Array; RGBA/FLOAT
      // is the read every float colour buffer accepts, so read that directly.
      const gl = renderer.getContext();
      const previous = renderer.getRenderTarget();
      renderer.setRenderTarget(target);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, this.floats);
      renderer.setRenderTarget(previous);
    } else {
      if (this.bytes.length !== n) this.bytes = new Uint8Array(n);
      renderer.readRenderTargetPixels(target, 0, 0, width, height, this.bytes);
      for (let i = 0; i < n; i++) this.floats[i] = this.bytes[i] / 255;
    }
    return this.floats;
  }
}
