/**
 * The chord and the great arc. Left: the plane through the origin of 4D
 * spanned by q0 and q1 (arcPlaneCoords), with the unit circle, the chord that
 * lerp follows, the arc that slerp follows, and equal-t samples of lerp
 * (on the chord), nlerp (the chord's points pushed out to the circle, along
 * the faint rays) and slerp (on the arc). Right: one object per method, each
 * turned by its method's quaternion at t.
 */
import type { WebGLRenderer } from 'three';
import { dot, normalize, scale, squaredNorm } from '../../src/core/quaternion';
import { arcPlaneCoords, interpolate, slerpOmega, type InterpolationMethod } from '../../src/core/slerp';
import { disposeObject } from '../../src/render/dispose';
import { Discs, Stroke, View2D } from '../../src/render/gizmos2d';
import { Arrow, enableOrbit, orientationMarker, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { drawPlayhead, fillRect } from './gizmos';
import { axisOf, endpoints, METHOD_COLOR, METHOD_TINT, METHODS, SAMPLES } from './model';

interface P {
  t: number;
  angle: number;
  axisAz: number;
  axisEl: number;
  start: string;
  shortestPath: boolean;
  showLerp: boolean;
  showNlerp: boolean;
  showSlerp: boolean;
}

const CIRCLE = 129;
const ARC = 97;
const WEDGE = 25;
const WEDGE_R = 0.2;
const STRIP_PX = 5;
const HALF_FOV = (20 * Math.PI) / 180;

const LEGEND: readonly (readonly [InterpolationMethod, string])[] = [
  ['lerp', 'lerp: on the chord'],
  ['nlerp', 'nlerp: pushed out to the circle'],
  ['slerp', 'slerp: along the arc'],
];

const shown = (p: P, m: InterpolationMethod) => (m === 'lerp' ? p.showLerp : m === 'nlerp' ? p.showNlerp : p.showSlerp);

export function createArcScene(ctx: SceneContext<P>): Scene<P> {
  // ---- the 4D plane
  const plane = new View2D(-1.22, 1.22, -0.62, 1.34, palette.background);
  const circle = new Stroke(CIRCLE, palette.grid, 1.5, -0.4);
  const radius0 = new Stroke(2, palette.grid, 1.5, -0.35);
  const radiusB = new Stroke(2, palette.grid, 1.5, -0.35);
  const wedge = new Stroke(WEDGE, palette.muted, 1.5, -0.3);
  const rays: Stroke[] = [];
  for (let k = 0; k < SAMPLES; k++) rays.push(new Stroke(2, 0xcfe3da, 1, -0.25));
  const ray = new Stroke(2, palette.green, 1.5, -0.2);
  const arc = new Stroke(ARC, palette.blue, 3.5, -0.15);
  const chord = new Stroke(2, palette.vermillion, 2.5, -0.1);
  const lerpDots = new Discs(SAMPLES, palette.vermillion, 3.5, 0.1);
  const slerpDots = new Discs(SAMPLES, palette.blue, 5.5, 0.12);
  const nlerpDots = new Discs(SAMPLES, palette.green, 3.2, 0.14);
  const ends = new Discs(3, palette.ink, 4.5, 0.2);
  const current = new Discs(3, palette.ink, 8, 0.3);
  const legend = new Discs(3, palette.ink, 6, 0.3);
  plane.scene.add(
    circle.mesh,
    radius0.mesh,
    radiusB.mesh,
    wedge.mesh,
    ...rays.map((r) => r.mesh),
    ray.mesh,
    arc.mesh,
    chord.mesh,
    lerpDots.mesh,
    slerpDots.mesh,
    nlerpDots.mesh,
    ends.mesh,
    current.mesh,
    legend.mesh,
  );

  // ---- one object per method
  const views = METHODS.map((m) => {
    const view = new View3D(0.6, 0.35, 6, METHOD_TINT[m]);
    const marker = orientationMarker(1);
    const axis = new Arrow(palette.muted, 0.018);
    view.scene.add(marker, axis.group);
    return { method: m, view, marker, axis };
  });
  enableOrbit(
    ctx.stage,
    views.map((v) => v.view),
    () => ctx.stage.invalidate(),
  );

  const labels = new Labels(ctx.stage.host);
  const q0 = new Float64Array(4);
  const q1 = new Float64Array(4);
  const b = new Float64Array(4);
  const q = new Float64Array(4);
  const qn = new Float64Array(4);
  const c = new Float64Array(2);
  const n = new Float64Array(3);
  const ring = new Float64Array(2 * CIRCLE);
  const arcXY = new Float64Array(2 * ARC);
  const wedgeXY = new Float64Array(2 * WEDGE);
  const seg = new Float64Array(4);
  const world = [0, 0];
  const now: Record<InterpolationMethod, Float64Array> = { lerp: new Float64Array(2), nlerp: new Float64Array(2), slerp: new Float64Array(2) };
  for (let i = 0; i < CIRCLE; i++) {
    ring[2 * i] = Math.cos((2 * Math.PI * i) / (CIRCLE - 1));
    ring[2 * i + 1] = Math.sin((2 * Math.PI * i) / (CIRCLE - 1));
  }
  let params = ctx.params;
  let w = 0, h = 0;

  /** Coordinates of the method's interpolant at t in the plane of (q0, b). */
  const at = (out: Float64Array, m: InterpolationMethod, t: number) => {
    interpolate(q, m, q0, q1, t, params.shortestPath);
    arcPlaneCoords(out, q0, b, q);
    return out;
  };
  const segment = (s: Stroke, x0: number, y0: number, x1: number, y1: number) => {
    seg[0] = x0; seg[1] = y0; seg[2] = x1; seg[3] = y1;
    s.set(seg, 2, plane.unitsPerPixel);
  };
  const px = (x: number) => plane.x + (x - plane.camera.left) / plane.unitsPerPixel;
  const py = (y: number) => plane.y + (plane.camera.top - y) / plane.unitsPerPixel;

  const draw = () => {
    const upp = plane.unitsPerPixel;
    const sp = params.shortestPath;
    endpoints(q0, q1, params);
    // The end the interpolation heads for: q1, or −q1 on the shorter arc.
    const flipped = sp && dot(q0, q1) < 0;
    scale(b, q1, flipped ? -1 : 1);
    const omega = slerpOmega(q0, q1, sp);

    circle.set(ring, CIRCLE, upp);
    arcPlaneCoords(c, q0, b, b);
    const bx = c[0], by = c[1];
    segment(radius0, 0, 0, 1, 0);
    segment(radiusB, 0, 0, bx, by);
    for (let i = 0; i < WEDGE; i++) {
      const a = (omega * i) / (WEDGE - 1);
      wedgeXY[2 * i] = WEDGE_R * Math.cos(a);
      wedgeXY[2 * i + 1] = WEDGE_R * Math.sin(a);
    }
    wedge.set(wedgeXY, WEDGE, upp);
    // The arc is slerp's path, sampled through the core function.
    for (let i = 0; i < ARC; i++) {
      at(c, 'slerp', i / (ARC - 1));
      arcXY[2 * i] = c[0];
      arcXY[2 * i + 1] = c[1];
    }
    arc.set(arcXY, ARC, upp);
    segment(chord, 1, 0, bx, by);
    arc.mesh.visible = params.showSlerp;
    chord.mesh.visible = params.showLerp || params.showNlerp;

    // Equal steps of t.
    for (let k = 0; k < SAMPLES; k++) {
      const t = k / (SAMPLES - 1);
      at(c, 'lerp', t);
      lerpDots.place(k, c[0], c[1], upp);
      at(c, 'nlerp', t);
      nlerpDots.place(k, c[0], c[1], upp);
      segment(rays[k], 0, 0, c[0], c[1]);
      rays[k].mesh.visible = params.showNlerp;
      at(c, 'slerp', t);
      slerpDots.place(k, c[0], c[1], upp);
    }
    lerpDots.count = params.showLerp ? SAMPLES : 0;
    nlerpDots.count = params.showNlerp ? SAMPLES : 0;
    slerpDots.count = params.showSlerp ? SAMPLES : 0;

    ends.place(0, 0, 0, upp, palette.ink, 3.5);
    ends.place(1, 1, 0, upp, palette.ink);
    ends.place(2, bx, by, upp, palette.ink);
    ends.count = 3;
    let nCurrent = 0;
    for (const m of METHODS) {
      at(now[m], m, params.t);
      if (shown(params, m)) current.place(nCurrent++, now[m][0], now[m][1], upp, METHOD_COLOR[m], m === 'slerp' ? 9 : 7);
    }
    current.count = nCurrent;
    segment(ray, 0, 0, now.nlerp[0], now.nlerp[1]);
    ray.mesh.visible = params.showNlerp;

    // ---- the objects
    axisOf(n, params);
    for (const v of views) {
      interpolate(q, v.method, q0, q1, params.t, sp);
      // lerp's quaternion is not unit: through p' = q p q̄ every point is
      // rotated by q/|q| and scaled by |q|² (rotationTerms in the core).
      const n2 = squaredNorm(q);
      v.marker.visible = shown(params, v.method) && n2 > 1e-12;
      if (v.marker.visible) {
        normalize(qn, q);
        v.marker.quaternion.set(qn[0], qn[1], qn[2], qn[3]);
        v.marker.scale.setScalar(v.method === 'lerp' ? n2 : 1);
      }
      v.axis.set(-1.6 * n[0], -1.6 * n[1], -1.6 * n[2], 3.2 * n[0], 3.2 * n[1], 3.2 * n[2]);
    }

    // ---- labels
    labels.begin();
    labels.add('the plane of q₀ and q₁ in 4D', plane.x + 8, plane.y + 8, 'title');
    labels.add('q₀', px(1) + 6, py(0) - 8);
    // Beside the end point: to its left near the top (clear of the title), else outwards.
    if (by > 0.7) labels.add(flipped ? '−q₁' : 'q₁', px(bx) - (flipped ? 34 : 26), py(by) - 9);
    else labels.add(flipped ? '−q₁' : 'q₁', px(1.12 * bx) - 10, py(1.12 * by) - 9);
    labels.add('0', px(0) - 4, py(0) + 6, 'muted');
    if (omega > 4 * (Math.PI / 180)) {
      labels.add('ω', px(0.33 * Math.cos(omega / 2)) - 4, py(0.33 * Math.sin(omega / 2)) - 8);
    }
    LEGEND.forEach(([m, text], i) => {
      const ly = plane.y + plane.height - 14 - 20 * (2 - i);
      plane.toWorld(world, plane.x + 16, ly);
      legend.place(i, world[0], world[1], upp, METHOD_COLOR[m]);
      labels.add(shown(params, m) ? text : `${m}: hidden`, plane.x + 26, ly - 8, shown(params, m) ? '' : 'muted');
    });
    legend.count = 3;
    for (const v of views) {
      const x = v.view.x + STRIP_PX + 6, y = v.view.y + 6;
      if (!shown(params, v.method)) {
        labels.add(`${v.method}: hidden`, x, y, 'muted');
      } else if (v.method === 'lerp') {
        const n2 = squaredNorm(interpolate(q, 'lerp', q0, q1, params.t, sp));
        labels.add('lerp', x, y, 'title');
        labels.add(`size ×|q|² = ${n2.toFixed(2)}`, x, y + 18, 'muted');
      } else {
        labels.add(v.method, x, y, 'title');
      }
    }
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
        if (width >= 1.3 * height) {
          const left = Math.round(width * 0.58);
          plane.layout(0, 0, left - 1, height);
          const rowH = Math.floor(height / 3);
          views.forEach((v, i) => v.view.layout(left + 1, i * rowH + (i > 0 ? 1 : 0), width - left - 1, i === 2 ? height - 2 * rowH - 1 : rowH - (i > 0 ? 1 : 0)));
        } else {
          const top = Math.round(height * 0.6);
          plane.layout(0, 0, width, top - 1);
          const colW = Math.floor(width / 3);
          views.forEach((v, i) => v.view.layout(i * colW + (i > 0 ? 1 : 0), top + 1, i === 2 ? width - 2 * colW - 1 : colW - (i > 0 ? 1 : 0), height - top - 1));
        }
        for (const v of views) {
          // Close enough that the object fills most of its small view.
          v.view.distance = Math.max(3, 1.3 / (Math.tan(HALF_FOV) * Math.min(1, v.view.width / v.view.height)));
          v.view.placeCamera();
        }
        draw();
      }
      renderer.setClearColor(palette.grid);
      renderer.clear();
      plane.render(renderer, height);
      for (const v of views) {
        v.view.render(renderer, height);
        fillRect(renderer, height, v.view.x, v.view.y, STRIP_PX, v.view.height, METHOD_COLOR[v.method]);
      }
      drawPlayhead(renderer, width, height, params.t, palette.muted, palette.grid);
    },
    dispose() {
      disposeObject(plane.scene);
      for (const v of views) disposeObject(v.view.scene);
      labels.dispose();
    },
  };
}
