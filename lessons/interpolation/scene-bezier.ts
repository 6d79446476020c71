/**
 * A Bézier curve of degree n and de Casteljau's construction at t: each
 * level of points interpolates the level above, down to B(t). Drag the
 * control points; an arrow shows the velocity B'(t).
 */
import {
  bezier,
  bezierDerivative,
  deCasteljauLevelOffset,
  deCasteljauLevelsInto,
  deCasteljauLevelsLength,
} from '../../src/core/interpolation';
import { figureScene, fillCanvas, isFiniteNumbers } from '../../src/render/figure';
import { Discs, enableDrag, nearestHandle, Stroke, View2D } from '../../src/render/gizmos2d';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { formatNumber } from '../../src/ui/format';
import type { Params } from './params';
import { controlPoints, MAX_DEGREE, sampleCurve } from './model';

type P = Pick<Params, 't' | 'degree' | 'ctrl' | 'construction'>;

const CURVE_SAMPLES = 160;
const LEVEL_COLORS = [palette.muted, palette.green, palette.purple, palette.sky, palette.orange, palette.green];
const VELOCITY_SCALE = 0.25;

/**
 * Draw with my code: the student's deCasteljau(points, t) at the curve's
 * samples of t and at the figure's t (the scene's student() gets the values
 * in this order), points as an array of [x, y] rows.
 */
export function deCasteljauCalls(p: P): unknown[][] {
  const used = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
  const points = Array.from({ length: used.length / 2 }, (_, i) => [used[2 * i], used[2 * i + 1]]);
  const calls: unknown[][] = [];
  for (let k = 0; k < CURVE_SAMPLES; k++) calls.push([points, k / (CURVE_SAMPLES - 1)]);
  calls.push([points, p.t]);
  return calls;
}

/** The student's value as a 2D point in `out`, or false when it is not two finite numbers. */
function studentPoint(out: Float64Array, v: unknown): boolean {
  if (!isFiniteNumbers(v, 2)) return false;
  out[0] = v[0] as number;
  out[1] = v[1] as number;
  return true;
}

