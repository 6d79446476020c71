/**
 * Euler angles and gimbal lock: the wiring of the two figures (the schema
 * is params.ts). The math is in
 * src/core/euler.ts (and quaternion.ts, slerp.ts for the comparison).
 */
import { degreesOfFreedom, eulerToQuat, isEulerSequence, lockedAxisPair, type EulerSequence } from '../../src/core/euler';
import { DEG } from '../../src/core/angles';
import { angleBetween, toAxisAngle } from '../../src/core/quaternion';
import { css } from '../../src/render/theme';
import { formatAngle, formatDegrees, formatTuple } from '../../src/ui/format';
import { defineLesson, plotOverTime } from '../../src/ui/lesson';
import { snapToStep } from '../../src/ui/params';
import {
  angleSlotOfRing,
  appliedAngles,
  axisLetterOfRing,
  endAngles,
  eulerAxisIsFixed,
  eulerOrientationAt,
  interpolationSequenceOf,
  keysInSequence,
  sequenceOf,
  setAngles,
  slerpOrientationAt,
  startAngles,
  totalTurn,
} from './model';
import { params, type Params } from './params';
import { createGimbalScene } from './scene-gimbal';
import { createPathsScene, EULER_COLOR, SLERP_COLOR } from './scene-paths';

type P = Params;

// Scratch for the readouts and plots (they run on every change, also while the clock plays).
const sA = new Float64Array(3);
const sB = new Float64Array(3);
const sQ = new Float64Array(4);
const sR = new Float64Array(4);
const sAxis = new Float64Array(3);
const sC = new Float64Array(3);
const sD = new Float64Array(3);

/** The paths figure's keys (sA, sB in the rotation order) and the same orientations in the interpolation order (sC, sD). */
function pathKeys(p: P): { seq: EulerSequence; iseq: EulerSequence } {
  const seq = sequenceOf(p);
  const iseq = interpolationSequenceOf(p);
  startAngles(sA, p);
  endAngles(sB, p);
  keysInSequence(sC, sD, sA, sB, seq, iseq);
  return { seq, iseq };
}


function ringOrder(seq: EulerSequence): string {
  return ([0, 1, 2] as const).map((n) => `${axisLetterOfRing(seq, n)} (${angleSlotOfRing(seq, n) + 1}${['st', 'nd', 'rd'][angleSlotOfRing(seq, n)]})`).join(' · ');
}

const PLOT_SAMPLES = 201;
const tAxis = Float64Array.from({ length: PLOT_SAMPLES }, (_, i) => i / (PLOT_SAMPLES - 1));

/** Angular speed (degrees per unit t) by central differences of sampled orientations: honest about what the figure shows. */
function angularSpeeds(p: P): { euler: Float64Array; slerp: Float64Array } {
  const { seq, iseq } = pathKeys(p);
  const out = { euler: new Float64Array(PLOT_SAMPLES), slerp: new Float64Array(PLOT_SAMPLES) };
  const h = 1e-3;
  for (const method of ['euler', 'slerp'] as const) {
    const euler = method === 'euler';
    const at = euler ? eulerOrientationAt : slerpOrientationAt;
    const [k0, k1, s] = euler ? [sC, sD, iseq] : [sA, sB, seq];
    for (let i = 0; i < PLOT_SAMPLES; i++) {
      const ta = Math.max(0, tAxis[i] - h);
      const tb = Math.min(1, tAxis[i] + h);
      at(sQ, k0, k1, s, ta);
      at(sR, k0, k1, s, tb);
      out[method][i] = angleBetween(sQ, sR) / (tb - ta) / DEG;
    }
  }
  return out;
}

/**
 * The gimbal figure for a euler-to-matrix case: its sequence and its three
 * angles, when they are whole degrees within the sliders (δ at 0, so the
 * rings turn by exactly those angles), or why not.
 */
function showEuler(input: readonly unknown[]): Partial<P> | string {
  const [angles, seq] = input as [number[], string];
  if (!isEulerSequence(seq)) return `The figure offers the twelve sequences, and ${JSON.stringify(seq)} is none of them.`;
  const specs = [params.a1, params.a2, params.a3];
  const deg = angles.map((a) => a / DEG);
  const fits = deg.map((d, i) => Math.abs(snapToStep(d, specs[i].min, specs[i].max, specs[i].step) - d) < 1e-6);
  if (fits.every(Boolean)) {
    const [a1, a2, a3] = deg.map((d, i) => snapToStep(d, specs[i].min, specs[i].max, specs[i].step));
    return { seq, a1, a2, a3, comp: 0 };
  }
  const shown = deg.map((d) => formatDegrees(d, 2)).join(', ');
  return `The figure’s angles are whole degrees, from −180° to 180° (the middle one from −90° to 90°), and this case’s are ${shown}: compare the matrices above instead.`;
}

