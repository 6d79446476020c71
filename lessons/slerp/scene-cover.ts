/**
 * The double cover. Left: the great circle of 4D through q0, q1 and −q1 (the
 * plane of arcPlaneCoords). q1 and −q1 are opposite points of the circle and
 * the same orientation, so two arcs lead from q0 to "the end": to q1 (turning
 * by θ) and to −q1 (turning by 360° − θ the other way). The one slerp takes
 * is bold blue, the other thin purple; the shortest-path rule picks the
 * shorter. Right: the object and its nose path both ways round, same colours.
 */
import type { WebGLRenderer } from 'three';
import { dot, rotatePoint, scale } from '../../src/core/quaternion';
import { arcPlaneCoords, slerp, slerpOmega } from '../../src/core/slerp';
import { disposeObject } from '../../src/render/dispose';
import { Discs, Stroke, View2D } from '../../src/render/gizmos2d';
import { Arrow, enableOrbit, guideSphere, orientationMarker, Trace, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { Balls, drawPlayhead } from './gizmos';
import { axisOf, deg, DEG, endpoints, SAMPLES } from './model';

interface P {
  t: number;
  angle: number;
  axisAz: number;
  axisEl: number;
  start: string;
  shortestPath: boolean;
}

const CIRCLE = 129;
const ARC = 129;
const HALF = 65;
const MARKER_SCALE = 0.8;
const NOSE = [1.245 * MARKER_SCALE, 0, 0];

export function createCoverScene(ctx: SceneContext<P>): Scene<P> {
  const plane = new View2D(-1.3, 1.3, -1.3, 1.3, palette.background);
  const circle = new Stroke(CIRCLE, palette.grid, 1.5, -0.4);
  // With the shortest-path check, slerp's target always lies in this half: q0·q ≥ 0.
  const half = new Stroke(HALF, 0xd3e4f1, 12, -0.45);
  const diameter = new Stroke(2, palette.grid, 1.5, -0.35);
  const other = new Stroke(ARC, palette.purple, 2, -0.2);
  const taken = new Stroke(ARC, palette.blue, 4, -0.1);
  const samples = new Discs(SAMPLES, palette.blue, 4.5, 0.1);
  const ends = new Discs(4, palette.ink, 5, 0.2);
  const current = new Discs(1, palette.blue, 9, 0.3);
  plane.scene.add(half.mesh, circle.mesh, diameter.mesh, other.mesh, taken.mesh, samples.mesh, ends.mesh, current.mesh);

  const space = new View3D(0.6, 0.35, 5.5);
  const marker = orientationMarker(MARKER_SCALE);
  const sphere = guideSphere(NOSE[0], palette.grid);
  const axis = new Arrow(palette.muted, 0.015);
  const pathTaken = new Trace(ARC, palette.blue);
  const pathOther = new Trace(ARC, palette.purple);
  const balls = new Balls(SAMPLES, palette.blue, 0.04);
  const nose = new Balls(1, palette.ink, 0.06);
  space.scene.add(sphere, marker, axis.group, pathTaken.line, pathOther.line, balls.mesh, nose.mesh);
  enableOrbit(ctx.stage, [space], () => ctx.stage.invalidate());

  const labels = new Labels(ctx.stage.host);
  const q0 = new Float64Array(4);
  const q1 = new Float64Array(4);
  const minusQ1 = new Float64Array(4);
  const q = new Float64Array(4);
  const c = new Float64Array(2);
  const n = new Float64Array(3);
  const p3 = new Float64Array(3);
  const ring = new Float64Array(2 * CIRCLE);
  const halfXY = new Float64Array(2 * HALF);
  for (let i = 0; i < HALF; i++) {
    const a = Math.PI * (i / (HALF - 1) - 0.5);
    halfXY[2 * i] = Math.cos(a);
    halfXY[2 * i + 1] = Math.sin(a);
  }
  const takenXY = new Float64Array(2 * ARC);
  const otherXY = new Float64Array(2 * ARC);
  const seg = new Float64Array(4);
  for (let i = 0; i < CIRCLE; i++) {
    ring[2 * i] = Math.cos((2 * Math.PI * i) / (CIRCLE - 1));
    ring[2 * i + 1] = Math.sin((2 * Math.PI * i) / (CIRCLE - 1));
  }
  let params = ctx.params;
  let w = 0, h = 0;

  const px = (x: number) => plane.x + (x - plane.camera.left) / plane.unitsPerPixel;
  const py = (y: number) => plane.y + (plane.camera.top - y) / plane.unitsPerPixel;

  const draw = () => {
    const upp = plane.unitsPerPixel;
    endpoints(q0, q1, params);
    scale(minusQ1, q1, -1);
    // slerp takes the arc to −q1 exactly when the shortest-path rule flips q1.
    const flipped = params.shortestPath && dot(q0, q1) < 0;
    const toTaken = flipped ? minusQ1 : q1;
    const toOther = flipped ? q1 : minusQ1;
    // Both arcs in the plane of q0 and q1 (the same plane holds −q1).
    for (let i = 0; i < ARC; i++) {
      const s = i / (ARC - 1);
      arcPlaneCoords(c, q0, q1, slerp(q, q0, toTaken, s, false));
      takenXY[2 * i] = c[0];
      takenXY[2 * i + 1] = c[1];
      rotatePoint(p3, q, NOSE);
      pathTaken.setPoint(i, p3[0], p3[1], p3[2]);
      arcPlaneCoords(c, q0, q1, slerp(q, q0, toOther, s, false));
      otherXY[2 * i] = c[0];
      otherXY[2 * i + 1] = c[1];
      rotatePoint(p3, q, NOSE);
      pathOther.setPoint(i, p3[0], p3[1], p3[2]);
    }
    pathTaken.commit(ARC);
    pathOther.commit(ARC);
    circle.set(ring, CIRCLE, upp);
    half.set(halfXY, HALF, upp);
    half.mesh.visible = params.shortestPath;
    taken.set(takenXY, ARC, upp);
    other.set(otherXY, ARC, upp);
    arcPlaneCoords(c, q0, q1, q1);
    const bx = c[0], by = c[1];
    seg[0] = bx; seg[1] = by; seg[2] = -bx; seg[3] = -by;
    diameter.set(seg, 2, upp);
    ends.place(0, 1, 0, upp);
    ends.place(1, bx, by, upp);
    ends.place(2, -bx, -by, upp);
    ends.place(3, 0, 0, upp, palette.ink, 3);
    ends.count = 4;
    for (let k = 0; k < SAMPLES; k++) {
      slerp(q, q0, q1, k / (SAMPLES - 1), params.shortestPath);
      arcPlaneCoords(c, q0, q1, q);
      samples.place(k, c[0], c[1], upp);
      rotatePoint(p3, q, NOSE);
      balls.place(k, p3[0], p3[1], p3[2]);
    }
    samples.count = SAMPLES;
    balls.count = SAMPLES;
    // The object, at slerp(q0, q1; t) with the lesson's shortest-path setting.
    slerp(q, q0, q1, params.t, params.shortestPath);
    arcPlaneCoords(c, q0, q1, q);
    current.place(0, c[0], c[1], upp);
    current.count = 1;
    marker.quaternion.set(q[0], q[1], q[2], q[3]);
    rotatePoint(p3, q, NOSE);
    nose.place(0, p3[0], p3[1], p3[2]);
    nose.count = 1;
    axisOf(n, params);
    axis.set(-1.5 * n[0], -1.5 * n[1], -1.5 * n[2], 3 * n[0], 3 * n[1], 3 * n[2]);

    // The rotation each way: 2ω to q1 (ω ∈ [0°, 180°]) and 360° − 2ω to −q1.
    const toQ1 = 2 * slerpOmega(q0, q1, false);
    const turnTaken = flipped ? 2 * Math.PI - toQ1 : toQ1;
    labels.begin();
    labels.add('q₁ and −q₁: one orientation, two points', plane.x + 8, plane.y + 8, 'title');
    labels.add('q₀', px(1.08), py(0) - 8);
    labels.add('q₁', px(1.12 * bx) - 8, py(1.12 * by) - 8);
    labels.add('−q₁', px(-1.12 * bx) - 12, py(-1.12 * by) - 8);
    if (params.shortestPath) labels.add('light band: q₀·q ≥ 0', plane.x + 8, plane.y + plane.height - 58, 'muted');
    labels.add(`bold: slerp turns ${deg(turnTaken, 0)}`, plane.x + 8, plane.y + plane.height - 40, '');
    labels.add(`thin: the other way round, ${deg(2 * Math.PI - turnTaken, 0)}`, plane.x + 8, plane.y + plane.height - 22, 'muted');
    labels.add(flipped ? 'heading for −q₁ (flipped)' : 'heading for q₁', space.x + 8, space.y + 8, 'title');
    labels.add(params.shortestPath ? 'shortest path: on' : 'shortest path: off', space.x + 8, space.y + 26, 'muted');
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
          const left = Math.round(width / 2);
          plane.minX = -1.3;
          plane.maxY = 1.3;
          plane.layout(0, 0, left - 1, height);
          space.layout(left + 1, 0, width - left - 1, height);
        } else {
          const top = Math.round(height / 2);
          // Stacked (a phone): room above and left of the circle for the labels.
          plane.minX = -3.2;
          plane.maxY = 1.75;
          plane.layout(0, 0, width, top - 1);
          space.layout(0, top + 1, width, height - top - 1);
        }
        // Back off in a narrow view so the sphere fits its width.
        space.distance = Math.max(4.5, 1.3 / (Math.tan(20 * DEG) * Math.min(1, space.width / space.height)));
        space.placeCamera();
        draw();
      }
      renderer.setClearColor(palette.grid);
      renderer.clear();
      plane.render(renderer, height);
      space.render(renderer, height);
      drawPlayhead(renderer, width, height, params.t, palette.muted, palette.grid);
    },
    dispose() {
      disposeObject(plane.scene);
      disposeObject(space.scene);
      labels.dispose();
    },
  };
}
