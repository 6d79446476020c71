/**
 * Sub-pixel jitter of a three.js camera: the projection matrix is shifted by
 * a fraction of a pixel for one frame (src/core/jitter.ts) and restored after,
 * so nothing else (picking, labels) ever sees the jittered matrix.
 */
import type { Camera } from 'three';
import { jitterProjection } from '../../core/jitter';

export class CameraJitter {
  private readonly saved = new Float64Array(16);
  private camera: Camera | null = null;

  /**
   * Moves the image `camera` renders by (dx, dy) pixels of a width × height
   * viewport (+x right, +y up). Call `restore()` after the frame.
   */
  apply(camera: Camera, dx: number, dy: number, width: number, height: number): void {
    if (this.camera) this.restore();
    const m = camera.projectionMatrix.elements;
    this.saved.set(m);
    jitterProjection(m, m, dx, dy, width, height);
    this.camera = camera;
  }

  /** Puts the camera's own projection back (no-op when nothing is applied). */
  restore(): void {
    if (!this.camera) return;
    const m = this.camera.projectionMatrix.elements;
    for (let i = 0; i < 16; i++) m[i] = this.saved[i];
    this.camera = null;
  }
}
