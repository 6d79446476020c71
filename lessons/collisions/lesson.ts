/**
 * Collisions in time: the wiring of the four figures (the schema, every
 * control, its range and default, is ./params.ts). The math is in src/core/collision.ts; the
 * lanes, groups and plots are laid out in ./model.ts.
 */
import { missProbability } from '../../src/core/collision';
import { css, palette } from '../../src/render/theme';
import { formatNumber } from '../../src/ui/format';
import { defineLesson } from '../../src/ui/lesson';
import { PAIRS_SECONDS, params, type Params } from './params';
import { missCurves, laneReadouts, adaptiveReadouts, responseReadouts, pairsReadouts, MC_TRIALS, MC_SEED } from './readouts';
import { createTunnelScene } from './scene-tunnel';
import { createAdaptiveScene } from './scene-adaptive';
import { createResponseScene } from './scene-response';
import { createPairsScene } from './scene-pairs';

/** On the figure's grid (values off it are clamped): a multiple of `step`, up to round-off. */
const onGrid = (x: number, step: number) => Math.abs(x / step - Math.round(x / step)) < 1e-9;

/**
 * Show in the figure (swept-sphere-plane): the tunnel lane is the motion along the plane's normal (motion along
 * the plane does not change τ), approaching from the front, with the contact in the step from frame 1 to frame 2:
 * frame 1 at the gap s₀ − r = (1 − φ)·vΔt, so φ = 1 − τ and vΔt = s₀ − s₁. The lane's radius is at most 0.5 m,
 * so a larger case is scaled down (τ does not change when every length does).
 */
function showSweep(input: readonly unknown[], p: Readonly<Params>): Partial<Params> | string {
  const [c0, c1, r, n, d] = input as [number[], number[], number, number[], number];
  const dist = (c: number[]) => n[0] * c[0] + n[1] * c[1] + n[2] * c[2] - d;
  const s0 = dist(c0);
  // The lane is seen from the side the sphere starts on.
  const side = s0 < 0 ? -1 : 1;
  const a0 = side * s0;
  const a1 = side * dist(c1);
  if (!(r > 0) || a0 <= r) return 'This sphere touches the plane at the start of the step; the lane’s ball always starts clear of the wall.';
  if (a1 >= a0) return 'This sphere moves along the plane or away from it; the lane’s ball always flies at the wall.';
  if (a1 > r) return 'This step ends before the sphere reaches the plane; in the lane the ball always reaches the wall by frame 2.';
  const tau = (a0 - r) / (a0 - a1);
  const phase = 1 - tau;
  if (!onGrid(phase, 0.01) || phase > 0.99) return `This contact is at τ = ${formatNumber(tau, 6)}; the lane’s phase φ = 1 − τ moves in steps of 0.01 from 0 to 0.99.`;
  const fpsList = [p.fps, ...Array.from({ length: 111 }, (_, i) => 10 + i)];
  // The case as it is (k = 1), else scaled so that the radius is a whole number of centimetres up to 0.5 m.
  for (const k of [1, ...Array.from({ length: 49 }, (_, i) => (0.5 - 0.01 * i) / r)]) {
    const radius = r * k;
    if (!onGrid(radius, 0.01) || radius < 0.02 - 1e-12 || radius > 0.5 + 1e-12) continue;
    const fps = fpsList.find((f) => {
      const v = (a0 - a1) * k * f;
      return onGrid(v, 0.5) && v >= 0.5 - 1e-12 && v <= 60 + 1e-12;
    });
    if (fps === undefined) continue;
    const speed = Math.round((a0 - a1) * k * fps * 2) / 2;
    return { method: 'continuous', radius: Math.round(radius * 100) / 100, speed, fps, phase: Math.round(phase * 100) / 100 };
  }
  return 'No radius, speed and frame rate of the lane make this step (radius 0.02 to 0.5 m in centimetres, speed up to 60 m/s in halves).';
}

