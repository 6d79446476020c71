/**
 * Quaternions: the wiring of the figures (the schema is params.ts). The math is in src/core/quaternion.ts.
 */
import { angleBetween, fromAxisAngle, inverse, multiply, norm, rotatePoint, rotationTerms } from '../../src/core/quaternion';
import { DEG } from '../../src/core/angles';
import { defineLesson } from '../../src/ui/lesson';
import { snapToStep } from '../../src/ui/params';
import { formatNumber } from '../../src/ui/format';
import { css, palette } from '../../src/render/theme';
import {
  AXES,
  axisAngleQuat,
  axisFromAngles,
  COMPONENT_NAMES,
  Conversion,
  num,
  POINT,
  Products,
  negate,
  pureQuat,
  quat,
  sameComponents,
  sandwich,
  vec,
} from './model';
import { AXIS_LABELS, params, SPIN_SECONDS, type Params } from './params';
import './quaternions.css';
import { createComposeScene } from './scene-compose';
import { createConvertScene } from './scene-convert';
import { createProductScene } from './scene-product';
import { createRotateScene } from './scene-rotate';
import { createSpinScene } from './scene-spin';
import { spinErrorDegrees, spinErrorHistory, spinGrowth, spinStateAt } from './spin-model';


// Buffers of the readouts, allocated once: the page recomputes every readout on each tick while Play runs.
const products = new Products();
const conversion = new Conversion();
const buf = {
  inv: new Float64Array(4),
  check: new Float64Array(4),
  n: new Float64Array(3),
  q: new Float64Array(4),
  a: new Float64Array(3),
  b: new Float64Array(3),
  c: new Float64Array(3),
  r: new Float64Array(3),
  q1: new Float64Array(4),
  q2: new Float64Array(4),
  q12: new Float64Array(4),
  q21: new Float64Array(4),
  neg: new Float64Array(4),
  pure: new Float64Array(4),
  left: new Float64Array(4),
  both: new Float64Array(4),
};

/** A quaternion as the product figure builds one: length · (axis, angle), or null when it is not one. */
interface FigureQuat {
  axis: string;
  angle: number;
  length: number;
}

/**
 * q as the product figure's q1 (any length its slider offers) or q2 (unit):
 * an axis of the list and a whole number of degrees in [0°, 360°], exact up
 * to round-off, or null. A q with no vector part keeps the figure's axis.
 */
function asFigureQuat(q: readonly number[], withLength: boolean, axisNow: string): FigureQuat | null {
  if (!Array.isArray(q) || q.length !== 4 || !q.every(Number.isFinite)) return null;
  const L = Math.hypot(q[0], q[1], q[2], q[3]);
  const spec = params.q1Length;
  const length = withLength ? snapToStep(L, spec.min, spec.max, spec.step) : 1;
  if (Math.abs(length - L) > 1e-9) return null;
  const v = Math.hypot(q[0], q[1], q[2]);
  // θ/2 ∈ [0°, 180°]: the figure's vector part always points along its axis, never against it.
  const exact = (2 * Math.atan2(v, q[3])) / DEG;
  const angle = Math.round(exact);
  if (Math.abs(angle - exact) > 1e-6) return null;
  const axis = v < 1e-12 ? axisNow : Object.keys(AXIS_LABELS).find((k) => {
    const n = AXES[k];
    const len = Math.hypot(n[0], n[1], n[2]);
    return [0, 1, 2].every((i) => Math.abs(n[i] / len - q[i] / v) < 1e-9);
  });
  if (!axis) return null;
  const built = axisAngleQuat(buf.q, axis, angle);
  return [0, 1, 2, 3].every((i) => Math.abs(length * built[i] - q[i]) < 1e-9 * Math.max(1, L)) ? { axis, angle, length } : null;
}

/**
 * The product figure for a hamilton-product case (a, b): a·b is the figure's
 * q1·q2 with q1 = a, q2 = b (the left object), or its q2·q1 with q1 = b,
 * q2 = a (the right one) when only b has a length other than 1.
 */
function showProduct(input: readonly unknown[], p: Params): Partial<Params> | string {
  const [a, b] = input as [number[], number[]];
  for (const [first, second] of [[a, b], [b, a]]) {
    const q1 = asFigureQuat(first, true, p.q1Axis);
    const q2 = asFigureQuat(second, false, p.q2Axis);
    if (q1 && q2) return { q1Axis: q1.axis, q1Angle: q1.angle, q1Length: q1.length, q2Axis: q2.axis, q2Angle: q2.angle };
  }
  return 'The figure builds q1 and q2 from an axis in its list (x, y, z, (1, 1, 0), (0, 1, 1), (1, 1, 1)) and a whole number of degrees from 0° to 360°, q1 with a length from 0.5 to 2 in steps of 0.05 and q2 of length 1, and this case’s a and b are not both of that kind.';
}

