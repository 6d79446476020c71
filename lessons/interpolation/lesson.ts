/**
 * Interpolation: the wiring of the figures (the schema is params.ts). The
 * math is in src/core/interpolation.ts and curves.ts.
 */
import { arcLengthTable, bezier, curveLength, sampleLinear, tAtArcLength } from '../../src/core/interpolation';
import { DEG } from '../../src/core/angles';
import { css, palette } from '../../src/render/theme';
import { formatNumber as fmt, formatTuple } from '../../src/ui/format';
import { defineLesson, plotOverTime } from '../../src/ui/lesson';
import { snapToStep } from '../../src/ui/params';
import {
  activeControlRows,
  ArcLength,
  armAngleLerp,
  armEndpointLerp,
  armLength,
  controlPoints,
  JOIN_READOUT,
  joinKind,
  keyArrays,
  Piecewise,
  speedOf,
  trueLength,
} from './model';
import { MAX_DEGREE, params, type Params } from './params';
import { createArmScene } from './scene-arm';
import { createArcLengthScene } from './scene-arclength';
import { createBezierScene, deCasteljauCalls } from './scene-bezier';
import { createKeyframeScene } from './scene-keyframes';
import { createPiecewiseScene } from './scene-piecewise';

type P = Params;

const PLOT_SAMPLES = 201;
/** Chord counts of the length-convergence plot. */
const CHORD_COUNTS = Float64Array.from({ length: 40 }, (_, i) => i + 1);
const uAxis = Float64Array.from({ length: PLOT_SAMPLES }, (_, i) => i / (PLOT_SAMPLES - 1));

function keyframePlots(p: P) {
  const times = new Float64Array(p.keys.length);
  const values = new Float64Array(2 * p.keys.length);
  keyArrays(p, times, values);
  const x = new Float64Array(PLOT_SAMPLES);
  const y = new Float64Array(PLOT_SAMPLES);
  const out = new Float64Array(2);
  uAxis.forEach((u, i) => {
    sampleLinear(out, times, values, 2, u);
    x[i] = out[0];
    y[i] = out[1];
  });
  return { x, y };
}

/** The velocity plot's text alternative, by what the joins are (the same test as the readout). */
const VELOCITY_SUMMARY = {
  none: 'With two keys there is one segment and no join; the velocity changes smoothly along it.',
  stops: 'The velocity falls to zero at every key, where the motion stops, so it is continuous even across a corner of the path.',
  jumps: 'This timing curve stops the motion at one end of each segment only, so the velocity jumps at the inner keys.',
  C0: 'With turned handles the velocity jumps at every inner key: the joins are C⁰ only.',
  C1: 'The velocity is continuous across every key: the joins are C¹.',
} as const;

/** The piecewise figure's path sampled at the plot's times. */
function piecewisePath(p: P) {
  const pw = new Piecewise(6).update(p);
  const x = new Float64Array(PLOT_SAMPLES);
  const y = new Float64Array(PLOT_SAMPLES);
  const out = new Float64Array(2);
  uAxis.forEach((u, i) => {
    pw.at(out, u);
    x[i] = out[0];
    y[i] = out[1];
  });
  return { x, y };
}

/** One velocity component by central differences (one-sided at the ends). */
function rateOf(v: Float64Array): Float64Array {
  const n = v.length;
  const h = 1 / (n - 1);
  const r = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const a = Math.max(0, i - 1);
    const b = Math.min(n - 1, i + 1);
    r[i] = (v[b] - v[a]) / ((b - a) * h);
  }
  return r;
}

/** x on the grid of a range [min, max] with this step (a value the control keeps as it is). */
const onGrid = (x: number, min: number, max: number, step: number) => Math.abs(snapToStep(x, min, max, step) - x) < 1e-9;

/**
 * The bezier figure's parameters for a de-casteljau case: its control points
 * as the figure's P0 … end (a 1D curve on the x axis, further coordinates 0),
 * or why the figure cannot hold them.
 */
