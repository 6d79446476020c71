/**
 * The slerp lesson's questions and numbers against the core: each keyed
 * answer is read from lesson.md and recomputed here, so a changed formula or
 * a changed sentence fails the test.
 */
import { describe, expect, it } from 'vitest';
import { expectWithin, lessonQuestions } from '../helpers/lesson-md';
import { DEG } from '../../src/core/angles';
import { fromAxisAngle, identity } from '../../src/core/quaternion';
import { angleTurned, angularSpeed, interpolate, slerp, SLERP_NLERP_THRESHOLD } from '../../src/core/slerp';
import { endpoints } from '../../lessons/slerp/model';

const { md, numeric, keyed } = lessonQuestions('slerp');

const Z = [0, 0, 1];
const Y = [0, 1, 0];
const rot = (axis: number[], deg: number) => fromAxisAngle(new Float64Array(4), axis, deg * DEG);
const id = identity(new Float64Array(4));
const norm4 = (q: ArrayLike<number>) => Math.hypot(q[0], q[1], q[2], q[3]);
const within = expectWithin;

/** nlerp's middle-to-end speed ratio for a rotation of `deg` degrees between the keys. */
function nlerpRatio(deg: number): number {
  const q1 = rot(Z, deg);
  return angularSpeed('nlerp', id, q1, 0.5) / angularSpeed('nlerp', id, q1, 0);
}

describe('slerp lesson: the chord picture of nlerp’s pace', () => {
  it('the chord meets the arc at ω/2 (42.5° at the default 170°), and the middle is 1/cos²(ω/2) = 1.84 times faster', () => {
    expect(md).toContain('(42.5° for the figure\'s default, $\\omega = 85°$)');
    // The angle between the chord q1 − q0 and the arc's tangent at q0, in the plane of the figure.
    const w = 85 * DEG;
    const chord = [Math.cos(w) - 1, Math.sin(w)];
    expect(Math.acos(chord[1] / Math.hypot(chord[0], chord[1])) / DEG).toBeCloseTo(42.5, 9);
    // Arc speed at the ends = chord speed × cos(ω/2), in the middle = chord speed / cos(ω/2).
    const chordSpeed = 2 * Math.sin(w / 2); // |q1 − q0|, in 4D radians per unit t
    const q1 = rot(Z, 170);
    expect(angularSpeed('nlerp', id, q1, 0) / 2).toBeCloseTo(chordSpeed * Math.cos(w / 2), 12);
    expect(angularSpeed('nlerp', id, q1, 0.5) / 2).toBeCloseTo(chordSpeed / Math.cos(w / 2), 12);
    expect(md).toContain('1.84 at the default');
    expect(nlerpRatio(170)).toBeCloseTo(1.84, 2);
  });

  it('keys 120° apart: nlerp is 4/3 times faster in the middle; the plot reads 99.2 and 132.3 °/unit t', () => {
    const q = numeric('Two keys are $120°$ apart');
    within(nlerpRatio(120), q);
    expect(nlerpRatio(120)).toBeCloseTo(4 / 3, 12);
    const q1 = rot(Z, 120);
    expect(md).toContain('$2\\sin 60° = 99.2°$ and $4\\tan 30° = 132.3°$');
    expect(angularSpeed('nlerp', id, q1, 0) / DEG).toBeCloseTo(99.2, 1);
    expect(angularSpeed('nlerp', id, q1, 0.5) / DEG).toBeCloseTo(132.3, 1);
  });

  it('keys 20° apart: nlerp is 0.51 % slower than slerp at the ends, and within 0.6 % everywhere', () => {
    const q = numeric('Keys $20°$ apart ($\\omega = 10°$ in 4D).');
    const q1 = rot(Z, 20);
    const slerpSpeed = angularSpeed('slerp', id, q1, 0.5);
    within(100 * (1 - angularSpeed('nlerp', id, q1, 0) / slerpSpeed), q);
    expect(Math.sin(10 * DEG) / (10 * DEG)).toBeCloseTo(0.99493, 5);
    for (const t of [0, 0.1, 0.25, 0.5, 0.75, 1]) {
      expect(Math.abs(angularSpeed('nlerp', id, q1, t) / slerpSpeed - 1)).toBeLessThan(0.006);
      expect(angularSpeed('nlerp', id, q1, t)).toBeLessThanOrEqual(angularSpeed('nlerp', id, q1, 0.5) + 1e-15);
    }
  });

  it('near the threshold the textbook formula is still correct to round-off (the fallback is a margin against 0/0)', () => {
    const w = Math.acos(1 - SLERP_NLERP_THRESHOLD);
    let worst = 0;
    for (let k = 0; k < 50; k++) {
      const q0 = fromAxisAngle(new Float64Array(4), [Math.sin(k), Math.cos(2 * k), 1], 0.3 * k);
      const r = fromAxisAngle(new Float64Array(4), [1, Math.sin(3 * k), Math.cos(k)], 2 * w);
      const q1 = new Float64Array(4);
      q1[0] = r[3] * q0[0] + q0[3] * r[0] + r[1] * q0[2] - r[2] * q0[1];
      q1[1] = r[3] * q0[1] + q0[3] * r[1] + r[2] * q0[0] - r[0] * q0[2];
      q1[2] = r[3] * q0[2] + q0[3] * r[2] + r[0] * q0[1] - r[1] * q0[0];
      q1[3] = r[3] * q0[3] - r[0] * q0[0] - r[1] * q0[1] - r[2] * q0[2];
      const d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
      const om = Math.acos(d);
      for (const t of [0.1, 0.5, 0.9]) {
        const a = Math.sin((1 - t) * om) / Math.sin(om), b = Math.sin(t * om) / Math.sin(om);
        // Reference: the rotation r raised to t, applied to q0 (no division by a small number).
        const rt = fromAxisAngle(new Float64Array(4), [1, Math.sin(3 * k), Math.cos(k)], 2 * w * t);
        const ref = [
          rt[3] * q0[0] + q0[3] * rt[0] + rt[1] * q0[2] - rt[2] * q0[1],
          rt[3] * q0[1] + q0[3] * rt[1] + rt[2] * q0[0] - rt[0] * q0[2],
          rt[3] * q0[2] + q0[3] * rt[2] + rt[0] * q0[1] - rt[1] * q0[0],
          rt[3] * q0[3] - rt[0] * q0[0] - rt[1] * q0[1] - rt[2] * q0[2],
        ];
        for (let i = 0; i < 4; i++) worst = Math.max(worst, Math.abs(a * q0[i] + b * q1[i] - ref[i]));
      }
    }
    expect(worst).toBeLessThan(1e-13);
  });
});

