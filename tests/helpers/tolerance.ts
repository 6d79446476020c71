/** Tolerances used by every test: the core's, from one place (src/core/tolerance.ts). */
import { EPS64 } from '../../src/core/tolerance';

export { EPS32, EPS64, EPS_INPUT } from '../../src/core/tolerance';

/** Fixed seed for fast-check so a failure reproduces; printed in test names. */
export const SEED = 20261214;

/** fast-check parameters shared by property tests. */
export const FC_PARAMS = { seed: SEED, numRuns: 200 } as const;

/** Largest absolute difference between two numeric sequences. */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** Throws with both values printed when the sequences differ by more than eps. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, eps = EPS64): void {
  const d = maxAbsDiff(actual, expected);
  if (!(d <= eps)) {
    throw new Error(
      `expected [${Array.from(actual).join(', ')}] to be within ${eps} of [${Array.from(expected).join(', ')}] (max diff ${d})`,
    );
  }
}
