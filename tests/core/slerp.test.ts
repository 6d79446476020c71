import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quat as glQuat } from 'gl-matrix';
import { Quaternion } from 'three';
import * as Q from '../../src/core/quaternion';
import {
  PARALLEL_EPSILON,
  SLERP_NLERP_THRESHOLD,
  angleTurned,
  angularSpeed,
  arcPlaneCoords,
  interpolate,
  lerp,
  nlerp,
  slerp,
  slerpBranch,
  slerpOmega,
  type InterpolationMethod,
} from '../../src/core/slerp';
import { EPS32, EPS64, FC_PARAMS, SEED, expectClose, maxAbsDiff } from '../helpers/tolerance';
import { mulberry32 } from '../helpers/rng';
import { shoemake, unitQuatArb } from '../helpers/quat';

// ---------------------------------------------------------------- helpers

const unit01 = fc.double({ min: 0, max: 1, noNaN: true });
const unitQuat = unitQuatArb;
/** Pairs of unit quaternions not (anti)parallel, so the plane through them is well defined. */
const generalPair = fc.tuple(unitQuat, unitQuat).filter(([a, b]) => Math.abs(Q.dot(a, b)) < 1 - 1e-6);
const tArb = fc.double({ min: 0, max: 1, noNaN: true });

const rng = mulberry32(SEED);
const randomUnitQuat = () => shoemake(rng(), rng(), rng());
const neg = (q: ArrayLike<number>) => Q.scale(Q.create(), q, -1) as Float64Array;
const rotDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.min(maxAbsDiff(a, b), maxAbsDiff(a, neg(b)));

/**
 * Exact oracle for b = a · r(n, θ): the slerp from a to b at t is a · r(n, tθ)
 * (the great arc is a one-parameter group through a), no dot product needed.
 */
function arcOracle(a: ArrayLike<number>, n: number[], theta: number, t: number): Float64Array {
  return Q.multiply(Q.create(), a, Q.fromAxisAngle(Q.create(), n, t * theta)) as Float64Array;
}

/** Orthonormal basis (e0, e1) of span(a, b) by Gram–Schmidt (test-side oracle). */
function planeBasis(a: ArrayLike<number>, b: ArrayLike<number>): [Float64Array, Float64Array] {
  const e0 = Q.normalize(Q.create(), a) as Float64Array;
  const d = Q.dot(e0, b);
  const r = Float64Array.of(b[0] - d * e0[0], b[1] - d * e0[1], b[2] - d * e0[2], b[3] - d * e0[3]);
  return [e0, Q.normalize(Q.create(), r) as Float64Array];
}

const methods: InterpolationMethod[] = ['lerp', 'nlerp', 'slerp'];

// ---------------------------------------------------------------- lerp

describe('lerp (raw chord)', () => {
  it('is (1 − t) a + t b, not normalized; exact at the ends', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromValues(1, 0, 0, 0);
    const out = Q.create();
    expect(lerp(out, a, b, 0.5)).toBe(out);
    expect(Array.from(out)).toEqual([0.5, 0, 0, 0.5]);
    expect(Q.norm(out)).toBeCloseTo(Math.SQRT1_2, 15);
    expect(Array.from(lerp(out, a, b, 0))).toEqual([0, 0, 0, 1]);
    expect(Array.from(lerp(out, a, b, 1))).toEqual([1, 0, 0, 0]);
  });
  it('never flips b (a·b < 0 passes near the origin)', () => {
    const a = randomUnitQuat();
    const out = lerp(Q.create(), a, neg(a), 0.5);
    expectClose(out, [0, 0, 0, 0], EPS64);
  });
  it('aliasing out === a and out === b; inputs unchanged', () => {
    const a0 = randomUnitQuat();
    const b0 = randomUnitQuat();
    const expected = lerp(Q.create(), a0, b0, 0.3);
    const a = Float64Array.from(a0);
    const b = Float64Array.from(b0);
    lerp(a, a, b, 0.3);
    expectClose(a, expected, 0);
    expectClose(b, b0, 0);
    const a2 = Float64Array.from(a0);
    const b2 = Float64Array.from(b0);
    lerp(b2, a2, b2, 0.3);
    expectClose(b2, expected, 0);
    expectClose(a2, a0, 0);
  });
});

