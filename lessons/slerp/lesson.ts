/**
 * Slerp: the wiring of the three figures (the schema, every control, its
 * range and default, is params.ts). The math is in src/core/slerp.ts and src/core/quaternion.ts.
 */
import { conjugate, dot, multiply, toAxisAngle } from '../../src/core/quaternion';
import { angleTurned, angularSpeed, angularVelocityAt, slerpBranch, slerpOmega, type InterpolationMethod } from '../../src/core/slerp';
import { css } from '../../src/render/theme';
import { DEG } from '../../src/core/angles';
import { formatNumber } from '../../src/ui/format';
import { defineLesson, plotOverTime, type PlotSeries } from '../../src/ui/lesson';
import { BRANCH_TEXT, startOrientation, CURVE_COLOR, CURVE_NAME, CURVES, deg, endpoints, KEY_COUNT, keyCurve, METHOD_COLOR, quatNormAt } from './model';
import { params, START_OPTIONS, type Params } from './params';
import { createArcScene, slerpCalls } from './scene-arc';
import { createCompareScene } from './scene-compare';
import { createCoverScene } from './scene-cover';
import { createKeysScene } from './scene-keys';

const PLOT_SAMPLES = 201;
const tAxis = Float64Array.from({ length: PLOT_SAMPLES }, (_, i) => i / (PLOT_SAMPLES - 1));

/** The keyframes of the current state (fresh arrays: plots and readouts run outside the frame loop). */
function keys(p: Params) {
  const q0 = new Float64Array(4);
  const q1 = new Float64Array(4);
  endpoints(q0, q1, p);
  return { q0, q1 };
}

// Drawn in this order, so lerp's dashed line lies on top of nlerp's (they coincide for angles and speeds).
const PLOT_ORDER: readonly InterpolationMethod[] = ['slerp', 'nlerp', 'lerp'];
const plotSeries: PlotSeries[] = PLOT_ORDER.map((m) => ({ label: m, color: css(METHOD_COLOR[m]), dash: m === 'lerp' }));

/**
 * Plotted values are rounded to 4 decimals: for tiny rotations a curve can be
 * constant up to round-off (|lerp| = 0.99999990 … 1), and uPlot's axis ticks
 * never finish on a range that small. Rounded, the curve is exactly flat.
 */
const PLOT_DECIMALS = 1e4;
function curves(p: Params, f: (m: InterpolationMethod, q0: Float64Array, q1: Float64Array, t: number) => number) {
  const { q0, q1 } = keys(p);
  return {
    x: tAxis,
    y: PLOT_ORDER.map((m) => tAxis.map((t) => Math.round(f(m, q0, q1, t) * PLOT_DECIMALS) / PLOT_DECIMALS)),
  };
}

const KEY_SAMPLES = 401;
const uAxis = Float64Array.from({ length: KEY_SAMPLES }, (_, i) => ((KEY_COUNT - 1) * i) / (KEY_SAMPLES - 1));
const keySeries: PlotSeries[] = CURVES.map((c) => ({ label: CURVE_NAME[c], color: css(CURVE_COLOR[c]) }));
const w3 = new Float64Array(3);
const speed = (w: ArrayLike<number>) => Math.hypot(w[0], w[1], w[2]) / DEG;

/** How much the angular velocity changes across inner key i, in degrees per unit (the arriving against the leaving one). */
function jumpAt(keys: Float64Array, controls: Float64Array, curve: (typeof CURVES)[number], i: number): number {
  const a = angularVelocityAt(new Float64Array(3), keys, controls, curve, i, -1);
  const b = angularVelocityAt(new Float64Array(3), keys, controls, curve, i, 1);
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) / DEG;
}

