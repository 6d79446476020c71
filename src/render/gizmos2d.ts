/**
 * Shared 2D drawing for figures: an orthographic view fitted to a world
 * rectangle, thick polylines, discs, and dragging. All buffers are
 * preallocated; updates write into them (no allocation per frame).
 */
import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Color,
  DynamicDrawUsage,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  type WebGLRenderer,
} from 'three';
import type { Stage } from './stage';

/** A viewport (in CSS pixels from the canvas's top left) showing a world rectangle, aspect kept. */
export class View2D {
  readonly camera = new OrthographicCamera(-1, 1, 1, -1, -10, 10);
  readonly scene = new Scene();
  /** Viewport in CSS px. */
  x = 0;
  y = 0;
  width = 1;
  height = 1;
  /** World units per CSS pixel, after fitting. */
  unitsPerPixel = 1;

  /**
   * @param fit 'contain' shows the whole rectangle; 'width' shows exactly
   *   minX..maxX and centres minY..maxY at the same scale (a timeline strip)
   */
  constructor(
    public minX: number,
    public maxX: number,
    public minY: number,
    public maxY: number,
    background: number,
    readonly fit: 'contain' | 'width' = 'contain',
  ) {
    this.scene.background = new Color(background);
  }

  /** Places the view in a canvas region and fits the world rectangle inside it, centred. */
  layout(x: number, y: number, width: number, height: number): void {
    this.x = x;
    this.y = y;
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
    const ww = this.maxX - this.minX;
    const wh = this.maxY - this.minY;
    this.unitsPerPixel = this.fit === 'width' ? ww / this.width : Math.max(ww / this.width, wh / this.height);
    const cx = (this.minX + this.maxX) / 2;
    const cy = (this.minY + this.maxY) / 2;
    const hw = (this.width * this.unitsPerPixel) / 2;
    const hh = (this.height * this.unitsPerPixel) / 2;
    this.camera.left = cx - hw;
    this.camera.right = cx + hw;
    this.camera.top = cy + hh;
    this.camera.bottom = cy - hh;
    this.camera.updateProjectionMatrix();
  }

  /** Renders into this view's viewport of the canvas. */
  render(renderer: WebGLRenderer, canvasHeight: number): void {
    const yGl = canvasHeight - this.y - this.height;
    renderer.setScissorTest(true);
    renderer.setViewport(this.x, yGl, this.width, this.height);
    renderer.setScissor(this.x, yGl, this.width, this.height);
    renderer.render(this.scene, this.camera);
    renderer.setScissorTest(false);
  }

  contains(px: number, py: number): boolean {
    return px >= this.x && px < this.x + this.width && py >= this.y && py < this.y + this.height;
  }

  /** CSS pixel (from the canvas top left) → world, written into out. */
  toWorld(out: number[], px: number, py: number): number[] {
    out[0] = this.camera.left + (px - this.x) * this.unitsPerPixel;
    out[1] = this.camera.top - (py - this.y) * this.unitsPerPixel;
    return out;
  }
}

/**
 * A thick polyline (triangle strip as indexed triangles) with a constant
 * width in pixels; joins are mitred and capped at twice the width.
 */
export class Stroke {
  readonly mesh: Mesh;
  private readonly positions: Float32Array;
  private readonly geometry = new BufferGeometry();

  constructor(
    readonly capacity: number,
    color: number,
    public widthPx = 2,
    z = 0,
  ) {
    this.positions = new Float32Array(capacity * 2 * 3);
    const index = new Uint32Array(Math.max(0, capacity - 1) * 6);
    for (let i = 0; i < capacity - 1; i++) {
      const a = 2 * i;
      index.set([a, a + 1, a + 2, a + 1, a + 3, a + 2], 6 * i);
    }
    const attr = new BufferAttribute(this.positions, 3);
    attr.setUsage(DynamicDrawUsage);
    this.geometry.setAttribute('position', attr);
    this.geometry.setIndex(new BufferAttribute(index, 1));
    this.geometry.setDrawRange(0, 0);
    this.mesh = new Mesh(this.geometry, new MeshBasicMaterial({ color, transparent: false }));
    this.mesh.position.z = z;
    this.mesh.frustumCulled = false;
  }

  setColor(color: number): void {
    (this.mesh.material as MeshBasicMaterial).color.setHex(color);
  }

