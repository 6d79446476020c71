/**
 * The gimbal-lock lesson's glue (lessons/gimbal-lock/model.ts): degrees to
 * radians, the rings of the gimbal, and the two interpolations the paths
 * figure compares. Cross-checked against compositions of axis–angle turns.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEG } from '../../src/core/angles';
import { EULER_SEQUENCES, eulerToQuat, parseSequence, type EulerSequence } from '../../src/core/euler';
import { angleBetween, equalsRotation, fromAxisAngle, multiply } from '../../src/core/quaternion';
import {
  angleSlotOfRing,
  appliedAngles,
  axisLetterOfRing,
  endAngles,
  eulerAxisIsFixed,
  eulerOrientationAt,
  interpolationSequenceOf,
  KEY_ORDER,
  keysInSequence,
  ringFrames,
  sequenceOf,
  setAngles,
  slerpAxis,
  slerpOrientationAt,
  startAngles,
  totalTurn,
} from '../../lessons/gimbal-lock/model';
import { EPS64, FC_PARAMS, SEED } from '../helpers/tolerance';

const BASIS = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const seqArb = fc.constantFrom(...EULER_SEQUENCES);
const deg180 = fc.integer({ min: -180, max: 180 });
const deg90 = fc.integer({ min: -90, max: 90 });
const triple = fc.tuple(deg180, deg90, deg180).map(([a, b, c]) => new Float64Array([a * DEG, b * DEG, c * DEG]));
const q = () => new Float64Array(4);

describe('sequenceOf and the degree → radian helpers', () => {
  it('falls back to xyz for a sequence the core does not know', () => {
    expect(sequenceOf({ seq: 'ZXZ' })).toBe('xyz');
    expect(sequenceOf({ seq: 'zyx' })).toBe('zyx');
  });

  it('reads each triple from its own sliders, in radians', () => {
    const p = { seq: 'xyz', a1: 30, a2: -45, a3: 90, comp: 0, from1: 10, from2: 20, from3: 30, to1: -10, to2: -20, to3: -30 };
    expect(Array.from(setAngles(new Float64Array(3), p))).toEqual([30 * DEG, -45 * DEG, 90 * DEG]);
    expect(Array.from(appliedAngles(new Float64Array(3), p))).toEqual([30 * DEG, -45 * DEG, 90 * DEG]);
    expect(Array.from(startAngles(new Float64Array(3), p))).toEqual([10 * DEG, 20 * DEG, 30 * DEG]);
    expect(Array.from(endAngles(new Float64Array(3), p))).toEqual([-10 * DEG, -20 * DEG, -30 * DEG]);
  });
});

describe('appliedAngles (the compensation δ)', () => {
  it(`at lock δ moves the rings but not the object; away from lock it turns the object (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, deg180, deg180, fc.integer({ min: 5, max: 90 }), fc.boolean(), deg90, (seq, a1, a3, comp, up, free) => {
        const at = (a2: number) => {
          const p = { seq, a1, a2, a3, comp: up ? comp : -comp };
          const applied = appliedAngles(new Float64Array(3), p);
          expect(applied[1]).toBe(a2 * DEG);
          return angleBetween(eulerToQuat(q(), applied, seq), eulerToQuat(q(), setAngles(new Float64Array(3), p), seq));
        };
        expect(at(up ? 90 : -90)).toBeLessThan(1e-7);
        // cos β scales what δ does off lock: at |β| ≤ 80° it is well above round-off.
        if (Math.abs(free) <= 80) expect(at(free)).toBeGreaterThan(1e-3);
      }),
      FC_PARAMS,
    );
  });
});

describe('the rings of the gimbal', () => {
  it('an intrinsic sequence drives the rings outer → inner in order, an extrinsic one reversed', () => {
    expect([0, 1, 2].map((n) => angleSlotOfRing('XYZ', n as 0 | 1 | 2))).toEqual([0, 1, 2]);
    expect([0, 1, 2].map((n) => angleSlotOfRing('xyz', n as 0 | 1 | 2))).toEqual([2, 1, 0]);
    expect([0, 1, 2].map((n) => axisLetterOfRing('XYZ', n as 0 | 1 | 2)).join('')).toBe('xyz');
    expect([0, 1, 2].map((n) => axisLetterOfRing('xyz', n as 0 | 1 | 2)).join('')).toBe('zyx');
  });

  it(`each ring is its parent turned about its own axis (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, (seq: EulerSequence, angles) => {
        const axes = parseSequence(seq).intrinsicAxes;
        const outer = q(), middle = q(), inner = q();
        ringFrames(outer, middle, inner, angles, seq);
        // Independent composition: R_outer = R(e_a0, α_outer), R_middle = R_outer R(e_a1, α_1), …
        const expected = [q(), q(), q()];
        const turn = q();
        fromAxisAngle(expected[0], BASIS[axes[0]], angles[angleSlotOfRing(seq, 0)]);
        multiply(expected[1], expected[0], fromAxisAngle(turn, BASIS[axes[1]], angles[angleSlotOfRing(seq, 1)]));
        multiply(expected[2], expected[1], fromAxisAngle(turn, BASIS[axes[2]], angles[angleSlotOfRing(seq, 2)]));
        expect(equalsRotation(outer, expected[0], 1e-12)).toBe(true);
        expect(equalsRotation(middle, expected[1], 1e-12)).toBe(true);
        expect(equalsRotation(inner, expected[2], 1e-12)).toBe(true);
        // The object rides in the inner ring: the whole Euler rotation.
        expect(equalsRotation(inner, eulerToQuat(q(), angles, seq), 1e-12)).toBe(true);
      }),
      FC_PARAMS,
    );
  });
});

describe('Euler interpolation against slerp', () => {
  it(`both start at the start and end at the end (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, triple, (seq, a0, a1) => {
        const q0 = eulerToQuat(q(), a0, seq), q1 = eulerToQuat(q(), a1, seq);
        for (const at of [eulerOrientationAt, slerpOrientationAt]) {
          expect(angleBetween(at(q(), a0, a1, seq, 0), q0)).toBeLessThan(1e-7);
          expect(angleBetween(at(q(), a0, a1, seq, 1), q1)).toBeLessThan(1e-7);
        }
      }),
      FC_PARAMS,
    );
  });

  it('170° to −170° on the first angle: 340° the long way by Euler angles, 20° by slerp', () => {
    const a0 = [170 * DEG, 0, 0], a1 = [-170 * DEG, 0, 0];
    expect(totalTurn('euler', a0, a1, 'xyz', 240) / DEG).toBeCloseTo(340, 6);
    expect(totalTurn('slerp', a0, a1, 'xyz', 240) / DEG).toBeCloseTo(20, 6);
  });

  it(`slerp turns exactly the angle between the ends, Euler angles at least that (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, triple, (seq, a0, a1) => {
        const between = angleBetween(eulerToQuat(q(), a0, seq), eulerToQuat(q(), a1, seq));
        const slerped = totalTurn('slerp', a0, a1, seq, 60);
        expect(Math.abs(slerped - between)).toBeLessThan(1e-7);
        expect(totalTurn('euler', a0, a1, seq, 60)).toBeGreaterThanOrEqual(between - 1e-7);
      }),
      { ...FC_PARAMS, numRuns: 100 },
    );
  });

  it(`slerpAxis: turning the start by θ about the axis gives the end, θ ∈ [0, π] (seed ${SEED})`, () => {
    fc.assert(
      fc.property(seqArb, triple, triple, (seq, a0, a1) => {
        const axis = new Float64Array(3);
        const theta = slerpAxis(axis, a0, a1, seq);
        expect(theta).toBeGreaterThanOrEqual(0);
        expect(theta).toBeLessThanOrEqual(Math.PI + EPS64);
        const q0 = eulerToQuat(q(), a0, seq), q1 = eulerToQuat(q(), a1, seq);
        if (theta < 1e-6) return;
        const moved = multiply(q(), fromAxisAngle(q(), axis, theta), q0);
        expect(angleBetween(moved, q1)).toBeLessThan(1e-7);
        // Halfway along slerp is halfway about that one axis.
        const half = multiply(q(), fromAxisAngle(q(), axis, theta / 2), q0);
        expect(angleBetween(slerpOrientationAt(q(), a0, a1, seq, 0.5), half)).toBeLessThan(1e-7);
      }),
      FC_PARAMS,
    );
  });

  it('slerpAxis of equal ends is a zero turn', () => {
    const a = [0.3, 0.2, -1];
    expect(slerpAxis(new Float64Array(3), a, a, 'ZYX')).toBeLessThan(1e-12);
  });
});

describe('keysInSequence: the same two orientations in another interpolation order', () => {
  const a0 = Float64Array.from([0, 0, 0]);
  const a1 = Float64Array.from([120 * DEG, 60 * DEG, 150 * DEG]);
  it('keeps both end orientations, changes the path between them, and copies the keys for the same order', () => {
    const b0 = new Float64Array(3), b1 = new Float64Array(3);
    for (const iseq of EULER_SEQUENCES) {
      keysInSequence(b0, b1, a0, a1, 'xyz', iseq);
      const q = (a: ArrayLike<number>, s: EulerSequence) => eulerToQuat(new Float64Array(4), a, s);
      expect(angleBetween(q(b0, iseq), q(a0, 'xyz'))).toBeLessThan(1e-9);
      expect(angleBetween(q(b1, iseq), q(a1, 'xyz'))).toBeLessThan(1e-9);
      const mid = eulerOrientationAt(new Float64Array(4), b0, b1, iseq, 0.5);
      const midKeys = eulerOrientationAt(new Float64Array(4), a0, a1, 'xyz', 0.5);
      if (iseq === 'xyz') expect(angleBetween(mid, midKeys)).toBe(0);
      // Moving-axes ZYX is fixed-axes xyz with the angles reversed: the same path.
      else if (iseq === 'ZYX') expect(angleBetween(mid, midKeys)).toBeLessThan(1e-9);
      else expect(angleBetween(mid, midKeys) / DEG, iseq).toBeGreaterThan(1);
    }
    // The same order copies the triples (170° → −170° keeps its long way).
    const c0 = Float64Array.from([170 * DEG, 0, 0]), c1 = Float64Array.from([-170 * DEG, 0, 0]);
    keysInSequence(b0, b1, c0, c1, 'xyz', 'xyz');
    expect([...b0, ...b1]).toEqual([...c0, ...c1]);
  });
  it('the select: "keys" (or anything unknown) means the rotation order', () => {
    expect(interpolationSequenceOf({ seq: 'ZXY', pathSeq: KEY_ORDER })).toBe('ZXY');
    expect(interpolationSequenceOf({ seq: 'ZXY', pathSeq: 'yzx' })).toBe('yzx');
    expect(interpolationSequenceOf({ seq: 'ZXY' })).toBe('ZXY');
  });
});

describe('eulerAxisIsFixed: does the interpolated-angles motion keep one world axis?', () => {
  const r = (a: number[]) => Float64Array.from(a, (x) => x * DEG);
  it('one angle changing: a fixed axis, for every order, even the long way round', () => {
    for (const seq of EULER_SEQUENCES) {
      expect(eulerAxisIsFixed(r([170, 0, 0]), r([-170, 0, 0]), seq), seq).toBe(true);
      expect(eulerAxisIsFixed(r([0, 0, 0]), r([0, 0, 120]), seq), seq).toBe(true);
    }
    // A full turn, at which the turn so far has no axis, does not count as wandering.
    expect(eulerAxisIsFixed(r([-180, 0, 0]), r([180, 0, 0]), 'xyz')).toBe(true);
    expect(eulerAxisIsFixed(r([10, 20, 30]), r([10, 20, 30]), 'xyz')).toBe(true);
  });
  it('two ring angles changing: the inner axis moves with the outer ring, so the axis wanders', () => {
    expect(eulerAxisIsFixed(r([0, 0, 0]), r([90, 0, 90]), 'xyz')).toBe(false);
    expect(eulerAxisIsFixed(r([0, 0, 0]), r([120, 60, 150]), 'xyz')).toBe(false);
    // Only the outer ring's angle changing (xyz: the third angle) turns about a world axis.
    expect(eulerAxisIsFixed(r([20, 40, 0]), r([20, 40, 150]), 'xyz')).toBe(true);
  });
});