describe('slerp lesson: the keyed answers', () => {
  it('|lerp| at t = ½ between the identity and a half turn is 0.707', () => {
    const q = numeric('$q_0$ is the identity and $q_1$ is a half turn (180°)');
    within(norm4(interpolate(new Float64Array(4), 'lerp', id, rot(Z, 180), 0.5)), q);
  });

  it('q0·q1 = ½ means a turn of 120°, and the cover figure at 120° shows q0·q1 = 0.5000', () => {
    const q = numeric('Two keyframes are stored as unit quaternions with $q_0 \\cdot q_1 = \\tfrac12$');
    within((2 * Math.acos(0.5)) / DEG, q);
    const q0 = new Float64Array(4), q1 = new Float64Array(4);
    endpoints(q0, q1, { angle: 120, axisAz: 35, axisEl: 50, start: 'identity' });
    const d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
    expect(d.toFixed(4)).toBe('0.5000');
  });

  it('nlerp at t = ¼ of a half turn has turned 36.9°', () => {
    const q = numeric('$q_0$ and $q_1$ are a half turn (180°) apart');
    within(angleTurned('nlerp', id, rot(Z, 180), 0.25) / DEG, q);
    expect(angleTurned('slerp', id, rot(Z, 180), 0.25) / DEG).toBeCloseTo(45, 9);
  });

  it('300° about y with the shortest-path check: slerp turns 60° the other way', () => {
    expect(keyed('$q_0$ is the identity and $q_1$ turns 300°')).toEqual(['Turns 60° the other way about $y$']);
    const q1 = rot(Y, 300);
    expect(angleTurned('slerp', id, q1, 1) / DEG).toBeCloseTo(60, 9);
    // Half-way it is 30° in the negative sense about y.
    const mid = slerp(new Float64Array(4), id, q1, 0.5);
    const expected = rot(Y, -30);
    for (let i = 0; i < 4; i++) expect(mid[i]).toBeCloseTo(expected[i], 12);
  });

  it('the textbook formula at q1 = q0 gives NaN; the fallback gives q0', () => {
    expect(keyed('A pose is held: $q_1 = q_0$.')).toEqual(['NaN, because both weights are $0/0$']);
    const omega = Math.acos(1);
    expect(Math.sin(0.5 * omega) / Math.sin(omega)).toBeNaN();
    expect([...slerp(new Float64Array(4), id, id, 0.5)]).toEqual([...id]);
  });

  it('the threshold: ω < 1.41e-3 rad (0.081°), rotations under 0.16°, nlerp within 5e-11 rad of slerp', () => {
    const w = Math.acos(1 - SLERP_NLERP_THRESHOLD);
    expect(w).toBeCloseTo(1.41e-3, 5);
    expect(w / DEG).toBeCloseTo(0.081, 3);
    expect((2 * w) / DEG).toBeCloseTo(0.16, 2);
    // The largest gap between nlerp's and slerp's 4D angle on that arc (exact formula for φ(t)).
    let gap = 0;
    for (let k = 0; k <= 100; k++) {
      const t = k / 100;
      gap = Math.max(gap, Math.abs(Math.atan2(t * Math.sin(w), 1 - t + t * Math.cos(w)) - t * w));
    }
    expect(gap).toBeLessThan(5e-11);
    expect(gap).toBeGreaterThan(1e-11);
  });

  it('the digits: 1 − d is exact (Sterbenz), the round-off in d is a few 1e-16, and ω keeps about ten digits at 1 − d = 1e-6', () => {
    // d in double-double (TwoProduct by Dekker's split, TwoSum) as the oracle for the rounded dot product.
    const split = (a: number) => { const c = 134217729 * a; const hi = c - (c - a); return [hi, a - hi]; };
    const twoProd = (a: number, b: number) => {
      const p = a * b; const [ah, al] = split(a); const [bh, bl] = split(b);
      return [p, ((ah * bh - p) + ah * bl + al * bh) + al * bl];
    };
    const exactDot = (a: ArrayLike<number>, b: ArrayLike<number>) => {
      let hi = 0, lo = 0;
      for (let i = 0; i < 4; i++) {
        const [p, e] = twoProd(a[i], b[i]);
        const t = hi + p; lo += (hi - (t - (t - hi))) + (p - (t - hi)) + e; hi = t;
      }
      return [hi, lo];
    };
    let worstD = 0, worstOmega = 0;
    for (let k = 0; k < 200; k++) {
      const axis = [Math.sin(k), Math.cos(3 * k), Math.sin(5 * k + 1)];
      const q0 = fromAxisAngle(new Float64Array(4), axis, 0.37 * k);
      // t1 = r q0: q0 turned by 2·arccos(1 − 1e-6) about another axis, so 1 − d ≈ 1e-6.
      const r = fromAxisAngle(new Float64Array(4), [Math.cos(k), 1, Math.sin(2 * k)], 2 * Math.acos(1 - 1e-6));
      const t1 = new Float64Array(4);
      t1[0] = r[3] * q0[0] + q0[3] * r[0] + r[1] * q0[2] - r[2] * q0[1];
      t1[1] = r[3] * q0[1] + q0[3] * r[1] + r[2] * q0[0] - r[0] * q0[2];
      t1[2] = r[3] * q0[2] + q0[3] * r[2] + r[0] * q0[1] - r[1] * q0[0];
      t1[3] = r[3] * q0[3] - r[0] * q0[0] - r[1] * q0[1] - r[2] * q0[2];
      const d = q0[0] * t1[0] + q0[1] * t1[1] + q0[2] * t1[2] + q0[3] * t1[3];
      const [hi, lo] = exactDot(q0, t1);
      const oneMinusD = 1 - d;
      expect(oneMinusD + d).toBe(1); // the subtraction is exact: d ∈ [½, 2]
      const errD = Math.abs(d - hi - lo);
      worstD = Math.max(worstD, errD);
      const omegaExact = Math.acos(hi) + -lo / Math.sqrt(1 - hi * hi);
      worstOmega = Math.max(worstOmega, Math.abs(Math.acos(d) - omegaExact) / omegaExact);
    }
    expect(worstD).toBeLessThan(5e-16);
    expect(worstD).toBeGreaterThan(0);
    expect(worstOmega).toBeLessThan(1e-9);
  });
});
