/**
 * Composition: two copies of the object start together. Left, q1 is applied
 * first, then q2 (the product q2·q1); right, q2 first, then q1 (q1·q2). Each
 * step turns about a fixed world axis; `progress` runs 0 → 1 through the
 * first step and 1 → 2 through the second. Ghosts show the start and the
 * pose after the first step; the nose traces the path.
 */
import { Vector3, type WebGLRenderer } from 'three';
import { identity, multiply, rotatePoint } from '../../src/core/quaternion';
import { disposeObject } from '../../src/render/dispose';
import { Arrow, axesArrows, enableOrbit, orientationMarker, Trace, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { AXES, AXIS_SHORT, axisAngleQuat, num } from './model';
import { Beads, ghostMarker, orient } from './parts';

export interface ComposeParams {
  q1Axis: string;
  q1Angle: number;
  q2Axis: string;
  q2Angle: number;
  progress: number;
}

const PATH = 97;
/** Beads on the travelled part of the nose's path. */
const BEADS = 41;
const NOSE = [1.15, 0, 0];

export function createComposeScene(ctx: SceneContext<ComposeParams>): Scene<ComposeParams> {
  const views = [new View3D(0.65, 0.4, 5.8), new View3D(0.65, 0.4, 5.8, 0xf1f0ea)];
  const start = views.map(() => ghostMarker(palette.muted, 0.18, 0.85));
  const middle = views.map(() => ghostMarker(palette.sky, 0.3, 0.85));
  const objects = views.map(() => orientationMarker(0.85));
  const stepAxis = views.map(() => new Arrow(palette.purple, 0.03));
  const fullPath = views.map(() => new Trace(PATH, palette.grid));
  const donePath = views.map(() => new Beads(BEADS + 1, palette.orange, 0.03));
  views.forEach((v, i) => {
    v.scene.add(axesArrows(1.25), start[i], middle[i], objects[i], stepAxis[i].group, fullPath[i].line, donePath[i].mesh);
  });
  const labels = new Labels(ctx.stage.host);
  enableOrbit(ctx.stage, views, () => {
    draw();
    ctx.stage.invalidate();
  });

  const q1 = new Float64Array(4);
  const q2 = new Float64Array(4);
  const partial = new Float64Array(4);
  const pose = new Float64Array(4);
  const nose = new Float64Array(3);
  const v3 = new Vector3();
  const pix = [0, 0];
  let params = ctx.params;
  let w = 0, h = 0;

  /**
   * Pose at progress t of "first `a` (axis aName, angle aDeg), then `b`": in the
   * first step a rotation by t·aDeg about a's axis, in the second
   * R(b, (t − 1)·bDeg) · a. Written into out.
   */
  const poseAt = (out: Float64Array, t: number, aName: string, aDeg: number, bName: string, bDeg: number, a: Float64Array) => {
    if (t <= 1) return axisAngleQuat(out, aName, t * aDeg);
    axisAngleQuat(partial, bName, (t - 1) * bDeg);
    return multiply(out, partial, a) as Float64Array;
  };

  const draw = () => {
    // Labels project through the camera: bring its matrices up to date before the first render.
    for (const v of views) v.camera.updateMatrixWorld();
    const p = params;
    axisAngleQuat(q1, p.q1Axis, p.q1Angle);
    axisAngleQuat(q2, p.q2Axis, p.q2Angle);
    labels.begin();
    for (let i = 0; i < 2; i++) {
      const v = views[i];
      // Left: q1 then q2 (= q2·q1). Right: q2 then q1 (= q1·q2).
      const aName = i === 0 ? p.q1Axis : p.q2Axis;
      const aDeg = i === 0 ? p.q1Angle : p.q2Angle;
      const bName = i === 0 ? p.q2Axis : p.q1Axis;
      const bDeg = i === 0 ? p.q2Angle : p.q1Angle;
      const a = i === 0 ? q1 : q2;
      identity(pose);
      orient(start[i], pose);
      orient(middle[i], a);
      middle[i].visible = p.progress >= 1;
      for (let k = 0; k < PATH; k++) {
        poseAt(pose, (2 * k) / (PATH - 1), aName, aDeg, bName, bDeg, a);
        rotatePoint(nose, pose, NOSE);
        fullPath[i].setPoint(k, nose[0], nose[1], nose[2]);
      }
      fullPath[i].commit(PATH);
      // Beads at equal steps of progress up to now, the last one at the current pose.
      const done = Math.max(1, Math.min(BEADS, Math.floor((p.progress / 2) * (BEADS - 1)) + 1));
      for (let k = 0; k < done; k++) {
        poseAt(pose, (2 * k) / (BEADS - 1), aName, aDeg, bName, bDeg, a);
        rotatePoint(nose, pose, NOSE);
        donePath[i].place(k, nose[0], nose[1], nose[2]);
      }
      poseAt(pose, p.progress, aName, aDeg, bName, bDeg, a);
      rotatePoint(nose, pose, NOSE);
      donePath[i].place(done, nose[0], nose[1], nose[2], 0.045);
      donePath[i].count = done + 1;
      orient(objects[i], pose);

      // The world axis of the step in progress.
      const second = p.progress > 1;
      const axisName = second ? bName : aName;
      const ax = AXES[axisName] ?? AXES.x;
      const l = 1.6 / Math.hypot(ax[0], ax[1], ax[2]);
      stepAxis[i].set(0, 0, 0, l * ax[0], l * ax[1], l * ax[2]);

      const first = i === 0 ? 'q1' : 'q2';
      const then = i === 0 ? 'q2' : 'q1';
      const narrow = v.width < 330;
      const title = i === 0 ? 'q2 · q1' : 'q1 · q2';
      const order = `first ${first}, then ${then}`;
      const step = second ? `step 2: ${then}, ${num(bDeg, 0)}°` : `step 1: ${first}, ${num(aDeg, 0)}°`;
      const about = `about the world ${AXIS_SHORT[axisName] ?? axisName}`;
      if (narrow) {
        labels.add(title, v.x + 8, v.y + 8, 'title');
        labels.add(order, v.x + 8, v.y + 26, 'muted');
        labels.add(step, v.x + 8, v.y + v.height - 40, 'qn-axis');
        labels.add(about, v.x + 8, v.y + v.height - 22, 'qn-axis');
      } else {
        labels.add(`${title}: ${order}`, v.x + 8, v.y + 8, 'title');
        labels.add(`${step} ${about}`, v.x + 8, v.y + v.height - 22, 'qn-axis');
      }
      v3.set(ax[0] * l, ax[1] * l, ax[2] * l);
      v.toPixel(pix, v3);
      // Keep the axis name clear of the title and the step line.
      const lx = Math.min(v.x + v.width - 24, Math.max(v.x + 4, pix[0] + 6));
      const ly = Math.min(v.y + v.height - 62, Math.max(v.y + 46, pix[1] - 8));
      labels.add(second ? then : first, lx, ly, 'qn-axis');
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
        const half = Math.floor(width / 2);
        views[0].layout(0, 0, half, height);
        views[1].layout(half, 0, width - half, height);
        draw();
      }
      for (const v of views) v.render(renderer, height);
    },
    dispose() {
      for (const v of views) disposeObject(v.scene);
      labels.dispose();
    },
  };
}