export function createBezierScene(ctx: SceneContext<P>) {
  return figureScene(ctx, ({ stage, labels, setParams }) => {
    const view = new View2D(-1.1, 1.1, -1.1, 1.1, palette.background);
    const polygon = new Stroke(MAX_DEGREE + 1, palette.muted, 1.5, -0.2);
    const curve = new Stroke(CURVE_SAMPLES, palette.blue, 3.5, 0);
    const levels = Array.from({ length: MAX_DEGREE - 1 }, (_, i) => new Stroke(MAX_DEGREE, LEVEL_COLORS[i + 1], 2, 0.05));
    const levelDots = new Discs(64, palette.green, 4.5, 0.15);
    const ctrlDots = new Discs(MAX_DEGREE + 1, palette.orange, 8, 0.2);
    const point = new Discs(1, palette.vermillion, 9, 0.4);
    const arrow = new Stroke(2, palette.vermillion, 2.5, 0.3);
    const head = new Stroke(3, palette.vermillion, 2.5, 0.3);
    // Draw with my code: the student's curve and B(t) in purple, over the reference drawn faint.
    const mine = new Stroke(CURVE_SAMPLES, palette.purple, 3, 0.1);
    const mineNow = new Discs(1, palette.purple, 8, 0.45);
    mine.mesh.visible = false;
    mineNow.count = 0;
    let student: readonly unknown[] | null = null;
    let studentLabel = '';
    view.scene.add(polygon.mesh, curve.mesh, levelDots.mesh, ctrlDots.mesh, point.mesh, arrow.mesh, head.mesh, mine.mesh, mineNow.mesh);
    for (const l of levels) view.scene.add(l.mesh);

    const pts = new Float64Array(2 * (MAX_DEGREE + 1));
    const levelBuf = new Float64Array(deCasteljauLevelsLength(MAX_DEGREE, 2));
    const curveXY = new Float64Array(2 * CURVE_SAMPLES);
    const mineXY = new Float64Array(2 * CURVE_SAMPLES);
    const m = new Float64Array(2);
    const b = new Float64Array(2);
    const v = new Float64Array(2);
    const a = new Float64Array(6);
    const world = [0, 0];
    let used: Float64Array = pts;
    let ctrl: readonly number[][] = ctx.params.ctrl;

    enableDrag(stage, {
      pick(x, y) {
        const n = used.length / 2 - 1;
        const i = nearestHandle(x, y, n + 1, (out, i) => view.toPixel(out, used[2 * i], used[2 * i + 1]));
        // The end is always the last row of the list, whatever the degree.
        return i === null ? null : i === n ? ctrl.length - 1 : i;
      },
      move(i, x, y) {
        view.toWorld(world, x, y);
        const next = ctrl.map((c) => [...c]);
        next[i] = [world[0], world[1]];
        setParams({ ctrl: next });
      },
    });

    return {
      views: [view],
      layout: fillCanvas(view),
      student(values, label) {
        student = values;
        studentLabel = label;
      },
      draw(p) {
        const upp = view.unitsPerPixel;
        ctrl = p.ctrl;
        used = controlPoints(p, pts);
        const n = used.length / 2 - 1;
        polygon.set(used, n + 1, upp);
        for (let i = 0; i <= n; i++) {
          const inner = i > 0 && i < n;
          ctrlDots.place(i, used[2 * i], used[2 * i + 1], upp, inner ? palette.purple : palette.orange, inner ? 7 : 8);
        }
        ctrlDots.count = n + 1;
        curve.set(sampleCurve(curveXY, used, CURVE_SAMPLES), CURVE_SAMPLES, upp);
        // The student's curve (values of deCasteljauCalls: CURVE_SAMPLES samples of t, then t).
        curve.setColor(student ? palette.faintBlue : palette.blue);
        let nMine = 0;
        if (student) {
          for (let k = 0; k < CURVE_SAMPLES; k++) {
            if (!studentPoint(m, student[k])) continue;
            mineXY[2 * nMine] = m[0];
            mineXY[2 * nMine + 1] = m[1];
            nMine++;
          }
        }
        mine.mesh.visible = nMine > 1;
        if (nMine > 1) mine.set(mineXY, nMine, upp);
        const mineAtT = student !== null && studentPoint(m, student[CURVE_SAMPLES]);
        if (mineAtT) mineNow.place(0, m[0], m[1], upp);
        mineNow.count = mineAtT ? 1 : 0;
        // The construction: level l has n + 1 − l points, each a lerp of two above.
        deCasteljauLevelsInto(levelBuf, used, 2, p.t);
        let dots = 0;
        for (let l = 1; l < MAX_DEGREE; l++) {
          const stroke = levels[l - 1];
          if (!p.construction || l >= n) {
            stroke.set(levelBuf, 0, upp);
            continue;
          }
          const off = deCasteljauLevelOffset(n, l, 2);
          stroke.set(levelBuf.subarray(off), n + 1 - l, upp);
          for (let i = 0; i < n + 1 - l; i++) levelDots.place(dots++, levelBuf[off + 2 * i], levelBuf[off + 2 * i + 1], upp, LEVEL_COLORS[l]);
        }
        levelDots.count = dots;
        bezier(b, used, 2, p.t);
        point.place(0, b[0], b[1], upp);
        point.count = 1;
        // Velocity arrow, scaled down so it fits: B'(t) is in units per unit t.
        bezierDerivative(v, used, 2, p.t);
        const ex = b[0] + VELOCITY_SCALE * v[0], ey = b[1] + VELOCITY_SCALE * v[1];
        arrow.segment(b[0], b[1], ex, ey, upp);
        const len = Math.hypot(v[0], v[1]);
        if (len > 1e-9) {
          const ux = v[0] / len, uy = v[1] / len, s = 12 * upp;
          a[0] = ex - s * (ux - 0.5 * uy); a[1] = ey - s * (uy + 0.5 * ux);
          a[2] = ex; a[3] = ey;
          a[4] = ex - s * (ux + 0.5 * uy); a[5] = ey - s * (uy - 0.5 * ux);
          head.set(a, 3, upp);
        } else head.set(a, 0, upp);

        for (let i = 0; i <= n; i++) labels.at(view, i === 0 ? 'P0 start' : i === n ? `P${n} end` : `P${i}`, used[2 * i], used[2 * i + 1], 0, 10, -20);
        labels.at(view, `B(${formatNumber(p.t)})`, b[0], b[1], 0, 12, 6, 'title');
        if (len > 1e-9) labels.at(view, 'velocity B′(t) × ¼', ex, ey, 0, 8, -8, 'muted');
        if (student) labels.add(nMine > 1 ? `purple: your ${studentLabel}` : `your ${studentLabel}: no 2D points to draw`, view.x + 10, view.y + 10);
      },
    };
  });
}
