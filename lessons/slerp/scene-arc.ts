/**
 * The chord and the great arc. Left: the plane through the origin of 4D
 * spanned by q0 and q1 (arcPlaneCoords), with the unit circle, the chord that
 * lerp follows, the arc that slerp follows, and equal-t samples of lerp
 * (on the chord), nlerp (the chord's points pushed out to the circle, along
 * the faint rays) and slerp (on the arc). Right: one object per method, each
 * turned by its method's quaternion at t.
 */
import { DEG } from '../../src/core/angles';
import { dot, normalize, scale, squaredNorm } from '../../src/core/quaternion';
import { arcPlaneCoords, interpolate, slerpOmega, type InterpolationMethod } from '../../src/core/slerp';
import { figureScene, isFiniteNumbers, split, tile, whole } from '../../src/render/figure';
import { arcPoints, circlePoints, Discs, Stroke, View2D } from '../../src/render/gizmos2d';
import { Arrow, orient, orientationMarker, View3D } from '../../src/render/gizmos3d';
import { drawPlayhead, fillRect } from '../../src/render/overlay';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { fitFace } from '../../src/render/view';
import { formatNumber } from '../../src/ui/format';
import type { Params } from './params';
import { axisOf, endpoints, METHOD_COLOR, METHOD_TINT, METHODS, SAMPLES } from './model';

const CIRCLE = 129;
const ARC = 97;
const WEDGE = 25;
const WEDGE_R = 0.2;
const STRIP_PX = 5;

// [method, text, text for a narrow plane]
const LEGEND: readonly (readonly [InterpolationMethod, string, string])[] = [
  ['lerp', 'lerp: on the chord', 'lerp: chord'],
  ['nlerp', 'nlerp: pushed out to the circle', 'nlerp: pushed out'],
  ['slerp', 'slerp: along the arc', 'slerp: arc'],
];
/** The legend's left edge (world x) and its first row (CSS px under the origin): inside the circle's lower half, where nothing else is drawn (every q(t) has y ≥ 0). */
const LEGEND_X = -0.7;
const LEGEND_TOP_PX = 26;
const LEGEND_ROW_PX = 17;
/** Room (CSS px) from LEGEND_X to x = 1 below which the legend takes its short texts. */
const LEGEND_WIDE_PX = 230;

const shown = (p: Params, m: InterpolationMethod) => (m === 'lerp' ? p.showLerp : m === 'nlerp' ? p.showNlerp : p.showSlerp);

/**
 * Draw with my code: the student's slerp(q₀, q₁, t) at the arc's samples of t
 * and at the figure's t (the scene's student() gets the values in this order).
 */
export function slerpCalls(p: Params): unknown[][] {
  const q0 = new Float64Array(4);
  const q1 = new Float64Array(4);
  endpoints(q0, q1, p);
  const a = [...q0];
  const b = [...q1];
  const calls: unknown[][] = [];
  for (let i = 0; i < ARC; i++) calls.push([a, b, i / (ARC - 1)]);
  calls.push([a, b, p.t]);
  return calls;
}