// ---------------------------------------------------------------- nlerp

describe('nlerp', () => {
  it('exact at t = 0 and t = 1 (b or −b)', () => {
    const a = randomUnitQuat();
    const b = randomUnitQuat();
    expect(Array.from(nlerp(Q.create(), a, b, 0))).toEqual(Array.from(a));
    const end = nlerp(Q.create(), a, b, 1);
    expect(Array.from(end)).toEqual(Array.from(Q.dot(a, b) < 0 ? neg(b) : b));
    expect(Array.from(nlerp(Q.create(), a, b, 1, false))).toEqual(Array.from(b));
  });
  it('is the normalized chord, with the shortest-path flip', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromValues(0, 0, -0.6, -0.8); // a·b < 0
    const out = nlerp(Q.create(), a, b, 0.5);
    expectClose(out, Q.normalize(Q.create(), [0, 0, 0.3, 0.9]));
    const long = nlerp(Q.create(), a, b, 0.5, false);
    expectClose(long, Q.normalize(Q.create(), [0, 0, -0.3, 0.1]));
  });
  it('a = b gives a for every t; a = −b with the flip gives a', () => {
    const a = randomUnitQuat();
    for (const t of [0, 0.25, 0.5, 1]) {
      expectClose(nlerp(Q.create(), a, a, t), a, EPS64);
      expectClose(nlerp(Q.create(), a, neg(a), t), a, EPS64);
    }
  });
  it('a = −b without the flip: the chord passes through 0 at t = ½ → returns a (documented), no NaN', () => {
    const a = randomUnitQuat();
    expectClose(nlerp(Q.create(), a, neg(a), 0.5, false), a, 0);
    expectClose(nlerp(Q.create(), a, neg(a), 0.25, false), a, EPS64);
    expectClose(nlerp(Q.create(), a, neg(a), 0.75, false), neg(a), EPS64);
  });
  it('NaN input → RangeError', () => {
    expect(() => nlerp(Q.create(), [NaN, 0, 0, 1], [0, 0, 0, 1], 0.5)).toThrow(RangeError);
  });
  it('aliasing out === a and out === b; inputs unchanged', () => {
    const a0 = randomUnitQuat();
    const b0 = randomUnitQuat();
    const expected = nlerp(Q.create(), a0, b0, 0.3);
    const a = Float64Array.from(a0);
    const b = Float64Array.from(b0);
    nlerp(a, a, b, 0.3);
    expectClose(a, expected, 0);
    expectClose(b, b0, 0);
    const a2 = Float64Array.from(a0);
    const b2 = Float64Array.from(b0);
    nlerp(b2, a2, b2, 0.3);
    expectClose(b2, expected, 0);
    expectClose(a2, a0, 0);
  });
  it(`property (seed ${SEED}): unit result, on the great arc, same direction as the chord`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
        const out = nlerp(Q.create(), a, b, t);
        expect(Math.abs(Q.norm(out) - 1)).toBeLessThan(EPS64);
        const chord = interpolate(Q.create(), 'lerp', a, b, t);
        if (Q.norm(chord) > 1e-6) expectClose(out, Q.normalize(Q.create(), chord), EPS64);
      }),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- slerp

