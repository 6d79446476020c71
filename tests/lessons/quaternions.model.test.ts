/**
 * lessons/quaternions/model.ts: from the lesson's parameters to the
 * quaternions its figures and readouts show. Fixed cases, properties under
 * a fixed seed, and cross-checks with three.js.
 */
import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { DEG } from '../../src/core/angles';
import { equalsRotation, norm } from '../../src/core/quaternion';
import { AXES, axisAngleQuat, axisFromAngles, Conversion, num, Products, quat, vec } from '../../lessons/quaternions/model';
import { EPS64, FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';

const axisNames = fc.constantFrom(...Object.keys(AXES));
const degrees = fc.double({ min: 0, max: 360, noNaN: true });

/** three.js's quaternion for the same axis and angle, as [x, y, z, w]. */
function threeAxisAngle(axis: readonly number[], deg: number): number[] {
  const q = new Quaternion().setFromAxisAngle(new Vector3(axis[0], axis[1], axis[2]).normalize(), deg * DEG);
  return [q.x, q.y, q.z, q.w];
}

describe('axisAngleQuat', () => {
  it('a quarter turn about x is (cos 45°; sin 45°, 0, 0); an unknown axis name falls back to x', () => {
    const h = Math.SQRT1_2;
    expectClose(axisAngleQuat(new Float64Array(4), 'x', 90), [h, 0, 0, h]);
    expectClose(axisAngleQuat(new Float64Array(4), 'nope', 90), [h, 0, 0, h]);
    expectClose(axisAngleQuat(new Float64Array(4), 'y', 180), [0, 1, 0, 0]);
  });

  it(`agrees with three.js for every axis of the selects (seed ${SEED})`, () => {
    fc.assert(
      fc.property(axisNames, degrees, (name, deg) => {
        expectClose(axisAngleQuat(new Float64Array(4), name, deg), threeAxisAngle(AXES[name], deg), 1e-12);
      }),
      FC_PARAMS,
    );
  });
});

describe('axisFromAngles (the course convention: azimuth from +z towards +x)', () => {
  it('fixed directions: (0, 0) is +z, (90°, 0) is +x, elevation 90° is +y', () => {
    expectClose(axisFromAngles(new Float64Array(3), 0, 0), [0, 0, 1]);
    expectClose(axisFromAngles(new Float64Array(3), 90, 0), [1, 0, 0]);
    expectClose(axisFromAngles(new Float64Array(3), -90, 0), [-1, 0, 0]);
    expectClose(axisFromAngles(new Float64Array(3), 37, 90), [0, 1, 0]);
  });

  it('the default (120°, 55°) is the axis the lesson drew before the switch, (30°, 55°) "from +x towards −z"', () => {
    const az = 30 * DEG, el = 55 * DEG;
    const before = [Math.cos(el) * Math.cos(az), Math.sin(el), -Math.cos(el) * Math.sin(az)];
    expectClose(axisFromAngles(new Float64Array(3), 120, 55), before, 1e-15);
  });

  it(`is a unit vector whose elevation is the given one (seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.double({ min: -180, max: 180, noNaN: true }), fc.double({ min: -90, max: 90, noNaN: true }), (az, el) => {
        const n = axisFromAngles(new Float64Array(3), az, el);
        expect(Math.hypot(n[0], n[1], n[2])).toBeCloseTo(1, 12);
        expect(Math.asin(n[1]) / DEG).toBeCloseTo(el, 6);
      }),
      FC_PARAMS,
    );
  });
});

describe('Products', () => {
  it('the defaults: q1·q2 = (½; ½, ½, ½) and q2·q1 = (½; ½, ½, −½)', () => {
    const pr = new Products().update({ q1Axis: 'x', q1Angle: 90, q1Length: 1, q2Axis: 'y', q2Angle: 90 });
    expectClose(pr.q12, [0.5, 0.5, 0.5, 0.5]);
    expectClose(pr.q21, [0.5, 0.5, -0.5, 0.5]);
  });

  it(`q1·q2 is three.js's product, |q1·q2| = |q1|, and the unit versions are the same rotation (seed ${SEED})`, () => {
    fc.assert(
      fc.property(axisNames, degrees, fc.double({ min: 0.5, max: 2, noNaN: true }), axisNames, degrees, (a1, t1, len, a2, t2) => {
        const pr = new Products().update({ q1Axis: a1, q1Angle: t1, q1Length: len, q2Axis: a2, q2Angle: t2 });
        const [x1, y1, z1, w1] = threeAxisAngle(AXES[a1], t1);
        const [x2, y2, z2, w2] = threeAxisAngle(AXES[a2], t2);
        const three = new Quaternion(x1, y1, z1, w1).multiply(new Quaternion(x2, y2, z2, w2));
        expectClose(pr.q12, [three.x * len, three.y * len, three.z * len, three.w * len], 1e-12);
        expect(norm(pr.q12)).toBeCloseTo(len, 12);
        expect(norm(pr.u21)).toBeCloseTo(1, 12);
        expect(equalsRotation(pr.u12, three.toArray(), 1e-12)).toBe(true);
      }),
      FC_PARAMS,
    );
  });
});