export function createArcScene(ctx: SceneContext<Params>) {
  return figureScene(ctx, (kit) => {
    // ---- the 4D plane
    const plane = new View2D(-1.22, 1.22, -0.62, 1.34, palette.background);
    const circle = new Stroke(CIRCLE, palette.grid, 1.5, -0.4);
    const radius0 = new Stroke(2, palette.grid, 1.5, -0.35);
    const radiusB = new Stroke(2, palette.grid, 1.5, -0.35);
    const wedge = new Stroke(WEDGE, palette.muted, 1.5, -0.3);
    const rays: Stroke[] = [];
    for (let k = 0; k < SAMPLES; k++) rays.push(new Stroke(2, palette.faintGreen, 1, -0.25));
    const ray = new Stroke(2, palette.green, 1.5, -0.2);
    const arc = new Stroke(ARC, palette.blue, 3.5, -0.15);
    const chord = new Stroke(2, palette.vermillion, 2.5, -0.1);
    const lerpDots = new Discs(SAMPLES, palette.vermillion, 3.5, 0.1);
    // slerp's dots are rings and nlerp's sit on top of them, so where the two meet both show.
    const slerpDots = new Discs(SAMPLES, palette.blue, 6, 0.12);
    const slerpHoles = new Discs(SAMPLES + 1, palette.background, 3.8, 0.13);
    const nlerpDots = new Discs(SAMPLES, palette.green, 3.2, 0.14);
    const ends = new Discs(3, palette.ink, 4.5, 0.2);
    const current = new Discs(3, palette.ink, 8, 0.3);
    const legend = new Discs(3, palette.ink, 6, 0.3);
    const legendHole = new Discs(1, palette.background, 3.6, 0.31);
    // Draw with my code: the student's slerp at the arc's samples and at t, in purple over the faint reference.
    const mine = new Stroke(ARC, palette.purple, 3, 0.05);
    const mineNow = new Discs(1, palette.purple, 8, 0.32);
    mine.mesh.visible = false;
    mineNow.count = 0;
    let student: readonly unknown[] | null = null;
    let studentLabel = '';
    plane.scene.add(mine.mesh, mineNow.mesh);
    plane.scene.add(
      ...[circle, radius0, radiusB, wedge, ...rays, ray, arc, chord].map((s) => s.mesh),
      ...[lerpDots, slerpDots, slerpHoles, nlerpDots, ends, current, legend, legendHole].map((d) => d.mesh),
    );

    // ---- one object per method
    const objects = METHODS.map((m) => {
      const view = new View3D(0.6, 0.35, 6, METHOD_TINT[m]);
      const marker = orientationMarker(1);
      const axis = new Arrow(palette.muted, 0.018);
      view.scene.add(marker, axis.group);
      return { method: m, view, marker, axis };
    });
    const objectViews = objects.map((o) => o.view);
    kit.orbit(objectViews);

    const q0 = new Float64Array(4);
    const q1 = new Float64Array(4);
    const b = new Float64Array(4);
    const q = new Float64Array(4);
    const qn = new Float64Array(4);
    const c = new Float64Array(2);
    const n = new Float64Array(3);
    const ring = circlePoints(CIRCLE);
    const arcXY = new Float64Array(2 * ARC);
    const wedgeXY = new Float64Array(2 * WEDGE);
    const world = [0, 0];
    const now: Record<InterpolationMethod, Float64Array> = { lerp: new Float64Array(2), nlerp: new Float64Array(2), slerp: new Float64Array(2) };
    // What overlay() and at() need of the parameters, kept by draw().
    let sp = true;
    let time = 0;

    /** Coordinates of the method's interpolant at t in the plane of (q0, b). */
    const at = (out: Float64Array, m: InterpolationMethod, t: number) => {
      interpolate(q, m, q0, q1, t, sp);
      arcPlaneCoords(out, q0, b, q);
      return out;
    };

    const mineXY = new Float64Array(2 * ARC);
    /** The student's value as a quaternion in `q`, or false when it is not 4 finite numbers. */
    const studentQuat = (v: unknown) => {
      if (!isFiniteNumbers(v, 4)) return false;
      for (let i = 0; i < 4; i++) q[i] = v[i] as number;
      return true;
    };

    return {
      views: [plane, ...objectViews],
      gap: palette.grid,
      student(values, label) {
        student = values;
        studentLabel = label;
      },
      layout(w, h) {
        const s = split(whole(w, h), w >= 1.3 * h ? 0.58 : 0.6, 1.3, 1);
        plane.layout(s.first.x, s.first.y, s.first.width, s.first.height);
        tile(objectViews, s.second, s.wide ? 'column' : 'row', 1);
        // Close enough that the object fills most of its small view.
        for (const v of objectViews) fitFace(v, 1.3, 3);
      },
      draw(p) {
        const upp = plane.unitsPerPixel;
        const { labels } = kit;
        sp = p.shortestPath;
        time = p.t;
        endpoints(q0, q1, p);
        // The end the interpolation heads for: q1, or −q1 on the shorter arc.
        const flipped = sp && dot(q0, q1) < 0;
        scale(b, q1, flipped ? -1 : 1);
        const omega = slerpOmega(q0, q1, sp);

        circle.set(ring, CIRCLE, upp);
        arcPlaneCoords(c, q0, b, b);
        const bx = c[0], by = c[1];
        radius0.segment(0, 0, 1, 0, upp);
        radiusB.segment(0, 0, bx, by, upp);
        wedge.set(arcPoints(wedgeXY, WEDGE, WEDGE_R, 0, omega), WEDGE, upp);
        // The arc is slerp's path, sampled through the core function.
        for (let i = 0; i < ARC; i++) {
          at(c, 'slerp', i / (ARC - 1));
          arcXY[2 * i] = c[0];
          arcXY[2 * i + 1] = c[1];
        }
        arc.set(arcXY, ARC, upp);
        chord.segment(1, 0, bx, by, upp);
        arc.mesh.visible = p.showSlerp;
        chord.mesh.visible = p.showLerp || p.showNlerp;

        // Equal steps of t.
        for (let k = 0; k < SAMPLES; k++) {
          const t = k / (SAMPLES - 1);
          at(c, 'lerp', t);
          lerpDots.place(k, c[0], c[1], upp);
          at(c, 'nlerp', t);
          nlerpDots.place(k, c[0], c[1], upp);
          rays[k].segment(0, 0, c[0], c[1], upp);
          rays[k].mesh.visible = p.showNlerp;
          at(c, 'slerp', t);
          slerpDots.place(k, c[0], c[1], upp);
          slerpHoles.place(k, c[0], c[1], upp);
        }
        lerpDots.count = p.showLerp ? SAMPLES : 0;
        nlerpDots.count = p.showNlerp ? SAMPLES : 0;
        slerpDots.count = p.showSlerp ? SAMPLES : 0;
        slerpHoles.count = slerpDots.count;

        ends.place(0, 0, 0, upp, palette.ink, 3.5);
        ends.place(1, 1, 0, upp, palette.ink);
        ends.place(2, bx, by, upp, palette.ink);
        ends.count = 3;
        let nCurrent = 0;
        for (const m of METHODS) {
          at(now[m], m, p.t);
          if (shown(p, m)) current.place(nCurrent++, now[m][0], now[m][1], upp, METHOD_COLOR[m], m === 'slerp' ? 9 : 7);
        }
        current.count = nCurrent;
        ray.segment(0, 0, now.nlerp[0], now.nlerp[1], upp);
        ray.mesh.visible = p.showNlerp;

        // The student's slerp (values of slerpCalls: ARC samples of t, then t), projected into the plane.
        arc.setColor(student ? palette.faintBlue : palette.blue);
        let nMine = 0;
        if (student) {
          for (let i = 0; i < ARC; i++) {
            if (!studentQuat(student[i])) continue;
            arcPlaneCoords(c, q0, b, q);
            mineXY[2 * nMine] = c[0];
            mineXY[2 * nMine + 1] = c[1];
            nMine++;
          }
        }
        mine.mesh.visible = nMine > 1;
        if (nMine > 1) mine.set(mineXY, nMine, upp);
        mineNow.count = 0;
        if (student && studentQuat(student[ARC])) {
          arcPlaneCoords(c, q0, b, q);
          mineNow.place(0, c[0], c[1], upp);
          mineNow.count = 1;
        }

        // ---- the objects
        axisOf(n, p);
        for (const o of objects) {
          interpolate(q, o.method, q0, q1, p.t, sp);
          // lerp's quaternion is not unit: through p' = q p q̄ every point is
          // rotated by q/|q| and scaled by |q|² (rotationTerms in the core).
          const n2 = squaredNorm(q);
          o.marker.visible = shown(p, o.method) && n2 > 1e-12;
          if (o.marker.visible) {
            orient(o.marker, normalize(qn, q));
            o.marker.scale.setScalar(o.method === 'lerp' ? n2 : 1);
          }
          o.axis.set(-1.6 * n[0], -1.6 * n[1], -1.6 * n[2], 3.2 * n[0], 3.2 * n[1], 3.2 * n[2]);
        }

        // ---- labels
        labels.add('the plane of q₀ and q₁ in 4D', plane.x + 8, plane.y + 8, 'title');
        labels.at(plane, 'q₀', 1, 0, 0, 6, -8);
        // Beside the end point: to its left near the top (clear of the title), else outwards.
        const end = flipped ? '−q₁' : 'q₁';
        if (by > 0.7) labels.at(plane, end, bx, by, 0, flipped ? -34 : -26, -9);
        else labels.at(plane, end, 1.12 * bx, 1.12 * by, 0, -10, -9);
        labels.at(plane, '0', 0, 0, 0, -4, 6, 'muted');
        if (omega > 4 * DEG) labels.at(plane, 'ω', 0.33 * Math.cos(omega / 2), 0.33 * Math.sin(omega / 2), 0, -4, -8);
        const narrow = (1 - LEGEND_X) / upp < LEGEND_WIDE_PX;
        plane.toPixel(world, LEGEND_X, 0);
        const lx = world[0], ly0 = world[1] + LEGEND_TOP_PX;
        for (let i = 0; i < LEGEND.length; i++) {
          const [m, wide, short] = LEGEND[i];
          const ly = ly0 + LEGEND_ROW_PX * i;
          plane.toWorld(world, lx, ly);
          legend.place(i, world[0], world[1], upp, METHOD_COLOR[m]);
          if (m === 'slerp') legendHole.place(0, world[0], world[1], upp);
          labels.add(shown(p, m) ? (narrow ? short : wide) : `${m}: hidden`, lx + 10, ly - 7, shown(p, m) ? '' : 'muted');
        }
        legend.count = 3;
        legendHole.count = 1;
        if (student) {
          const ly = ly0 + LEGEND_ROW_PX * LEGEND.length;
          labels.add(nMine > 1 ? `purple: your ${studentLabel}` : `your ${studentLabel}: no quaternions to draw`, lx + 10, ly - 7);
        }
        for (const o of objects) {
          const x = o.view.x + STRIP_PX + 6, y = o.view.y + 6;
          if (!shown(p, o.method)) {
            labels.add(`${o.method}: hidden`, x, y, 'muted');
          } else if (o.method === 'lerp') {
            const n2 = squaredNorm(interpolate(q, 'lerp', q0, q1, p.t, sp));
            labels.add('lerp', x, y, 'title');
            labels.add(`size ×|q|² = ${formatNumber(n2, 2)}`, x, y + 18, 'muted');
          } else {
            labels.add(o.method, x, y, 'title');
          }
        }
      },
      overlay(renderer, w, h) {
        for (const o of objects) fillRect(renderer, h, o.view.x, o.view.y, STRIP_PX, o.view.height, METHOD_COLOR[o.method]);
        drawPlayhead(renderer, w, h, time, palette.muted, palette.grid);
      },
    };
  });
}
