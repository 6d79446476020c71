/**
 * Two small drawing helpers of this lesson: a set of small 3D balls drawn as
 * one instanced mesh (equal-t samples on a path), and a coloured strip
 * cleared straight into the canvas (a legend key beside an HTML label).
 */
import { InstancedMesh, Matrix4, MeshLambertMaterial, SphereGeometry, type WebGLRenderer } from 'three';

/** Up to `capacity` balls of one colour; place() writes one, `count` says how many are drawn. */
export class Balls {
  readonly mesh: InstancedMesh;
  private readonly m = new Matrix4();

  constructor(
    readonly capacity: number,
    color: number,
    public radius = 0.04,
  ) {
    // 8 × 6 segments: 80 triangles a ball, round enough at this size.
    this.mesh = new InstancedMesh(new SphereGeometry(1, 8, 6), new MeshLambertMaterial({ color }), capacity);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
  }

  place(i: number, x: number, y: number, z: number, radius = this.radius): void {
    this.m.makeScale(radius, radius, radius).setPosition(x, y, z);
    this.mesh.setMatrixAt(i, this.m);
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  set count(n: number) {
    this.mesh.count = Math.max(0, Math.min(n, this.capacity));
  }
}

/** Fills a rectangle (CSS px from the canvas's top left) with a colour. */
export function fillRect(renderer: WebGLRenderer, canvasHeight: number, x: number, y: number, w: number, h: number, color: number): void {
  renderer.setScissorTest(true);
  renderer.setScissor(x, canvasHeight - y - h, w, h);
  renderer.setViewport(x, canvasHeight - y - h, w, h);
  renderer.setClearColor(color, 1);
  renderer.clear(true, false, false);
  renderer.setScissorTest(false);
}

/** Height in CSS px of the time strip along the bottom edge of a figure. */
export const PLAYHEAD_PX = 4;

/**
 * A thin strip along the bottom of the canvas filled up to t ∈ [0, 1]: time
 * runs even when nothing turns (q1 = q0), and the strip says so.
 */
export function drawPlayhead(renderer: WebGLRenderer, width: number, height: number, t: number, color: number, track: number): void {
  const filled = Math.round(Math.max(0, Math.min(1, t)) * width);
  fillRect(renderer, height, 0, height - PLAYHEAD_PX, width, PLAYHEAD_PX, track);
  if (filled > 0) fillRect(renderer, height, 0, height - PLAYHEAD_PX, filled, PLAYHEAD_PX, color);
}