describe('Conversion: Shepperd against the slides', () => {
  const convert = (convAxis: string, convAngle: number) => new Conversion().update({ convAxis, convAngle });

  it('a half-turn about y: the slides divide 0 by 0 (NaN), Shepperd picks 4y² = 4', () => {
    const c = convert('y', 180);
    expect(c.status).toBe('nonfinite');
    expect(c.fallback).toBe(true);
    expect(c.pick).toBe(1);
    expect(c.candidates[1]).toBeCloseTo(4, 12);
    expect(c.robustOk).toBe(true);
    expect(c.slidesDrawable()).toBeNull();
    expect(c.slidesProblem()).toBe('division by zero: x = 0');
  });

  it('a half-turn about x: the fallback divides by x = 1 and is right', () => {
    const c = convert('x', 180);
    expect(c.fallback).toBe(true);
    expect(c.status).toBe('ok');
    expect(c.slidesProblem()).toBe('');
  });

  it('an axis 1e-8 rad from y: finite, but not a unit quaternion', () => {
    const c = convert('ytip', 180);
    expect(c.status).toBe('wrong');
    expect(c.slidesNorm).toBeGreaterThan(0.9);
    expect(c.slidesNorm).toBeLessThan(1);
    expect(c.slidesProblem()).toMatch(/^wrong: \|q\| = 0\.9\d\d, not 1/);
  });

  it(`Shepperd is always the input rotation; the slides are right away from s ≈ 0 (seed ${SEED})`, () => {
    fc.assert(
      fc.property(axisNames, degrees, (axis, angle) => {
        const c = convert(axis, angle);
        expect(c.robustOk).toBe(true);
        // The candidates are 4x², 4y², 4z², 4s² of a unit quaternion: they sum to 4.
        expect(c.candidates[0] + c.candidates[1] + c.candidates[2] + c.candidates[3]).toBeCloseTo(4, 9);
        if (Math.abs(Math.cos((angle * DEG) / 2)) > 1e-3) expect(c.status).toBe('ok');
      }),
      FC_PARAMS,
    );
  });

  it('the matrix is the one three.js makes (column-major 3×3)', () => {
    const c = convert('xyz', 70);
    const m = new Matrix4().makeRotationFromQuaternion(new Quaternion(c.q[0], c.q[1], c.q[2], c.q[3])).elements;
    expectClose(c.m, [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]], EPS64);
  });
});

describe('readout formatting', () => {
  it('a true minus, no −0, and NaN spelled as the lesson names it', () => {
    expect(num(-0.5)).toBe('−0.500');
    expect(num(-1e-9)).toBe('0.000');
    expect(num(NaN)).toBe('NaN');
    expect(num(Infinity)).toBe('∞');
    expect(quat([0.5, -0.5, 0, 0.5])).toBe('(0.500; 0.500, −0.500, 0.000)');
    expect(vec([1, -0.004, 2])).toBe('(1.00, 0.00, 2.00)');
  });
});
