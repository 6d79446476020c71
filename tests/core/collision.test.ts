import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  MAX_TUNNEL_SAMPLES,
  aabbOverlap,
  adaptiveMissProbability,
  adaptiveMissRate,
  adaptiveSteps,
  broadPhasePairs,
  conservativeAdvance,
  conservativeSteps,
  continuousHit1D,
  createTunnelRun,
  discreteHit,
  discreteMissRate,
  kineticEnergy,
  missProbability,
  momentum,
  sphereImpulse,
  sweptSpherePlane,
  sweptSphereSphere,
  tunnelSpeed,
  type BroadPhaseStats,
} from '../../src/core/collision';
import { FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';
import { createRandom, mulberry32 } from '../helpers/rng';

// ---------------------------------------------------------------- helpers

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const vec = fc.tuple(coord, coord, coord).map((a) => Float64Array.from(a));
const rad = fc.double({ min: 0, max: 3, noNaN: true });

const lerp3 = (a: ArrayLike<number>, b: ArrayLike<number>, t: number) => [0, 1, 2].map((k) => a[k] + t * (b[k] - a[k]));
const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Brute-force oracle: first of N + 1 samples τ = k/N at which f(τ) ≤ 0, or Infinity. */
function firstSample(f: (tau: number) => number, N: number): number {
  for (let k = 0; k <= N; k++) if (f(k / N) <= 0) return k / N;
  return Infinity;
}

/**
 * Checks a time of impact against dense sampling of the gap f (≤ 0 in contact):
 * a finite τ is a contact (f(τ) ≈ 0, or f(0) ≤ 0 for τ = 0) with no sample clearly in
 * contact before it; Infinity means no sample is clearly in contact.
 */
function expectAgreesWithSampling(tau: number, f: (tau: number) => number, scale: number): void {
  const N = 2000;
  const tol = 1e-9 * (1 + scale);
  const clearly = firstSample((s) => f(s) + tol, N);
  if (tau === Infinity) {
    expect(clearly).toBe(Infinity);
    return;
  }
  expect(tau).toBeGreaterThanOrEqual(0);
  expect(tau).toBeLessThanOrEqual(1);
  if (tau === 0) expect(f(0)).toBeLessThanOrEqual(tol);
  else expect(Math.abs(f(tau))).toBeLessThanOrEqual(1e-7 * (1 + scale));
  expect(clearly).toBeGreaterThanOrEqual(tau - 1e-12);
}

// ---------------------------------------------------------------- swept spheres

describe('sweptSphereSphere', () => {
  const o = [0, 0, 0];
  it('head-on: a runs into a resting b at τ = 0.3', () => {
    expect(sweptSphereSphere([0, 0, 0], [10, 0, 0], 1, [5, 0, 0], [5, 0, 0], 1)).toBeCloseTo(0.3, 15);
    // both moving towards each other: the closing speed doubles, τ halves
    expect(sweptSphereSphere([0, 0, 0], [10, 0, 0], 1, [5, 0, 0], [-5, 0, 0], 1)).toBeCloseTo(0.15, 15);
  });
  it('τ exactly 0 when they touch or overlap at the start, exactly 1 when they touch at the end', () => {
    expect(sweptSphereSphere([0, 0, 0], [10, 0, 0], 1, [2, 0, 0], [2, 0, 0], 1)).toBe(0);
    expect(sweptSphereSphere([0, 0, 0], [-10, 0, 0], 1, [0.5, 0, 0], [0.5, 0, 0], 1)).toBe(0); // inside, moving out
    expect(sweptSphereSphere([0, 0, 0], [1, 0, 0], 1, [3, 0, 0], [3, 0, 0], 1)).toBe(1);
    expect(sweptSphereSphere([0, 0, 0], [0.999, 0, 0], 1, [3, 0, 0], [3, 0, 0], 1)).toBe(Infinity);
  });
  it('a tangent graze touches at one instant; a hair further out never', () => {
    expect(sweptSphereSphere([-5, 2, 0], [5, 2, 0], 1, o, o, 1)).toBe(0.5);
    expect(sweptSphereSphere([-5, 2 + 1e-9, 0], [5, 2 + 1e-9, 0], 1, o, o, 1)).toBe(Infinity);
    expect(sweptSphereSphere([-5, 2 - 1e-9, 0], [5, 2 - 1e-9, 0], 1, o, o, 1)).toBeCloseTo(0.5, 4);
  });
  it('zero relative motion: Infinity apart, 0 overlapping (never NaN)', () => {
    expect(sweptSphereSphere([0, 0, 0], [3, 3, 3], 1, [5, 0, 0], [8, 3, 3], 1)).toBe(Infinity);
    expect(sweptSphereSphere([0, 0, 0], [3, 3, 3], 1, [1, 0, 0], [4, 3, 3], 1)).toBe(0);
    expect(sweptSphereSphere(o, o, 0, o, o, 0)).toBe(0); // two points at the same place
  });
  it('moving apart, passing by, or arriving after the step: Infinity', () => {
    expect(sweptSphereSphere([0, 0, 0], [-10, 0, 0], 1, [5, 0, 0], [5, 0, 0], 1)).toBe(Infinity);
    expect(sweptSphereSphere([0, 0, 0], [10, 0, 0], 1, [5, 3, 0], [5, 3, 0], 1)).toBe(Infinity);
    expect(sweptSphereSphere([0, 0, 0], [2, 0, 0], 1, [5, 0, 0], [5, 0, 0], 1)).toBe(Infinity);
  });
  it('non-finite input or a negative radius → RangeError', () => {
    expect(() => sweptSphereSphere([NaN, 0, 0], o, 1, o, o, 1)).toThrow(RangeError);
    expect(() => sweptSphereSphere(o, [Infinity, 0, 0], 1, o, o, 1)).toThrow(RangeError);
    expect(() => sweptSphereSphere(o, o, -1, o, o, 1)).toThrow(RangeError);
    expect(() => sweptSphereSphere(o, o, 1, o, o, NaN)).toThrow(/rb/);
  });
  it(`property (seed ${SEED}): agrees with dense sampling of the distance; symmetric in a and b`, () => {
    fc.assert(
      fc.property(vec, vec, rad, vec, vec, rad, (a0, a1, ra, b0, b1, rb) => {
        const tau = sweptSphereSphere(a0, a1, ra, b0, b1, rb);
        const gap = (t: number) => dist(lerp3(a0, a1, t), lerp3(b0, b1, t)) - (ra + rb);
        expectAgreesWithSampling(tau, gap, 20);
        const swapped = sweptSphereSphere(b0, b1, rb, a0, a1, ra);
        if (tau === Infinity) expect(swapped).toBe(Infinity);
        else expect(Math.abs(swapped - tau)).toBeLessThanOrEqual(1e-12);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): head-on collisions built to touch at a chosen τ are found at that τ`, () => {
    fc.assert(
      fc.property(vec, vec, fc.double({ min: 0.01, max: 0.99, noNaN: true }), rad, rad, (b, dir, t, ra, rb) => {
        const L = Math.hypot(dir[0], dir[1], dir[2]);
        fc.pre(L > 0.1);
        const u = [dir[0] / L, dir[1] / L, dir[2] / L];
        const R = ra + rb;
        // a reaches distance R from b at τ = t, travelling 10 units along u
        const a0 = [0, 1, 2].map((k) => b[k] - u[k] * (R + 10 * t));
        const a1 = [0, 1, 2].map((k) => a0[k] + 10 * u[k]);
        expect(Math.abs(sweptSphereSphere(a0, a1, ra, b, b, rb) - t)).toBeLessThan(1e-9);
      }),
      FC_PARAMS,
    );
  });
});

describe('sweptSpherePlane', () => {
  const n = [0, 1, 0];
  it('from the front and from the back', () => {
    expect(sweptSpherePlane([0, 5, 0], [0, -5, 0], 1, n, 0)).toBeCloseTo(0.4, 15);
    expect(sweptSpherePlane([0, -5, 0], [0, 5, 0], 1, n, 0)).toBeCloseTo(0.4, 15);
    expect(sweptSpherePlane([3, 10, 1], [3, 0, 1], 0.5, n, 2)).toBeCloseTo(0.75, 15);
  });
  it('exactly 0 when touching at the start, exactly 1 when touching at the end', () => {
    expect(sweptSpherePlane([0, 1, 0], [0, 5, 0], 1, n, 0)).toBe(0);
    expect(sweptSpherePlane([0, 0.2, 0], [0, 5, 0], 1, n, 0)).toBe(0);
    expect(sweptSpherePlane([0, 5, 0], [0, 1, 0], 1, n, 0)).toBe(1);
    expect(sweptSpherePlane([0, -5, 0], [0, -1, 0], 1, n, 0)).toBe(1);
  });
  it('parallel, moving away or stopping short: Infinity', () => {
    expect(sweptSpherePlane([0, 5, 0], [9, 5, 0], 1, n, 0)).toBe(Infinity);
    expect(sweptSpherePlane([0, 5, 0], [0, 9, 0], 1, n, 0)).toBe(Infinity);
    expect(sweptSpherePlane([0, -5, 0], [0, -1.5, 0], 1, n, 0)).toBe(Infinity);
  });
  it('a sphere that crosses the whole plane in one step is still caught (τ of first touch)', () => {
    expect(sweptSpherePlane([0, 100, 0], [0, -100, 0], 1, n, 0)).toBeCloseTo(99 / 200, 15);
  });
  it('bad input → RangeError', () => {
    expect(() => sweptSpherePlane([0, 0, 0], [0, 0, 0], -1, n, 0)).toThrow(RangeError);
    expect(() => sweptSpherePlane([0, 0, 0], [0, 0, 0], 1, [NaN, 1, 0], 0)).toThrow(RangeError);
    expect(() => sweptSpherePlane([0, 0, 0], [0, 0, 0], 1, n, Infinity)).toThrow(RangeError);
  });
  it(`property (seed ${SEED}): agrees with dense sampling of |n·c − d| − r`, () => {
    fc.assert(
      fc.property(vec, vec, rad, vec, coord, (c0, c1, r, dir, d) => {
        const L = Math.hypot(dir[0], dir[1], dir[2]);
        fc.pre(L > 1e-3);
        const nn = [dir[0] / L, dir[1] / L, dir[2] / L];
        const tau = sweptSpherePlane(c0, c1, r, nn, d);
        expectAgreesWithSampling(tau, (t) => Math.abs(dot(nn, lerp3(c0, c1, t)) - d) - r, 20);
      }),
      FC_PARAMS,
    );
  });
});

describe('aabbOverlap', () => {
  it('closed intervals: touching faces, edges and corners overlap', () => {
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [1, 0, 0], [2, 1, 1])).toBe(true);
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [1, 1, 1], [2, 2, 2])).toBe(true);
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [0.2, 0.2, 0.2], [0.3, 0.3, 0.3])).toBe(true); // inside
  });
  it('a gap on any one axis separates them; NaN never overlaps', () => {
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [1 + 1e-12, 0, 0], [2, 1, 1])).toBe(false);
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [0, 0, 1.5], [1, 1, 2])).toBe(false);
    expect(aabbOverlap([0, 0, 0], [1, 1, 1], [0, -2, 0], [1, -1, 1])).toBe(false);
    expect(aabbOverlap([0, NaN, 0], [1, 1, 1], [0, 0, 0], [1, 1, 1])).toBe(false);
  });
});

// ---------------------------------------------------------------- response

describe('sphereImpulse', () => {
  const x = [1, 0, 0];
  it('equal masses, head-on, e = 1: the velocities are exchanged; j = m·Δv', () => {
    const va = new Float64Array(3);
    const vb = new Float64Array(3);
    const j = sphereImpulse(va, vb, [2, 0, 0], [-1, 0, 0], 1, 1, x, 1);
    expect(j).toBe(3);
    expect(Array.from(va)).toEqual([-1, 0, 0]);
    expect(Array.from(vb)).toEqual([2, 0, 0]);
  });
  it('e = 0: both leave with the common normal velocity (perfectly inelastic along n)', () => {
    const va = new Float64Array(3);
    const vb = new Float64Array(3);
    sphereImpulse(va, vb, [3, 1, 0], [0, 0, 0], 2, 1, x, 0);
    expectClose(va, [2, 1, 0], 1e-15);
    expectClose(vb, [2, 0, 0], 1e-15);
  });
  it('separating or sliding bodies: no impulse, velocities copied', () => {
    const va = new Float64Array(3);
    const vb = new Float64Array(3);
    expect(sphereImpulse(va, vb, [-1, 2, 0], [1, 0, 3], 1, 2, x, 0.5)).toBe(0);
    expect(Array.from(va)).toEqual([-1, 2, 0]);
    expect(Array.from(vb)).toEqual([1, 0, 3]);
    expect(sphereImpulse(va, vb, [1, 2, 0], [1, 0, 3], 1, 2, x, 0.5)).toBe(0); // (vb − va)·n = 0
  });
  it('a static wall (mass ∞) reflects the normal component scaled by e and keeps the tangential one', () => {
    const wall = new Float64Array(3);
    const ball = new Float64Array(3);
    const n = [0, 1, 0]; // from the wall (a) to the ball (b)
    for (const e of [0, 0.3, 1]) {
      sphereImpulse(wall, ball, [0, 0, 0], [2, -4, 1], Infinity, 3, n, e);
      expect(Array.from(wall)).toEqual([0, 0, 0]);
      expectClose(ball, [2, 4 * e, 1], 1e-15);
    }
    // the wall as body b: the same with the normal from the ball to the wall
    sphereImpulse(ball, wall, [2, 4, 1], [0, 0, 0], 3, Infinity, n, 0.5);
    expectClose(ball, [2, -2, 1], 1e-15);
    expect(Array.from(wall)).toEqual([0, 0, 0]);
  });
  it('two static bodies exchange nothing (no NaN from 0/0)', () => {
    const va = new Float64Array(3);
    const vb = new Float64Array(3);
    expect(sphereImpulse(va, vb, [1, 0, 0], [-1, 0, 0], Infinity, Infinity, x, 1)).toBe(0);
    expect(Array.from(va)).toEqual([1, 0, 0]);
    expect(Array.from(vb)).toEqual([-1, 0, 0]);
  });
  it('bad masses, restitution or vectors → RangeError', () => {
    const o = new Float64Array(3);
    expect(() => sphereImpulse(o, o, x, x, 0, 1, x, 1)).toThrow(RangeError);
    expect(() => sphereImpulse(o, o, x, x, 1, -1, x, 1)).toThrow(RangeError);
    expect(() => sphereImpulse(o, o, x, x, NaN, 1, x, 1)).toThrow(RangeError);
    expect(() => sphereImpulse(o, o, x, x, 1, 1, x, 1.5)).toThrow(/restitution/);
    expect(() => sphereImpulse(o, o, x, x, 1, 1, x, NaN)).toThrow(RangeError);
    expect(() => sphereImpulse(o, o, [NaN, 0, 0], x, 1, 1, x, 1)).toThrow(RangeError);
  });
  it('outs may alias the inputs (va, vb), also crosswise; inputs otherwise unchanged', () => {
    const va0 = [1.5, -2, 0.25];
    const vb0 = [-3, 1, 2];
    const n = [0.6, 0, -0.8];
    const ra = new Float64Array(3);
    const rb = new Float64Array(3);
    const j = sphereImpulse(ra, rb, va0, vb0, 2, 5, n, 0.7);
    const a = Float64Array.from(va0);
    const b = Float64Array.from(vb0);
    expect(sphereImpulse(a, b, a, b, 2, 5, n, 0.7)).toBe(j);
    expect(Array.from(a)).toEqual(Array.from(ra));
    expect(Array.from(b)).toEqual(Array.from(rb));
    const a2 = Float64Array.from(va0);
    const b2 = Float64Array.from(vb0);
    sphereImpulse(b2, a2, a2, b2, 2, 5, n, 0.7); // outVa = vb, outVb = va
    expect(Array.from(b2)).toEqual(Array.from(ra));
    expect(Array.from(a2)).toEqual(Array.from(rb));
    expect(n).toEqual([0.6, 0, -0.8]);
  });
  const mass = fc.double({ min: 0.01, max: 100, noNaN: true });
  const e01 = fc.double({ min: 0, max: 1, noNaN: true });
  const unit = vec.filter((v) => Math.hypot(v[0], v[1], v[2]) > 1e-3).map((v) => {
    const L = Math.hypot(v[0], v[1], v[2]);
    return Float64Array.of(v[0] / L, v[1] / L, v[2] / L);
  });
  it(`property (seed ${SEED}): momentum kept (1e-12 relative); normal relative speed becomes −e times; energy kept only at e = 1`, () => {
    fc.assert(
      fc.property(vec, vec, mass, mass, unit, e01, (va, vb, ma, mb, n, e) => {
        const oa = new Float64Array(3);
        const ob = new Float64Array(3);
        const j = sphereImpulse(oa, ob, va, vb, ma, mb, n, e);
        const p0 = momentum(new Float64Array(3), va, ma, vb, mb);
        const p1 = momentum(new Float64Array(3), oa, ma, ob, mb);
        const scale = ma * Math.hypot(...va) + mb * Math.hypot(...vb);
        expectClose(p1, p0, 1e-12 * (scale + 1e-300));
        const vn0 = dot(n, [vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]]);
        const vn1 = dot(n, [ob[0] - oa[0], ob[1] - oa[1], ob[2] - oa[2]]);
        const k0 = kineticEnergy(va, ma, vb, mb);
        const k1 = kineticEnergy(oa, ma, ob, mb);
        if (vn0 >= 0) {
          expect(j).toBe(0);
          expect(Array.from(oa)).toEqual(Array.from(va));
          expect(Array.from(ob)).toEqual(Array.from(vb));
          return;
        }
        expect(j).toBeGreaterThan(0);
        expect(Math.abs(vn1 + e * vn0)).toBeLessThanOrEqual(1e-12 * (Math.hypot(...va) + Math.hypot(...vb)) * 4);
        // energy lost = ½ μ (1 − e²) vn0², μ the reduced mass
        const mu = (ma * mb) / (ma + mb);
        const lost = 0.5 * mu * (1 - e * e) * vn0 * vn0;
        expect(Math.abs(k0 - k1 - lost)).toBeLessThanOrEqual(1e-10 * (k0 + 1e-300));
        if (e === 1) expect(Math.abs(k1 - k0)).toBeLessThanOrEqual(1e-12 * k0);
        if (e < 0.99 && mu * vn0 * vn0 > 1e-6 * k0) expect(k1).toBeLessThan(k0);
      }),
      FC_PARAMS,
    );
  });
});

describe('momentum and kineticEnergy', () => {
  it('sum over the two bodies; a wall at rest contributes nothing, a moving infinite mass ±Infinity', () => {
    expect(Array.from(momentum(new Float64Array(3), [1, 2, 3], 2, [0, -1, 0], 4))).toEqual([2, 0, 6]);
    expect(Array.from(momentum(new Float64Array(3), [1, 2, 3], 2, [0, 0, 0], Infinity))).toEqual([2, 4, 6]);
    expect(Array.from(momentum(new Float64Array(3), [0, 0, 0], Infinity, [1, 0, 0], 1))).toEqual([1, 0, 0]);
    expect(momentum(new Float64Array(3), [0, 1, 0], Infinity, [1, 0, 0], 1)[1]).toBe(Infinity);
    expect(kineticEnergy([1, 2, 2], 2, [0, 0, 0], Infinity)).toBe(9);
    expect(kineticEnergy([1, 0, 0], 2, [0, 3, 4], 4)).toBe(51);
    expect(kineticEnergy([0, 0, 1], Infinity, [0, 0, 0], 1)).toBe(Infinity);
  });
  it('momentum: out may alias va or vb', () => {
    const va = Float64Array.of(1, 2, 3);
    expect(Array.from(momentum(va, va, 2, [1, 1, 1], 3))).toEqual([5, 7, 9]);
    const vb = Float64Array.of(1, 1, 1);
    expect(Array.from(momentum(vb, [1, 2, 3], 2, vb, 3))).toEqual([5, 7, 9]);
  });
});

// ---------------------------------------------------------------- broad phase

function randomScene(seed: number, n: number, spread: number, size: number, sharedX = false) {
  const rnd = mulberry32(seed);
  const boxes = new Float64Array(6 * n);
  const groups = new Uint32Array(n);
  const masks = new Uint32Array(n);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 3; k++) {
      const lo = sharedX && k === 0 ? 0 : rnd() * spread;
      // some boxes get integer corners so exactly touching boxes occur
      const s = rnd() < 0.2 ? Math.round(rnd() * size) : rnd() * size;
      boxes[6 * i + k] = rnd() < 0.2 ? Math.round(lo) : lo;
      boxes[6 * i + 3 + k] = sharedX && k === 0 ? 1 : boxes[6 * i + k] + s;
    }
    groups[i] = 1 << Math.floor(rnd() * 4);
    masks[i] = rnd() < 0.1 ? 0 : (Math.floor(rnd() * 16) | 1) >>> 0;
  }
  return { boxes, groups, masks };
}

function oraclePairs(boxes: Float64Array, groups: Uint32Array, masks: Uint32Array): number[] {
  const out: number[] = [];
  const n = boxes.length / 6;
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      const ok = (masks[i] & groups[j]) !== 0 && (masks[j] & groups[i]) !== 0;
      const a = boxes.subarray(6 * i, 6 * i + 6);
      const b = boxes.subarray(6 * j, 6 * j + 6);
      if (ok && aabbOverlap(a.subarray(0, 3), a.subarray(3), b.subarray(0, 3), b.subarray(3))) out.push(i, j);
    }
  }
  return out;
}

const newStats = (): BroadPhaseStats => ({ pairsConsidered: -1, maskRejects: -1, boxTests: -1, pairs: -1 });

describe('broadPhasePairs', () => {
  it('fixed case: touching boxes pair, groups filter, output sorted by i then j', () => {
    // 0 and 2 touch on x; 1 overlaps both but its group is masked out by 2
    const boxes = Float64Array.of(0, 0, 0, 1, 1, 1, 0.5, 0, 0, 1.5, 1, 1, 1, 0, 0, 2, 1, 1, 5, 5, 5, 6, 6, 6);
    const groups = Uint32Array.of(1, 2, 1, 1);
    const masks = Uint32Array.of(3, 3, 1, 3);
    for (const method of ['brute', 'sap'] as const) {
      const stats = newStats();
      expect(Array.from(broadPhasePairs(boxes, groups, masks, method, stats))).toEqual([0, 1, 0, 2]);
      expect(stats.pairs).toBe(2);
      expect(stats.maskRejects).toBe(1); // (1, 2): 2's mask excludes 1's group
      // brute looks at all 6 pairs; the sweep only at (0, 1), (0, 2), (1, 2), whose x intervals overlap
      expect(stats.pairsConsidered).toBe(method === 'brute' ? 6 : 3);
      expect(stats.boxTests).toBe(method === 'brute' ? 5 : 2);
    }
  });
  it('empty and single inputs give no pairs', () => {
    for (const method of ['brute', 'sap'] as const) {
      expect(broadPhasePairs(new Float64Array(0), [], [], method).length).toBe(0);
      expect(broadPhasePairs([0, 0, 0, 1, 1, 1], [1], [1], method).length).toBe(0);
    }
  });
  it('bad input → RangeError with a clear message', () => {
    const b = [0, 0, 0, 1, 1, 1];
    expect(() => broadPhasePairs([0, 0, 0, 1, 1], [1], [1], 'sap')).toThrow(/multiple|6 numbers/);
    expect(() => broadPhasePairs([2, 0, 0, 1, 1, 1], [1], [1], 'sap')).toThrow(/min > max/);
    expect(() => broadPhasePairs([0, NaN, 0, 1, 1, 1], [1], [1], 'brute')).toThrow(/non-finite/);
    expect(() => broadPhasePairs([0, 0, 0, 1, 1, Infinity], [1], [1], 'brute')).toThrow(RangeError);
    expect(() => broadPhasePairs(b, [1, 1], [1], 'brute')).toThrow(/groups/);
    expect(() => broadPhasePairs(b, [1], [], 'sap')).toThrow(/masks/);
    expect(() => broadPhasePairs(b, [1.5], [1], 'sap')).toThrow(/32-bit/);
    expect(() => broadPhasePairs(b, [1], [1], 'bvh' as never)).toThrow(/method/);
  });
  const cases = [
    { name: 'sparse', n: 300, spread: 100, size: 6, sharedX: false },
    { name: 'dense', n: 120, spread: 10, size: 5, sharedX: false },
    { name: 'all boxes sharing one x interval (sweep and prune worst case)', n: 80, spread: 10, size: 3, sharedX: true },
  ];
  for (const c of cases) {
    for (const seed of [SEED, SEED + 1, SEED + 2]) {
      it(`${c.name} (seed ${seed}): brute and sap both equal all-pairs aabbOverlap under the masks`, () => {
        const { boxes, groups, masks } = randomScene(seed, c.n, c.spread, c.size, c.sharedX);
        const expected = oraclePairs(boxes, groups, masks);
        const sb = newStats();
        const ss = newStats();
        const brute = broadPhasePairs(boxes, groups, masks, 'brute', sb);
        const sap = broadPhasePairs(boxes, groups, masks, 'sap', ss);
        expect(Array.from(brute)).toEqual(expected);
        expect(Array.from(sap)).toEqual(expected);
        const all = (c.n * (c.n - 1)) / 2;
        expect(sb.pairsConsidered).toBe(all);
        expect(sb.maskRejects + sb.boxTests).toBe(all);
        expect(ss.maskRejects + ss.boxTests).toBe(ss.pairsConsidered);
        expect(sb.pairs).toBe(expected.length / 2);
        expect(ss.pairs).toBe(expected.length / 2);
        if (c.sharedX) expect(ss.pairsConsidered).toBe(all);
        if (c.name === 'sparse') expect(ss.pairsConsidered).toBeLessThan(all / 5);
      });
    }
  }
  it(`property (seed ${SEED}): random small scenes, pairs sorted with i < j, both methods equal the oracle`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 1e9 }), fc.integer({ min: 0, max: 25 }), (seed, n) => {
        const { boxes, groups, masks } = randomScene(seed, n, 4, 2);
        const expected = oraclePairs(boxes, groups, masks);
        const sap = Array.from(broadPhasePairs(boxes, groups, masks, 'sap'));
        expect(sap).toEqual(expected);
        expect(Array.from(broadPhasePairs(boxes, groups, masks, 'brute'))).toEqual(expected);
        for (let k = 0; k < sap.length; k += 2) {
          expect(sap[k]).toBeLessThan(sap[k + 1]);
          if (k > 0) expect(sap[k - 2] * n + sap[k - 1]).toBeLessThan(sap[k] * n + sap[k + 1]);
        }
      }),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- tunnelling

/** Monte Carlo agreement within 4 standard errors (plus a hair for p ≈ 0 or 1). */
function expectWithinSampling(rate: number, p: number, trials: number): void {
  const sigma = Math.sqrt((p * (1 - p)) / trials);
  expect(Math.abs(rate - p)).toBeLessThanOrEqual(4 * sigma + 1e-12);
}

describe('missProbability and the discrete detector', () => {
  it('max(0, 1 − (2r + h)/(v dt)); 0 for v = 0 or dt = 0', () => {
    expect(missProbability(0.1, 0.2, 10, 0.1)).toBeCloseTo(0.6, 15);
    expect(missProbability(0.1, 0.2, -10, 0.1)).toBeCloseTo(0.6, 15); // either direction
    expect(missProbability(0.1, 0.2, 4, 0.1)).toBe(0);
    expect(missProbability(0.1, 0.2, 0, 0.1)).toBe(0);
    expect(missProbability(0.1, 0.2, 10, 0)).toBe(0);
    expect(missProbability(0, 0, 10, 0.1)).toBe(1); // a point against a plane: caught with probability 0
    expect(tunnelSpeed(0.1, 0.2, 0.1)).toBeCloseTo(4, 12);
    expect(() => missProbability(-1, 0, 1, 1)).toThrow(RangeError);
    expect(() => missProbability(1, 0, NaN, 1)).toThrow(RangeError);
    expect(() => missProbability(1, -0.5, 1, 1)).toThrow(RangeError);
  });
  it('discreteHit: first overlapping sample, either direction, within the steps, or −1', () => {
    // ball r = 0.5 from x = 0 at 1 per step; slab [3, 3.5]: overlap for x ∈ [2.5, 4]
    expect(discreteHit(0, 1, 1, 0.5, 3, 0.5, 10)).toBe(3);
    expect(discreteHit(0, 1, 1, 0.5, 3, 0.5, 2)).toBe(-1); // stops short
    expect(discreteHit(0, 1, 1, 0.5, 3, 0.5, 3)).toBe(3); // the last sample counts
    expect(discreteHit(10, -1, 1, 0.5, 3, 0.5, 10)).toBe(6); // x = 4 touches
    expect(discreteHit(0, 5, 1, 0.5, 3, 0.5, 10)).toBe(-1); // 0, 5: jumps it
    expect(discreteHit(3, 0, 1, 0.5, 3, 0.5, 10)).toBe(0);
    expect(discreteHit(0, 0, 1, 0.5, 3, 0.5, 10)).toBe(-1);
    expect(discreteHit(5, 1, 1, 0.5, 3, 0.5, 10)).toBe(-1); // moving away
    expect(() => discreteHit(0, 1, 1, 0.5, 3, 0.5, 1.5)).toThrow(RangeError);
    expect(() => discreteHit(NaN, 1, 1, 0.5, 3, 0.5, 1)).toThrow(RangeError);
  });
  it(`property (seed ${SEED}): discreteHit equals stepping sample by sample`, () => {
    const small = fc.double({ min: -5, max: 5, noNaN: true });
    fc.assert(
      fc.property(small, small, fc.double({ min: 0, max: 2, noNaN: true }), rad, small, rad, fc.integer({ min: 0, max: 40 }), (x0, v, dt, r, w, h, steps) => {
        let expected = -1;
        for (let k = 0; k <= steps; k++) {
          const x = x0 + k * (v * dt);
          if (x >= w - r && x <= w + h + r) {
            expected = k;
            break;
          }
          if (v * dt === 0) break;
        }
        expect(discreteHit(x0, v, dt, r, w, h, steps)).toBe(expected);
      }),
      FC_PARAMS,
    );
  });
  it('discreteMissRate agrees with missProbability within 4σ (20,000 seeded trials each)', () => {
    const trials = 20000;
    const random = createRandom(SEED);
    for (const [r, h, v, dt] of [
      [0.1, 0.2, 10, 0.1],
      [0.05, 0.02, 30, 1 / 60],
      [0.1, 0.2, 3.5, 0.1],
      [0.01, 0, 100, 0.05],
    ]) {
      const rate = discreteMissRate(r, h, v, dt, trials, () => random.next());
      expectWithinSampling(rate, missProbability(r, h, v, dt), trials);
    }
    expect(discreteMissRate(0.1, 0.2, 0, 0.1, 10, () => random.next())).toBe(0);
    expect(() => discreteMissRate(0.1, 0.2, 1, 0.1, 0, () => random.next())).toThrow(RangeError);
  });
});

describe('the adaptive rule (refine when 0 < s < e)', () => {
  const run = createTunnelRun();
  it('refines in the band and then catches the ball', () => {
    // r = 0.5, slab [10, 10.2]: overlap for x ∈ [9.5, 10.7]; e = 1, coarse step 0.9, fine 0.09
    adaptiveSteps(run, 0, 9, 0.1, 0.5, 10, 0.2, 1, 10, 100);
    expect(run.hit).toBe(true);
    expect(run.tunnelled).toBe(false);
    // coarse samples 0, 0.9, …, 8.1, 9.0 (s = 0.5 < e), then fine from 9.0 to 9.54
    expect(run.samples).toBe(11 + 6);
    expect(run.position).toBeGreaterThanOrEqual(9.5);
    expect(run.position).toBeLessThanOrEqual(9.5 + 0.09 + 1e-12);
  });
  it('a step longer than e + 2r + h jumps band and slab: the rule never refines', () => {
    // coarse step 2.8 > e + L = 1 + 1.2: samples at 0, 2.8, 5.6, 8.4 (s = 1.1 ≥ e), 11.2 (beyond)
    adaptiveSteps(run, 0, 28, 0.1, 0.5, 10, 0.2, 1, 10, 100);
    expect(run.hit).toBe(false);
    expect(run.tunnelled).toBe(true);
    expect(run.samples).toBe(5);
  });
  it('stops at the end of the time budget without a verdict, and never hangs', () => {
    adaptiveSteps(run, 0, 1, 0.1, 0.5, 10, 0.2, 1, 10, 5);
    expect(run).toMatchObject({ hit: false, tunnelled: false, samples: 6 });
    expect(adaptiveSteps(run, 0, 0, 0.1, 0.5, 10, 0.2, 1, 10, 5).samples).toBe(1);
    expect(adaptiveSteps(run, 1e9, -1e-9, 1, 0, 0, 0, 0, 1, 1e12).samples).toBeLessThanOrEqual(MAX_TUNNEL_SAMPLES);
    expect(() => adaptiveSteps(run, 0, 1, 0.1, 0.5, 10, 0.2, 1, 0, 5)).toThrow(/refine/);
    expect(() => adaptiveSteps(run, 0, 1, 0.1, 0.5, 10, 0.2, -1, 2, 5)).toThrow(/band/);
  });
  it('closed form: refine = 1 is plain sampling; δ ≤ L gives max(0, 1 − (L + e)/D)', () => {
    for (const v of [1, 5, 10, 40]) {
      expect(adaptiveMissProbability(0.1, 0.2, v, 0.1, 0.5, 1)).toBeCloseTo(missProbability(0.1, 0.2, v, 0.1), 14);
      expect(adaptiveMissProbability(0.1, 0.2, v, 0.1, 0, 8)).toBeCloseTo(missProbability(0.1, 0.2, v, 0.1), 14);
    }
    // L = 0.4, e = 0.5, D = 2, δ = 0.2 ≤ L
    expect(adaptiveMissProbability(0.1, 0.2, 20, 0.1, 0.5, 10)).toBeCloseTo(1 - 0.9 / 2, 14);
    expect(adaptiveMissProbability(0.1, 0.2, 8, 0.1, 0.5, 10)).toBe(0);
    expect(adaptiveMissProbability(0.1, 0.2, 0, 0.1, 0.5, 10)).toBe(0);
    // D = 0.5 < e = 0.9, δ = 0.5 > L = 0.1: misses unless s mod 0.5 ≥ 0.4 on [0.4, 0.9)
    expect(adaptiveMissProbability(0.05, 0, 5, 0.1, 0.9, 1)).toBeCloseTo(0.8, 14);
  });
  it('Monte Carlo agrees with the closed form within 4σ, also where refined steps can jump the slab (δ > L)', () => {
    const trials = 20000;
    const random = createRandom(SEED + 7);
    for (const [r, h, v, dt, e, refine] of [
      [0.1, 0.2, 20, 0.1, 0.5, 10], // δ ≤ L
      [0.1, 0.2, 8, 0.1, 0.5, 10], // never misses
      [0.05, 0.0, 30, 0.1, 1.3, 4], // δ = 0.75 > L = 0.1, e not a multiple of δ
      [0.05, 0.1, 12, 0.1, 0.9, 2], // D = 1.2 < e + L
      [0.02, 0.01, 50, 0.05, 0.2, 3], // D ≫ e
      [0.05, 0.0, 5, 0.1, 0.9, 1], // D = 0.5 < e, no refinement: P = 0.8
    ]) {
      const p = adaptiveMissProbability(r, h, v, dt, e, refine);
      const rate = adaptiveMissRate(r, h, v, dt, e, refine, trials, () => random.next());
      expectWithinSampling(rate, p, trials);
    }
  });
  it('tunnels above the predicted speed (2r + h + e)/dt, never below it', () => {
    const [r, h, dt, e, refine] = [0.1, 0.2, 0.1, 0.5, 10];
    const vStar = tunnelSpeed(r, h, dt, e); // 9 with δ = vdt/10 ≤ L up to v = 40
    expect(vStar).toBeCloseTo(9, 12);
    const random = createRandom(SEED + 11);
    const rand = () => random.next();
    for (const v of [2, 5, 8, 8.9]) expect(adaptiveMissRate(r, h, v, dt, e, refine, 2000, rand)).toBe(0);
    for (const v of [9.5, 12, 20]) expect(adaptiveMissRate(r, h, v, dt, e, refine, 2000, rand)).toBeGreaterThan(0);
  });
});

describe('conservative advancement', () => {
  const run = createTunnelRun();
  it('Δt = distance / closing speed bound; 0 in contact, Infinity when not closing', () => {
    expect(conservativeAdvance(3, 1.5)).toBe(2);
    expect(conservativeAdvance(0, 1)).toBe(0);
    expect(conservativeAdvance(-1, 1)).toBe(0);
    expect(conservativeAdvance(1, 0)).toBe(Infinity);
    expect(conservativeAdvance(1, -2)).toBe(Infinity);
    expect(() => conservativeAdvance(NaN, 1)).toThrow(RangeError);
    expect(() => conservativeAdvance(1, NaN)).toThrow(RangeError);
  });
  it('with the exact speed as bound it lands on the slab in one step from within a frame', () => {
    conservativeSteps(run, 0, 28, 0.1, 0.5, 10, 0.2, 28, 1e-9, 100);
    expect(run.hit).toBe(true);
    // frames of 2.8 to 8.4, then one step of the gap 1.1 to the face
    expect(run.samples).toBe(5);
    expect(Math.abs(run.position - 9.5)).toBeLessThanOrEqual(1e-9);
  });
  it('a bound k·|v| costs ln(gap/tol)/ln(k/(k−1)) steps (k = 2: log₂)', () => {
    conservativeSteps(run, 0, 1, 1000, 0, 1, 0, 2, 1e-6, 1); // gap 1 halves each step
    expect(run.hit).toBe(true);
    expect(run.samples).toBe(1 + Math.ceil(Math.log2(1 / 1e-6)));
    expect(() => conservativeSteps(run, 0, 2, 0.1, 0.5, 10, 0.2, 1, 1e-9, 5)).toThrow(/speedBound/);
    expect(() => conservativeSteps(run, 0, 2, 0.1, 0.5, 10, 0.2, 2, 0, 5)).toThrow(/tol/);
  });
  it(`never tunnels over a seeded range of speeds and phases (seed ${SEED}); the adaptive rule does`, () => {
    const rnd = mulberry32(SEED);
    const [r, h, dt, e, refine] = [0.05, 0.02, 1 / 60, 0.1, 8];
    let adaptiveMisses = 0;
    let maxSamples = 0;
    for (let n = 0; n < 2000; n++) {
      const v = 1 + rnd() * 999; // up to 1000 units/s: 16.7 units a frame against a 0.12 slab
      const x0 = -r - e - rnd() * 20;
      const steps = Math.ceil((-x0 + 1) / (v * dt)) + 2;
      const bound = v * (1 + rnd() * 3);
      conservativeSteps(run, x0, v, dt, r, 0, h, bound, 1e-9, steps);
      expect(run.tunnelled).toBe(false);
      expect(run.hit).toBe(true);
      maxSamples = Math.max(maxSamples, run.samples - steps);
      adaptiveSteps(run, x0, v, dt, r, 0, h, e, refine, steps);
      if (run.tunnelled) adaptiveMisses++;
    }
    expect(adaptiveMisses).toBeGreaterThan(1000);
    expect(maxSamples).toBeLessThan(100); // the contact costs a bounded number of extra samples
  });
  it('the time of contact it reports matches the continuous answer', () => {
    conservativeSteps(run, -3, 2, 0.5, 0.25, 1, 0.5, 3, 1e-12, 10);
    // the ball touches at x = 0.75: t = 1.875
    expect(run.time).toBeCloseTo(1.875, 9);
  });
});

describe('continuousHit1D', () => {
  it('time of impact within the step through the face met first; 0 inside; Infinity when clear', () => {
    // overlap for x ∈ [9.5, 10.7]; one step of 28 × 0.1 from 8.4
    expect(continuousHit1D(8.4, 28, 0.1, 0.5, 10, 0.2)).toBeCloseTo(1.1 / 2.8, 15);
    expect(continuousHit1D(12, -28, 0.1, 0.5, 10, 0.2)).toBeCloseTo(1.3 / 2.8, 15);
    expect(continuousHit1D(10, 28, 0.1, 0.5, 10, 0.2)).toBe(0);
    expect(continuousHit1D(0, 28, 0.1, 0.5, 10, 0.2)).toBe(Infinity);
    expect(continuousHit1D(11, 28, 0.1, 0.5, 10, 0.2)).toBe(Infinity);
    expect(continuousHit1D(0, 0, 0.1, 0.5, 10, 0.2)).toBe(Infinity);
  });
  it(`property (seed ${SEED}): equals sweptSpherePlane against the face it approaches`, () => {
    const small = fc.double({ min: -20, max: 20, noNaN: true });
    fc.assert(
      fc.property(small, small, rad, small, rad, (x0, v, r, w, h) => {
        const tau = continuousHit1D(x0, v, 0.1, r, w, h);
        const x1 = x0 + v * 0.1;
        const same = (a: number, b: number) => (a === Infinity || b === Infinity ? a === b : Math.abs(a - b) <= 1e-9);
        if (x0 < w - r) expect(same(tau, sweptSpherePlane([x0, 0, 0], [x1, 0, 0], r, [1, 0, 0], w))).toBe(true);
        else if (x0 > w + h + r) expect(same(tau, sweptSpherePlane([x0, 0, 0], [x1, 0, 0], r, [1, 0, 0], w + h))).toBe(true);
        else expect(tau).toBe(0);
        expect(Number.isNaN(tau)).toBe(false);
      }),
      FC_PARAMS,
    );
  });
});