export default defineLesson({
  id: 'gimbal-lock',
  params,
  clock: { param: 't', duration: 4 },
  figures: {
    gimbal: {
      title: 'A gimbal built from three Euler angles',
      description:
        'Three nested rings carry an object: the outer ring turns on a fixed base, the middle ring inside it, the inner ring inside that, each about its own axis, in the chosen rotation order. ' +
        'When the middle angle reaches plus or minus 90 degrees the outer and inner axes line up (gimbal lock) and only two degrees of freedom remain; ' +
        'then the compensation δ, which changes the first and third angles by plus or minus δ so that the outer and inner rings turn equally and oppositely about their shared line, moves the rings but not the object.',
      controls: ['seq', 'a1', 'a2', 'a3', 'comp'],
      scene: createGimbalScene,
      readouts: (p) => {
        const seq = sequenceOf(p);
        appliedAngles(sA, p);
        setAngles(sB, p);
        const dof = degreesOfFreedom(sA, seq);
        const pair = lockedAxisPair(sA, seq);
        eulerToQuat(sQ, sA, seq);
        eulerToQuat(sR, sB, seq);
        const moved = angleBetween(sQ, sR);
        const theta = toAxisAngle(sAxis, sQ);
        // Report the turn as at most 180° (q and −q are the same rotation).
        const flip = theta > Math.PI;
        const turn = flip ? 2 * Math.PI - theta : theta;
        if (flip) for (let i = 0; i < 3; i++) sAxis[i] = -sAxis[i];
        return [
          { label: 'degrees of freedom', value: String(dof), emphasis: dof === 2 },
          {
            label: 'angles the rings turn (sliders with δ)',
            value: `${formatAngle(sA[0])}, ${formatAngle(sA[1])}, ${formatAngle(sA[2])}`,
          },
          { label: 'rings, outer → inner', value: ringOrder(seq) },
          {
            label: 'axes that coincide',
            value: pair ? `${seq[pair[0]].toLowerCase()} (outer) and ${seq[pair[1]].toLowerCase()} (inner)` : 'none',
            emphasis: pair !== null,
          },
          {
            label: 'the same as one turn',
            value: turn < 1e-9 ? 'none (identity)' : `${formatAngle(turn)} about ${formatTuple(sAxis)}`,
          },
          { label: 'δ moved the object by', value: formatAngle(moved) },
        ];
      },
    },
    paths: {
      title: 'Interpolating Euler angles against slerp',
      description:
        'Two views of the same motion from a start to an end orientation. Left: the three Euler angles are interpolated each on its own; right: slerp interpolates the orientation along the shortest great arc. ' +
        'On a guide sphere, dots at equal steps of time trace the path of the object’s nose; the Euler path in general wanders and its dots are unevenly spaced, while on the slerp side the nose moves along an arc of a circle around the drawn slerp axis with evenly spaced dots (a great circle of the sphere only when the nose is at right angles to that axis).',
      controls: ['t', 'seq', 'pathSeq', 'from1', 'from2', 'from3', 'to1', 'to2', 'to3', 'fin'],
      scene: createPathsScene,
      plots: [
        plotOverTime<Params>({
          id: 'angular-speed',
          title: 'Angular speed against time',
          y: { label: 'speed', unit: '°/t' },
          series: [
            { label: 'Euler angles', color: css(EULER_COLOR) },
            { label: 'slerp', color: css(SLERP_COLOR), dash: true },
          ],
          data: (p) => {
            const s = angularSpeeds(p);
            return { x: tAxis, y: [s.euler, s.slerp] };
          },
          summary: (p, d) => {
            const e = Array.from(d.y[0]);
            const sl = Array.from(d.y[1]);
            const lo = Math.min(...e);
            const hi = Math.max(...e);
            const s0 = sl[0].toFixed(0);
            if (hi < 0.5 && sl[0] < 0.5) return 'Start and end are the same orientation: neither method turns the object.';
            if (e.every((x, i) => Math.abs(x - sl[i]) < 0.5)) return `Both turn at a constant ${s0} degrees per unit of time: here the Euler angles happen to turn about one fixed axis too.`;
            if (hi - lo >= 1) return `Interpolating the angles, the object turns between ${lo.toFixed(0)} and ${hi.toFixed(0)} degrees per unit of time; slerp turns at a constant ${s0}.`;
            // Steady but not slerp's speed: the longer way is either the long way round one axis or a wandering axis.
            const { iseq } = pathKeys(p);
            const way = eulerAxisIsFixed(sC, sD, iseq) ? 'about one fixed axis, but the long way round' : 'about an axis that wanders';
            return `Interpolating the angles, the object turns at a steady ${lo.toFixed(0)} degrees per unit of time, more than slerp’s constant ${s0}: it goes a longer way, ${way}.`;
          },
        }),
      ],
      readouts: (p) => {
        const { seq, iseq } = pathKeys(p);
        eulerToQuat(sQ, sA, seq);
        eulerToQuat(sR, sB, seq);
        const between = angleBetween(sQ, sR);
        const eulerTurn = totalTurn('euler', sC, sD, iseq, 240);
        eulerOrientationAt(sQ, sC, sD, iseq, p.t);
        slerpOrientationAt(sR, sA, sB, seq, p.t);
        const apart = angleBetween(sQ, sR);
        const fmt = (a: Float64Array) => `${formatAngle(a[0], 0)}, ${formatAngle(a[1], 0)}, ${formatAngle(a[2], 0)}`;
        return [
          { label: `interpolated angles (${iseq})`, value: `${fmt(sC)} → ${fmt(sD)}` },
          { label: 'start → end (one turn)', value: formatAngle(between) },
          { label: 'Euler path turns in all', value: formatAngle(eulerTurn), emphasis: eulerTurn > between + 0.5 * DEG },
          { label: 'slerp turns in all', value: formatAngle(totalTurn('slerp', sA, sB, seq, 240)) },
          { label: 'the two objects now differ by', value: formatAngle(apart) },
        ];
      },
    },
  },
  exercises: {
    'euler-to-matrix': { figure: 'gimbal', show: showEuler },
  },
});