describe('slerp', () => {
  it('90° about z: halfway is 45° about z', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 2);
    const out = Q.create();
    expect(slerp(out, a, b, 0.5)).toBe(out);
    expectClose(out, Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 4), EPS64);
    expectClose(slerp(out, a, b, 0.25), Q.fromAxisAngle(Q.create(), [0, 0, 1], Math.PI / 8), EPS64);
  });
  it('exact at t = 0 (a) and t = 1 (b, or −b after the flip)', () => {
    for (let i = 0; i < 20; i++) {
      const a = randomUnitQuat();
      const b = randomUnitQuat();
      expect(Array.from(slerp(Q.create(), a, b, 0))).toEqual(Array.from(a));
      const flip = Q.dot(a, b) < 0;
      expect(Array.from(slerp(Q.create(), a, b, 1))).toEqual(Array.from(flip ? neg(b) : b));
      expect(Array.from(slerp(Q.create(), a, b, 1, false))).toEqual(Array.from(b));
      expect(Array.from(slerp(Q.create(), a, b, 0, false))).toEqual(Array.from(a));
    }
  });
  it('a = b: stays at a', () => {
    const a = randomUnitQuat();
    for (const t of [0, 0.3, 0.5, 1]) expectClose(slerp(Q.create(), a, a, t), a, EPS64);
  });
  it('a = −b with the shortest path: the same orientation, stays at a', () => {
    const a = randomUnitQuat();
    for (const t of [0, 0.3, 0.5, 1]) expectClose(slerp(Q.create(), a, neg(a), t), a, EPS64);
  });
  it('a = −b without the shortest path: a documented full turn a·(cos πt, sin πt ẑ), never NaN', () => {
    const a = randomUnitQuat();
    const b = neg(a);
    for (const t of [0.1, 0.25, 0.5, 0.75, 0.9]) {
      const out = slerp(Q.create(), a, b, t, false);
      expect(out.every((c) => Number.isFinite(c))).toBe(true);
      expect(Math.abs(Q.norm(out) - 1)).toBeLessThan(EPS64);
      expectClose(out, Q.multiply(Q.create(), a, [0, 0, Math.sin(Math.PI * t), Math.cos(Math.PI * t)]), EPS64);
      // constant speed along that arc: 4D angle πt from a
      expect(Math.abs(Math.acos(Math.max(-1, Math.min(1, Q.dot(a, out)))) - Math.PI * t)).toBeLessThan(1e-7);
    }
    expect(Math.abs(Q.dot(a, slerp(Q.create(), a, b, 0.5, false)))).toBeLessThan(EPS64);
    expect(Array.from(slerp(Q.create(), a, b, 1, false))).toEqual(Array.from(b));
  });
  it('nearly antipodal without the shortest path follows the unique long arc', () => {
    const a = randomUnitQuat();
    const n = [0.6, 0, 0.8];
    for (const theta of [2 * Math.PI - 1e-4, 2 * Math.PI - 1e-7]) {
      const b = arcOracle(a, n, theta, 1); // a·b = cos(θ/2) ≈ −1
      expect(Q.dot(a, b)).toBeLessThan(-1 + SLERP_NLERP_THRESHOLD);
      for (const t of [0.2, 0.5, 0.8]) {
        const out = slerp(Q.create(), a, b, t, false);
        // conditioning: round-off / |a + b|, with |a + b| ≈ (2π − θ)/2
        expectClose(out, arcOracle(a, n, theta, t), 1e-15 / (2 * Math.PI - theta) + EPS64);
      }
    }
  });
  it('nearly parallel (a·b = 1 − 1e-12): finite, unit, on the arc', () => {
    const a = randomUnitQuat();
    const n = [1, 2, -2].map((c) => c / 3);
    const theta = 2 * Math.acos(1 - 1e-12);
    const b = arcOracle(a, n, theta, 1);
    expect(Math.abs(Q.dot(a, b) - (1 - 1e-12))).toBeLessThan(1e-15);
    for (const t of [0.1, 0.5, 0.9]) {
      const out = slerp(Q.create(), a, b, t);
      expect(out.every((c) => Number.isFinite(c))).toBe(true);
      expect(Math.abs(Q.norm(out) - 1)).toBeLessThan(EPS64);
      expectClose(out, arcOracle(a, n, theta, t), EPS64);
    }
  });
  it(`around the nlerp fallback threshold (a·b = 1 − ${SLERP_NLERP_THRESHOLD} ± δ) both branches are on the arc`, () => {
    const a = randomUnitQuat();
    const n = [0, 0.6, 0.8];
    for (const d of [1 - SLERP_NLERP_THRESHOLD * 0.999, 1 - SLERP_NLERP_THRESHOLD * 1.001, 1 - 1e-4]) {
      const theta = 2 * Math.acos(d);
      const b = arcOracle(a, n, theta, 1);
      for (const t of [0.25, 0.5, 0.75]) expectClose(slerp(Q.create(), a, b, t), arcOracle(a, n, theta, t), 1e-9);
    }
  });
  it('aliasing out === a and out === b; inputs unchanged', () => {
    for (const sp of [true, false]) {
      const a0 = randomUnitQuat();
      const b0 = randomUnitQuat();
      const expected = slerp(Q.create(), a0, b0, 0.3, sp);
      const a = Float64Array.from(a0);
      const b = Float64Array.from(b0);
      slerp(a, a, b, 0.3, sp);
      expectClose(a, expected, 0);
      expectClose(b, b0, 0);
      const a2 = Float64Array.from(a0);
      const b2 = Float64Array.from(b0);
      slerp(b2, a2, b2, 0.3, sp);
      expectClose(b2, expected, 0);
      expectClose(a2, a0, 0);
    }
  });
  it(`property (seed ${SEED}): unit result for unit inputs (also without the shortest path)`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tArb, fc.boolean(), (a, b, t, sp) => {
        const out = slerp(Q.create(), a, b, t, sp);
        expect(Math.abs(Q.norm(out) - 1)).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): on the great arc: |q| = 1 and q ∈ span(a, b) at 4D angle tω`, () => {
    fc.assert(
      fc.property(generalPair, tArb, fc.boolean(), ([a, b], t, sp) => {
        const out = slerp(Q.create(), a, b, t, sp);
        const bb = sp && Q.dot(a, b) < 0 ? neg(b) : b;
        const [e0, e1] = planeBasis(a, bb);
        const c0 = Q.dot(out, e0);
        const c1 = Q.dot(out, e1);
        const inPlane = [0, 1, 2, 3].map((i) => c0 * e0[i] + c1 * e1[i]);
        expectClose(out, inPlane, EPS64);
        expect(Math.abs(c0 * c0 + c1 * c1 - 1)).toBeLessThan(EPS64);
        const omega = slerpOmega(a, b, sp);
        expect(Math.abs(Math.atan2(c1, c0) - t * omega)).toBeLessThan(1e-8);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): constant angular speed: angleTurned(slerp, t) = 2ωt = t · angleTurned(slerp, 1)`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
        const total = angleTurned('slerp', a, b, 1);
        const omega = slerpOmega(a, b);
        expect(Math.abs(total - 2 * omega)).toBeLessThan(1e-7);
        expect(Math.abs(angleTurned('slerp', a, b, t) - t * total)).toBeLessThan(1e-7);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): nlerp and slerp agree in orientation at t = 0, ½, 1`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (a, b, sp) => {
        for (const t of [0, 0.5, 1]) {
          const s = slerp(Q.create(), a, b, t, sp);
          const n = nlerp(Q.create(), a, b, t, sp);
          // without the flip and a ≈ −b the chord midpoint is ill-defined: skip that case
          if (!sp && t === 0.5 && Q.dot(a, b) < -1 + 1e-6) continue;
          expect(Q.equalsRotation(s, n, 1e-8)).toBe(true);
        }
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): symmetry slerp(a, b, t) ≡ slerp(b, a, 1 − t); b and −b give the same orientations`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
        const fwd = slerp(Q.create(), a, b, t);
        const back = slerp(Q.create(), b, a, 1 - t);
        expect(rotDiff(fwd, back)).toBeLessThan(1e-8);
        expect(rotDiff(fwd, slerp(Q.create(), a, neg(b), t))).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): matches gl-matrix quat.slerp and three slerpQuaternions (both take the shortest path)`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
        const ours = slerp(Q.create(), a, b, t);
        const gl = glQuat.slerp(new Float64Array(4), a, b, t);
        expectClose(ours, gl, EPS32);
        const th = new Quaternion().slerpQuaternions(
          new Quaternion(a[0], a[1], a[2], a[3]),
          new Quaternion(b[0], b[1], b[2], b[3]),
          t,
        );
        expectClose(ours, [th.x, th.y, th.z, th.w], EPS32);
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): exact oracle a·r(n, tθ) for b = a·r(n, θ), θ in (0, π]`, () => {
    fc.assert(
      fc.property(
        unitQuat,
        fc.tuple(unit01, unit01),
        fc.double({ min: 1e-9, max: Math.PI, noNaN: true }),
        tArb,
        (a, [u, v], theta, t) => {
          const z = 2 * u - 1;
          const r = Math.sqrt(1 - z * z);
          const n = [r * Math.cos(2 * Math.PI * v), r * Math.sin(2 * Math.PI * v), z];
          const b = arcOracle(a, n, theta, 1);
          expectClose(slerp(Q.create(), a, b, t), arcOracle(a, n, theta, t), EPS64);
        },
      ),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- ω

describe('slerpOmega', () => {
  it('is the 4D angle, half the rotation angle', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromAxisAngle(Q.create(), [0, 1, 0], 1.2); // rotation by 1.2 rad
    expect(slerpOmega(a, b)).toBeCloseTo(0.6, 14);
    expect(slerpOmega(a, a)).toBe(0);
    expect(slerpOmega(a, neg(a))).toBe(0);
    expect(slerpOmega(a, neg(a), false)).toBeCloseTo(Math.PI, 14);
    expect(slerpOmega(a, neg(b), false)).toBeCloseTo(Math.PI - 0.6, 14);
  });
  it('clamps a dot product that round-off pushed beyond 1', () => {
    expect(slerpOmega([0, 0, 0, 1 + 1e-15], [0, 0, 0, 1])).toBe(0);
    expect(slerpOmega([0, 0, 0, 1 + 1e-15], [0, 0, 0, -1], false)).toBe(Math.PI);
  });
  it(`property (seed ${SEED}): 2ω = angleBetween, ω in [0, π/2]`, () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const w = slerpOmega(a, b);
        expect(w).toBeGreaterThanOrEqual(0);
        expect(w).toBeLessThanOrEqual(Math.PI / 2);
        expect(Math.abs(2 * w - Q.angleBetween(a, b))).toBeLessThan(1e-7);
        expect(Math.abs(slerpOmega(a, b, false) - Math.acos(Math.max(-1, Math.min(1, Q.dot(a, b)))))).toBe(0);
      }),
      FC_PARAMS,
    );
  });
});