function showCurve(input: readonly unknown[], p: P): Partial<P> | string {
  const [points, t] = input as [number[][], number];
  const n = points.length - 1;
  if (n < 1 || n > MAX_DEGREE) return `The figure draws degrees 1 to ${MAX_DEGREE}, and this curve has ${points.length} points.`;
  const { ctrl, t: tSpec } = params;
  if (!points.every((q) => q.slice(2).every((c) => c === 0))) return 'The figure is a plane, and this case’s points have a third or fourth coordinate other than 0.';
  const xy = points.map((q) => [q[0], q.length > 1 ? q[1] : 0]);
  if (!xy.every((q) => q.every((c, d) => onGrid(c, ctrl.min[d], ctrl.max[d], ctrl.step)))) {
    return `The figure’s control points lie in [−1, 1] in steps of ${ctrl.step}, and this case’s do not: compare the points above instead.`;
  }
  if (!onGrid(t, tSpec.min, tSpec.max, tSpec.step)) return `The figure’s t moves in steps of ${tSpec.step}, and this case’s t = ${t} is between two of them.`;
  // The figure's end is always the last row of its list, whatever the degree.
  const rows = p.ctrl.map((r) => [...r]);
  for (let i = 0; i < n; i++) rows[i] = xy[i];
  rows[rows.length - 1] = xy[n];
  return { degree: n, ctrl: rows, t, construction: true };
}

function curvePath(p: P, constantSpeed: boolean) {
  const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
  const arc = new ArcLength();
  arc.update(pts, p.samples);
  const x = new Float64Array(PLOT_SAMPLES);
  const y = new Float64Array(PLOT_SAMPLES);
  const out = new Float64Array(2);
  uAxis.forEach((u, i) => {
    bezier(out, pts, 2, arc.parameterAt(u, constantSpeed));
    x[i] = out[0];
    y[i] = out[1];
  });
  return { x, y };
}

