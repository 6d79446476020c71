/**
 * Shutter profiles: above, the profile W(u) over the open shutter with the
 * N exposure times as ticks (drawn with density W, or uniformly and weighed
 * by W: the tick's height is its weight); for the complex profile its points
 * can be dragged (keys 1–6 pick a point, arrows move it; the point controls
 * under the figure do the same). Below, a bar 4 px wide moving across a row
 * of point pixels: the exact exposure as a line, the N-sample estimate as
 * columns. Draw with my code (shutter-inverse-cdf) draws the student's
 * times for the figure's ξ as purple ticks over the reference's, in grey.
 */
import { figureScene, split, whole } from '../../src/render/figure';
import { Discs, enableDrag, nearestHandle, Stroke, View2D } from '../../src/render/gizmos2d';
import { Markers } from '../../src/render/markers';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import type { Params } from './params';
import { profileOf, ROW_W, rowEstimate, rowExact, type Weighting } from './model';

type P = Pick<Params, 'profile' | 'shape' | 'samples' | 'weighting' | 'travel' | 'seed'>;

const CURVE = 201;
const MAX_POINTS = 6;
const MAX_N = 64;
const PICK_PX = 16;
/** World units per unit of u, and per unit of exposure: a wide profile and a tall row in a wide view. */
const UX = 5;
const YS = 12;