  /**
   * @param xy flat x,y pairs
   * @param count number of points used (≤ capacity)
   * @param unitsPerPixel from the View2D the stroke is drawn in
   */
  set(xy: ArrayLike<number>, count: number, unitsPerPixel: number): void {
    const n = Math.min(count, this.capacity);
    const half = (this.widthPx * unitsPerPixel) / 2;
    const p = this.positions;
    for (let i = 0; i < n; i++) {
      const i0 = Math.max(0, i - 1);
      const i1 = Math.min(n - 1, i + 1);
      let dx = xy[2 * i1] - xy[2 * i0];
      let dy = xy[2 * i1 + 1] - xy[2 * i0 + 1];
      let len = Math.hypot(dx, dy);
      // A zero-length neighbourhood (coincident points) keeps the previous direction.
      if (len < 1e-12) {
        dx = 1;
        dy = 0;
        len = 1;
      }
      let nx = -dy / len;
      let ny = dx / len;
      // Mitre: scale the normal by 1/cos of half the turn, capped.
      let scale = 1;
      if (i > 0 && i < n - 1) {
        const ax = xy[2 * i] - xy[2 * i0], ay = xy[2 * i + 1] - xy[2 * i0 + 1];
        const la = Math.hypot(ax, ay);
        if (la > 1e-12) {
          const c = Math.abs((-ay / la) * nx + (ax / la) * ny);
          scale = Math.min(2, 1 / Math.max(c, 0.5));
        }
      }
      nx *= half * scale;
      ny *= half * scale;
      const o = 6 * i;
      p[o] = xy[2 * i] + nx;
      p[o + 1] = xy[2 * i + 1] + ny;
      p[o + 2] = 0;
      p[o + 3] = xy[2 * i] - nx;
      p[o + 4] = xy[2 * i + 1] - ny;
      p[o + 5] = 0;
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.setDrawRange(0, Math.max(0, n - 1) * 6);
  }

  dispose(): void {
    this.geometry.dispose();
    (this.mesh.material as MeshBasicMaterial).dispose();
  }
}

/** Up to `capacity` filled discs of a radius in pixels, one colour each. */
export class Discs {
  readonly mesh: InstancedMesh;
  private readonly m = new Matrix4();
  private readonly c = new Color();

  constructor(
    readonly capacity: number,
    color: number,
    public radiusPx = 5,
    z = 0.1,
  ) {
    const geometry = new CircleGeometry(1, 24);
    this.mesh = new InstancedMesh(geometry, new MeshBasicMaterial({ color: 0xffffff }), capacity);
    this.mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    this.mesh.count = 0;
    this.mesh.position.z = z;
    this.mesh.frustumCulled = false;
    for (let i = 0; i < capacity; i++) this.mesh.setColorAt(i, this.c.setHex(color));
  }

  /** Writes disc i (i < capacity); the caller sets `count`. */
  place(i: number, x: number, y: number, unitsPerPixel: number, color?: number, radiusPx = this.radiusPx): void {
    const r = radiusPx * unitsPerPixel;
    this.m.makeScale(r, r, 1).setPosition(x, y, 0);
    this.mesh.setMatrixAt(i, this.m);
    if (color !== undefined) {
      this.mesh.setColorAt(i, this.c.setHex(color));
      this.mesh.instanceColor!.needsUpdate = true;
    }
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  set count(n: number) {
    this.mesh.count = Math.min(n, this.capacity);
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    (this.mesh.material as MeshBasicMaterial).dispose();
    this.mesh.dispose();
  }
}

export interface DragHandlers {
  /** Returns a handle id when the pointer at (px, py) grabs something, else null. */
  pick(px: number, py: number): number | null;
  move(handle: number, px: number, py: number): void;
  end?(): void;
}

/** Pointer dragging on a stage's canvas with pointer capture; removed with the stage. */
export function enableDrag(stage: Stage, h: DragHandlers): void {
  const canvas = stage.canvas;
  let active: number | null = null;
  const local = (e: PointerEvent) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top] as const;
  };
  stage.listen(canvas, 'pointerdown', (e) => {
    const [x, y] = local(e);
    active = h.pick(x, y);
    if (active !== null) {
      canvas.setPointerCapture(e.pointerId);
      e.preventDefault();
    }
  });
  stage.listen(canvas, 'pointermove', (e) => {
    const [x, y] = local(e);
    if (active !== null) h.move(active, x, y);
    else canvas.classList.toggle('can-grab', h.pick(x, y) !== null);
  });
  const stop = (e: PointerEvent) => {
    if (active === null) return;
    active = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    h.end?.();
  };
  stage.listen(canvas, 'pointerup', stop);
  stage.listen(canvas, 'pointercancel', stop);
}
