/**
 * Rotating a point: p′ = q p q̄, drawn as the slides' three terms
 * A = (s² − v·v) p, B = 2 v (v·p), C = 2 s (v × p), tip to tail from the
 * origin, so that their sum lands on p′. The circle p travels on about the
 * axis and the arc from p to p′ are drawn too.
 */
import { Vector3, type WebGLRenderer } from 'three';
import { fromAxisAngle, rotatePoint, rotationTerms } from '../../src/core/quaternion';
import { disposeObject } from '../../src/render/dispose';
import { Arrow, dot, enableOrbit, Trace, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { axisFromAngles, DEG, POINT, type RotateParams } from './model';
import { Beads } from './parts';

const CIRCLE = 97;
const ARC = 31;
const AXIS_LEN = 1.9;

export function createRotateScene(ctx: SceneContext<RotateParams>): Scene<RotateParams> {
  const view = new View3D(0.45, 0.42, 5.2);
  const labels = new Labels(ctx.stage.host);

  const worldAxes = [0, 1, 2].map(() => new Trace(2, palette.axis));
  worldAxes.forEach((t, i) => {
    t.setPoint(0, 0, 0, 0);
    t.setPoint(1, i === 0 ? 1.5 : 0, i === 1 ? 1.5 : 0, i === 2 ? 1.5 : 0);
    t.commit(2);
  });
  const axisLine = new Trace(2, palette.purple);
  const axisArrow = new Arrow(palette.purple, 0.022);
  const circle = new Trace(CIRCLE, palette.muted);
  const arc = new Beads(ARC, palette.orange, 0.028);
  const pArrow = new Arrow(palette.muted, 0.03);
  const pPrime = new Arrow(palette.ink, 0.03);
  const termA = new Arrow(palette.blue, 0.04);
  const termB = new Arrow(palette.green, 0.04);
  const termC = new Arrow(palette.vermillion, 0.04);
  const center = dot(palette.muted, 0.035);
  view.scene.add(
    ...worldAxes.map((t) => t.line),
    axisLine.line,
    axisArrow.group,
    circle.line,
    arc.mesh,
    pArrow.group,
    pPrime.group,
    termA.group,
    termB.group,
    termC.group,
    center,
  );
  enableOrbit(ctx.stage, [view], () => {
    draw();
    ctx.stage.invalidate();
  });

  const n = new Float64Array(3);
  const q = new Float64Array(4);
  const qk = new Float64Array(4);
  const a = new Float64Array(3);
  const b = new Float64Array(3);
  const c = new Float64Array(3);
  const r = new Float64Array(3);
  const pt = new Float64Array(3);
  const v3 = new Vector3();
  const pix = [0, 0];
  let params = ctx.params;
  let w = 0, h = 0;

  const label = (text: string, x: number, y: number, z: number, cls: string, dx = 6, dy = -8) => {
    v3.set(x, y, z);
    view.toPixel(pix, v3);
    if (view.contains(pix[0], pix[1])) labels.add(text, pix[0] + dx, pix[1] + dy, cls);
  };

  const draw = () => {
    // Labels project through the camera: bring its matrices up to date before the first render.
    view.camera.updateMatrixWorld();
    const theta = params.angle * DEG;
    axisFromAngles(n, params.axisAz, params.axisEl);
    fromAxisAngle(q, n, theta);
    rotationTerms(a, b, c, q, POINT);
    rotatePoint(r, q, POINT);

    axisLine.setPoint(0, -AXIS_LEN * n[0], -AXIS_LEN * n[1], -AXIS_LEN * n[2]);
    axisLine.setPoint(1, AXIS_LEN * n[0], AXIS_LEN * n[1], AXIS_LEN * n[2]);
    axisLine.commit(2);
    axisArrow.set(0, 0, 0, AXIS_LEN * n[0], AXIS_LEN * n[1], AXIS_LEN * n[2]);

    // The whole circle p travels on, and the arc this rotation sweeps.
    for (let i = 0; i < CIRCLE; i++) {
      fromAxisAngle(qk, n, (2 * Math.PI * i) / (CIRCLE - 1));
      rotatePoint(pt, qk, POINT);
      circle.setPoint(i, pt[0], pt[1], pt[2]);
    }
    circle.commit(CIRCLE);
    for (let i = 0; i < ARC; i++) {
      fromAxisAngle(qk, n, (theta * i) / (ARC - 1));
      rotatePoint(pt, qk, POINT);
      arc.place(i, pt[0], pt[1], pt[2]);
    }
    arc.count = ARC;
    // The circle's centre: the part of p along the axis, n (n·p).
    const along = n[0] * POINT[0] + n[1] * POINT[1] + n[2] * POINT[2];
    center.position.set(along * n[0], along * n[1], along * n[2]);

    pArrow.set(0, 0, 0, POINT[0], POINT[1], POINT[2]);
    pPrime.set(0, 0, 0, r[0], r[1], r[2]);
    termA.set(0, 0, 0, a[0], a[1], a[2]);
    termB.set(a[0], a[1], a[2], b[0], b[1], b[2]);
    termC.set(a[0] + b[0], a[1] + b[1], a[2] + b[2], c[0], c[1], c[2]);

    labels.begin();
    labels.add('p′ = q p q̄ = A + B + C', view.x + 8, view.y + 8, 'title');
    labels.add('A = (s² − v·v) p', view.x + 8, view.y + 28, 'qn-a');
    labels.add('B = 2 v (v·p)', view.x + 8, view.y + 46, 'qn-b');
    labels.add('C = 2 s (v × p)', view.x + 8, view.y + 64, 'qn-c');
    label('x', 1.55, 0, 0, 'muted', 2, -6);
    label('y', 0, 1.55, 0, 'muted', 2, -6);
    label('z', 0, 0, 1.55, 'muted', 2, -6);
    label('axis n', AXIS_LEN * n[0], AXIS_LEN * n[1], AXIS_LEN * n[2], 'qn-axis');
    label('p', POINT[0], POINT[1], POINT[2], 'title');
    label('p′', r[0], r[1], r[2], 'title', 6, 2);
    const big = (x: Float64Array) => Math.hypot(x[0], x[1], x[2]) > 0.12;
    if (big(a)) label('A', a[0] / 2, a[1] / 2, a[2] / 2, 'qn-a', -14, -6);
    if (big(b)) label('B', a[0] + b[0] / 2, a[1] + b[1] / 2, a[2] + b[2] / 2, 'qn-b');
    if (big(c)) label('C', a[0] + b[0] + c[0] / 2, a[1] + b[1] + c[1] / 2, a[2] + b[2] + c[2] / 2, 'qn-c');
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
        view.layout(0, 0, width, height);
        draw();
      }
      view.render(renderer, height);
    },
    dispose() {
      disposeObject(view.scene);
      labels.dispose();
    },
  };
}