export function createShutterScene(ctx: SceneContext<P>) {
  return figureScene(ctx, ({ stage, labels, setParams, redraw }) => {
    const shutter = new View2D(-0.04 * UX, 1.04 * UX, -0.25, 2.3, palette.background);
    const row = new View2D(-0.5, ROW_W + 0.5, -0.1 * YS, 1.3 * YS, palette.panel);
    const axis = new Stroke(2, palette.axis, 1.5, -0.2);
    const curve = new Stroke(CURVE, palette.blue, 3, 0);
    // The complex profile's points, faint, while a preset is shown (its edits still show).
    const ghost = new Stroke(MAX_POINTS, palette.faintBlue, 2, -0.1);
    const ghostXY = new Float64Array(2 * MAX_POINTS);
    const ticks = new Markers(MAX_N, 'rect', palette.vermillion, 1, 0.1);
    const handles = new Discs(MAX_POINTS, palette.orange, 8, 0.3);
    // Draw with my code: the student's shutterSample at the figure's ξ (values of shutterCalls, one per tick).
    const mine = new Markers(MAX_N, 'rect', palette.purple, 1, 0.15);
    let student: readonly unknown[] | null = null;
    let studentLabel = '';
    shutter.scene.add(axis.mesh, ghost.mesh, curve.mesh, ticks.mesh, mine.mesh, handles.mesh);
    const rowAxis = new Stroke(2, palette.axis, 1.5, -0.2);
    const exactLine = new Stroke(2 * ROW_W, palette.ink, 2.5, 0.2);
    const columns = new Markers(ROW_W, 'rect', palette.sky, 1, 0);
    row.scene.add(rowAxis.mesh, columns.mesh, exactLine.mesh);

    const curveXY = new Float64Array(2 * CURVE);
    const exactXY = new Float64Array(4 * ROW_W);
    const times = new Float64Array(MAX_N);
    const estimate = new Float64Array(ROW_W);
    const exact = new Float64Array(ROW_W);
    const world = [0, 0];
    let shape: readonly (readonly number[])[] = ctx.params.shape;
    let complex = false;
    let selected = 0;

    const movePoint = (i: number, u: number, w: number) => {
      const next = shape.map((q) => [...q]);
      if (!next[i]) return;
      const lo = i > 0 ? next[i - 1][0] : 0;
      const hi = i < next.length - 1 ? next[i + 1][0] : 1;
      next[i][0] = Math.min(hi, Math.max(lo, u));
      next[i][1] = Math.min(2, Math.max(0, w));
      setParams({ shape: next });
    };

    enableDrag(stage, {
      keys: 'With the complex profile, keys 1 to 6 pick a point of the shutter profile and the arrow keys move it.',
      pick(px, py) {
        if (!complex || !shutter.contains(px, py)) return null;
        const i = nearestHandle(px, py, shape.length, (out, i) => shutter.toPixel(out, shape[i][0] * UX, shape[i][1]), PICK_PX);
        if (i !== null) selected = i;
        return i;
      },
      move(i, px, py) {
        shutter.toWorld(world, px, py);
        movePoint(i, world[0] / UX, world[1]);
      },
    });
    stage.listen(stage.canvas, 'keydown', (e) => {
      if (!complex) return;
      const digit = Number(e.key);
      if (Number.isInteger(digit) && digit >= 1 && digit <= shape.length) {
        selected = digit - 1;
        redraw();
        return;
      }
      const dir = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, number[]>)[e.key];
      if (!dir || !shape[selected]) return;
      e.preventDefault();
      movePoint(selected, shape[selected][0] + 0.01 * dir[0], shape[selected][1] + 0.05 * dir[1]);
    });

    return {
      views: [shutter, row],
      gap: palette.grid,
      student(values, label) {
        student = values;
        studentLabel = label;
      },
      layout(w, h) {
        const s = split(whole(w, h), 0.5, 99);
        shutter.layout(s.first.x, s.first.y, s.first.width, s.first.height);
        row.layout(s.second.x, s.second.y, s.second.width, s.second.height);
      },
      draw(p) {
        shape = p.shape;
        complex = p.profile === 'complex';
        const profile = profileOf(p.profile, p.shape);
        const n = Number(p.samples);
        const weighting = p.weighting as Weighting;
        // The complex profile is drawn in the units of its points (before normalising), the presets normalised.
        let area = 1;
        let closed = false;
        if (complex) {
          area = 0;
          for (let i = 1; i < shape.length; i++) area += 0.5 * (shape[i][0] - shape[i - 1][0]) * (shape[i][1] + shape[i - 1][1]);
          if (!(area > 0)) {
            area = 1;
            closed = true;
          }
        }
        let top = 0;
        for (let i = 0; i < CURVE; i++) {
          const u = i / (CURVE - 1);
          const w = profile.weight(u) * area;
          curveXY[2 * i] = u * UX;
          curveXY[2 * i + 1] = w;
          top = Math.max(top, w);
        }
        const maxY = Math.max(2.1, Math.min(8, 1.1 * top));
        if (Math.abs(shutter.maxY - maxY) > 1e-9) {
          shutter.maxY = maxY;
          shutter.minY = -0.11 * maxY;
          shutter.layout(shutter.x, shutter.y, shutter.width, shutter.height);
        }
        const upp = shutter.unitsPerPixel;
        axis.segment(0, 0, UX, 0, upp);
        curve.set(curveXY, CURVE, upp);
        const ok = rowEstimate(estimate, times, n, 'stratified', weighting, profile, p.travel, p.seed);
        let sw = 0;
        for (let k = 0; k < n; k++) sw += weighting === 'importance' ? 1 : profile.weight(times[k]);
        const tickH = -shutter.minY * 0.9;
        const tickColor = student && student.length > 0 ? palette.muted : palette.vermillion;
        for (let k = 0; k < n; k++) {
          const wk = weighting === 'importance' ? 1 : (n * profile.weight(times[k])) / (sw || 1);
          ticks.placeRect(k, times[k] * UX - 0.8 * upp, shutter.minY * 0.95, times[k] * UX + 0.8 * upp, shutter.minY * 0.95 + Math.min(1.5, wk) * tickH * 0.66, tickColor);
        }
        ticks.count = n;
        // The student's times: purple, taller than the reference's, which turn grey (calls are empty where the figure's times are not a trapezoid's inverse CDF).
        let nMine = 0;
        if (student) {
          for (let k = 0; k < Math.min(n, student.length); k++) {
            const u = student[k];
            if (typeof u !== 'number' || !(u >= 0 && u <= 1)) continue;
            mine.placeRect(nMine++, u * UX - 1.2 * upp, shutter.minY * 0.95, u * UX + 1.2 * upp, -shutter.minY * 0.6);
          }
          const text =
            student.length === 0
              ? `your ${studentLabel} draws on a trapezoid (a preset, or points like one) with density-W times only`
              : nMine < Math.min(n, student.length)
                ? `purple: your ${studentLabel} (${Math.min(n, student.length) - nMine} of ${n} not a time in [0, 1])`
                : `purple: your ${studentLabel} · grey: the course’s`;
          labels.add(text, shutter.x + 10, shutter.y + 46);
        }
        mine.count = nMine;
        for (let i = 0; i < MAX_POINTS; i++)
          if (i < shape.length) handles.place(i, shape[i][0] * UX, shape[i][1], upp, i === selected ? palette.vermillion : palette.orange);
        handles.count = complex ? shape.length : 0;
        if (complex) for (let i = 0; i < Math.min(MAX_POINTS, shape.length); i++) labels.add(String(i + 1), shutter.px(shape[i][0] * UX) + (shape[i][0] > 0.9 ? -18 : 8), shutter.py(shape[i][1]) - 20, 'muted');
        const m = Math.min(MAX_POINTS, shape.length);
        for (let i = 0; i < m; i++) {
          ghostXY[2 * i] = shape[i][0] * UX;
          ghostXY[2 * i + 1] = shape[i][1];
        }
        ghost.mesh.visible = !complex;
        ghost.set(ghostXY, m, upp);
        labels.heading(shutter, `shutter W(u), ${p.profile}`, closed ? 'these points never open the shutter: the box is used' : complex ? 'drag the points (keys 1–6, arrows)' : `${n} times, ticks`);

        rowExact(exact, profile, p.travel);
        const rupp = row.unitsPerPixel;
        rowAxis.segment(0, 0, ROW_W, 0, rupp);
        for (let x = 0; x < ROW_W; x++) {
          exactXY[4 * x] = x;
          exactXY[4 * x + 1] = exact[x] * YS;
          exactXY[4 * x + 2] = x + 1;
          exactXY[4 * x + 3] = exact[x] * YS;
          columns.placeRect(x, x + 0.12, 0, x + 0.88, ok ? estimate[x] * YS : 0, undefined, rupp);
        }
        columns.count = ROW_W;
        exactLine.set(exactXY, 2 * ROW_W, rupp);
        labels.heading(row, 'exposure of each pixel', ok ? 'line: exact · columns: N-sample estimate' : 'every sample fell where the shutter is closed');
      },
    };
  });
}
