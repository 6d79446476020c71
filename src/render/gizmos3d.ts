/**
 * Shared 3D pieces for the rotation figures: orbiting the views, arrows, traces (polylines with preallocated buffers), axes, and an
 * asymmetric object whose orientation is easy to read.
 */
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  DynamicDrawUsage,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type Object3D,
} from 'three';
import { disposeObject } from './dispose';
import type { Stage } from './stage';
import { palette } from './theme';
import { View3D } from './view';

export { View3D } from './view';

const Y_UP = new Vector3(0, 1, 0);

/** The orbit's keys, for the canvas's accessible description (the page shows it). */
export const ORBIT_KEYS = 'Left and right arrows turn the view around; up and down arrows tilt it.';

/**
 * Orbit the views by dragging on them (and with arrow keys on the focused
 * canvas, unless a scene handles them first). Calls onChange after each move.
 * On touch only a sideways drag orbits (azimuth): the canvas lets the browser
 * pan vertically, so a vertical swipe scrolls the page; the arrows tilt.
 */
export function enableOrbit(stage: Stage, views: View3D[], onChange: () => void): void {
  const canvas = stage.canvas;
  let active: View3D | null = null;
  let touch = false;
  let lastX = 0, lastY = 0;
  stage.declareInput({ orbit: true, keys: ORBIT_KEYS });
  // Reset puts the camera back too: the view a link opens with.
  const start = views.map((v) => [v.azimuth, v.elevation]);
  stage.onReset(() => {
    views.forEach((v, i) => {
      [v.azimuth, v.elevation] = start[i];
      v.placeCamera();
    });
    onChange();
  });
  stage.listen(canvas, 'pointerdown', (e) => {
    const r = canvas.getBoundingClientRect();
    const x = e.clientX - r.left, y = e.clientY - r.top;
    active = views.find((v) => v.contains(x, y)) ?? null;
    if (!active) return;
    touch = e.pointerType === 'touch';
    lastX = e.clientX;
    lastY = e.clientY;
    canvas.setPointerCapture(e.pointerId);
  });
  stage.listen(canvas, 'pointermove', (e) => {
    if (!active) return;
    const dx = e.clientX - lastX, dy = touch ? 0 : e.clientY - lastY;
    lastX = e.clientX;
    lastY = e.clientY;
    for (const v of views) {
      v.azimuth -= dx * 0.01;
      v.elevation += dy * 0.01;
      v.placeCamera();
    }
    onChange();
  });
  const stop = (e: PointerEvent) => {
    active = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
  };
  stage.listen(canvas, 'pointerup', stop);
  stage.listen(canvas, 'pointercancel', stop);
  const deg = (r: number) => Math.round((r * 180) / Math.PI);
  stage.listen(canvas, 'keydown', (e) => {
    if (e.defaultPrevented) return;
    const d = { ArrowLeft: [0.1, 0], ArrowRight: [-0.1, 0], ArrowUp: [0, 0.1], ArrowDown: [0, -0.1] }[e.key];
    if (!d) return;
    e.preventDefault();
    for (const v of views) {
      v.azimuth += d[0];
      v.elevation += d[1];
      v.placeCamera();
    }
    onChange();
    const v = views[0];
    // Azimuth keeps turning past a full circle; say it in (−180°, 180°].
    if (v) stage.announce(`View turned: azimuth ${180 - ((((180 - deg(v.azimuth)) % 360) + 360) % 360)}°, elevation ${deg(v.elevation)}°.`);
  });
}

/** An arrow from an origin along a vector: a cylinder shaft and a cone head. */
export class Arrow {
  readonly group = new Group();
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private readonly q = new Quaternion();
  private readonly dir = new Vector3();

  constructor(color: number, readonly radius = 0.035) {
    const material = new MeshLambertMaterial({ color });
    this.shaft = new Mesh(new CylinderGeometry(radius, radius, 1, 12), material);
    this.head = new Mesh(new ConeGeometry(radius * 2.6, 1, 16), material);
    this.group.add(this.shaft, this.head);
  }

  /** Points from (ox, oy, oz) along (vx, vy, vz); hidden when the vector is (nearly) zero. */
  set(ox: number, oy: number, oz: number, vx: number, vy: number, vz: number): void {
    const len = Math.hypot(vx, vy, vz);
    this.group.visible = len > 1e-6;
    if (!this.group.visible) return;
    this.dir.set(vx / len, vy / len, vz / len);
    this.q.setFromUnitVectors(Y_UP, this.dir);
    const headLen = Math.min(len * 0.4, this.radius * 7);
    const shaftLen = len - headLen;
    this.group.position.set(ox, oy, oz);
    this.group.quaternion.copy(this.q);
    this.shaft.scale.set(1, Math.max(shaftLen, 1e-4), 1);
    this.shaft.position.set(0, shaftLen / 2, 0);
    this.head.scale.set(1, headLen, 1);
    this.head.position.set(0, shaftLen + headLen / 2, 0);
  }

  setColor(color: number): void {
    (this.shaft.material as MeshLambertMaterial).color.setHex(color);
  }

  dispose(): void {
    disposeObject(this.group);
  }
}