export default defineLesson({
  id: 'collisions',
  params,
  figures: {
    tunnel: {
      title: 'A ball thrown at a thin wall, tested at the frames or swept',
      description:
        'A ball flies from left to right at a thin wall, drawn at the moments the chosen method tests it. Discrete detection tests only at the frames, a step of v times Δt apart: when no frame falls where the ball overlaps the wall, the ball passes through it (tunnelling). The slides’ adaptive rule adds finer steps once the gap to the wall is below the threshold e; conservative advancement never steps further than the gap; continuous detection sweeps the ball over each step and finds the time of impact. Below the lane, the same motion in space and time, position across and time down: the ball’s path is a slanted line, each test a horizontal line, and the ball overlaps the wall only inside a shaded zone, so a miss is a path that crosses the zone between two test lines. On the focused picture the left and right arrow keys shift the frames and the up and down keys change the speed. A plot shows the chance of missing the wall against speed, for random phases of the frames: the formula and a seeded Monte Carlo estimate for discrete detection, the formula and a seeded Monte Carlo estimate for the slides’ rule (with the band e of the next figure), and zero for the two safe methods.',
      controls: ['speed', 'thickness', 'radius', 'fps', 'phase', 'method'],
      scene: createTunnelScene,
      readouts: laneReadouts,
      plots: [
        {
          id: 'miss-rate',
          title: 'Chance of missing the wall against speed (random phase)',
          x: { label: 'speed v', unit: 'm/s' },
          y: { label: 'P(miss)' },
          series: [
            { label: 'discrete, formula', color: css(palette.vermillion) },
            { label: `discrete, Monte Carlo (${MC_TRIALS} phases)`, color: css(palette.orange), dash: true },
            { label: 'slides’ rule, formula', color: css(palette.purple) },
            { label: 'slides’ rule, Monte Carlo', color: css(palette.sky), dash: true },
            { label: 'conservative, continuous', color: css(palette.green) },
          ],
          data: missCurves,
          cursor: (p) => p.speed,
          summary: (p) => {
            const dt = 1 / p.fps;
            const vMin = (2 * p.radius + p.thickness) / dt;
            return `Discrete testing can miss above v = (2r + h)/Δt = ${formatNumber(vMin, 1)} m/s; at ${formatNumber(p.speed, 1)} m/s it misses with probability ${formatNumber(missProbability(p.radius, p.thickness, p.speed, dt), 3)}. The Monte Carlo estimate (seed ${MC_SEED}) follows the formula; the two safe methods never miss.`;
          },
        },
      ],
    },
    adaptive: {
      title: 'The slides’ adaptive rule against conservative advancement',
      description:
        'Two lanes with the same ball and wall. Top: the slides’ rule, which tests the gap s between ball and wall at each frame and switches to finer sub-steps once s is below the threshold e, shown as a shaded band in front of the wall. A fast ball can jump from outside the band to beyond the wall in one frame and is never found. Bottom: conservative advancement, which never steps further than the gap divided by the closing speed, so it cannot pass the wall. Marks show every sample each method takes; the readouts list them.',
      controls: ['speed', 'band', 'fps', 'phase'],
      scene: createAdaptiveScene,
      readouts: adaptiveReadouts,
    },
    response: {
      title: 'Equal and opposite impulses: velocities, momentum and energy',
      description:
        'Two balls on a line meet, drawn at the moment of contact. Top: the velocities before, as arrows. Bottom: the velocities after equal and opposite impulses along the line of centres, with coefficient of restitution e. Bars beside or below them compare the total momentum and the total kinetic energy before and after: momentum is the same, kinetic energy is kept only when e is 1.',
      controls: ['m1', 'm2', 'restitution', 'v1', 'v2'],
      scene: createResponseScene,
      readouts: responseReadouts,
    },
    pairs: {
      title: 'Pair tests, collision groups and sweep and prune',
      description:
        'N balls move in a box, each with its bounding box, coloured by collision group. Pairs whose boxes overlap and whose groups may collide are joined by a line. The strip below shows each box’s interval on the x axis, the axis sweep and prune sorts: only boxes whose x intervals overlap are tested. Readouts count the N(N−1)/2 pairs, the pairs the groups allow, the box tests sweep and prune made and the overlapping pairs.',
      controls: ['bodies', 'groups', 'pairsTime'],
      clock: { param: 'pairsTime', duration: PAIRS_SECONDS },
      scene: createPairsScene,
      readouts: pairsReadouts,
    },
  },
  exercises: {
    'swept-sphere-plane': {
      figure: 'tunnel',
      show: showSweep,
    },
  },
});
