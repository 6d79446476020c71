/** Exercise blend-dual-quaternions (lesson lbs-vs-dqs): dual quaternion linear blending with antipodality. */
import fc from 'fast-check';
import * as dq from '../core/dualquat';
import { EPS64 } from '../core/tolerance';
import { between, niceVec, unitQuat, vec } from './arbitraries';
import { compareRigidMotion } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/**
 * src/core's `blend` over all the influences given, returning a new array of 8 numbers.
 * The influences are packed by a plain loop: `dqs.flat()` is several times slower in V8.
 */
export function reference(dqs: number[][], weights: number[]): number[] {
  const n = dqs.length;
  const packed = new Float64Array(8 * n);
  const joints = new Array<number>(n);
  for (let k = 0; k < n; k++) {
    packed.set(dqs[k], 8 * k);
    joints[k] = k;
  }
  return dq.blend(new Array<number>(8).fill(0), packed, joints, weights, n) as number[];
}

/** A unit dual quaternion: a rotation, a translation of up to 10, and either sign. */
const motion = fc
  .tuple(unitQuat(), niceVec(3, 10), fc.boolean())
  .map(([q, t, neg]) => (dq.fromRotationTranslation(new Array<number>(8).fill(0), q, t) as number[]).map((x) => (neg ? -x : x)));

/** Weights in [0, 1] (quarters first, so a failing case shrinks to them), not all (nearly) 0, some exactly 0, then scaled to sum 1. */
function weightsFor(n: number): fc.Arbitrary<number[]> {
  return fc
    .array(fc.oneof({ withCrossShrink: true }, fc.integer({ min: 0, max: 4 }).map((i) => i / 4), { arbitrary: between(0, 1), weight: 3 }), {
      minLength: n,
      maxLength: n,
    })
    .filter((w) => Math.max(...w) > 0.05)
    .map((w) => {
      const s = w.reduce((a, b) => a + b, 0);
      return w.map((x) => x / s);
    });
}

/** 1 to 4 influences; the arbitrary for each count is built once, not on every draw. */
const influencesOf = Array.from({ length: dq.MAX_INFLUENCES }, (_, i) => fc.tuple(fc.array(motion, { minLength: i + 1, maxLength: i + 1 }), weightsFor(i + 1)));
const influences = fc.integer({ min: 1, max: dq.MAX_INFLUENCES }).chain((n) => influencesOf[n - 1]);

/**
 * Three turns about z by 0°, 120° and 240°: each neighbour's dot product is ½, the outer two's −½.
 * With the largest weight on the middle one no sign flips; a pivot on the first flips the last.
 */
const s60 = Math.sqrt(3) / 2;
const pivotCase: unknown[] = [
  [
    [0, 0, 0, 1, 0, 0, 0, 0],
    [0, 0, s60, 0.5, 0, 0, 0, 0],
    [0, 0, s60, -0.5, 0, 0, 0, 0],
  ],
  [0.25, 0.5, 0.25],
];

/** Sets where signs matter: a motion with its own negative, the pivot case, and neighbours stored with opposite signs. */
const antipodal: fc.Arbitrary<unknown[]> = fc.oneof(
  fc.constant(pivotCase),
  motion.map((m) => [[m, m.map((x) => -x)], [0.5, 0.5]]),
  fc.tuple(motion, between(0.01, 0.99)).map(([m, w]) => [[m, m.map((x) => -x)], [w, 1 - w]]),
  fc
    .tuple(motion, vec(4, 0.2), vec(3, 1), weightsFor(3), fc.array(fc.boolean(), { minLength: 3, maxLength: 3 }))
    .map(([m, dr, dt, w, flip]) => {
      // Three nearby motions (a limb bending a little), each stored with either sign.
      const q = [m[0], m[1], m[2], m[3]];
      const t = dq.getTranslation([0, 0, 0], m);
      const near = [0, 1, 2].map((k) => {
        const r = q.map((x, i) => x + (k === 0 ? 0 : dr[i] * k));
        const l = Math.hypot(...r);
        const m2 = dq.fromRotationTranslation(new Array<number>(8).fill(0), r.map((x) => x / l), [0, 1, 2].map((i) => t[i] + k * dt[i])) as number[];
        return flip[k] ? m2.map((x) => -x) : m2;
      });
      return [near, w];
    }),
);

function agrees(fn: StudentFn, input: unknown[]) {
  const [dqs, weights] = input as [number[][], number[]];
  const expected = reference(dqs, weights);
  const actual = fn(dqs, weights);
  const bad = compareRigidMotion(actual, expected, EPS64, 20);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'gives the normalized weighted sum of 1 to 4 unit dual quaternions, as a rigid motion (rotation up to sign, and translation)',
    arbitrary: fc.oneof({ arbitrary: antipodal, weight: 1 }, { arbitrary: influences, weight: 2 }),
    check: agrees,
  },
  {
    name: 'chooses each sign against the influence of largest weight (q and −q blend to q)',
    arbitrary: antipodal,
    check: agrees,
  },
  {
    name: 'returns a unit dual quaternion: its real part has length 1',
    arbitrary: influences,
    check: agrees,
  },
  {
    name: 'gives one influence back as the motion it is',
    arbitrary: fc.tuple(motion, between(0.1, 1)).map(([m, w]) => [[m], [w]]),
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'blend-dual-quaternions',
  lesson: 'lbs-vs-dqs',
  signature: { name: 'blendDualQuaternions', params: ['dqs', 'weights'] },
  task: 'Return the weighted sum of the unit dual quaternions dqs, each sign chosen against the one of largest weight, normalized to a unit dual quaternion.',
  starter: `function blendDualQuaternions(dqs, weights) {
  // dqs[i] is [x, y, z, w, dx, dy, dz, dw]: the real part, then the dual part.
  const sum = [0, 0, 0, 0, 0, 0, 0, 0];
  for (let i = 0; i < dqs.length; i++) {
    for (let k = 0; k < 8; k++) sum[k] += weights[i] * dqs[i][k];
  }
  return sum;
}
`,
  properties,
  reference,
};
