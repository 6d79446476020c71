import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { angleBetween, fromAxisAngle, norm } from '../../src/core/quaternion';
import { SimulationRunner } from '../../src/core/simulation';
import { eulerNormAfter, integrateEuler, integrateExact, normalizedEulerStepAngle, spinSimulation } from '../../src/core/spin';
import { EPS32, EPS64, FC_PARAMS, expectClose } from '../helpers/tolerance';

const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l];
  });

describe('integrateExact', () => {
  it('n steps of a constant spin give the rotation by rate·n·dt (cross-check with three.js)', () => {
    fc.assert(
      fc.property(unit, fc.double({ min: -10, max: 10, noNaN: true }), fc.integer({ min: 1, max: 50 }), (axis, rate, n) => {
        const dt = 1 / 30;
        const omega = axis.map((a) => a * rate);
        const q = new Float64Array([0, 0, 0, 1]);
        for (let i = 0; i < n; i++) expect(integrateExact(q, q, omega, dt)).toBe(q);
        const t = new Quaternion().setFromAxisAngle(new Vector3(...axis), rate * n * dt);
        expect(angleBetween(q, [t.x, t.y, t.z, t.w])).toBeLessThan(1e-7);
        expect(norm(q)).toBeCloseTo(1, 12);
      }),
      FC_PARAMS,
    );
  });
  it('zero rate is the identity step; out may alias q; omega is not modified', () => {
    const q = fromAxisAngle(new Float64Array(4), [0, 1, 0], 0.7);
    const before = Array.from(q);
    const omega = [0, 0, 0];
    expectClose(integrateExact(new Float64Array(4), q, omega, 0.1), before, EPS64);
    const w = [0.3, -0.2, 0.5];
    const fresh = integrateExact(new Float64Array(4), q, w, 0.1);
    expect(integrateExact(q, q, w, 0.1)).toBe(q);
    expectClose(q, fresh, EPS64);
    expect(w).toEqual([0.3, -0.2, 0.5]);
  });
});

describe('integrateEuler', () => {
  it('grows |q| by √(1 + (|ω|dt/2)²) a step, for any unit q and ω', () => {
    fc.assert(
      fc.property(unit, unit, fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0, max: 0.5, noNaN: true }), (axis, qAxis, rate, dt) => {
        const q = fromAxisAngle(new Float64Array(4), qAxis, 1.1);
        const out = integrateEuler(new Float64Array(4), q, axis.map((a) => a * rate), dt);
        expect(norm(out)).toBeCloseTo(Math.sqrt(1 + ((rate * dt) / 2) ** 2), 12);
        expect(eulerNormAfter(Math.abs(rate), dt, 1)).toBeCloseTo(norm(out), 12);
      }),
      FC_PARAMS,
    );
  });
  it('normalised, one step turns by 2·atan(|ω|dt/2), less than |ω|dt', () => {
    const q = new Float64Array([0, 0, 0, 1]);
    const e = integrateEuler(new Float64Array(4), q, [0, Math.PI, 0], 0.1);
    const angle = 2 * Math.atan2(Math.hypot(e[0], e[1], e[2]), e[3]);
    expect(angle).toBeCloseTo(normalizedEulerStepAngle(Math.PI, 0.1), 12);
    expect(angle).toBeLessThan(Math.PI * 0.1);
  });
  it('out may alias q', () => {
    const q = fromAxisAngle(new Float64Array(4), [1, 0, 0], 0.4);
    const fresh = integrateEuler(new Float64Array(4), q, [1, 2, 3], 0.05);
    integrateEuler(q, q, [1, 2, 3], 0.05);
    expectClose(q, fresh, EPS64);
  });
});

describe('spinSimulation', () => {
  const setup = { axis: [0, 1, 0], rate: Math.PI, dt: 1 / 10, noise: 0, seed: 7 };
  it('without noise: the truth is exact, Euler grows as predicted, normalised Euler lags by n·(ω dt − 2 atan(ω dt/2))', () => {
    const s = new SimulationRunner(spinSimulation(setup)).seek(100);
    expect(angleBetween(s.truth, fromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI * 10))).toBeLessThan(1e-9);
    expect(norm(s.euler)).toBeCloseTo(eulerNormAfter(Math.PI, 0.1, 100), 9);
    const lag = 100 * (Math.PI * 0.1 - normalizedEulerStepAngle(Math.PI, 0.1));
    expect(angleBetween(s.normalized, s.truth)).toBeCloseTo(lag, 9);
  });
  it('with noise: the same seed gives the same state at step n by any path; another seed another state', () => {
    const noisy = { ...setup, noise: 0.5 };
    const a = new SimulationRunner(spinSimulation(noisy), 16);
    a.seek(300);
    a.seek(37);
    const viaBack = Array.from(a.seek(123).normalized);
    const b = new SimulationRunner(spinSimulation(noisy), 16);
    expect(Array.from(b.seek(123).normalized)).toEqual(viaBack);
    const c = new SimulationRunner(spinSimulation({ ...noisy, seed: 8 }), 16);
    expect(angleBetween(c.seek(123).normalized, viaBack)).toBeGreaterThan(EPS32);
  });
});
