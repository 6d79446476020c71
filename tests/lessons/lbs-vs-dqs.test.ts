/**
 * The lbs-vs-dqs lesson: its limb (weights, bones, measurements) against the
 * core, the numbers its prose states, and each keyed answer recomputed from
 * lesson.md, so a changed formula or sentence fails here.
 */
import { describe, expect, it } from 'vitest';
import { expectWithin, lessonQuestions } from '../helpers/lesson-md';
import { DEG } from '../../src/core/angles';
import { blend, fromRotationTranslation, getTranslation, multiply, transformPoint } from '../../src/core/dualquat';
import { fromAxisAngle } from '../../src/core/quaternion';
import { createRandom } from '../../src/core/random';
import { dualQuatsFromMatrices, lbsRadiusRatio, skinLBS } from '../../src/core/skinning';
import {
  BONES,
  boneMatrices,
  buildLimb,
  childWeight,
  dqsJointTurn,
  HALF_LENGTH,
  JOINT_RING,
  jointRadiusRatio,
  measure,
  meshVolume,
  radiusCurves,
  RADIUS,
  ringX,
  RINGS,
  SEGMENTS,
  skinLimb,
  tubeDeviation,
  volumeCurves,
  writeWeights,
} from '../../lessons/lbs-vs-dqs/model';

const { md, numeric, keyed } = lessonQuestions('lbs-vs-dqs');
const fmt3 = (x: number) => x.toFixed(3);

