/**
 * The playground: q1 and q2 set by axis and angle (and a length for q1).
 * Top: one object rotated by q1·q2, another by q2·q1, each with the axis of
 * its rotation. Bottom: the four components of q1, q2, q1·q2 and q2·q1 as bars.
 */
import type { WebGLRenderer } from 'three';
import { toAxisAngle } from '../../src/core/quaternion';
import { disposeObject } from '../../src/render/dispose';
import { Arrow, axesArrows, enableOrbit, orientationMarker, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { DEG, num, Products, vec, type ProductParams } from './model';
import { Bars, COMPONENT_COLORS, orient, PixelView } from './parts';

const GROUPS = 4;
/** Bar height scale: the chart shows components in [−BAR_RANGE, BAR_RANGE]. */
const BAR_RANGE = 2;
/** Components in the order the slides write them: s, x, y, z (indices into [x, y, z, w]). */
const ORDER = [3, 0, 1, 2] as const;
const NAMES = ['s', 'x', 'y', 'z'] as const;

export function createProductScene(ctx: SceneContext<ProductParams>): Scene<ProductParams> {
  const views = [new View3D(0.65, 0.4, 5.6), new View3D(0.65, 0.4, 5.6, 0xf1f0ea)];
  const objects = views.map(() => orientationMarker(1));
  const axisArrows = views.map(() => new Arrow(palette.purple, 0.03));
  views.forEach((v, i) => {
    v.scene.add(axesArrows(1.25), objects[i], axisArrows[i].group);
  });
  const chart = new PixelView(0xefede6);
  const bars = new Bars(GROUPS * 4 + GROUPS * 3);
  chart.scene.add(bars.mesh);
  const labels = new Labels(ctx.stage.host);
  enableOrbit(ctx.stage, views, () => {
    draw();
    ctx.stage.invalidate();
  });

  const products = new Products();
  const axis = new Float64Array(3);
  const pix = [0, 0];
  const tip = views[0].camera.position.clone();
  let params = ctx.params;
  let w = 0, h = 0;

  /** Axis and angle in [0°, 180°] of a unit quaternion, into `axis`; returns degrees. */
  const axisAngle = (q: Float64Array): number => {
    let a = toAxisAngle(axis, q);
    if (a > Math.PI) {
      // Same rotation the other way round: 2π − θ about −n.
      a = 2 * Math.PI - a;
      axis[0] = -axis[0];
      axis[1] = -axis[1];
      axis[2] = -axis[2];
    }
    return a / DEG;
  };

  const draw = () => {
    // Labels project through the camera: bring its matrices up to date before the first render.
    for (const v of views) v.camera.updateMatrixWorld();
    products.update(params);
    labels.begin();
    const units = [products.u12, products.u21];
    const titles = ['q1 · q2', 'q2 · q1'];
    const subtitles = ['q2 first, then q1', 'q1 first, then q2'];
    for (let i = 0; i < 2; i++) {
      const v = views[i];
      orient(objects[i], units[i]);
      const deg = axisAngle(units[i]);
      const show = deg > 0.05;
      axisArrows[i].set(0, 0, 0, 1.75 * axis[0], 1.75 * axis[1], 1.75 * axis[2]);
      axisArrows[i].group.visible = show;
      labels.add(titles[i], v.x + 8, v.y + 8, 'title');
      labels.add(subtitles[i], v.x + 8, v.y + 26, 'muted');
      if (!show) labels.add('no rotation', v.x + 8, v.y + v.height - 22, 'qn-axis');
      else if (v.width >= 300) labels.add(`${num(deg, 1)}° about ${vec(axis)}`, v.x + 8, v.y + v.height - 22, 'qn-axis');
      else {
        labels.add(`${num(deg, 1)}° about`, v.x + 8, v.y + v.height - 40, 'qn-axis');
        labels.add(vec(axis), v.x + 8, v.y + v.height - 22, 'qn-axis');
      }
      if (show) {
        tip.set(1.9 * axis[0], 1.9 * axis[1], 1.9 * axis[2]);
        v.toPixel(pix, tip);
        if (v.contains(pix[0], pix[1])) labels.add('axis', pix[0] + 4, pix[1] - 8, 'qn-axis');
      }
    }

    // Components as bars, one group per quaternion.
    const cw = chart.width, ch = chart.height;
    const bottom = 20, top = 10;
    const zero = bottom + (ch - bottom - top) / 2;
    const perUnit = (ch - bottom - top) / 2 / BAR_RANGE;
    const margin = 10;
    const gw = (cw - 2 * margin) / GROUPS;
    const bw = Math.max(3, Math.min(22, gw * 0.14));
    const quats = [products.q1, products.q2, products.q12, products.q21];
    const names = ['q1', 'q2', 'q1·q2', 'q2·q1'];
    let k = 0;
    for (let g = 0; g < GROUPS; g++) {
      const gx = margin + g * gw;
      const x0 = gx + gw * 0.12;
      const x1 = x0 + 4 * bw * 1.45;
      bars.place(k++, x0 - 3, zero, x1, zero, palette.axis);
      bars.place(k++, x0 - 3, zero + perUnit, x1, zero + perUnit, palette.grid);
      bars.place(k++, x0 - 3, zero - perUnit, x1, zero - perUnit, palette.grid);
      for (let c = 0; c < 4; c++) {
        const value = quats[g][ORDER[c]];
        const bx = x0 + c * bw * 1.45;
        bars.place(k++, bx, zero, bx + bw, zero + value * perUnit, COMPONENT_COLORS[ORDER[c]]);
        if (gw > 70) labels.add(NAMES[c], chart.px(bx + bw / 2 - 4), chart.py(bottom) + 3, `qn-${NAMES[c]}`);
      }
      labels.add(names[g], chart.px(x0 - 3), chart.py(ch - 2), 'title');
    }
    bars.count = k;
    labels.add('+1', chart.px(0), chart.py(zero + perUnit) - 7, 'muted');
    labels.add('−1', chart.px(0), chart.py(zero - perUnit) - 7, 'muted');
    labels.end();
  };

  return {
    update(p) {
      params = p;
      draw();
    },
    render(renderer: WebGLRenderer, width: number, height: number) {
      if (width !== w || height !== h) {
        w = width;
        h = height;
        const top = Math.round(height * 0.68);
        const half = Math.floor(width / 2);
        views[0].layout(0, 0, half, top);
        views[1].layout(half, 0, width - half, top);
        chart.layout(0, top, width, height - top);
        draw();
      }
      for (const v of views) v.render(renderer, height);
      chart.render(renderer, height);
    },
    dispose() {
      for (const v of views) disposeObject(v.scene);
      disposeObject(chart.scene);
      labels.dispose();
    },
  };
}
