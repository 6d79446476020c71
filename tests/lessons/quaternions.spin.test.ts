/**
 * The spin figure's lesson text against the simulation: the keyed answer of
 * the numeric question and the numbers in its explanation are computed here.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEG } from '../../src/core/angles';
import { angleBetween, squaredNorm } from '../../src/core/quaternion';
import { SimulationRunner } from '../../src/core/simulation';
import { spinSimulation } from '../../src/core/spin';
import { SPIN_AXIS, spinErrorHistory, spinStateAt } from '../../lessons/quaternions/spin-model';

const md = readFileSync(new URL('../../lessons/quaternions/lesson.md', import.meta.url), 'utf8');

function lagAfter(seconds: number, stepsPerSecond: number, rateDeg = 180): number {
  const r = new SimulationRunner(spinSimulation({ axis: SPIN_AXIS, rate: rateDeg * DEG, dt: 1 / stepsPerSecond, noise: 0, seed: 1 }));
  const s = r.seek(seconds * stepsPerSecond);
  return angleBetween(s.normalized, s.truth) / DEG;
}

describe('quaternions lesson: integrating a spin', () => {
  it('the keyed answer of the lag question is the simulated lag after 10 s at 20 steps/s', () => {
    const m = /::: question numeric ([\d.]+) ± ([\d.]+) °\nBefore you play the figure: with 20 steps a second/.exec(md);
    expect(m, 'the lag question in lesson.md').not.toBeNull();
    const [answer, tol] = [Number(m![1]), Number(m![2])];
    expect(Math.abs(lagAfter(10, 20) - answer)).toBeLessThanOrEqual(tol / 2);
  });

  it('the explanation: 9° a step, 8.9816° normalised, 0.0184° lost a step, about 0.4° at 60 and 14.6° at 10 steps/s', () => {
    expect(md).toContain('2\\arctan(\\pi/40) \\approx 8.9816°');
    expect((2 * Math.atan(Math.PI / 40)) / DEG).toBeCloseTo(8.9816, 4);
    expect(9 - (2 * Math.atan(Math.PI / 40)) / DEG).toBeCloseTo(0.0184, 4);
    const at60 = lagAfter(10, 60);
    expect(at60).toBeGreaterThan(0.35);
    expect(at60).toBeLessThan(0.45);
    expect(lagAfter(10, 20) / at60).toBeGreaterThan(8.5);
    expect(lagAfter(10, 20) / at60).toBeLessThan(9.5);
    expect(lagAfter(10, 10)).toBeCloseTo(14.6, 1);
    expect(lagAfter(10, 10) / lagAfter(10, 20)).toBeGreaterThan(3.8);
    expect(lagAfter(10, 10) / lagAfter(10, 20)).toBeLessThan(4.1);
  });

  it('the figure model: the state at t is the state after round(t·steps) steps; the plot starts at 0', () => {
    const p = { spinTime: 3.2, spinRate: 180, spinSteps: '10', spinNoise: 0, spinSeed: 7 };
    const s = spinStateAt(p);
    expect(squaredNorm(s.euler)).toBeCloseTo((1 + (Math.PI / 20) ** 2) ** 32, 9);
    const h = spinErrorHistory(p, 20);
    expect(h.x[0]).toBe(0);
    expect(h.y[0][0]).toBe(0);
    expect(h.y[0][h.y[0].length - 1]).toBeCloseTo(lagAfter(20, 10), 9);
    // Asking again (other time) after the history gives the same state as before.
    expect(squaredNorm(spinStateAt(p).euler)).toBeCloseTo((1 + (Math.PI / 20) ** 2) ** 32, 9);
  });
});