// ---------------------------------------------------------------- plots

describe('interpolate', () => {
  it('dispatches to slerp / nlerp; lerp flips b with the shortest path', () => {
    const a = randomUnitQuat();
    let b = randomUnitQuat();
    if (Q.dot(a, b) > 0) b = neg(b);
    const t = 0.37;
    expectClose(interpolate(Q.create(), 'slerp', a, b, t), slerp(Q.create(), a, b, t), 0);
    expectClose(interpolate(Q.create(), 'nlerp', a, b, t, false), nlerp(Q.create(), a, b, t, false), 0);
    expectClose(interpolate(Q.create(), 'lerp', a, b, t), lerp(Q.create(), a, neg(b), t), EPS64);
    expectClose(interpolate(Q.create(), 'lerp', a, b, t, false), lerp(Q.create(), a, b, t), 0);
  });
  it('unknown method → RangeError', () => {
    expect(() => interpolate(Q.create(), 'cubic' as InterpolationMethod, [0, 0, 0, 1], [0, 0, 0, 1], 0.5)).toThrow(
      RangeError,
    );
  });
  it('aliasing out === a, out === b for every method', () => {
    for (const m of methods) {
      const a0 = randomUnitQuat();
      const b0 = randomUnitQuat();
      const expected = interpolate(Q.create(), m, a0, b0, 0.6);
      const a = Float64Array.from(a0);
      const b = Float64Array.from(b0);
      interpolate(a, m, a, b, 0.6);
      expectClose(a, expected, 0);
      expectClose(b, b0, 0);
      const b2 = Float64Array.from(b0);
      interpolate(b2, m, a0, b2, 0.6);
      expectClose(b2, expected, 0);
    }
  });
});

