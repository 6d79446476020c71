/**
 * lerp, nlerp and slerp side by side on the same object. In each view the
 * object is turned by its method's quaternion q(t), the line is the path of
 * its nose tip, and the balls mark the nose at equal steps of t: evenly
 * spaced for slerp, bunched at the ends for nlerp and lerp. Every point is
 * moved by the slides' formula p' = q p q̄ (rotationTerms), so lerp's
 * shrinking quaternion shrinks its object and pulls its path inside the sphere.
 */
import type { WebGLRenderer } from 'three';
import { normalize, rotationTerms, squaredNorm } from '../../src/core/quaternion';
import { angleTurned, interpolate } from '../../src/core/slerp';
import { disposeObject } from '../../src/render/dispose';
import { Arrow, enableOrbit, guideSphere, orientationMarker, Trace, View3D } from '../../src/render/gizmos3d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { Balls, drawPlayhead, fillRect } from './gizmos';
import { axisOf, deg, endpoints, METHOD_COLOR, METHOD_TINT, METHODS, SAMPLES } from './model';

interface P {
  t: number;
  angle: number;
  axisAz: number;
  axisEl: number;
  start: string;
  shortestPath: boolean;
}

const MARKER_SCALE = 0.8;
/** The tip of orientationMarker's nose cone, in its own frame. */
const NOSE = [1.245 * MARKER_SCALE, 0, 0];
const PATH = 97;
const STRIP_PX = 5;
const HALF_FOV = (20 * Math.PI) / 180;

export function createCompareScene(ctx: SceneContext<P>): Scene<P> {
  const views = METHODS.map((m) => {
    const view = new View3D(0.6, 0.35, 6, METHOD_TINT[m]);
    const marker = orientationMarker(MARKER_SCALE);
    const sphere = guideSphere(NOSE[0], palette.grid);
    const axis = new Arrow(palette.muted, 0.015);
    const path = new Trace(PATH, METHOD_COLOR[m]);
    const samples = new Balls(SAMPLES, METHOD_COLOR[m], 0.04);
    const nose = new Balls(1, palette.ink, 0.06);
    view.scene.add(sphere, marker, axis.group, path.line, samples.mesh, nose.mesh);
    return { method: m, view, marker, axis, path, samples, nose };
  });
  enableOrbit(
    ctx.stage,
    views.map((v) => v.view),
    () => ctx.stage.invalidate(),
  );
  const labels = new Labels(ctx.stage.host);
  const q0 = new Float64Array(4);
  const q1 = new Float64Array(4);
  const q = new Float64Array(4);
  const qn = new Float64Array(4);
  const n = new Float64Array(3);
  const ta = new Float64Array(3);
  const tb = new Float64Array(3);
  const tc = new Float64Array(3);
  let params = ctx.params;
  let w = 0, h = 0;

  /** p' = q p q̄ of the nose tip for the method's (possibly non-unit) q at t, written into ta. */
  const noseAt = (m: (typeof METHODS)[number], t: number) => {
    interpolate(q, m, q0, q1, t, params.shortestPath);
    rotationTerms(ta, tb, tc, q, NOSE);
    ta[0] += tb[0] + tc[0];
    ta[1] += tb[1] + tc[1];
    ta[2] += tb[2] + tc[2];
    return ta;
  };

  const draw = () => {
    const sp = params.shortestPath;
    endpoints(q0, q1, params);
    axisOf(n, params);
    labels.begin();
    for (const v of views) {
      for (let i = 0; i < PATH; i++) {
        const p = noseAt(v.method, i / (PATH - 1));
        v.path.setPoint(i, p[0], p[1], p[2]);
      }
      v.path.commit(PATH);
      for (let k = 0; k < SAMPLES; k++) {
        const p = noseAt(v.method, k / (SAMPLES - 1));
        v.samples.place(k, p[0], p[1], p[2]);
      }
      v.samples.count = SAMPLES;
      const p = noseAt(v.method, params.t);
      v.nose.place(0, p[0], p[1], p[2]);
      v.nose.count = 1;
      // The object itself: rotation q/|q|, and for lerp the scale |q|² of q p q̄.
      interpolate(q, v.method, q0, q1, params.t, sp);
      const n2 = squaredNorm(q);
      v.marker.visible = n2 > 1e-12;
      if (v.marker.visible) {
        normalize(qn, q);
        v.marker.quaternion.set(qn[0], qn[1], qn[2], qn[3]);
        v.marker.scale.setScalar(n2);
      }
      v.axis.set(-1.5 * n[0], -1.5 * n[1], -1.5 * n[2], 3 * n[0], 3 * n[1], 3 * n[2]);

      const x = v.view.x + STRIP_PX + 6, y = v.view.y + 6;
      labels.add(v.method, x, y, 'title');
      labels.add(`from q₀: ${deg(angleTurned(v.method, q0, q1, params.t, sp))}`, x, y + 18, 'muted');
      if (v.method === 'lerp') labels.add(`|q|² = ${n2.toFixed(2)}`, x, y + 36, 'muted');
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
        const colW = Math.floor(width / 3);
        views.forEach((v, i) => {
          const x = i * colW + (i > 0 ? 1 : 0);
          const vw = i === 2 ? width - x : colW - (i > 0 ? 1 : 0);
          v.view.layout(x, 0, vw, height);
          // Back off until the sphere and the object fit the narrower side.
          const aspect = Math.min(1, vw / height);
          v.view.distance = Math.max(4, 1.2 / (Math.tan(HALF_FOV) * aspect));
          v.view.placeCamera();
        });
        draw();
      }
      renderer.setClearColor(palette.grid);
      renderer.clear();
      for (const v of views) {
        v.view.render(renderer, height);
        fillRect(renderer, height, v.view.x, v.view.y, STRIP_PX, v.view.height, METHOD_COLOR[v.method]);
      }
      drawPlayhead(renderer, width, height, params.t, palette.muted, palette.grid);
    },
    dispose() {
      for (const v of views) disposeObject(v.view.scene);
      labels.dispose();
    },
  };
}