describe('lbs-vs-dqs: the limb', () => {
  const limb = buildLimb(1.6);

  it('has a ring exactly on the joint, convex Float32 weights by decreasing size, ½ and ½ on the joint ring', () => {
    expect(ringX(JOINT_RING)).toBe(0);
    expect(limb.vertexCount).toBe(RINGS * SEGMENTS + 2);
    for (let i = 0; i < limb.vertexCount; i++) {
      const w = limb.weights.subarray(4 * i, 4 * i + 4);
      expect(w[0] + w[1] + w[2] + w[3]).toBeCloseTo(1, 6);
      expect(w[0]).toBeGreaterThanOrEqual(w[1]);
      expect(w[2]).toBe(0);
      expect(w[3]).toBe(0);
    }
    for (let s = 0; s < SEGMENTS; s++) {
      const i = JOINT_RING * SEGMENTS + s;
      expect([limb.joints[4 * i], limb.joints[4 * i + 1]]).toEqual([0, 1]);
      expect([limb.weights[4 * i], limb.weights[4 * i + 1]]).toEqual([0.5, 0.5]);
    }
  });

  it('childWeight: a smoothstep over the zone, a step at width 0, 0 and 1 outside', () => {
    expect(childWeight(0, 1.6)).toBe(0.5);
    expect(childWeight(-0.8, 1.6)).toBe(0);
    expect(childWeight(0.8, 1.6)).toBe(1);
    expect(childWeight(0.4, 1.6)).toBeCloseTo(0.84375, 12);
    expect([childWeight(-1e-9, 0), childWeight(0, 0), childWeight(1e-9, 0)]).toEqual([0, 0.5, 1]);
  });

  it('writeWeights in place equals building afresh', () => {
    const a = buildLimb(0.3);
    writeWeights(a, 2.5);
    const b = buildLimb(2.5);
    expect(a.weights).toEqual(b.weights);
    expect(a.joints).toEqual(b.joints);
  });

  it('boneMatrices: bone 0 the identity, bone 1 = R_z(bend) R_x(twist) (checked on the axes)', () => {
    const m = boneMatrices(new Float64Array(32), 30, 50);
    expect(Array.from(m.subarray(0, 16))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    const dq = dualQuatsFromMatrices(new Float64Array(16), m);
    const qt = fromAxisAngle(new Float64Array(4), [1, 0, 0], 30 * DEG);
    const qb = fromAxisAngle(new Float64Array(4), [0, 0, 1], 50 * DEG);
    const expected = multiply(new Float64Array(8), fromRotationTranslation(new Float64Array(8), qb, [0, 0, 0]), fromRotationTranslation(new Float64Array(8), qt, [0, 0, 0]));
    const sign = Math.sign(expected[3]);
    for (let i = 0; i < 8; i++) expect(dq[8 + i]).toBeCloseTo(sign * expected[i], 12);
  });

  it('the rest volume is that of the 40-sided prism; the rest shape has radius ratio 1 and no bulge', () => {
    const prism = 0.5 * SEGMENTS * Math.sin((2 * Math.PI) / SEGMENTS) * RADIUS * RADIUS * 2 * HALF_LENGTH;
    expect(meshVolume(limb.positions, limb.index)).toBeCloseTo(prism, 5);
    expect(jointRadiusRatio(limb.positions)).toBeCloseTo(1, 6);
    const t = tubeDeviation(limb.positions, 0);
    expect(Math.abs(t.bulge)).toBeLessThan(1e-6);
    expect(Math.abs(t.dent)).toBeLessThan(1e-6);
  });

  it('the candy-wrapper formula against skinLBS on the cylinder, on the joint ring and on rings off it (seeded twists)', () => {
    const out = new Float64Array(limb.positions.length);
    const r = createRandom(10);
    for (let n = 0; n < 20; n++) {
      const twist = r.range(0, 360);
      skinLimb(out, limb, 'lbs', twist, 0);
      expect(jointRadiusRatio(out)).toBeCloseTo(lbsRadiusRatio(0.5, twist * DEG), 5);
      // A ring off the joint: its weight from childWeight, its radius ratio by the same formula.
      const ring = JOINT_RING + 3;
      const w = Math.fround(childWeight(ringX(ring), 1.6));
      let sum = 0;
      for (let s = 0; s < SEGMENTS; s++) {
        const p = 3 * (ring * SEGMENTS + s);
        sum += Math.hypot(out[p + 1], out[p + 2]);
      }
      expect(sum / SEGMENTS / RADIUS).toBeCloseTo(lbsRadiusRatio(w, twist * DEG), 5);
      skinLimb(out, limb, 'dqs', twist, 0);
      expect(jointRadiusRatio(out)).toBeCloseTo(1, 5);
    }
  });

  it('DQS turns the joint ring by half the twist up to 180°, by half of twist − 360° past it', () => {
    expect(dqsJointTurn(90)).toBeCloseTo(45, 9);
    expect(dqsJointTurn(179)).toBeCloseTo(89.5, 9);
    expect(dqsJointTurn(181)).toBeCloseTo(-89.5, 9);
    expect(dqsJointTurn(270)).toBeCloseTo(-45, 9);
    // The same turn on the skinned mesh: the first ring vertex (0, r, 0) ends at angle turn about x.
    const out = skinLimb(new Float64Array(limb.positions.length), limb, 'dqs', 181, 0);
    const p = 3 * JOINT_RING * SEGMENTS;
    expect(Math.atan2(out[p + 2], out[p + 1]) / DEG).toBeCloseTo(-89.5, 4);
  });

  it('plots: the LBS curve measured on the mesh follows the formula (no bend); DQS stays at 1; volumes', () => {
    const { x, y } = radiusCurves(1.6, 0);
    for (let i = 0; i < x.length; i++) {
      expect(y[0][i]).toBeCloseTo(lbsRadiusRatio(0.5, x[i] * DEG), 4);
      expect(y[1][i]).toBeCloseTo(y[0][i], 3);
      expect(y[2][i]).toBe(1);
    }
    const v = volumeCurves(1.6);
    expect(v.y[0][0]).toBe(1);
    for (let i = 1; i < v.x.length; i++) expect(v.y[0][i]).toBeLessThan(v.y[0][i - 1] + 1e-9);
  });
});

describe('lbs-vs-dqs: the numbers in the prose', () => {
  it('0.707 at a quarter turn, 0.087 at 170°, 0 at 180° (w = ½)', () => {
    expect(md).toContain('0.707 at a quarter turn, 0.087 at 170°, and **0 at a half turn**');
    expect(fmt3(lbsRadiusRatio(0.5, 90 * DEG))).toBe('0.707');
    expect(fmt3(lbsRadiusRatio(0.5, 170 * DEG))).toBe('0.087');
    expect(lbsRadiusRatio(0.5, Math.PI)).toBe(0);
  });

  it('the elbow at 100°: volumes 0.939 and 0.999, radii 0.831 and 1, bulges 0.170 and 0.022', () => {
    const m = measure(1.6, 0, 100);
    expect(md).toContain('At the default 100° bend LBS keeps 0.939 of the volume and DQS\n0.999; LBS\'s ring shrinks to 0.831 of its radius, DQS\'s keeps 1');
    expect(fmt3(m.lbs.volume)).toBe('0.939');
    expect(fmt3(m.dqs.volume)).toBe('0.999');
    expect(fmt3(m.lbs.radius)).toBe('0.831');
    expect(fmt3(m.dqs.radius)).toBe('1.000');
    expect(md).toContain('0.170 of a radius beyond the tube, where LBS strays only 0.022');
    expect(fmt3(m.dqs.bulge)).toBe('0.170');
    expect(fmt3(m.lbs.bulge)).toBe('0.022');
  });

  it('a 90° bend: the in-plane offset of the joint ring comes out cos 45° long, the one along the axis keeps its length', () => {
    const limb = buildLimb(1.6);
    const out = skinLimb(new Float64Array(limb.positions.length), limb, 'lbs', 0, 90);
    const p = 3 * JOINT_RING * SEGMENTS; // (0, r, 0): in the plane of the bend
    const q = p + 3 * (SEGMENTS / 4); // (0, 0, r): along the bend's axis
    expect(Math.hypot(out[p], out[p + 1], out[p + 2]) / RADIUS).toBeCloseTo(Math.SQRT1_2, 6);
    expect(Math.hypot(out[q], out[q + 1], out[q + 2]) / RADIUS).toBeCloseTo(1, 6);
  });

  it('the 8-number norm shrinks a translated point by 1/(1 + |t|²/4): halfway for |t| = 2', () => {
    expect(md).toContain('$1 / (1 + \\lvert\\mathbf t\\rvert^2/4)$: a limb translated by 2\nunits lands halfway');
    for (const t of [0.5, 1, 2, 3]) {
      expect(wrongNormTranslation(t)).toBeCloseTo(t / (1 + (t * t) / 4), 12);
    }
  });
});

/** x where the origin lands under a pure translation (t, 0, 0) divided by its 8-number length, read with the unit formula 2 q_ε q₀*. */
function wrongNormTranslation(t: number): number {
  const dq = fromRotationTranslation(new Float64Array(8), [0, 0, 0, 1], [t, 0, 0]);
  const len = Math.hypot(...dq);
  for (let i = 0; i < 8; i++) dq[i] /= len;
  // 2 q_ε q₀* without dividing by |q₀|² (what the buggy shader does): getTranslation divides, so undo it.
  const n2 = dq[0] ** 2 + dq[1] ** 2 + dq[2] ** 2 + dq[3] ** 2;
  return getTranslation(new Float64Array(3), dq)[0] * n2;
}

describe('lbs-vs-dqs: the questions', () => {
  it('half the radius at w = ½: θ = 120°', () => {
    const q = numeric('A vertex on a joint ring has $w = \\tfrac12$.');
    expectWithin(2 * Math.acos(0.5) / DEG, q);
    expect(lbsRadiusRatio(0.5, q.answer * DEG)).toBeCloseTo(0.5, 12);
  });

  it('w = ¼ under a half turn keeps 0.5 of the radius (formula and skinLBS)', () => {
    const q = numeric('A vertex a little away from the joint has weight $w = \\tfrac14$');
    expectWithin(lbsRadiusRatio(0.25, Math.PI), q);
    // One vertex (0, 1, 0) with weights ¾ (bone 0) and ¼ (bone 1, turned 180° about x).
    const out = skinLBS(new Float64Array(3), Float32Array.of(0, 1, 0), Uint16Array.of(0, 1, 0, 0), Float32Array.of(0.75, 0.25, 0, 0), boneMatrices(new Float64Array(16 * BONES), 180, 0));
    expectWithin(Math.hypot(out[0], out[1], out[2]), q);
  });

  it('the dual part of (1 + 2ε)(3 + ε) is 7', () => {
    const q = numeric('What is the dual part of the product');
    const [a0, ae, b0, be] = [1, 2, 3, 1];
    expectWithin(a0 * be + ae * b0, q);
  });

  it('translate then rotate is q + ε ½ q t (dualquat.multiply, a point checked)', () => {
    expect(keyed('Which dual quaternion is the motion "translate by')).toEqual(['$q + \\varepsilon\\,\\tfrac12\\, q\\,\\mathbf t$']);
    const q = fromAxisAngle(new Float64Array(4), [0, 1, 0], 70 * DEG);
    const t = [0.3, -1, 2];
    const rot = fromRotationTranslation(new Float64Array(8), q, [0, 0, 0]);
    const tr = fromRotationTranslation(new Float64Array(8), [0, 0, 0, 1], t);
    const qt = multiply(new Float64Array(8), rot, tr); // q t̂: t̂ acts first
    const p = [1, 2, 3];
    const expected = transformPoint(new Float64Array(3), rot, [p[0] + t[0], p[1] + t[1], p[2] + t[2]]);
    const got = transformPoint(new Float64Array(3), qt, p);
    for (let i = 0; i < 3; i++) expect(got[i]).toBeCloseTo(expected[i], 12);
    // Its dual part is ½ q t, not ½ t q.
    const half = multiply(new Float64Array(8), [q[0], q[1], q[2], q[3], 0, 0, 0, 0], [0.5 * t[0], 0.5 * t[1], 0.5 * t[2], 0, 0, 0, 0, 0]);
    for (let i = 0; i < 4; i++) expect(qt[4 + i]).toBeCloseTo(half[i], 12);
  });

  it('the 8-number norm slip lands the vertex at x = 0.8', () => {
    expectWithin(wrongNormTranslation(4), numeric('A vertex at the origin has all its weight on one bone'));
  });

  it('antipodality: with weights 0.6 / 0.4 and a dot product −0.3, B is negated (blend gives the same as negating B by hand)', () => {
    expect(keyed('A vertex has weight 0.6 on bone A')).toEqual(['Negates $\\hat q_B$, then sums']);
    // Real parts with dot −0.3: A the identity, B with w = −0.3.
    const s = Math.sqrt(1 - 0.09);
    const a = fromRotationTranslation(new Float64Array(8), [0, 0, 0, 1], [1, 0, 0]);
    const b = fromRotationTranslation(new Float64Array(8), [s, 0, 0, -0.3], [0, 1, 0]);
    expect(a[3] * b[3] + a[0] * b[0]).toBeCloseTo(-0.3, 12);
    const dqs = Float64Array.from([...a, ...b]);
    const flippedB = Float64Array.from([...a, ...b.map((v) => -v)]);
    const out = blend(new Float64Array(8), dqs, [0, 1], [0.6, 0.4], 2);
    // Summing with B negated by hand, then the dual-number norm: the same.
    const byHand = blend(new Float64Array(8), flippedB, [0, 1], [0.6, 0.4], 2);
    for (let i = 0; i < 8; i++) expect(out[i]).toBeCloseTo(byHand[i], 12);
    // The plain sum (or both negated: the same up to sign) turns further: the long way round.
    const rawSum = Array.from({ length: 4 }, (_, i) => 0.6 * a[i] + 0.4 * b[i]);
    const angle = (w: number) => 2 * Math.acos(Math.min(1, Math.abs(w)));
    expect(angle(rawSum[3] / Math.hypot(...rawSum)) / DEG).toBeCloseTo(77.0, 0);
    expect(angle(out[3]) / DEG).toBeCloseTo(55.8, 0);
  });
});
