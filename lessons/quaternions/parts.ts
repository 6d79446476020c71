/**
 * Small drawing helpers of this lesson's figures: translucent "ghost" copies
 * of the orientation marker, a bar chart drawn in pixel units, and applying a
 * core quaternion [x, y, z, w] to a three.js object.
 */
import {
  Color,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PlaneGeometry,
  SphereGeometry,
  type Group,
  type Object3D,
} from 'three';
import { orientationMarker } from '../../src/render/gizmos3d';
import { View2D } from '../../src/render/gizmos2d';
import { palette } from '../../src/render/theme';

/** Colours of the components s, x, y, z (x, y, z as the axes arrows). Indexed like the core layout [x, y, z, w]. */
export const COMPONENT_COLORS = [palette.vermillion, palette.green, palette.blue, palette.ink] as const;

/** Sets an object's orientation from a core quaternion (unit, [x, y, z, w]). */
export function orient(obj: Object3D, q: ArrayLike<number>): void {
  obj.quaternion.set(q[0], q[1], q[2], q[3]);
}

/** The orientation marker drawn as a single-colour translucent ghost. */
export function ghostMarker(color: number, opacity: number, scale = 1): Group {
  const g = orientationMarker(scale);
  g.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh) return;
    const m = mesh.material as MeshLambertMaterial;
    m.color.setHex(color);
    m.transparent = true;
    m.opacity = opacity;
    m.depthWrite = false;
  });
  g.renderOrder = 1;
  return g;
}

/**
 * A 2D view whose world units are CSS pixels, y up, origin at the view's
 * bottom left: charts place bars and labels by pixels.
 */
export class PixelView extends View2D {
  constructor(background: number) {
    super(0, 1, 0, 1, background, 'pixels');
  }
}

/** Up to `capacity` axis-aligned rectangles (bars), one colour each, in a PixelView. */
export class Bars {
  readonly mesh: InstancedMesh;
  private readonly m = new Matrix4();
  private readonly c = new Color();

  constructor(readonly capacity: number) {
    this.mesh = new InstancedMesh(new PlaneGeometry(1, 1), new MeshBasicMaterial({ color: 0xffffff }), capacity);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
    for (let i = 0; i < capacity; i++) this.mesh.setColorAt(i, this.c.setHex(palette.muted));
  }

  /** Rectangle i from (x0, y0) to (x1, y1); a zero height still shows a hairline. */
  place(i: number, x0: number, y0: number, x1: number, y1: number, color: number): void {
    const w = Math.max(1, Math.abs(x1 - x0));
    const h = Math.max(1, Math.abs(y1 - y0));
    this.m.makeScale(w, h, 1).setPosition((x0 + x1) / 2, (y0 + y1) / 2, 0);
    this.mesh.setMatrixAt(i, this.m);
    this.mesh.setColorAt(i, this.c.setHex(color));
    this.mesh.instanceMatrix.needsUpdate = true;
    this.mesh.instanceColor!.needsUpdate = true;
  }

  set count(n: number) {
    this.mesh.count = Math.min(n, this.capacity);
  }
}

/** Up to `capacity` small spheres of one colour (a dotted path that reads better than a 1-pixel line). */
export class Beads {
  readonly mesh: InstancedMesh;
  private readonly m = new Matrix4();

  constructor(readonly capacity: number, color: number, readonly radius = 0.03) {
    this.mesh = new InstancedMesh(new SphereGeometry(1, 8, 6), new MeshLambertMaterial({ color }), capacity);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
  }

  /** Bead i at (x, y, z); the caller sets `count`. */
  place(i: number, x: number, y: number, z: number, radius = this.radius): void {
    this.m.makeScale(radius, radius, radius).setPosition(x, y, z);
    this.mesh.setMatrixAt(i, this.m);
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  set count(n: number) {
    this.mesh.count = Math.min(n, this.capacity);
  }
}
