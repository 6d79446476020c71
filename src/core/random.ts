/**
 * One seeded pseudo-random generator for the whole course: unit tests, e2e
 * tests and simulations draw from it, so a seed in a test name or a link
 * (`?seed=7`) reproduces the same numbers everywhere.
 *
 * The generator is mulberry32 (Tommy Ettinger, public domain): a 32-bit state
 * advanced by the odd constant 0x6D2B79F5 (so the period is exactly 2³²) and
 * mixed into the output by xor-shifts and multiplications. Statistically good
 * enough for teaching figures and randomized tests, and tiny; it is not
 * cryptographic, and 2³² draws is its whole period.
 *
 * Deterministic across platforms: the state and the raw outputs use only
 * 32-bit integer operations (`Math.imul`, `>>>`, `^`), and {@link Random.next}
 * divides by 2³², which is exact in Float64. `range`, `int` and `pick` add
 * only correctly rounded IEEE operations. {@link Random.gaussian} uses
 * `Math.log` and `Math.cos`, which ECMAScript lets engines round differently
 * in the last bit: its values agree across engines to about 1e-15, not
 * necessarily bit for bit.
 *
 * A generator allocates once, when created; drawing never allocates. Its
 * whole state is one uint32 ({@link Random.getState}), so a simulation can
 * checkpoint and restore it with the rest of its state.
 */

/** A seeded stream of pseudo-random numbers; see {@link createRandom}. */
export interface Random {
  /** Next raw output: an integer in [0, 2³²), uniformly distributed. Advances the state once. */
  nextUint32(): number;
  /** Next number in [0, 1), a multiple of 2⁻³² (k / 2³² with k = {@link nextUint32}). */
  next(): number;
  /**
   * Next number in [min, max): min + (max − min)·next(). The result can equal
   * max only through rounding when |min| ≫ max − min. min > max is allowed
   * (the interval is then (max, min]).
   */
  range(min: number, max: number): number;
  /**
   * Next integer in {0, …, n − 1}: floor(next()·n), bias below n/2³² per
   * value.
   * @throws RangeError unless n is an integer in [1, 2³²].
   */
  int(n: number): number;
  /**
   * A uniformly chosen element of list (list[int(list.length)]).
   * @throws RangeError for an empty list.
   */
  pick<T>(list: ArrayLike<T>): T;
  /**
   * Next standard normal number (mean 0, variance 1) by the Box–Muller
   * transform √(−2 ln u₁)·cos(2π u₂), with u₁ = 1 − next() ∈ (0, 1] and
   * u₂ = next(). Always consumes exactly two draws (no cached second value,
   * so the state stays one integer); |result| ≤ √(2·32 ln 2) ≈ 6.66.
   */
  gaussian(): number;
  /** The current state (a uint32): restoring it with setState replays the same stream. */
  getState(): number;
  /** Sets the state (converted with `>>> 0`, as a seed is). Returns this generator. */
  setState(state: number): Random;
}

const TWO_POW_32 = 4294967296;
const TWO_PI = 2 * Math.PI;

class Mulberry32 implements Random {
  private s: number;

  constructor(seed: number) {
    this.s = seed >>> 0;
  }

  nextUint32(): number {
    // The reference C: z = (state += 0x6D2B79F5); z = (z ^ z >> 15) * (z | 1);
    // z ^= z + (z ^ z >> 7) * (z | 61); return z ^ z >> 14 (uint32 arithmetic).
    this.s = (this.s + 0x6d2b79f5) >>> 0;
    let z = this.s;
    z = Math.imul(z ^ (z >>> 15), z | 1);
    z ^= z + Math.imul(z ^ (z >>> 7), z | 61);
    return (z ^ (z >>> 14)) >>> 0;
  }

  next(): number {
    return this.nextUint32() / TWO_POW_32;
  }

  range(min: number, max: number): number {
    return min + (max - min) * this.next();
  }

  int(n: number): number {
    if (!(Number.isInteger(n) && n >= 1 && n <= TWO_POW_32)) {
      throw new RangeError(`int: n must be an integer in [1, 2^32], got ${n}`);
    }
    // next() ≤ 1 − 2⁻³², so next()·n < n even after rounding (n ≤ 2³²).
    return Math.floor(this.next() * n);
  }

  pick<T>(list: ArrayLike<T>): T {
    if (list.length === 0) throw new RangeError('pick: the list is empty');
    return list[this.int(list.length)];
  }

  gaussian(): number {
    // 1 − next() ∈ [2⁻³², 1]: never 0, so the logarithm is finite.
    const u1 = 1 - this.next();
    const u2 = this.next();
    return Math.sqrt(-2 * Math.log(u1)) * Math.cos(TWO_PI * u2);
  }

  getState(): number {
    return this.s;
  }

  setState(state: number): Random {
    this.s = state >>> 0;
    return this;
  }
}

/**
 * A new generator seeded with `seed`. The seed is converted to a uint32 with
 * `>>> 0` (fractions dropped, negatives wrap modulo 2³², NaN → 0), so seeds
 * that convert equally give the same stream. Use {@link seedFromString} for a
 * seed per name (a lesson slug, a test title).
 *
 * The stream equals the mulberry32 of tests/helpers/rng.ts and of the e2e
 * helpers: `createRandom(s).next()` draws what `rng(s)()` drew.
 */
export function createRandom(seed: number): Random {
  return new Mulberry32(seed);
}

/**
 * A stable 32-bit seed from a string: the FNV-1a hash (offset basis
 * 0x811C9DC5, prime 16777619) over its UTF-16 code units. Equal strings give
 * equal seeds on every platform.
 */
export function seedFromString(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 16777619);
  return h >>> 0;
}
