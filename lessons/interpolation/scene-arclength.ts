/**
 * The slides' reparameterization example, side by side: samples of F(t) at
 * equal steps of t (left) and of F(s) at equal steps of arc length (right).
 * Small ticks mark the arc-length table's samples on the right.
 */
import type { WebGLRenderer } from 'three';
import { bezier, curveLength, tAtArcLength } from '../../src/core/interpolation';
import { disposeObject } from '../../src/render/dispose';
import { Discs, Stroke, View2D } from '../../src/render/gizmos2d';
import { Labels } from '../../src/render/labels';
import type { Scene, SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { ArcLength, controlPoints, MAX_DEGREE } from './model';

interface P {
  t: number;
  degree: number;
  ctrl: number[][];
  constantSpeed: boolean;
  samples: number;
  trail: number;
}

const CURVE_SAMPLES = 160;
const MAX_TRAIL = 40;
const MAX_TABLE = 201;

interface Panel {
  view: View2D;
  curve: Stroke;
  trail: Discs;
  ticks: Discs;
  object: Discs;
}

function panel(): Panel {
  const view = new View2D(-1.05, 1.05, -1.05, 1.05, palette.background);
  const p: Panel = {
    view,
    curve: new Stroke(CURVE_SAMPLES, palette.muted, 2.5, 0),
    trail: new Discs(MAX_TRAIL, palette.orange, 4.5, 0.1),
    ticks: new Discs(MAX_TABLE, palette.ink, 2, 0.05),
    object: new Discs(1, palette.blue, 9, 0.3),
  };
  view.scene.add(p.curve.mesh, p.trail.mesh, p.ticks.mesh, p.object.mesh);
  return p;
}

export function createArcLengthScene(ctx: SceneContext<P>): Scene<P> {
  const left = panel();
  const right = panel();
  const labels = new Labels(ctx.stage.host);
  const arc = new ArcLength();
  const pts = new Float64Array(2 * (MAX_DEGREE + 1));
  const curveXY = new Float64Array(2 * CURVE_SAMPLES);
  const b = new Float64Array(2);
  let params = ctx.params;
  let used: Float64Array = pts;
  let w = 0, h = 0;

  const draw = () => {
    used = controlPoints(params, pts);
    const table = arc.update(used, params.samples);
    const total = curveLength(table);
    for (let k = 0; k < CURVE_SAMPLES; k++) {
      bezier(b, used, 2, k / (CURVE_SAMPLES - 1));
      curveXY[2 * k] = b[0];
      curveXY[2 * k + 1] = b[1];
    }
    const m = Math.round(params.trail);
    for (const [i, side] of [left, right].entries()) {
      const upp = side.view.unitsPerPixel;
      side.curve.set(curveXY, CURVE_SAMPLES, upp);
      for (let k = 0; k < m; k++) {
        const u = k / (m - 1);
        // Left: equal steps of t. Right: equal steps of s, through the table.
        bezier(b, used, 2, i === 0 ? u : tAtArcLength(table, u * total));
        side.trail.place(k, b[0], b[1], upp);
      }
      side.trail.count = m;
      bezier(b, used, 2, arc.parameterAt(params.t, params.constantSpeed));
      side.object.place(0, b[0], b[1], upp, params.constantSpeed ? palette.green : palette.blue);
      side.object.count = 1;
    }
    const nTable = Math.min(MAX_TABLE, table.t.length);
    for (let k = 0; k < nTable; k++) {
      bezier(b, used, 2, table.t[k]);
      right.ticks.place(k, b[0], b[1], right.view.unitsPerPixel);
    }
    right.ticks.count = nTable;
    left.ticks.count = 0;

    labels.begin();
    labels.add(`F(t): ${m} equal steps of t`, left.view.x + 8, left.view.y + 8, 'title');
    labels.add(`F(s): ${m} equal steps of arc length`, right.view.x + 8, right.view.y + 8, 'title');
    labels.add(`table: ${Math.round(params.samples)} chords (black ticks)`, right.view.x + 8, right.view.y + 26, 'muted');
    labels.add(params.constantSpeed ? 'dot: constant speed (by s)' : 'dot: follows t', left.view.x + 8, left.view.y + 26, 'muted');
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
        // Side by side when wide, stacked on a phone.
        if (width >= height) {
          const half = Math.floor(width / 2);
          left.view.layout(0, 0, half - 1, height);
          right.view.layout(half + 1, 0, width - half - 1, height);
        } else {
          const half = Math.floor(height / 2);
          left.view.layout(0, 0, width, half - 1);
          right.view.layout(0, half + 1, width, height - half - 1);
        }
        draw();
      }
      renderer.setClearColor(palette.grid);
      renderer.clear();
      left.view.render(renderer, height);
      right.view.render(renderer, height);
    },
    dispose() {
      disposeObject(left.view.scene);
      disposeObject(right.view.scene);
      labels.dispose();
    },
  };
}
