/**
 * Shared 2D drawing for figures: thick polylines, discs sized in pixels,
 * picking the nearest handle, and dragging. All buffers are
 * preallocated; updates write into them (no allocation per frame).
 */
import { BufferAttribute, BufferGeometry, DynamicDrawUsage, Mesh, MeshBasicMaterial } from 'three';
import { Markers } from './markers';
import type { Stage } from './stage';

export { View2D } from './view';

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

  /** A single segment (x0, y0)–(x1, y1): an arm, a playhead. */
  segment(x0: number, y0: number, x1: number, y1: number, unitsPerPixel: number): void {
    const s = this.seg;
    s[0] = x0; s[1] = y0; s[2] = x1; s[3] = y1;
    this.set(s, 2, unitsPerPixel);
  }

  private readonly seg = new Float64Array(4);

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

/**
 * `count` points (x, y pairs) round a circle of `radius` about the origin,
 * the last equal to the first so a Stroke closes it.
 */
export function circlePoints(count: number, radius = 1): Float64Array {
  const xy = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    xy[2 * i] = radius * Math.cos((2 * Math.PI * i) / (count - 1));
    xy[2 * i + 1] = radius * Math.sin((2 * Math.PI * i) / (count - 1));
  }
  return xy;
}

/**
 * `count` points (x, y pairs) along an arc of a circle of `radius` about the
 * origin, from angle `from` to `to` (radians, counter-clockwise for to > from),
 * written into out (no allocation: an arc that changes with the parameters).
 */
export function arcPoints(out: Float64Array, count: number, radius: number, from: number, to: number): Float64Array {
  for (let i = 0; i < count; i++) {
    const a = from + ((to - from) * i) / (count - 1);
    out[2 * i] = radius * Math.cos(a);
    out[2 * i + 1] = radius * Math.sin(a);
  }
  return out;
}

/** Up to `capacity` flat discs whose radius is given in CSS pixels (2D views). */
export class Discs extends Markers {
  constructor(capacity: number, color: number, public radiusPx = 5, z = 0.1) {
    super(capacity, 'disc', color, 1, z);
  }

  /**
   * Writes disc i (i < capacity) at world (x, y) with a radius in CSS pixels
   * (converted with the view's unitsPerPixel); the caller sets `count`.
   */
  override place(i: number, x: number, y: number, unitsPerPixel: number, color?: number, radiusPx = this.radiusPx): void {
    super.placeScaled(i, x, y, 0, radiusPx * unitsPerPixel, radiusPx * unitsPerPixel, 1, color);
  }
}

/**
 * The handle nearest to a pointer, within `maxPx` CSS pixels, or null.
 * @param handleAt writes handle i's pixel position into out
 */
export function nearestHandle(px: number, py: number, count: number, handleAt: (out: number[], i: number) => void, maxPx = 14): number | null {
  let best: number | null = null;
  let bestD = maxPx * maxPx;
  for (let i = 0; i < count; i++) {
    handleAt(scratchPx, i);
    const d = (scratchPx[0] - px) ** 2 + (scratchPx[1] - py) ** 2;
    if (d <= bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}
const scratchPx = [0, 0];

export interface DragHandlers {
  /** Returns a handle id when the pointer at (px, py) grabs something, else null. */
  pick(px: number, py: number): number | null;
  move(handle: number, px: number, py: number): void;
  end?(): void;
  /** What the scene's own keys do, for the canvas's description ("Keys 1 to 4 pick a key; arrows move it."). */
  keys?: string;
}

/**
 * Pointer dragging on a stage's canvas with pointer capture; removed with the stage.
 * The canvas lets the browser pan vertically (touch-action: pan-y in site.css),
 * so a swipe scrolls the page; only a touch that starts on a handle is kept
 * (its touchstart default is prevented) and drags it.
 */
export function enableDrag(stage: Stage, h: DragHandlers): void {
  const canvas = stage.canvas;
  let active: number | null = null;
  const local = (e: { clientX: number; clientY: number }) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top] as const;
  };
  stage.declareInput({ drag: true, keys: h.keys });
  // Non-passive: preventDefault here is what stops the page from scrolling under a dragged handle.
  stage.listen(
    canvas,
    'touchstart',
    (e) => {
      const t = e.touches[0];
      if (e.touches.length !== 1 || !t) return;
      const [x, y] = local(t);
      // Not cancelable while a fling still scrolls the page: then the touch only stops the fling.
      if (e.cancelable && h.pick(x, y) !== null) e.preventDefault();
    },
    { passive: false },
  );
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
    else if (e.pointerType === 'mouse') canvas.classList.toggle('can-grab', h.pick(x, y) !== null);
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