/** A 3D polyline of up to `capacity` points (a path traced on a sphere, a circle). */
export class Trace {
  readonly line: Line;
  private readonly positions: Float32Array;

  constructor(readonly capacity: number, color: number, opacity = 1) {
    this.positions = new Float32Array(capacity * 3);
    const geometry = new BufferGeometry();
    const attr = new BufferAttribute(this.positions, 3);
    attr.setUsage(DynamicDrawUsage);
    geometry.setAttribute('position', attr);
    geometry.setDrawRange(0, 0);
    this.line = new Line(geometry, new LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
    this.line.frustumCulled = false;
  }

  /** Sets point i; call commit(count) after the last one. */
  setPoint(i: number, x: number, y: number, z: number): void {
    this.positions[3 * i] = x;
    this.positions[3 * i + 1] = y;
    this.positions[3 * i + 2] = z;
  }

  commit(count: number): void {
    this.line.geometry.attributes.position.needsUpdate = true;
    this.line.geometry.setDrawRange(0, Math.min(count, this.capacity));
  }

  dispose(): void {
    disposeObject(this.line);
  }
}

/** Sets an object's orientation from a core quaternion [x, y, z, w] (unit). */
export function orient(obj: Object3D, q: ArrayLike<number>): void {
  obj.quaternion.set(q[0], q[1], q[2], q[3]);
}

/**
 * Turns an object (e.g. orientationMarker()) into a single-colour
 * translucent "ghost": a pose to compare against, drawn after the opaque
 * objects and without hiding them.
 */
export function ghost<T extends Object3D>(obj: T, color: number, opacity: number): T {
  obj.traverse((o) => {
    if ((o as Mesh).isMesh) ((o as Mesh).material as MeshLambertMaterial).color.setHex(color);
  });
  return translucent(obj, opacity);
}

/**
 * Makes an object translucent in its own colours (a pose "before", shown
 * behind the current one): drawn after the opaque objects, hiding none.
 */
export function translucent<T extends Object3D>(obj: T, opacity: number): T {
  obj.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh) return;
    const m = mesh.material as MeshLambertMaterial;
    m.transparent = true;
    m.opacity = opacity;
    m.depthWrite = false;
  });
  obj.renderOrder = 1;
  return obj;
}

/** The x, y, z axes as red, green, blue arrows of the given length. */
export function axesArrows(length = 1.6): Group {
  const g = new Group();
  const colors = [palette.vermillion, palette.green, palette.blue];
  for (let i = 0; i < 3; i++) {
    const a = new Arrow(colors[i], 0.02);
    a.set(0, 0, 0, i === 0 ? length : 0, i === 1 ? length : 0, i === 2 ? length : 0);
    g.add(a.group);
  }
  return g;
}

/**
 * An object whose orientation reads at a glance: a body along +x (the nose,
 * orange), a fin along +y (blue), and a wing along z (grey), so no rotation
 * looks like another.
 */
export function orientationMarker(scale = 1): Group {
  const g = new Group();
  const body = new Mesh(new BoxGeometry(1.6 * scale, 0.28 * scale, 0.28 * scale), new MeshLambertMaterial({ color: 0xd8d3c4 }));
  const nose = new Mesh(new ConeGeometry(0.2 * scale, 0.45 * scale, 16), new MeshLambertMaterial({ color: palette.orange }));
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = 1.02 * scale;
  const fin = new Mesh(new BoxGeometry(0.35 * scale, 0.55 * scale, 0.06 * scale), new MeshLambertMaterial({ color: palette.blue }));
  fin.position.set(-0.55 * scale, 0.38 * scale, 0);
  const wing = new Mesh(new BoxGeometry(0.45 * scale, 0.06 * scale, 1.5 * scale), new MeshLambertMaterial({ color: 0x8a877f }));
  wing.position.x = 0.05 * scale;
  g.add(body, nose, fin, wing);
  return g;
}

/** A faint wireframe-like sphere (latitude and longitude circles) to trace paths on. */
export function guideSphere(radius: number, color: number = palette.grid): Group {
  const g = new Group();
  const n = 64;
  for (let k = 0; k < 6; k++) {
    const ring = new Trace(n + 1, color);
    const lon = (k * Math.PI) / 6;
    for (let i = 0; i <= n; i++) {
      const a = (2 * Math.PI * i) / n;
      ring.setPoint(i, radius * Math.cos(a) * Math.cos(lon), radius * Math.sin(a), radius * Math.cos(a) * Math.sin(lon));
    }
    ring.commit(n + 1);
    g.add(ring.line);
  }
  for (let k = -2; k <= 2; k++) {
    const ring = new Trace(n + 1, color);
    const lat = (k * Math.PI) / 6;
    for (let i = 0; i <= n; i++) {
      const a = (2 * Math.PI * i) / n;
      ring.setPoint(i, radius * Math.cos(lat) * Math.cos(a), radius * Math.sin(lat), radius * Math.cos(lat) * Math.sin(a));
    }
    ring.commit(n + 1);
    g.add(ring.line);
  }
  return g;
}

/** A small sphere marker. */
export function dot(color: number, radius = 0.06): Mesh {
  return new Mesh(new SphereGeometry(radius, 16, 12), new MeshLambertMaterial({ color }));
}
