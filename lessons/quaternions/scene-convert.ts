/**
 * Quaternion → matrix → quaternion, by Shepperd's method (left) and by the
 * slides' method (right). Each view shows the input rotation as a ghost and
 * the converted result as the solid object; when the slides' result is not
 * finite there is nothing to draw and the ghost turns red. Bottom: the
 * matrix, and the four candidates 4s², 4x², 4y², 4z² with the one each method
 * divides by.
 */
import type { WebGLRenderer } from 'three';
import { disposeObject } from '../../src/render/dispose';
import { axesArrows, enableOrbit, orientationMarker, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { Conversion, num, type ConvertParams } from './model';
import { Bars, ghostMarker, orient, PixelView } from './parts';

/** Candidates in the slides' order s, x, y, z (indices into [x, y, z, w]). */
const ORDER = [3, 0, 1, 2] as const;
const NAMES = ['4s²', '4x²', '4y²', '4z²'] as const;

export function createConvertScene(ctx: SceneContext<ConvertParams>): Scene<ConvertParams> {
  const views = [new View3D(0.65, 0.4, 5.2), new View3D(0.65, 0.4, 5.2, 0xf1f0ea)];
  const ghosts = [ghostMarker(palette.muted, 0.28, 1), ghostMarker(palette.muted, 0.28, 1)];
  const objects = [orientationMarker(1), orientationMarker(1)];
  views.forEach((v, i) => v.scene.add(axesArrows(1.25), ghosts[i], objects[i]));
  const ghostMaterials: { color: { setHex(c: number): void }; opacity: number }[] = [];
  ghosts[1].traverse((o) => {
    const m = (o as { material?: { color: { setHex(c: number): void }; opacity: number } }).material;
    if (m) ghostMaterials.push(m);
  });
  const chart = new PixelView(0xefede6);
  const bars = new Bars(5);
  chart.scene.add(bars.mesh);
  const labels = new Labels(ctx.stage.host);
  enableOrbit(ctx.stage, views, () => {
    draw();
    ctx.stage.invalidate();
  });

  const conv = new Conversion();
  let params = ctx.params;
  let w = 0, h = 0;

  const cell = (x: number) => num(x, 2).padStart(5, ' ');

  const draw = () => {
    conv.update(params);
    labels.begin();

    // Left: Shepperd's result over the input ghost.
    const [left, right] = views;
    orient(ghosts[0], conv.q);
    orient(objects[0], conv.robust);
    const narrow = left.width < 330;
    labels.add('Shepperd (robust)', left.x + 8, left.y + 8, 'title');
    labels.add(narrow ? '÷ the largest candidate' : 'divides by the largest candidate', left.x + 8, left.y + 26, 'muted');
    labels.add(conv.robustOk ? '✓ same rotation as q' : '✗ not the same rotation', left.x + 8, left.y + left.height - 22, conv.robustOk ? 'qn-good' : 'qn-bad');

    // Right: the slides' result, or a red ghost where it has none.
    orient(ghosts[1], conv.q);
    const drawable = conv.slidesDrawable();
    objects[1].visible = drawable !== null;
    if (drawable) orient(objects[1], drawable);
    const bad = conv.status !== 'ok';
    for (const m of ghostMaterials) {
      m.color.setHex(bad ? palette.vermillion : palette.muted);
      m.opacity = bad ? 0.4 : 0.28;
    }
    labels.add('the slides’ method', right.x + 8, right.y + 8, 'title');
    labels.add(conv.fallback ? (narrow ? 's ≈ 0, so ÷ x' : 's ≈ 0, so it divides by x') : narrow ? '÷ s' : 'divides by s', right.x + 8, right.y + 26, 'muted');
    let status: string;
    if (conv.status === 'nonfinite') {
      status = conv.slides[0] === 0 ? (narrow ? '✗ x = 0: divides by 0' : '✗ division by zero: x = 0') : `✗ x = ${num(conv.slides[0], 3)}: not finite`;
      labels.add(narrow ? 'NaN: no object' : 'NaN: nothing to draw', right.x + right.width / 2 - (narrow ? 50 : 70), right.y + right.height / 2 - 8, 'qn-bad');
    } else if (conv.status === 'wrong') {
      status = narrow ? `✗ |q| = ${num(conv.slidesNorm, 3)}, not 1` : `✗ finite but wrong: |q| = ${num(conv.slidesNorm, 3)}, not 1`;
    } else {
      status = '✓ same rotation as q';
    }
    labels.add(status, right.x + 8, right.y + right.height - 22, bad ? 'qn-bad' : 'qn-good');

    // Bottom left: the matrix.
    const m = conv.m;
    const mx = chart.px(10);
    labels.add('R = toMat3(q)', mx, chart.py(chart.height - 6), 'title');
    for (let r = 0; r < 3; r++) {
      const row = `${cell(m[r])} ${cell(m[3 + r])} ${cell(m[6 + r])}`;
      labels.add(row, mx, chart.py(chart.height - 26 - 16 * r), 'qn-matrix');
    }

    // Bottom right: the candidates, the one Shepperd divides by, the ones the slides use.
    const cw = chart.width, ch = chart.height;
    const x0 = Math.max(150, cw * 0.42);
    const slot = (cw - x0 - 8) / 4;
    const base = 18, topPad = 36;
    const perUnit = (ch - base - topPad) / 4;
    const bw = Math.max(6, Math.min(34, slot * 0.4));
    labels.add('candidates (sum 4)', chart.px(x0), chart.py(ch - 6), 'muted');
    bars.place(0, x0, base, cw - 8, base, palette.axis);
    for (let c = 0; c < 4; c++) {
      const idx = ORDER[c];
      const value = conv.candidates[idx];
      const bx = x0 + c * slot + (slot - bw) / 2;
      const pick = idx === conv.pick;
      bars.place(c + 1, bx, base, bx + bw, base + Math.max(0, value) * perUnit, pick ? palette.green : palette.muted);
      labels.add(NAMES[c], chart.px(bx), chart.py(base) + 3, pick ? 'qn-good' : 'muted');
      const top = chart.py(base + Math.max(0, value) * perUnit);
      labels.add(num(value, 2), chart.px(bx), top - 16, pick ? 'qn-good' : '');
      const slidesDivisor = conv.fallback ? idx === 0 : idx === 3;
      if (slidesDivisor) labels.add('slides ÷', chart.px(bx - 6), top - 32, value < 1e-9 ? 'qn-bad' : 'muted');
    }
    bars.count = 5;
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
        const top = Math.round(height * 0.64);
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