export default defineLesson({
  id: 'quaternions',
  params,
  clock: { param: 'progress', duration: 5 },
  figures: {
    product: {
      title: 'Two quaternions and their products q1·q2 and q2·q1',
      description:
        'Two copies of an object with a nose, a fin and a wing. The left one is rotated by the product q1·q2, the right one by q2·q1, each with the axis of its rotation drawn. Below, bars show the four components s, x, y, z of q1, q2, q1·q2 and q2·q1.',
      controls: ['q1Axis', 'q1Angle', 'q1Length', 'q2Axis', 'q2Angle'],
      scene: createProductScene,
      readouts: (p: Params) => {
        const pr = products.update(p);
        const inv = inverse(buf.inv, pr.q1);
        const check = multiply(buf.check, pr.q1, inv);
        const commute = sameComponents(pr.q12, pr.q21);
        const sameRotation = commute || sameComponents(pr.q12, negate(buf.neg, pr.q21));
        return [
          { label: 'q1 (s; x, y, z)', value: quat(pr.q1) },
          { label: 'q2 (s; x, y, z)', value: quat(pr.q2) },
          { label: 'q1·q2', value: quat(pr.q12) },
          { label: 'q2·q1', value: quat(pr.q21) },
          { label: 'q1·q2 = q2·q1?', value: commute ? 'yes, they commute' : 'no: they differ' },
          { label: 'the same rotation?', value: sameRotation ? (commute ? 'yes' : 'yes: q1·q2 = −q2·q1') : 'no' },
          { label: '|q1| |q2| = |q1·q2|', value: `${num(norm(pr.q1))} × ${num(norm(pr.q2))} = ${num(norm(pr.q12))}` },
          { label: 'q1⁻¹ = q̄1 / |q1|²', value: quat(inv) },
          { label: 'q1 · q1⁻¹', value: quat(check) },
        ];
      },
    },
    rotate: {
      title: 'Rotating a point: p′ = q p q̄ as three vectors',
      description:
        'A point p, a rotation axis n through the origin and the rotated point p′. Three arrows placed tip to tail from the origin, the terms (s² − v·v) p, 2 v (v·p) and 2 s (v × p), add up to p′. A circle shows the path of p about the axis and an arc the part this rotation sweeps.',
      controls: ['angle', 'axisAz', 'axisEl'],
      scene: createRotateScene,
      readouts: (p: Params) => {
        const n = axisFromAngles(buf.n, p.axisAz, p.axisEl);
        const q = fromAxisAngle(buf.q, n, p.angle * DEG);
        const { a, b, c } = buf;
        rotationTerms(a, b, c, q, POINT);
        const r = rotatePoint(buf.r, q, POINT);
        return [
          { label: 'q = (cos θ/2; sin θ/2 n)', value: quat(q) },
          { label: 'axis n (unit by construction)', value: vec(n) },
          { label: 'A = (s² − v·v) p', value: vec(a) },
          { label: 'B = 2 v (v·p)', value: vec(b) },
          { label: 'C = 2 s (v × p)', value: vec(c) },
          { label: 'p′ = A + B + C', value: vec(r) },
          { label: '|p| = |p′|', value: `${num(Math.hypot(POINT[0], POINT[1], POINT[2]))} = ${num(Math.hypot(r[0], r[1], r[2]))}` },
          // The half angle: one side leaves the pure quaternions, the sandwich comes back to them.
          { label: 'one side only: q p', value: quat(multiply(buf.left, q, pureQuat(buf.pure, POINT))) },
          { label: 'both sides: q p q̄', value: quat(sandwich(buf.both, q, POINT)) },
        ];
      },
    },
    compose: {
      title: 'Composition: q1 then q2 is q2·q1',
      description:
        'Two copies of an object start from the same pose. The left one turns by q1 about its world axis and then by q2 about its world axis, ending at q2·q1; the right one does q2 first, then q1, ending at q1·q2. Faint ghosts show the start and the pose after the first step, and the path of the nose is traced.',
      controls: ['q1Axis', 'q1Angle', 'q2Axis', 'q2Angle', 'progress'],
      scene: createComposeScene,
      readouts: (p: Params) => {
        const q1 = axisAngleQuat(buf.q1, p.q1Axis, p.q1Angle);
        const q2 = axisAngleQuat(buf.q2, p.q2Axis, p.q2Angle);
        const q21 = multiply(buf.q21, q2, q1);
        const q12 = multiply(buf.q12, q1, q2);
        return [
          { label: 'left ends at q2·q1', value: quat(q21) },
          { label: 'right ends at q1·q2', value: quat(q12) },
          { label: 'the two end poses differ by', value: `${num(angleBetween(q21, q12) / DEG, 1)}°` },
        ];
      },
    },
    convert: {
      title: 'Matrix to quaternion: the slides’ method against Shepperd’s',
      description:
        'A rotation q is turned into its matrix and back into a quaternion twice. Left, Shepperd’s method, which takes the square root of the largest of four candidates and divides by four times that component; right, the slides’ method, which divides by s, or by x when s is near zero. Each view shows the input as a ghost and the result as a solid object; a result that is not finite cannot be drawn and the ghost turns red. Below, the matrix and the four candidates.',
      controls: ['convAxis', 'convAngle'],
      scene: createConvertScene,
      readouts: (p: Params) => {
        const c = conversion.update(p);
        const k = c.pick;
        const slidesBad = c.status !== 'ok';
        const verdict = slidesBad ? c.slidesProblem() : c.fallback ? 'correct (fallback, x ≠ 0)' : 'correct';
        return [
          { label: 'input q (s; x, y, z)', value: quat(c.q) },
          { label: 'Shepperd', value: quat(c.robust) },
          { label: 'Shepperd’s method', value: c.robustOk ? 'correct' : 'wrong', emphasis: !c.robustOk },
          // Shepperd's divisor is 4 × the component, 4 · ½√candidate = 2√candidate, not the candidate itself.
          {
            label: 'Shepperd’s largest candidate',
            value: `4${COMPONENT_NAMES[k]}² = ${num(c.candidates[k])}, so it divides by 4${COMPONENT_NAMES[k]} = ${num(2 * Math.sqrt(c.candidates[k]))}`,
          },
          { label: 'slides', value: quat(c.slides), emphasis: slidesBad },
          { label: 'slides’ method', value: verdict, emphasis: slidesBad },
        ];
      },
    },
    spin: {
      title: 'Integrating a spin, one time step at a time',
      description:
        'Three copies of an object spin about the same tilted axis. Left (top on a narrow screen), the true orientation, the exact rotation by the rate times the time. Middle, an integrator that adds half of omega times q times dt to q each step and never normalises: the quaternion grows and the object, rotated by the sandwich, grows with it (drawn at most 1.8 times its size; a label gives the true factor). Right (bottom), the same steps normalised after each one: the size stays, but each step turns a little less than it should, so it lags the truth. With gyroscope noise, both integrators see the true rate plus seeded random noise and drift away from the truth. A plot shows the angle between the integrated and the true orientation against time.',
      controls: ['spinTime', 'spinRate', 'spinSteps', 'spinNoise', 'spinSeed'],
      clock: { param: 'spinTime', duration: SPIN_SECONDS },
      scene: createSpinScene,
      inactive: (p) => (p.spinNoise > 0 ? {} : { spinSeed: 'no gyroscope noise: the seed draws nothing' }),
      readouts: (p: Params) => {
        const s = spinStateAt(p);
        const n = Math.round(p.spinTime * Number(p.spinSteps));
        return [
          { label: 'step n = round(t / dt)', value: String(n) },
          // Between two steps the picture holds: say which time it shows.
          { label: 'time t, and the time n · dt of the step shown', value: `${formatNumber(p.spinTime, 2)} s → ${formatNumber(n / Number(p.spinSteps), 2)} s` },
          { label: 'size |q|² (never normalised)', value: formatNumber(spinGrowth(s), 3), emphasis: spinGrowth(s) > 1.5 },
          { label: 'angle from the truth', value: `${formatNumber(spinErrorDegrees(s), 2)}°` },
        ];
      },
      plots: [
        {
          id: 'spin-error',
          title: 'Angle between the integrated and the true orientation',
          x: { label: 'time', unit: 's' },
          y: { label: 'error', unit: '°' },
          series: [{ label: 'integrated (both)', color: css(palette.vermillion) }],
          data: (p) => spinErrorHistory(p, SPIN_SECONDS),
          cursor: (p) => p.spinTime,
          summary: (_, d) => {
            const last = d.y[0][d.y[0].length - 1];
            return `After ${SPIN_SECONDS} s the integrated orientation is ${formatNumber(last, 1)}° from the truth.`;
          },
        },
      ],
    },
  },
  exercises: {
    'hamilton-product': { figure: 'product', show: showProduct },
  },
});
