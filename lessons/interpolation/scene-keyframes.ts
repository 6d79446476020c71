/**
 * Keyframes in space and on a timeline; a dot moves by linear interpolation.
 * Drag a key in space (x, y) or on the timeline (time); on the focused
 * canvas, keys 1–6 pick a key, arrows move it, Shift+arrows change its time.
 */
import type { WebGLRenderer } from 'three';
import { sampleLinear } from '../../src/core/interpolation';
import { disposeObject } from '../../src/render/dispose';
import { Discs, enableDrag, Stroke, View2D } from '../../src/render/gizmos2d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { keyArrays } from './model';

interface P {
  t: number;
  keys: number[][];
}

const MAX_KEYS = 6;
const TRAIL = 25;
const PICK_PX = 14;

export function createKeyframeScene(ctx: SceneContext<P>): Scene<P> {
  const space = new View2D(-1.1, 1.1, -1.1, 1.1, palette.background);
  const timeline = new View2D(-0.06, 1.06, -0.5, 0.5, 0xefede6, 'width');
  const labels = new Labels(ctx.stage.host);

  const frame = new Stroke(5, palette.grid, 1.5, -0.5);
  const path = new Stroke(MAX_KEYS, palette.muted, 3, 0);
  const keyDots = new Discs(MAX_KEYS, palette.orange, 8, 0.2);
  const trail = new Discs(TRAIL, palette.sky, 3.5, 0.1);
  const object = new Discs(1, palette.blue, 10, 0.3);
  space.scene.add(frame.mesh, path.mesh, trail.mesh, keyDots.mesh, object.mesh);

  const base = new Stroke(2, palette.axis, 2, 0);
  const playhead = new Stroke(2, palette.blue, 2.5, 0.3);
  const keyTicks = new Discs(MAX_KEYS, palette.orange, 7, 0.2);
  timeline.scene.add(base.mesh, playhead.mesh, keyTicks.mesh);

  const times = new Float64Array(MAX_KEYS);
  const values = new Float64Array(2 * MAX_KEYS);
  const p2 = new Float64Array(2);
  const xy = new Float64Array(2 * MAX_KEYS);
  const seg = new Float64Array(4);
  const world = [0, 0];
  let params = ctx.params;
  let count = 0;
  // Views of the first `count` keys, remade only when the number of keys changes.
  let keyTimes = times.subarray(0, 0);
  let keyValues = values.subarray(0, 0);
  let selected = 0;
  let w = 1, h = 1;

  const draw = () => {
    const upp = space.unitsPerPixel;
    const n = keyArrays(params, times, values);
    if (n !== count) {
      count = n;
      keyTimes = times.subarray(0, n);
      keyValues = values.subarray(0, 2 * n);
    }
    frame.set([-1, -1, 1, -1, 1, 1, -1, 1, -1, -1], 5, upp);
    for (let i = 0; i < count; i++) {
      xy[2 * i] = values[2 * i];
      xy[2 * i + 1] = values[2 * i + 1];
      keyDots.place(i, values[2 * i], values[2 * i + 1], upp, i === selected ? palette.vermillion : palette.orange);
      keyTicks.place(i, times[i], 0, timeline.unitsPerPixel, i === selected ? palette.vermillion : palette.orange);
    }
    keyDots.count = count;
    keyTicks.count = count;
    path.set(xy, count, upp);
    // Equal steps of time: their spacing shows each segment's speed.
    for (let k = 0; k < TRAIL; k++) {
      sampleLinear(p2, keyTimes, keyValues, 2, k / (TRAIL - 1));
      trail.place(k, p2[0], p2[1], upp);
    }
    trail.count = TRAIL;
    sampleLinear(p2, keyTimes, keyValues, 2, params.t);
    object.place(0, p2[0], p2[1], upp);
    object.count = 1;
    seg[0] = 0; seg[1] = 0; seg[2] = 1; seg[3] = 0;
    base.set(seg, 2, timeline.unitsPerPixel);
    const half = (timeline.height / 2 - 4) * timeline.unitsPerPixel;
    seg[0] = params.t; seg[1] = -half; seg[2] = params.t; seg[3] = half;
    playhead.set(seg, 2, timeline.unitsPerPixel);

    labels.begin();
    for (let i = 0; i < count; i++) {
      const [px, py] = toPixel(space, values[2 * i], values[2 * i + 1]);
      labels.add(`key ${i + 1}`, px + 10, py - 22);
    }
    const tl = timeline;
    labels.add('timeline', tl.x + 6, tl.y + 4, 'muted');
    const [x0, y0] = toPixel(tl, 0, 0);
    const [x1] = toPixel(tl, 1, 0);
    labels.add('0', x0 - 4, y0 + 10, 'muted');
    labels.add('1', x1 - 4, y0 + 10, 'muted');
    const [xp] = toPixel(tl, params.t, 0);
    labels.add(`t = ${params.t.toFixed(2)}`, Math.min(xp + 6, tl.x + tl.width - 60), tl.y + 4);
    labels.end();
  };

  function toPixel(v: View2D, x: number, y: number): [number, number] {
    return [v.x + (x - v.camera.left) / v.unitsPerPixel, v.y + (v.camera.top - y) / v.unitsPerPixel];
  }

  const moveKey = (i: number, time: number | null, x: number | null, y: number | null) => {
    const keys = params.keys.map((k) => [...k]);
    if (time !== null) {
      // Keep the order of key times: a key cannot pass its neighbours.
      const lo = i > 0 ? keys[i - 1][0] : 0;
      const hi = i < keys.length - 1 ? keys[i + 1][0] : 1;
      keys[i][0] = Math.min(hi, Math.max(lo, time));
    }
    if (x !== null) keys[i][1] = x;
    if (y !== null) keys[i][2] = y;
    ctx.setParams({ keys });
  };

  enableDrag(ctx.stage, {
    pick(px, py) {
      let best: number | null = null;
      let bestD = PICK_PX;
      for (let i = 0; i < count; i++) {
        const [sx, sy] = toPixel(space, values[2 * i], values[2 * i + 1]);
        const [tx, ty] = toPixel(timeline, times[i], 0);
        const ds = Math.hypot(sx - px, sy - py);
        const dt = Math.hypot(tx - px, ty - py);
        if (space.contains(px, py) && ds < bestD) (bestD = ds), (best = i);
        if (timeline.contains(px, py) && dt < bestD) (bestD = dt), (best = i + 100);
      }
      if (best !== null) selected = best % 100;
      return best;
    },
    move(handle, px, py) {
      if (handle >= 100) {
        timeline.toWorld(world, px, py);
        moveKey(handle - 100, world[0], null, null);
      } else {
        space.toWorld(world, px, py);
        moveKey(handle, null, world[0], world[1]);
      }
    },
  });

  ctx.stage.listen(ctx.stage.canvas, 'keydown', (e) => {
    const digit = Number(e.key);
    if (Number.isInteger(digit) && digit >= 1 && digit <= count) {
      selected = digit - 1;
      draw();
      ctx.stage.invalidate();
      return;
    }
    const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
    if (!dir) return;
    e.preventDefault();
    const k = params.keys[selected];
    if (!k) return;
    if (e.shiftKey) moveKey(selected, k[0] + dir[0] * 0.01, null, null);
    else moveKey(selected, null, k[1] + dir[0] * 0.02, k[2] + dir[1] * 0.02);
  });

  return {
    update(p) {
      params = p;
      draw();
    },
    render(renderer: WebGLRenderer, width: number, height: number) {
      if (width !== w || height !== h) {
        w = width;
        h = height;
        const th = Math.round(Math.min(90, Math.max(56, height * 0.2)));
        space.layout(0, 0, width, height - th);
        timeline.layout(0, height - th, width, th);
        draw();
      }
      space.render(renderer, height);
      timeline.render(renderer, height);
    },
    dispose() {
      disposeObject(space.scene);
      disposeObject(timeline.scene);
      labels.dispose();
    },
  };
}
