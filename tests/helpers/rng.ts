/** Seeded pseudo-random numbers for tests: the core's one generator (src/core/random.ts). */
import { createRandom } from '../../src/core/random';

export { createRandom, seedFromString, type Random } from '../../src/core/random';

/** A function drawing numbers in [0, 1) from the core's mulberry32 seeded with seed. */
export function mulberry32(seed: number): () => number {
  const r = createRandom(seed);
  return () => r.next();
}
