import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createRandom, seedFromString } from '../../src/core/random';
import { mulberry32 } from '../helpers/rng';
import { FC_PARAMS, SEED } from '../helpers/tolerance';

/**
 * Independent oracle: mulberry32 exactly as its reference C (uint32 state,
 * wrapping arithmetic), written with BigInt instead of Math.imul and >>>.
 */
function* referenceMulberry32(seed: number): Generator<number> {
  const M = (1n << 32n) - 1n;
  let state = BigInt(seed >>> 0);
  for (;;) {
    state = (state + 0x6d2b79f5n) & M;
    let z = state;
    z = ((z ^ (z >> 15n)) * (z | 1n)) & M;
    z = (z ^ ((z + (((z ^ (z >> 7n)) * (z | 61n)) & M)) & M)) & M;
    yield Number(z ^ (z >> 14n));
  }
}

const N = 100_000;

describe('random: the reference definition', () => {
  // First outputs of the reference C implementation of mulberry32 (compiled
  // and run separately), for seeds at the edges and the tests' fixed seed.
  it.each([
    [0, [1144304738, 1416247, 958946056, 627933444, 2007157716]],
    [1, [2693262067, 11749833, 2265367787, 4213581821, 4159151403]],
    [20261214, [1973288514, 2943881255, 2931431805, 3596693604, 2545101458]],
    [0xffffffff, [3850105811, 813802916, 3073704848, 4054706436, 3630262831]],
  ])('seed %i gives the reference first outputs', (seed, expected) => {
    const r = createRandom(seed);
    expect(expected.map(() => r.nextUint32())).toEqual(expected);
  });

  it(`matches a BigInt transcription of the reference for any seed (fast-check seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0xffffffff }), (seed) => {
        const r = createRandom(seed);
        const ref = referenceMulberry32(seed);
        for (let i = 0; i < 20; i++) expect(r.nextUint32()).toBe(ref.next().value);
      }),
      { ...FC_PARAMS, numRuns: 50 },
    );
  });

  it('next() is nextUint32() / 2³², in [0, 1)', () => {
    const a = createRandom(7);
    const b = createRandom(7);
    for (let i = 0; i < 1000; i++) {
      const u = a.next();
      expect(u).toBe(b.nextUint32() / 2 ** 32);
      expect(u >= 0 && u < 1).toBe(true);
    }
  });

  it('seeds convert with >>> 0: −1 ≡ 2³² − 1, 1.9 ≡ 1, NaN ≡ 0', () => {
    const first = (s: number) => createRandom(s).nextUint32();
    expect(first(-1)).toBe(first(0xffffffff));
    expect(first(1.9)).toBe(first(1));
    expect(first(NaN)).toBe(first(0));
    expect(first(2 ** 32 + 5)).toBe(first(5));
    expect(first(1)).not.toBe(first(2));
  });

  it('tests/helpers/rng.ts mulberry32 is this generator', () => {
    const f = mulberry32(SEED);
    const r = createRandom(SEED);
    for (let i = 0; i < 100; i++) expect(f()).toBe(r.next());
  });
});

describe('random: reproducibility and checkpoints', () => {
  it('the same seed gives the same sequence; different seeds differ', () => {
    const draw = (seed: number) => {
      const r = createRandom(seed);
      return Array.from({ length: 50 }, () => r.next());
    };
    expect(draw(42)).toEqual(draw(42));
    expect(draw(42)).not.toEqual(draw(43));
  });

  it('getState / setState replays the stream from a checkpoint', () => {
    const r = createRandom(99);
    for (let i = 0; i < 17; i++) r.next();
    const saved = r.getState();
    const after = [r.next(), r.gaussian(), r.int(10), r.range(-1, 1)];
    expect(r.setState(saved)).toBe(r);
    expect([r.next(), r.gaussian(), r.int(10), r.range(-1, 1)]).toEqual(after);
    // A fresh generator given the state continues identically too.
    const s = createRandom(0).setState(saved);
    expect(s.next()).toBe(after[0]);
  });

  it('gaussian always consumes exactly two draws', () => {
    const a = createRandom(5);
    const b = createRandom(5);
    for (let i = 0; i < 100; i++) {
      a.gaussian();
      b.next();
      b.next();
      expect(a.getState()).toBe(b.getState());
    }
  });
});

describe('random: range, int, pick', () => {
  it('range stays in [min, max), and min > max gives (max, min]', () => {
    const r = createRandom(3);
    for (let i = 0; i < 10_000; i++) {
      const x = r.range(-2, 5);
      expect(x >= -2 && x < 5).toBe(true);
      const y = r.range(5, -2);
      expect(y > -2 && y <= 5).toBe(true);
    }
  });

  it('int covers {0, …, n − 1} with a chi-square fit (n = 10, 1e5 draws)', () => {
    const r = createRandom(SEED);
    const counts = new Array(10).fill(0);
    for (let i = 0; i < N; i++) counts[r.int(10)]++;
    const e = N / 10;
    const chi2 = counts.reduce((s, c) => s + (c - e) ** 2 / e, 0);
    // 9 degrees of freedom: P(χ² > 27.9) = 0.001.
    expect(chi2).toBeLessThan(27.9);
    expect(Math.min(...counts)).toBeGreaterThan(0);
  });

  it('int(1) is 0, int(2³²) is nextUint32; invalid n throws', () => {
    const r = createRandom(11);
    const s = createRandom(11);
    expect(r.int(1)).toBe(0);
    s.next();
    expect(r.int(2 ** 32)).toBe(s.nextUint32());
    for (const n of [0, -1, 1.5, NaN, Infinity, 2 ** 32 + 1]) expect(() => r.int(n)).toThrow(RangeError);
  });

  it(`int(n) < n for any n and seed (fast-check seed ${SEED})`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0xffffffff }), fc.integer({ min: 1, max: 2 ** 32 }), (seed, n) => {
        const r = createRandom(seed);
        for (let i = 0; i < 10; i++) {
          const k = r.int(n);
          expect(Number.isInteger(k) && k >= 0 && k < n).toBe(true);
        }
      }),
      FC_PARAMS,
    );
  });

  it('pick returns elements of the list, each of them, and throws on an empty list', () => {
    const r = createRandom(8);
    const list = ['a', 'b', 'c'] as const;
    const seen = new Set<string>();
    for (let i = 0; i < 100; i++) {
      const x = r.pick(list);
      expect(list).toContain(x);
      seen.add(x);
    }
    expect(seen.size).toBe(3);
    expect(r.pick(Float64Array.of(2.5))).toBe(2.5);
    expect(() => r.pick([])).toThrow(RangeError);
  });
});

describe('random: distribution sanity (1e5 draws)', () => {
  function moments(draw: () => number): { mean: number; variance: number; min: number; max: number } {
    let s = 0;
    let s2 = 0;
    let min = Infinity;
    let max = -Infinity;
    for (let i = 0; i < N; i++) {
      const x = draw();
      s += x;
      s2 += x * x;
      if (x < min) min = x;
      if (x > max) max = x;
    }
    const mean = s / N;
    return { mean, variance: s2 / N - mean * mean, min, max };
  }

  // Bounds are about 5 standard errors of the estimate wide (σ of the mean of
  // U(0,1) is √(1/12/N) ≈ 9e-4; of its variance ≈ 2.4e-4; for N(0,1) the
  // mean's σ is 3.2e-3 and the variance's √(2/N) ≈ 4.5e-3).
  it.each([1, SEED, 0xffffffff])('next() has mean ½ and variance 1/12 (seed %i)', (seed) => {
    const r = createRandom(seed);
    const m = moments(() => r.next());
    expect(Math.abs(m.mean - 0.5)).toBeLessThan(5e-3);
    expect(Math.abs(m.variance - 1 / 12)).toBeLessThan(1.2e-3);
    expect(m.min).toBeGreaterThanOrEqual(0);
    expect(m.max).toBeLessThan(1);
  });

  it.each([1, SEED, 0xffffffff])('gaussian() has mean 0 and variance 1, within ±6.67 (seed %i)', (seed) => {
    const r = createRandom(seed);
    const m = moments(() => r.gaussian());
    expect(Math.abs(m.mean)).toBeLessThan(0.016);
    expect(Math.abs(m.variance - 1)).toBeLessThan(0.023);
    expect(Math.max(-m.min, m.max)).toBeLessThanOrEqual(Math.sqrt(64 * Math.LN2));
    // Tails: about 0.27 % of N(0,1) lies beyond 3σ.
    const t = createRandom(seed);
    let beyond = 0;
    for (let i = 0; i < N; i++) if (Math.abs(t.gaussian()) > 3) beyond++;
    expect(beyond / N).toBeGreaterThan(0.0017);
    expect(beyond / N).toBeLessThan(0.0037);
  });

  it('successive draws are uncorrelated (lag-1 correlation of next())', () => {
    const r = createRandom(SEED);
    let prev = r.next();
    let sxy = 0;
    for (let i = 0; i < N; i++) {
      const x = r.next();
      sxy += (prev - 0.5) * (x - 0.5);
      prev = x;
    }
    // Correlation = E[(x−½)(y−½)] / (1/12); its σ is 1/√N ≈ 3.2e-3.
    expect(Math.abs(sxy / N / (1 / 12))).toBeLessThan(0.016);
  });
});

describe('random: seedFromString (FNV-1a)', () => {
  it('matches the published FNV-1a 32-bit test vectors', () => {
    expect(seedFromString('')).toBe(0x811c9dc5);
    expect(seedFromString('a')).toBe(0xe40c292c);
    expect(seedFromString('foobar')).toBe(0xbf9cf968);
  });

  it('is a uint32 and differs between lesson slugs', () => {
    const slugs = ['quaternions', 'slerp', 'gimbal-lock', 'interpolation'];
    const seeds = slugs.map(seedFromString);
    for (const s of seeds) expect(Number.isInteger(s) && s >= 0 && s < 2 ** 32).toBe(true);
    expect(new Set(seeds).size).toBe(slugs.length);
  });
});
