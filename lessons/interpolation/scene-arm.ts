/**
 * Choosing the animation variable: an arm turning about its shoulder. The
 * chosen variable (endpoint position or angle) is interpolated linearly; the
 * other method is drawn faintly for comparison.
 */
import type { WebGLRenderer } from 'three';
import { armAngleLerp, armEndpointLerp } from '../../src/core/interpolation';
import { disposeObject } from '../../src/render/dispose';
import { Discs, Stroke, View2D } from '../../src/render/gizmos2d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';

interface P {
  t: number;
  armMode: string;
  armFrom: number;
  armTo: number;
}

const TRAIL = 21;
const CIRCLE = 97;
const DEG = Math.PI / 180;

export function createArmScene(ctx: SceneContext<P>): Scene<P> {
  const view = new View2D(-1.25, 1.25, -1.25, 1.25, palette.background);
  const labels = new Labels(ctx.stage.host);
  const circle = new Stroke(CIRCLE, palette.grid, 1.5, -0.3);
  const startArm = new Stroke(2, palette.grid, 4, -0.2);
  const endArm = new Stroke(2, palette.grid, 4, -0.2);
  const ghost = new Stroke(2, palette.muted, 2, -0.1);
  const arm = new Stroke(2, palette.ink, 8, 0.1);
  const trail = new Discs(TRAIL, palette.orange, 3.5, 0);
  const joints = new Discs(3, palette.ink, 7, 0.3);
  view.scene.add(circle.mesh, startArm.mesh, endArm.mesh, ghost.mesh, arm.mesh, trail.mesh, joints.mesh);

  const ring = new Float64Array(2 * CIRCLE);
  for (let i = 0; i < CIRCLE; i++) {
    ring[2 * i] = Math.cos((2 * Math.PI * i) / (CIRCLE - 1));
    ring[2 * i + 1] = Math.sin((2 * Math.PI * i) / (CIRCLE - 1));
  }
  const seg = new Float64Array(4);
  const hand = new Float64Array(2);
  const other = new Float64Array(2);
  let params = ctx.params;
  let w = 0, h = 0;

  const segment = (s: Stroke, x: number, y: number) => {
    seg[0] = 0; seg[1] = 0; seg[2] = x; seg[3] = y;
    s.set(seg, 2, view.unitsPerPixel);
  };

  const draw = () => {
    const upp = view.unitsPerPixel;
    const a0 = params.armFrom * DEG, a1 = params.armTo * DEG;
    const byEndpoint = params.armMode === 'endpoint';
    const chosen = byEndpoint ? armEndpointLerp : armAngleLerp;
    const compare = byEndpoint ? armAngleLerp : armEndpointLerp;
    circle.set(ring, CIRCLE, upp);
    segment(startArm, Math.cos(a0), Math.sin(a0));
    segment(endArm, Math.cos(a1), Math.sin(a1));
    compare(other, a0, a1, 1, params.t);
    segment(ghost, other[0], other[1]);
    chosen(hand, a0, a1, 1, params.t);
    segment(arm, hand[0], hand[1]);
    arm.setColor(byEndpoint ? palette.vermillion : palette.blue);
    for (let k = 0; k < TRAIL; k++) {
      chosen(other, a0, a1, 1, k / (TRAIL - 1));
      trail.place(k, other[0], other[1], upp);
    }
    trail.count = TRAIL;
    joints.place(0, 0, 0, upp, palette.ink, 8);
    joints.place(1, hand[0], hand[1], upp, byEndpoint ? palette.vermillion : palette.blue, 9);
    joints.count = 2;

    labels.begin();
    const cx = view.x + (0 - view.camera.left) / upp, cy = view.y + view.camera.top / upp;
    labels.add('shoulder', cx + 10, cy + 8, 'muted');
    labels.add(byEndpoint ? 'interpolating the endpoint: the hand moves on a straight line' : 'interpolating the angle: the hand stays on the circle', view.x + 8, view.y + 8, 'title');
    labels.add(`faint: the other choice`, view.x + 8, view.y + 26, 'muted');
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
