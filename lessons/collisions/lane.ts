/**
 * One lane of the tunnel pictures: the wall (a slab seen edge on), the
 * ball's path, and the ball drawn at every sample one method takes, in a
 * View2D that fits the five frames around the wall. Shared by the tunnel
 * and adaptive figures. Buffers are made once; draw() writes into them.
 */
import type { Labels } from '../../src/render/labels';
import { Markers } from '../../src/render/markers';
import { Stroke, View2D } from '../../src/render/gizmos2d';
import { palette } from '../../src/render/theme';
import { ballAt, CONTACT_FRAME, LANE_FRAMES, MAX_SAMPLES, SAMPLE_KIND, type LaneRun, type Tunnel } from './model';

/** Colour of a sample by why it was taken; the one that found the wall is vermillion. */
const KIND_COLOR = [palette.blue, palette.purple, palette.green, palette.green];
/** Smallest radius a ball is drawn with, in CSS px (a 2 cm ball at 60 m/s would vanish). */
const MIN_BALL_PX = 3;
/** Labels closer than this many CSS px to the previous one are left out. */
const LABEL_GAP_PX = 16;

/** The colour of sample i of a run: by kind, vermillion for the one that found the wall. */
export function sampleColor(run: LaneRun, i: number): number {
  return i === run.hit ? palette.vermillion : KIND_COLOR[run.kinds[i]];
}

export class Lane {
  readonly view: View2D;
  private readonly wall = new Markers(2, 'rect', palette.ink, 1, 0.05);
  private readonly band = new Markers(1, 'rect', palette.faintGreen, 1, -0.2);
  private readonly sweep = new Stroke(2, palette.faintBlue, 2, -0.1);
  private readonly path = new Stroke(2, palette.muted, 1.5, -0.15);
  private readonly rims = new Markers(MAX_SAMPLES, 'disc', palette.ink, 1, 0.1);
  private readonly balls = new Markers(MAX_SAMPLES, 'disc', palette.blue, 1, 0.2);
  private readonly px = [0, 0];

  constructor(background: number = palette.background) {
    this.view = new View2D(-1, 1, -0.3, 0.3, background);
    this.view.scene.add(this.band.mesh, this.sweep.mesh, this.path.mesh, this.wall.mesh, this.rims.mesh, this.balls.mesh);
  }

  /**
   * Fits the view to the frames and draws one run.
   * @param band the slides' threshold e, drawn as a band in front of the wall (null: none)
   */
  draw(labels: Labels, tun: Tunnel, run: LaneRun, title: string, note: string, band: number | null): void {
    const v = this.view;
    const { r, h, step } = tun;
    // From the frame two steps before the wall to two steps past it, whatever the phase.
    const x0 = -r - CONTACT_FRAME * step - r;
    const x1 = Math.max(h + r, -r + (LANE_FRAMES - CONTACT_FRAME) * step) + r;
    const pad = 0.06 * (x1 - x0);
    v.minX = x0 - pad;
    v.maxX = x1 + pad;
    // In pixels: the heading's room on top, the path centred in what is left, the ball fitting it.
    const headPx = v.width < 480 ? 52 : 44;
    const freePx = Math.max(20, v.height - headPx - 18);
    const unit = Math.max((v.maxX - v.minX) / v.width, (2.6 * r) / freePx);
    const centrePx = headPx + freePx / 2;
    v.maxY = centrePx * unit;
    v.minY = v.maxY - v.height * unit;
    v.layout(v.x, v.y, v.width, v.height);
    const upp = v.unitsPerPixel;

    const avail = freePx * unit;
    const wallHalf = Math.min(0.45 * avail, Math.max(1.3 * r, 0.3 * avail));
    this.wall.placeRect(0, 0, -wallHalf, h, wallHalf, palette.ink, 2 * upp);
    this.wall.count = 1;
    if (band !== null && band > 0) {
      this.band.placeRect(0, -band, -wallHalf, 0, wallHalf, palette.faintGreen);
      this.band.count = 1;
    } else this.band.count = 0;

    const tEnd = (tun.phase + LANE_FRAMES - 1) * tun.dt;
    this.path.segment(ballAt(tun, 0), 0, ballAt(tun, Math.max(tEnd, tun.dt)), 0, upp);

    const drawR = Math.max(r, MIN_BALL_PX * upp);
    let lastPx = -Infinity;
    for (let i = 0; i < run.count; i++) {
      const x = ballAt(tun, run.times[i]);
      const color = sampleColor(run, i);
      this.rims.place(i, x, 0, 0, drawR + 1.5 * upp, palette.ink);
      this.balls.place(i, x, 0, 0, drawR, color);
      v.toPixel(this.px, x, 0);
      if (this.px[0] - lastPx >= LABEL_GAP_PX && v.contains(this.px[0], this.px[1])) {
        labels.add(String(i + 1), this.px[0] - 4, this.px[1] + drawR / upp + 4, 'muted');
        lastPx = this.px[0];
      }
    }
    this.rims.count = this.balls.count = run.count;

    // The sweep of the step that holds the swept contact: the ball's whole path over that step.
    const last = run.count - 1;
    if (run.hit === last && run.kinds[last] === SAMPLE_KIND.swept && last > 0) {
      const t0 = run.times[last - 1];
      this.sweep.widthPx = (2 * drawR) / upp;
      this.sweep.segment(ballAt(tun, t0), 0, ballAt(tun, t0 + tun.dt), 0, upp);
    } else this.sweep.segment(0, 0, 0, 0, upp);

    labels.at(v, `wall h = ${h.toFixed(2)} m`, 0, -wallHalf, 0, -36, 4, 'muted');
    labels.heading(v, title, note);
  }

  dispose(): void {
    this.sweep.dispose();
    this.path.dispose();
  }
}