export default defineLesson({
  id: 'slerp',
  params,
  clock: { param: 't', duration: 4 },
  figures: {
    arc: {
      title: 'The chord and the great arc',
      description:
        'Left: the plane through the origin of 4D that holds the unit quaternions q0 and q1, with the unit circle. lerp moves along the straight chord between them, inside the circle; nlerp pushes each chord point out to the circle along a ray from the origin; slerp moves along the arc. Dots mark equal steps of t for each method. Right: the same object three times, turned by the lerp, nlerp and slerp quaternions at t.',
      controls: ['t', 'angle', 'showLerp', 'showNlerp', 'showSlerp'],
      scene: createArcScene,
      readouts: (p) => {
        const { q0, q1 } = keys(p);
        const omega = slerpOmega(q0, q1, p.shortestPath);
        const branch = slerpBranch(q0, q1, p.shortestPath);
        return [
          { label: 'ω = arccos|q₀·q₁| (shorter arc)', value: deg(omega) },
          { label: 'rotation 2ω', value: deg(2 * omega) },
          { label: '|lerp q(t)|', value: formatNumber(quatNormAt('lerp', q0, q1, p.t, p.shortestPath), 3) },
          { label: 'slerp branch', value: BRANCH_TEXT[branch], emphasis: branch !== 'great-arc' },
        ];
      },
    },
    compare: {
      title: 'lerp, nlerp and slerp on the same object',
      description:
        'Three copies of an object turn from the start orientation q0 to the end orientation q1, driven by lerp, nlerp and slerp. Each view shows the path of the nose tip with balls at equal steps of t: evenly spaced for slerp, bunched at the ends for nlerp. lerp turns like nlerp but its quaternion is shorter than 1, so the object and its path shrink in the middle. Plots show the angle from q0, the angular speed and the length of the quaternion against t.',
      controls: ['t', 'angle', 'axisAz', 'axisEl', 'start', 'shortestPath'],
      scene: createCompareScene,
      plots: [
        plotOverTime<Params>({
          id: 'angle-turned',
          title: 'Angle from the start orientation',
          xLabel: 't',
          y: { label: 'angle', unit: '°' },
          series: plotSeries,
          data: (p) => curves(p, (m, q0, q1, t) => angleTurned(m, q0, q1, t, p.shortestPath) / DEG),
          summary: (p) => {
            const { q0, q1 } = keys(p);
            const total = 2 * slerpOmega(q0, q1, p.shortestPath);
            const folds = total > Math.PI + 1e-9 ? ' Past 180° the angle from q₀ folds back: the object is coming round the other side.' : '';
            return `slerp's angle grows in a straight line to ${deg(total)}; nlerp's (and lerp's) is an S-curve, behind slerp at first and ahead after the middle.${folds}`;
          },
        }),
        plotOverTime<Params>({
          id: 'angular-speed',
          title: 'Angular speed',
          xLabel: 't',
          y: { label: 'speed', unit: '°/unit t' },
          series: plotSeries,
          data: (p) => curves(p, (m, q0, q1, t) => angularSpeed(m, q0, q1, t, p.shortestPath) / DEG),
          summary: (p) => {
            const { q0, q1 } = keys(p);
            const sp = p.shortestPath;
            return `slerp turns at a constant ${deg(angularSpeed('slerp', q0, q1, 0, sp), 0)} per unit of t; nlerp starts at ${deg(angularSpeed('nlerp', q0, q1, 0, sp), 0)} and peaks at ${deg(angularSpeed('nlerp', q0, q1, 0.5, sp), 0)} in the middle.`;
          },
        }),
        plotOverTime<Params>({
          id: 'quat-norm',
          title: 'Length |q(t)| of the interpolated quaternion',
          xLabel: 't',
          y: { label: '|q|' },
          series: plotSeries,
          data: (p) => curves(p, (m, q0, q1, t) => quatNormAt(m, q0, q1, t, p.shortestPath)),
          summary: (p) => {
            const { q0, q1 } = keys(p);
            return `lerp's quaternion shrinks to ${formatNumber(quatNormAt('lerp', q0, q1, 0.5, p.shortestPath), 3)} at t = 0.5 (cos ω/2); nlerp's and slerp's stay at 1.`;
          },
        }),
      ],
      readouts: (p) => {
        const { q0, q1 } = keys(p);
        const sp = p.shortestPath;
        return [
          { label: 'slerp turns in all (2ω)', value: deg(2 * slerpOmega(q0, q1, sp)) },
          { label: 'slerp: angle from q₀', value: deg(angleTurned('slerp', q0, q1, p.t, sp)) },
          { label: 'nlerp: angle from q₀', value: deg(angleTurned('nlerp', q0, q1, p.t, sp)) },
          { label: '|lerp q(t)|', value: formatNumber(quatNormAt('lerp', q0, q1, p.t, sp), 3) },
        ];
      },
    },
    cover: {
      title: 'q and −q: the shorter and the longer arc',
      description:
        'Left: the great circle of 4D through q0, q1 and −q1, which are opposite points of the circle and the same orientation. The arc to q1 turns the object by the chosen angle; the arc to −q1 turns it the other way round by 360 degrees minus that angle. The arc slerp takes is bold blue, the other thin purple; with the shortest path on, a light band marks the half of the circle within 90 degrees of q0, where the target then always lies. Right: the object at slerp(q0, q1; t) and its nose path both ways round, in the same colours.',
      controls: ['t', 'angle', 'shortestPath'],
      scene: createCoverScene,
      readouts: (p) => {
        const { q0, q1 } = keys(p);
        const d = dot(q0, q1);
        const branch = slerpBranch(q0, q1, p.shortestPath);
        return [
          { label: 'q₀·q₁', value: formatNumber(d, 4) },
          { label: 'slerp heads for', value: p.shortestPath && d < 0 ? '−q₁ (flipped)' : 'q₁' },
          { label: 'ω used', value: deg(slerpOmega(q0, q1, p.shortestPath), 2) },
          { label: 'slerp branch', value: BRANCH_TEXT[branch], emphasis: branch !== 'great-arc' },
        ];
      },
    },
    keys: {
      title: 'A curve through five keys: piecewise slerp and squad',
      description:
        'Two views of the same five key orientations. Left, piecewise slerp: one slerp per pair of keys. Right, squad: Shoemake\'s curve built from slerps with one inner control per key. In each, the line is the path of the object\'s nose over the whole animation, the large dark balls the nose at the keys, the small balls equal steps of time, and the arrow from the centre the angular velocity. The plot gives the angular speed of both against time: slerp\'s is constant in each segment and jumps at the keys, squad\'s runs on without a break.',
      controls: ['u', 'turn2'],
      clock: { param: 'u', duration: 8 },
      scene: createKeysScene,
      plots: [
        {
          id: 'key-speed',
          title: 'Angular speed along the keys',
          x: { label: 'time u (one unit per segment)' },
          y: { label: 'speed', unit: '°/unit u' },
          series: keySeries,
          cursor: (p) => p.u,
          data: (p) => {
            const { keys, controls } = keyCurve(p.turn2);
            // Just past each key for slerp, so a sample on a key shows the segment it starts.
            return { x: uAxis, y: CURVES.map((c) => uAxis.map((u) => Math.round(speed(angularVelocityAt(w3, keys, controls, c, u)) * 1e3) / 1e3)) };
          },
          summary: (p) => {
            const { keys, controls } = keyCurve(p.turn2);
            const jumps = [1, 2, 3].map((i) => deg(jumpAt(keys, controls, 'slerp', i) * DEG, 1)).join(', ');
            return `slerp's angular velocity jumps by ${jumps} per unit at the three inner keys; squad's is continuous across each.`;
          },
        },
      ],
      readouts: (p) => {
        const { keys, controls } = keyCurve(p.turn2);
        const near = Math.min(KEY_COUNT - 2, Math.max(1, Math.round(p.u)));
        return [
          { label: 'slerp: angular speed now', value: `${deg(speed(angularVelocityAt(w3, keys, controls, 'slerp', p.u)) * DEG, 1)}/unit` },
          { label: 'squad: angular speed now', value: `${deg(speed(angularVelocityAt(w3, keys, controls, 'squad', p.u)) * DEG, 1)}/unit` },
          { label: `slerp: jump in ω at key ${near}`, value: `${deg(jumpAt(keys, controls, 'slerp', near) * DEG, 1)}/unit`, emphasis: true },
          { label: `squad: jump in ω at key ${near}`, value: `${deg(jumpAt(keys, controls, 'squad', near) * DEG, 1)}/unit` },
        ];
      },
    },
  },
  exercises: {
    slerp: {
      figure: 'arc',
      /** The figure's keys are q₀ (one of its three starts) and q₁ = r·q₀: a case shows when its a is one of those starts, up to sign. */
      show(input) {
        const [a, b, t] = input as [number[], number[], number];
        const q0 = new Float64Array(4);
        const start = (Object.keys(START_OPTIONS) as (keyof typeof START_OPTIONS)[]).find((k) => Math.abs(dot(startOrientation(q0, k), a)) > 1 - 1e-9);
        if (!start) return 'The figure’s first key is the identity, a quarter turn about y or a half turn about x, and this case’s a is none of them; Draw with my code shows your slerp on the figure’s own keys.';
        startOrientation(q0, start);
        // Keep a's sign: q₀ = ±a, so that b's side of the arc is the case's.
        const sign = dot(q0, a) < 0 ? -1 : 1;
        const r = multiply(new Float64Array(4), b.map((x) => sign * x), conjugate(new Float64Array(4), q0));
        const axis = new Float64Array(3);
        const angle = toAxisAngle(axis, r) / DEG;
        const az = Math.atan2(axis[0], axis[2]) / DEG;
        const el = Math.asin(Math.max(-1, Math.min(1, axis[1]))) / DEG;
        return { start, angle: Math.round(angle * 10) / 10, axisAz: Math.round(az), axisEl: Math.round(el), t, shortestPath: true, showSlerp: true };
      },
      calls: slerpCalls,
    },
  },
});