export default defineLesson({
  id: 'interpolation',
  params,
  clock: { param: 't', duration: 4 },
  figures: {
    keyframes: {
      title: 'Linear interpolation between keyframes',
      description:
        'A path through 2D keyframes; a dot moves along it as time runs. Below, a timeline shows each key at its time and the playhead at t. Dots along the path mark equal steps of time.',
      controls: ['t', 'keys'],
      scene: createKeyframeScene,
      plots: [
        plotOverTime<Params>({
          id: 'keyframe-position',
          title: 'Position against time',
          y: { label: 'coordinate' },
          series: [
            { label: 'x(t)', color: css(palette.blue) },
            { label: 'y(t)', color: css(palette.vermillion) },
          ],
          data: (p) => {
            const { x, y } = keyframePlots(p);
            return { x: uAxis, y: [x, y] };
          },
          summary: () => 'Each coordinate is a straight line between keys, with a kink at the inner key times (where the slopes differ).',
        }),
        plotOverTime<Params>({
          id: 'keyframe-speed',
          title: 'Speed against time',
          y: { label: 'speed' },
          series: [{ label: 'speed', color: css(palette.green) }],
          data: (p) => {
            const { x, y } = keyframePlots(p);
            return { x: uAxis, y: [speedOf(x, y)] };
          },
          summary: () => 'The speed is constant within a segment, and in general it jumps at each inner key: linear interpolation is not smooth.',
        }),
      ],
      readouts: (p) => {
        const times = new Float64Array(p.keys.length);
        const values = new Float64Array(2 * p.keys.length);
        keyArrays(p, times, values);
        const out = sampleLinear(new Float64Array(2), times, values, 2, p.t);
        return [
          { label: 'position at t', value: formatTuple(out) },
          { label: 'keys', value: String(p.keys.length) },
        ];
      },
    },
    piecewise: {
      title: 'A piecewise curve through the keyframes, and its timing',
      description:
        'The keyframes joined by cubic Bézier segments. At each key, purple handles show the tangent: collinear handles at distances in proportion to the segment durations give a C¹ join (which these tangents always produce), turned handles a corner (C⁰). A dot moves along the curve as time runs; beside it, the timing curve maps the fraction of the current segment’s time to the fraction of its progress.',
      // The keys are edited in the keyframes figure (one editor per list on the page).
      controls: ['t', 'kink', 'tangents', 'ease'],
      scene: createPiecewiseScene,
      plots: [
        plotOverTime<Params>({
          id: 'piecewise-velocity',
          title: 'Velocity against time',
          y: { label: 'velocity' },
          series: [
            { label: 'x′(t)', color: css(palette.blue) },
            { label: 'y′(t)', color: css(palette.vermillion) },
          ],
          data: (p) => {
            const { x, y } = piecewisePath(p);
            return { x: uAxis, y: [rateOf(x), rateOf(y)] };
          },
          summary: (p) => VELOCITY_SUMMARY[joinKind(p)],
        }),
      ],
      readouts: (p) => {
        const pw = new Piecewise(6).update(p);
        const out = pw.at(new Float64Array(2), p.t);
        const kind = joinKind(p);
        return [
          { label: 'position at t', value: formatTuple(out) },
          { label: 'path joins', value: JOIN_READOUT[kind], emphasis: kind === 'C0' || kind === 'jumps' },
        ];
      },
    },
    bezier: {
      title: 'Bézier interpolation by de Casteljau’s construction',
      description:
        'A Bézier curve of degree n from the start point to the end point, pulled by the attractors. At time t, each level of de Casteljau’s construction interpolates the previous one, down to the single point on the curve; an arrow shows the velocity there.',
      controls: ['t', 'degree', 'ctrl', 'construction'],
      scene: createBezierScene,
      activeRows: (p) => ({ ctrl: activeControlRows(p) }),
      readouts: (p) => {
        const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
        const b = bezier(new Float64Array(2), pts, 2, p.t);
        return [
          { label: 'degree', value: String(p.degree) },
          { label: 'attractors', value: String(p.degree - 1) },
          { label: `B(${fmt(p.t)})`, value: formatTuple(b) },
        ];
      },
    },
    arclength: {
      title: 'Arc length: equal steps of t against equal steps of distance',
      description:
        'The same Bézier curve twice. Left: samples at equal steps of the parameter t, bunched where the curve is slow. Right: samples at equal steps of arc length s, evenly spaced. The moving dot follows t, or arc length when constant speed is on.',
      controls: ['t', 'constantSpeed', 'samples', 'trail'],
      scene: createArcLengthScene,
      plots: [
        {
          id: 'arc-speed',
          title: 'Speed of the moving dot against time',
          x: { label: 'time' },
          y: { label: 'speed' },
          series: [{ label: 'speed', color: css(palette.green) }],
          data: (p) => {
            const { x, y } = curvePath(p, p.constantSpeed);
            return { x: uAxis, y: [speedOf(x, y)] };
          },
          cursor: (p) => p.t,
          summary: (p, d) => {
            const v = Array.from(d.y[0]);
            const lo = Math.min(...v), hi = Math.max(...v);
            return p.constantSpeed
              ? `With arc length on, the speed stays between ${fmt(lo)} and ${fmt(hi)}: flat, up to the table's resolution.`
              : `Following t, the speed swings between ${fmt(lo)} and ${fmt(hi)}.`;
          },
        },
        {
          id: 'arc-s-of-t',
          title: 'Arc length s(t) and its inverse t(s)',
          x: { label: 't, or s / L' },
          y: { label: 's / L, or t' },
          series: [
            { label: 's(t) / L', color: css(palette.blue) },
            { label: 't(s)', color: css(palette.vermillion), dash: true },
          ],
          data: (p) => {
            const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
            const table = arcLengthTable(pts, 2, p.samples);
            const total = curveLength(table);
            const m = table.t.length - 1;
            const s = new Float64Array(PLOT_SAMPLES), t = new Float64Array(PLOT_SAMPLES);
            uAxis.forEach((u, i) => {
              // s(t) read from the table (linear between its nodes), and its inverse.
              const k = Math.min(m - 1, Math.floor(u * m));
              const f = u * m - k;
              s[i] = total > 0 ? (table.s[k] + f * (table.s[k + 1] - table.s[k])) / total : u;
              t[i] = tAtArcLength(table, u * total);
            });
            return { x: uAxis, y: [s, t] };
          },
          summary: (p) => {
            const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
            const table = arcLengthTable(pts, 2, p.samples);
            return `The two curves are mirror images across the diagonal; half the length is reached at t = ${fmt(tAtArcLength(table, curveLength(table) / 2), 3)}.`;
          },
        },
        {
          id: 'arc-chords',
          title: 'Chord estimate of the length against the number of chords',
          x: { label: 'chords' },
          y: { label: 'length' },
          series: [
            { label: 'sum of chords', color: css(palette.blue) },
            { label: 'true length', color: css(palette.green), dash: true },
          ],
          data: (p) => {
            const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
            const n = CHORD_COUNTS.length;
            const est = new Float64Array(n), truth = new Float64Array(n).fill(trueLength(pts, 2));
            CHORD_COUNTS.forEach((m, i) => {
              est[i] = curveLength(arcLengthTable(pts, 2, m));
            });
            return { x: CHORD_COUNTS, y: [est, truth] };
          },
          summary: (p, d) => {
            const L = d.y[1][0];
            const at = curveLength(arcLengthTable(controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1))), 2, p.samples));
            return `The chord sum approaches the true length ${fmt(L, 3)}; with ${Math.round(p.samples)} chords it is ${fmt((100 * (L - at)) / L, 2)} % short.`;
          },
        },
      ],
      readouts: (p) => {
        const pts = controlPoints(p, new Float64Array(2 * (MAX_DEGREE + 1)));
        const arc = new ArcLength();
        const table = arc.update(pts, p.samples);
        return [
          { label: 'curve length (table)', value: fmt(table.s[table.s.length - 1], 4) },
          { label: 'true length', value: fmt(trueLength(pts, 2), 4) },
          { label: 'parameter at this time', value: fmt(arc.parameterAt(p.t, p.constantSpeed), 3) },
        ];
      },
    },
    arm: {
      title: 'Choosing the animation variable: an arm',
      description:
        'An arm turning about its shoulder from the start angle to the end angle. Interpolating the endpoint position moves the hand on a straight line and the arm shrinks; interpolating the angle keeps its length.',
      controls: ['t', 'armMode', 'armFrom', 'armTo'],
      scene: createArmScene,
      plots: [
        plotOverTime<Params>({
          id: 'arm-length',
          title: 'Arm length against time',
          y: { label: 'length', unit: 'arm lengths' },
          series: [
            { label: 'endpoint interpolated', color: css(palette.vermillion) },
            { label: 'angle interpolated', color: css(palette.blue), dash: true },
          ],
          data: (p) => {
            const a0 = p.armFrom * DEG, a1 = p.armTo * DEG;
            const e = new Float64Array(PLOT_SAMPLES), g = new Float64Array(PLOT_SAMPLES);
            const out = new Float64Array(2);
            uAxis.forEach((u, i) => {
              e[i] = armLength(armEndpointLerp(out, a0, a1, 1, u));
              g[i] = armLength(armAngleLerp(out, a0, a1, 1, u));
            });
            return { x: uAxis, y: [e, g] };
          },
          summary: (_, d) => `Interpolating the endpoint, the arm is as short as ${fmt(Math.min(...Array.from(d.y[0])))} arm lengths; interpolating the angle it stays 1.`,
        }),
      ],
      readouts: (p) => {
        const a0 = p.armFrom * DEG, a1 = p.armTo * DEG;
        const out = new Float64Array(2);
        const len = armLength(p.armMode === 'endpoint' ? armEndpointLerp(out, a0, a1, 1, p.t) : armAngleLerp(out, a0, a1, 1, p.t));
        return [{ label: 'arm length now', value: fmt(len), emphasis: len < 0.98 }];
      },
    },
  },
  exercises: {
    'de-casteljau': { figure: 'bezier', show: showCurve, calls: deCasteljauCalls },
  },
});
