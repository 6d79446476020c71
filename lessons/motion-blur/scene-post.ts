/**
 * Motion blur as a post-process against the accumulated reference: the row
 * of the moving bar in front of a static bar. Line: the exact exposure
 * (what accumulating every instant of the shutter converges to). Columns:
 * one sharp frame at mid-exposure blurred along each pixel's velocity.
 * Below, the velocity buffer: the travel of what covers each pixel.
 */
import { figureScene, split, whole } from '../../src/render/figure';
import { Stroke, View2D } from '../../src/render/gizmos2d';
import { Markers } from '../../src/render/markers';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import type { Params } from './lesson';
import { POST_W, postProcess, postReference } from './model';

type P = Pick<Params, 'travel'>;
/** World units per unit of brightness, and per pixel of velocity. */
const YS = 10;
const VS = 0.2;

export function createPostScene(ctx: SceneContext<P>) {
  return figureScene(ctx, ({ labels }) => {
    const row = new View2D(-0.5, POST_W + 0.5, -0.1 * YS, 1.3 * YS, palette.background, 'width');
    const vel = new View2D(-0.5, POST_W + 0.5, -0.5, 24 * VS + 2.5, palette.panel, 'width');
    const axis = new Stroke(2, palette.axis, 1.5, -0.2);
    const reference = new Stroke(2 * POST_W, palette.ink, 2.5, 0.2);
    const columns = new Markers(POST_W, 'rect', palette.sky, 1, 0);
    row.scene.add(axis.mesh, columns.mesh, reference.mesh);
    const velAxis = new Stroke(2, palette.axis, 1.5, -0.2);
    const velBars = new Markers(POST_W, 'rect', palette.orange, 1, 0);
    vel.scene.add(velAxis.mesh, velBars.mesh);
    const ref = new Float64Array(POST_W);
    const post = new Float64Array(POST_W);
    const sharp = new Float64Array(POST_W);
    const velocity = new Float64Array(POST_W);
    const refXY = new Float64Array(4 * POST_W);

    return {
      views: [row, vel],
      gap: palette.grid,
      layout(w, h) {
        const s = split(whole(w, h), 0.7, 99);
        row.layout(s.first.x, s.first.y, s.first.width, s.first.height);
        vel.layout(s.second.x, s.second.y, s.second.width, s.second.height);
      },
      draw(p) {
        postReference(ref, p.travel);
        postProcess(post, sharp, velocity, p.travel);
        const upp = row.unitsPerPixel;
        axis.segment(0, 0, POST_W, 0, upp);
        for (let x = 0; x < POST_W; x++) {
          refXY[4 * x] = x;
          refXY[4 * x + 1] = ref[x] * YS;
          refXY[4 * x + 2] = x + 1;
          refXY[4 * x + 3] = ref[x] * YS;
          columns.placeRect(x, x + 0.12, 0, x + 0.88, post[x] * YS, undefined, upp);
          velBars.placeRect(x, x + 0.2, 0, x + 0.8, velocity[x] * VS, undefined, vel.unitsPerPixel);
        }
        columns.count = POST_W;
        velBars.count = POST_W;
        reference.set(refXY, 2 * POST_W, upp);
        velAxis.segment(0, 0, POST_W, 0, vel.unitsPerPixel);
        labels.heading(row, 'post-process against the accumulated reference', 'line: reference (exact) · columns: sharp frame blurred along its velocity');
        labels.heading(vel, 'velocity buffer', `${p.travel} px where the moving bar covers the pixel at mid-exposure, 0 elsewhere`);
      },
    };
  });
}
