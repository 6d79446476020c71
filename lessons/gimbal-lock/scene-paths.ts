/**
 * Euler-angle interpolation against slerp, side by side. Each view shows the
 * object at time t and the path its nose traces on a guide sphere from the
 * start to the end orientation (dots at equal steps of t), with the other
 * method's path faint for comparison. Optionally the fin tip's path too,
 * which shows the twist about the nose that the nose path cannot.
 */
import {
  CylinderGeometry,
  Group,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { eulerPathPoint, type EulerSequence } from '../../src/core/euler';
import { rotatePoint } from '../../src/core/quaternion';
import { disposeObject } from '../../src/render/dispose';
import { dot, enableOrbit, guideSphere, orientationMarker, Trace, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { endAngles, eulerOrientationAt, sequenceOf, slerpAxis, slerpOrientationAt, startAngles, type PathParams } from './model';

interface P extends PathParams {
  t: number;
  fin: boolean;
}

/** Samples along each path (equal steps of t). */
const SAMPLES = 121;
/** Dots at equal steps of t on the bold path: their spacing shows the angular speed. */
const DOTS = 25;
const SPHERE = 1.45;
const OBJECT_SCALE = 0.6;
/** The points of the object whose paths are traced: the nose (+x) and the fin tip direction (+y), on the sphere. */
const NOSE = [SPHERE, 0, 0];
const FIN = [0, SPHERE, 0];
/** Half-length of the drawn slerp axis. */
const AXIS_HALF = SPHERE + 0.3;

export const EULER_COLOR = palette.vermillion;
export const SLERP_COLOR = palette.blue;
const EULER_FIN = palette.orange;
const SLERP_FIN = palette.sky;

type Method = 'euler' | 'slerp';

interface Panel {
  method: Method;
  view: View3D;
  object: Group;
  /** The nose path of this panel's method, and of the other method (faint). */
  own: Trace;
  other: Trace;
  ownFin: Trace;
  otherFin: Trace;
  dots: InstancedMesh;
  finDots: InstancedMesh;
  now: Mesh;
  finNow: Mesh;
  start: Mesh;
  end: Mesh;
  /** A thin rod from the centre to the current nose point on the sphere. */
  rod: Mesh;
  /** The slerp panel only: the one fixed axis slerp turns about. */
  axis: Mesh | null;
}

export function createPathsScene(ctx: SceneContext<P>): Scene<P> {
  const labels = new Labels(ctx.stage.host);
  const panels: Panel[] = (['euler', 'slerp'] as const).map((method) => makePanel(method));
  enableOrbit(
    ctx.stage,
    panels.map((p) => p.view),
    () => ctx.stage.invalidate(),
  );

  const a0 = new Float64Array(3);
  const a1 = new Float64Array(3);
  const q = new Float64Array(4);
  const pt = new Float64Array(3);
  // Sampled paths, [x, y, z] per sample: nose and fin, for each method.
  const path = {
    euler: { nose: new Float64Array(3 * SAMPLES), fin: new Float64Array(3 * SAMPLES) },
    slerp: { nose: new Float64Array(3 * SAMPLES), fin: new Float64Array(3 * SAMPLES) },
  };
  const m4 = new Matrix4();
  const v = new Vector3();
  const Y = new Vector3(0, 1, 0);
  const px = [0, 0];
  const axisTip = new Vector3();
  let keySeq = '';
  const keyAngles = new Float64Array(6);
  let fin = false;
  let w = 0;

  /** A point of the object (p, on the sphere) at time t along the given method's interpolation. */
  const pointAt = (out: Float64Array, method: Method, seq: EulerSequence, t: number, p: readonly number[]) => {
    if (method === 'euler') return eulerPathPoint(out, a0, a1, seq, t, p);
    slerpOrientationAt(q, a0, a1, seq, t);
    return rotatePoint(out, q, p);
  };

  const samplePaths = (seq: EulerSequence) => {
    for (const method of ['euler', 'slerp'] as const) {
      for (let i = 0; i < SAMPLES; i++) {
        const t = i / (SAMPLES - 1);
        pointAt(pt, method, seq, t, NOSE);
        path[method].nose.set(pt, 3 * i);
        pointAt(pt, method, seq, t, FIN);
        path[method].fin.set(pt, 3 * i);
      }
    }
    for (const panel of panels) {
      const other: Method = panel.method === 'euler' ? 'slerp' : 'euler';
      fill(panel.own, path[panel.method].nose);
      fill(panel.other, path[other].nose);
      fill(panel.ownFin, path[panel.method].fin);
      fill(panel.otherFin, path[other].fin);
      for (let k = 0; k < DOTS; k++) {
        const i = Math.round((k * (SAMPLES - 1)) / (DOTS - 1));
        const n = path[panel.method].nose;
        panel.dots.setMatrixAt(k, m4.makeTranslation(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
        const f = path[panel.method].fin;
        panel.finDots.setMatrixAt(k, m4.makeTranslation(f[3 * i], f[3 * i + 1], f[3 * i + 2]));
      }
      panel.dots.instanceMatrix.needsUpdate = true;
      panel.finDots.instanceMatrix.needsUpdate = true;
      const n = path[panel.method].nose;
      panel.start.position.set(n[0], n[1], n[2]);
      const e = 3 * (SAMPLES - 1);
      panel.end.position.set(n[e], n[e + 1], n[e + 2]);
      if (panel.axis) {
        const turn = slerpAxis(pt, a0, a1, seq);
        panel.axis.visible = turn > 1e-9;
        if (panel.axis.visible) panel.axis.quaternion.setFromUnitVectors(Y, v.set(pt[0], pt[1], pt[2]));
        axisTip.copy(v).multiplyScalar(AXIS_HALF);
      }
    }
  };

  const fill = (trace: Trace, xyz: Float64Array) => {
    for (let i = 0; i < SAMPLES; i++) trace.setPoint(i, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    trace.commit(SAMPLES);
  };

  const update = (p: Readonly<P>) => {
    const seq = sequenceOf(p);
    startAngles(a0, p);
    endAngles(a1, p);
    // Resample the paths only when the keys or the order change (not when t ticks).
    let changed = seq !== keySeq;
    for (let i = 0; i < 3; i++) changed ||= a0[i] !== keyAngles[i] || a1[i] !== keyAngles[i + 3];
    if (changed) {
      keySeq = seq;
      keyAngles.set(a0, 0);
      keyAngles.set(a1, 3);
      samplePaths(seq);
    }
    fin = p.fin;
    for (const panel of panels) {
      if (panel.method === 'euler') eulerOrientationAt(q, a0, a1, seq, p.t);
      else slerpOrientationAt(q, a0, a1, seq, p.t);
      panel.object.quaternion.set(q[0], q[1], q[2], q[3]);
      rotatePoint(pt, q, NOSE);
      panel.now.position.set(pt[0], pt[1], pt[2]);
      v.set(pt[0], pt[1], pt[2]).normalize();
      panel.rod.quaternion.setFromUnitVectors(Y, v);
      panel.rod.position.copy(v).multiplyScalar(SPHERE / 2);
      rotatePoint(pt, q, FIN);
      panel.finNow.position.set(pt[0], pt[1], pt[2]);
      panel.ownFin.line.visible = fin;
      panel.otherFin.line.visible = fin;
      panel.finDots.visible = fin;
      panel.finNow.visible = fin;
    }
  };

  const drawLabels = () => {
    labels.begin();
    for (const panel of panels) {
      const view = panel.view;
      const narrow = view.width < 280;
      const euler = panel.method === 'euler';
      labels.add(euler ? (narrow ? 'Euler angles' : 'Euler angles, interpolated') : 'slerp', view.x + 8, view.y + 8, 'title');
      labels.add(euler ? (narrow ? 'faint: slerp' : 'faint: the slerp path') : narrow ? 'faint: Euler' : 'faint: the Euler path', view.x + 8, view.y + 26, 'muted');
      const right = view.x + view.width;
      view.toPixel(px, v.copy(panel.start.position));
      labels.add('start', Math.min(px[0] + 7, right - 36), px[1] - 7);
      view.toPixel(px, v.copy(panel.end.position));
      labels.add('end', Math.min(px[0] + 7, right - 28), px[1] - 7);
      if (panel.axis?.visible) {
        view.toPixel(px, axisTip);
        labels.add('slerp’s one axis', Math.min(px[0] + 6, right - 100), Math.max(px[1] - 8, view.y + 44), 'muted');
      }
    }
    labels.end();
  };

  return {
    update(p) {
      update(p);
      if (w > 0) drawLabels();
    },
    render(renderer: WebGLRenderer, width: number, height: number) {
      w = width;
      const half = Math.floor(width / 2);
      panels[0].view.layout(0, 0, half, height);
      panels[1].view.layout(half, 0, width - half, height);
      for (const panel of panels) panel.view.render(renderer, height);
      drawLabels();
    },
    dispose() {
      for (const panel of panels) disposeObject(panel.view.scene);
      labels.dispose();
    },
  };
}

function makePanel(method: Method): Panel {
  const own = method === 'euler' ? EULER_COLOR : SLERP_COLOR;
  const other = method === 'euler' ? SLERP_COLOR : EULER_COLOR;
  const ownFinColor = method === 'euler' ? EULER_FIN : SLERP_FIN;
  const otherFinColor = method === 'euler' ? SLERP_FIN : EULER_FIN;
  const view = new View3D(0.55, 0.45, 5.6);
  const object = orientationMarker(OBJECT_SCALE);
  const ownTrace = new Trace(SAMPLES, own);
  const otherTrace = new Trace(SAMPLES, other, 0.45);
  const ownFin = new Trace(SAMPLES, ownFinColor);
  const otherFin = new Trace(SAMPLES, otherFinColor, 0.45);
  const dots = new InstancedMesh(new SphereGeometry(0.03, 6, 4), new MeshLambertMaterial({ color: own }), DOTS);
  const finDots = new InstancedMesh(new SphereGeometry(0.022, 6, 4), new MeshLambertMaterial({ color: ownFinColor }), DOTS);
  dots.frustumCulled = false;
  finDots.frustumCulled = false;
  const now = dot(own, 0.075);
  const finNow = dot(ownFinColor, 0.06);
  const start = dot(palette.muted, 0.05);
  const end = dot(palette.ink, 0.05);
  const rod = new Mesh(new CylinderGeometry(0.012, 0.012, SPHERE, 8), new MeshLambertMaterial({ color: own }));
  view.scene.add(guideSphere(SPHERE), object, ownTrace.line, otherTrace.line, ownFin.line, otherFin.line, dots, finDots, now, finNow, start, end, rod);
  let axis: Mesh | null = null;
  if (method === 'slerp') {
    axis = new Mesh(new CylinderGeometry(0.018, 0.018, 2 * AXIS_HALF, 8), new MeshLambertMaterial({ color: palette.ink }));
    view.scene.add(axis);
  }
  return { method, view, object, own: ownTrace, other: otherTrace, ownFin, otherFin, dots, finDots, now, finNow, start, end, rod, axis };
}