describe('angleTurned', () => {
  it('90° about x: slerp turns 2ωt; nlerp lags at t = ¼ and catches up at ½', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromAxisAngle(Q.create(), [1, 0, 0], Math.PI / 2);
    expect(angleTurned('slerp', a, b, 0.25)).toBeCloseTo(Math.PI / 8, 14);
    expect(angleTurned('nlerp', a, b, 0.5)).toBeCloseTo(Math.PI / 4, 14);
    expect(angleTurned('nlerp', a, b, 0.25)).toBeLessThan(Math.PI / 8 - 1e-3);
    expect(angleTurned('nlerp', a, b, 0.75)).toBeGreaterThan((3 * Math.PI) / 8 + 1e-3);
    expect(angleTurned('lerp', a, b, 0.25)).toBeCloseTo(angleTurned('nlerp', a, b, 0.25), 14);
    for (const m of methods) {
      expect(angleTurned(m, a, b, 0)).toBe(0);
      expect(angleTurned(m, a, b, 1)).toBeCloseTo(Math.PI / 2, 14);
    }
  });
  it('without the shortest path the orientation distance folds back past π', () => {
    const a = Q.fromValues(0, 0, 0, 1);
    const b = Q.fromAxisAngle(Q.create(), [0, 0, 1], 1.5 * Math.PI); // a·b < 0
    expect(angleTurned('slerp', a, b, 1, false)).toBeCloseTo(Math.PI / 2, 14);
    expect(angleTurned('slerp', a, b, 0.5, false)).toBeCloseTo(0.75 * Math.PI, 14);
    expect(angleTurned('slerp', a, b, 0.5)).toBeCloseTo(Math.PI / 4, 14);
  });
  it(`property (seed ${SEED}): nlerp/lerp turn the same total as slerp and are ordered (behind before ½, ahead after)`, () => {
    fc.assert(
      fc.property(generalPair, fc.double({ min: 0.01, max: 0.49, noNaN: true }), ([a, b], t) => {
        const s = angleTurned('slerp', a, b, t);
        const n = angleTurned('nlerp', a, b, t);
        expect(n).toBeLessThanOrEqual(s + 1e-12);
        expect(angleTurned('nlerp', a, b, 1 - t)).toBeGreaterThanOrEqual(angleTurned('slerp', a, b, 1 - t) - 1e-12);
        expect(Math.abs(angleTurned('lerp', a, b, t) - n)).toBeLessThan(EPS64);
        expect(Math.abs(angleTurned('nlerp', a, b, 1) - angleTurned('slerp', a, b, 1))).toBeLessThan(EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('angularSpeed', () => {
  const a = Q.fromValues(0, 0, 0, 1);
  const b = Q.fromAxisAngle(Q.create(), [0, 1, 0], 2); // ω = 1
  it('slerp: constant 2ω', () => {
    for (const t of [0, 0.2, 0.5, 1]) expect(angularSpeed('slerp', a, b, t)).toBeCloseTo(2, 14);
  });
  it('nlerp: 2 sin ω at the ends, 4 tan(ω/2) > 2ω in the middle; lerp the same', () => {
    expect(angularSpeed('nlerp', a, b, 0)).toBeCloseTo(2 * Math.sin(1), 14);
    expect(angularSpeed('nlerp', a, b, 1)).toBeCloseTo(2 * Math.sin(1), 14);
    expect(angularSpeed('nlerp', a, b, 0.5)).toBeCloseTo(4 * Math.tan(0.5), 14);
    expect(angularSpeed('nlerp', a, b, 0.5)).toBeGreaterThan(2);
    expect(angularSpeed('lerp', a, b, 0.3)).toBe(angularSpeed('nlerp', a, b, 0.3));
  });
  it('a = ±b: no turning, 0 (not NaN)', () => {
    for (const m of methods) {
      expect(angularSpeed(m, a, a, 0.5)).toBe(0);
      expect(angularSpeed(m, a, neg(a), 0.5)).toBe(0);
    }
    expect(angularSpeed('nlerp', a, neg(a), 0.5, false)).toBe(0);
    expect(angularSpeed('slerp', a, neg(a), 0.5, false)).toBeCloseTo(2 * Math.PI, 14);
  });
  it(`property (seed ${SEED}): equals the central difference of angleTurned (h = 1e-5); integrates to the total angle`, () => {
    fc.assert(
      fc.property(generalPair, fc.double({ min: 0.01, max: 0.99, noNaN: true }), ([qa, qb], t) => {
        const h = 1e-5;
        for (const m of methods) {
          const fd = (angleTurned(m, qa, qb, t + h) - angleTurned(m, qa, qb, t - h)) / (2 * h);
          expect(Math.abs(angularSpeed(m, qa, qb, t) - fd)).toBeLessThan(1e-5);
        }
        // Simpson's rule over [0, 1] for nlerp: ∫ speed dt = 2ω
        const N = 64;
        let sum = 0;
        for (let i = 0; i <= N; i++) {
          const w = i === 0 || i === N ? 1 : i % 2 ? 4 : 2;
          sum += w * angularSpeed('nlerp', qa, qb, i / N);
        }
        expect(Math.abs(sum / (3 * N) - 2 * slerpOmega(qa, qb))).toBeLessThan(1e-5);
      }),
      FC_PARAMS,
    );
  });
});

describe('arcPlaneCoords', () => {
  it('a → (1, 0), b → (cos ω, sin ω); returns out2', () => {
    const a = randomUnitQuat();
    const b = randomUnitQuat();
    const out = new Float64Array(2);
    expect(arcPlaneCoords(out, a, b, a)).toBe(out);
    expectClose(out, [1, 0], EPS64);
    const w = slerpOmega(a, b, false);
    expectClose(arcPlaneCoords(out, a, b, b), [Math.cos(w), Math.sin(w)], EPS64);
  });
  it('degenerate a ∥ b: e1 = a·k (documented), finite; slerp’s antipodal arc lies in that plane', () => {
    const a = randomUnitQuat();
    const out = [0, 0];
    const ak = Q.multiply(Q.create(), a, [0, 0, 1, 0]);
    expectClose(arcPlaneCoords(out, a, a, ak), [0, 1], EPS64);
    expectClose(arcPlaneCoords(out, a, neg(a), neg(a)), [-1, 0], EPS64);
    const mid = slerp(Q.create(), a, neg(a), 0.3, false);
    expectClose(arcPlaneCoords(out, a, neg(a), mid), [Math.cos(0.3 * Math.PI), Math.sin(0.3 * Math.PI)], EPS64);
    expect(PARALLEL_EPSILON).toBeLessThan(1e-6);
  });
  it('a point outside the plane is projected', () => {
    const a = [0, 0, 0, 1];
    const b = [0, 0, 1, 0];
    expectClose(arcPlaneCoords([0, 0], a, b, [5, 0, 0.5, 0.25]), [0.25, 0.5], 0);
  });
  it(`property (seed ${SEED}): slerp points lie on the unit circle at angle tω; lerp points on the chord`, () => {
    fc.assert(
      fc.property(generalPair, tArb, ([a, b], t) => {
        const out = new Float64Array(2);
        const bb = Q.dot(a, b) < 0 ? neg(b) : b;
        const w = slerpOmega(a, b);
        arcPlaneCoords(out, a, bb, slerp(Q.create(), a, b, t));
        expect(Math.abs(Math.hypot(out[0], out[1]) - 1)).toBeLessThan(EPS64);
        expect(Math.abs(Math.atan2(out[1], out[0]) - t * w)).toBeLessThan(1e-8);
        arcPlaneCoords(out, a, bb, interpolate(Q.create(), 'lerp', a, b, t));
        expectClose(out, [1 - t + t * Math.cos(w), t * Math.sin(w)], EPS64);
      }),
      FC_PARAMS,
    );
  });
});

describe('slerpBranch', () => {
  const axis = [0.36, -0.48, 0.8];
  const rot = (deg: number) => Q.fromAxisAngle(Q.create(), axis, (deg * Math.PI) / 180);
  it('fixed cases: the lesson’s examples and the thresholds', () => {
    const id = Q.fromValues(0, 0, 0, 1);
    expect(slerpBranch(id, id)).toBe('nlerp-fallback');
    expect(slerpBranch(id, rot(90))).toBe('great-arc');
    expect(slerpBranch(id, rot(170))).toBe('great-arc');
    // Rotations under ≈ 0.162° (ω < ≈ 0.081°) fall back to nlerp.
    expect(slerpBranch(id, rot(0.1))).toBe('nlerp-fallback');
    expect(slerpBranch(id, rot(0.2))).toBe('great-arc');
    // 360° is −identity: with the flip it is q0 itself, without it the antipode.
    expect(slerpBranch(id, rot(360))).toBe('nlerp-fallback');
    expect(slerpBranch(id, rot(360), false)).toBe('antipodal');
    expect(slerpBranch(id, rot(359.9), false)).toBe('near-antipodal');
    expect(slerpBranch(id, rot(359.9), true)).toBe('nlerp-fallback');
    expect(slerpBranch(id, rot(300), false)).toBe('great-arc');
  });
  it('agrees with the threshold constant at the boundary', () => {
    const id = [0, 0, 0, 1];
    const w = Math.acos(1 - SLERP_NLERP_THRESHOLD);
    expect(slerpBranch(id, [Math.sin(w * 0.999), 0, 0, Math.cos(w * 0.999)])).toBe('nlerp-fallback');
    expect(slerpBranch(id, [Math.sin(w * 1.001), 0, 0, Math.cos(w * 1.001)])).toBe('great-arc');
  });
  it('does not modify its inputs', () => {
    const a = randomUnitQuat();
    const b = randomUnitQuat();
    const a0 = Array.from(a), b0 = Array.from(b);
    slerpBranch(a, b, false);
    expect(Array.from(a)).toEqual(a0);
    expect(Array.from(b)).toEqual(b0);
  });
  // Pairs b = a · r(n, θ) with θ log-uniform around the thresholds, either sign of b.
  const nearPair = fc
    .tuple(unitQuat, unitQuat, fc.double({ min: -8, max: 0, noNaN: true }), fc.boolean(), fc.boolean())
    .map(([a, n, e, far, flip]) => {
      const theta = far ? 2 * Math.PI - 10 ** e : 10 ** e;
      const b = Q.multiply(Q.create(), a, Q.fromAxisAngle(Q.create(), [n[0], n[1], n[2]], theta));
      return [a, flip ? neg(b) : b] as const;
    });
  it(`property (seed ${SEED}): the branch named is the computation slerp does`, () => {
    fc.assert(
      fc.property(fc.oneof(nearPair, fc.tuple(unitQuat, unitQuat)), fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.boolean(), ([a, b], t, sp) => {
        const out = slerp(Q.create(), a, b, t, sp);
        const branch = slerpBranch(a, b, sp);
        const sigma = sp && Q.dot(a, b) < 0 ? -1 : 1;
        const bb = sigma < 0 ? neg(b) : b;
        switch (branch) {
          case 'nlerp-fallback':
            // Exactly the same numbers as nlerp.
            expect(Array.from(out)).toEqual(Array.from(nlerp(Q.create(), a, b, t, sp)));
            break;
          case 'great-arc': {
            const w = Math.acos(Math.min(1, Math.max(-1, Q.dot(a, bb))));
            const k0 = Math.sin((1 - t) * w) / Math.sin(w);
            const k1 = Math.sin(t * w) / Math.sin(w);
            expectClose(out, [0, 1, 2, 3].map((i) => k0 * a[i] + k1 * bb[i]), 1e-7);
            break;
          }
          case 'near-antipodal':
          case 'antipodal': {
            expect(sp).toBe(false);
            expect(Q.dot(a, b)).toBeLessThan(SLERP_NLERP_THRESHOLD - 1 + 1e-15);
            // On the unit sphere, in the plane arcPlaneCoords uses, at angle tω.
            expect(Math.abs(Q.norm(out) - 1)).toBeLessThan(EPS64);
            const c = arcPlaneCoords(new Float64Array(2), a, b, out);
            const w = branch === 'antipodal' ? Math.PI : slerpOmega(a, b, false);
            expectClose(c, [Math.cos(t * w), Math.sin(t * w)], 1e-6);
            if (branch === 'antipodal') expect(rotDiff(b, neg(a))).toBeLessThan(1e-8);
            break;
          }
        }
      }),
      FC_PARAMS,
    );
  });
  it(`property (seed ${SEED}): every branch is reached by the near pairs`, () => {
    const seen = new Set<string>();
    fc.assert(
      fc.property(nearPair, fc.boolean(), ([a, b], sp) => {
        seen.add(slerpBranch(a, b, sp));
      }),
      { ...FC_PARAMS, numRuns: 400 },
    );
    seen.add(slerpBranch([0, 0, 0, 1], [0, 0, 0, -1], false));
    expect([...seen].sort()).toEqual(['antipodal', 'great-arc', 'near-antipodal', 'nlerp-fallback']);
  });
});
