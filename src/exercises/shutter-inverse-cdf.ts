/** Exercise shutter-inverse-cdf (lesson motion-blur): an exposure time with density W, the trapezoid shutter's inverse CDF. */
import fc from 'fast-check';
import { shutterCdf, shutterSample as coreShutterSample } from '../core/sampling';
import { EPS64 } from '../core/tolerance';
import { evenly, param01 } from './arbitraries';
import { compareNumber, show } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `shutterSample` (it already returns a number). */
export function reference(open: number, close: number, xi: number): number {
  return coreShutterSample(open, close, xi);
}

/** Twentieths i/20 and k/20 with i + k ≤ 20 (exact profiles a failing case shrinks to). */
const twentieths: fc.Arbitrary<[number, number]> = fc
  .tuple(fc.integer({ min: 0, max: 20 }), fc.integer({ min: 0, max: 20 }))
  .map(([i, k]): [number, number] => [i / 20, (k % (21 - i)) / 20]);

/** A trapezoid (open, close ≥ 0, open + close ≤ 1): twentieths first, then any. */
const trapezoid: fc.Arbitrary<[number, number]> = fc.oneof(
  { withCrossShrink: true },
  twentieths,
  fc.tuple(evenly(0, 1), evenly(0, 1)).map(([o, f]): [number, number] => [o, f * (1 - o)]),
);

/** Both ramps and a flat top of some width: open, close ≥ 0.01, open + close ≤ 0.98 (a failing case shrinks to [0.05, 0.05]). */
const trapezoidWithTop: fc.Arbitrary<[number, number]> = fc.oneof(
  { withCrossShrink: true },
  fc.tuple(fc.integer({ min: 1, max: 18 }), fc.integer({ min: 1, max: 18 })).map(([i, k]): [number, number] => [i / 20, (1 + ((k - 1) % (19 - i))) / 20]),
  fc.tuple(evenly(0.01, 0.97), evenly(0.01, 1)).map(([o, f]): [number, number] => [o, f * (0.98 - o)]),
);

/** The slides' profiles and the limits where a ramp has no width: box, linear open, linear close, triangles, instant open or close. */
const LIMITS: [number, number][] = [
  [0, 0],
  [1, 0],
  [0, 1],
  [0.5, 0.5],
  [0.3, 0.7],
  [0, 0.25],
  [0.25, 0],
];

/** xi anywhere, or exactly where a ramp meets the flat top (C(open) and C(1 − close)), or a hair either side. */
function withXi(profiles: fc.Arbitrary<[number, number]>): fc.Arbitrary<unknown[]> {
  return fc.tuple(profiles, param01(), fc.constantFrom('any', 'any', 'open', 'close'), fc.constantFrom(0, 1e-12, -1e-12)).map(([[open, close], xi, where, nudge]): unknown[] => {
    if (where === 'any') return [open, close, xi];
    const at = shutterCdf(open, close, where === 'open' ? open : 1 - close);
    return [open, close, Math.min(1, Math.max(0, at + nudge))];
  });
}

/**
 * u agrees with the reference within EPS64, or C(u) agrees with xi within
 * EPS64: at an end where W falls to 0, C is flat and u ill-conditioned, so a
 * root finder's u (C(u) = xi to round-off) may be 1e-8 off near xi = 1.
 */
function agrees(fn: StudentFn, input: unknown[]) {
  const [open, close, xi] = input as number[];
  const expected = reference(open, close, xi);
  const actual = fn(open, close, xi);
  const bad = compareNumber(actual, expected, EPS64);
  if (!bad) return null;
  if (typeof actual !== 'number' || !(actual >= 0 && actual <= 1)) return { expected, actual, message: bad };
  const c = shutterCdf(open, close, actual);
  if (Math.abs(c - xi) <= EPS64) return null;
  return { expected, actual, message: `${bad}: C(${show(actual)}) = ${show(c)}, not xi = ${show(xi)}` };
}

const properties: Property[] = [
  {
    name: 'gives the time u with C(u) = xi: a square root on each ramp, linear on the flat top',
    arbitrary: withXi(trapezoidWithTop),
    check: agrees,
  },
  {
    name: 'gives u = xi for the box shutter (open = close = 0) and handles an instant open or close without dividing by 0',
    arbitrary: withXi(fc.oneof(fc.constant<[number, number]>([0, 0]), trapezoid.map(([, c]): [number, number] => [0, c]), trapezoid.map(([o]): [number, number] => [o, 0]))),
    check: agrees,
  },
  {
    name: 'handles the triangles (open + close = 1), the linear open W = 2u and the linear close, also at the peak',
    arbitrary: withXi(fc.oneof(fc.constantFrom(...LIMITS.slice(1, 5)), evenly(0, 1).map((o): [number, number] => [o, 1 - o]))),
    check: agrees,
  },
  {
    name: 'keeps the ramps apart: the opening ramp at the start of the exposure, the closing one at its end',
    arbitrary: withXi(fc.oneof(fc.constantFrom<[number, number]>([0.5, 0.1], [0.1, 0.6], [0, 0.25], [0.25, 0]), twentieths.filter(([o, c]) => Math.abs(o - c) > 0.1))),
    check: agrees,
  },
  {
    name: 'gives 0 at xi = 0 and 1 at xi = 1, and never a time outside [0, 1]',
    arbitrary: fc.tuple(fc.oneof(trapezoid, fc.constantFrom(...LIMITS)), fc.constantFrom(0, 1, 1e-12, 1 - 1e-12)).map(([[o, c], xi]): unknown[] => [o, c, xi]),
    check(fn, input) {
      const [open, close, xi] = input as number[];
      const actual = fn(open, close, xi);
      if (typeof actual === 'number' && !(actual >= 0 && actual <= 1)) {
        return { expected: 'a time in [0, 1]', actual, message: `${show(actual)} is outside the exposure [0, 1]` };
      }
      return agrees(fn, input);
    },
  },
];

export const exercise: Exercise = {
  id: 'shutter-inverse-cdf',
  lesson: 'motion-blur',
  signature: { name: 'shutterSample', params: ['open', 'close', 'xi'] },
  task: 'Return the exposure time u in [0, 1] with C(u) = xi, where C(u) = ∫₀ᵘ W is the CDF of the trapezoid shutter W that rises linearly over [0, open], stays flat, falls linearly over [1 − close, 1] and is scaled so ∫₀¹ W = 1 (open, close ≥ 0, open + close ≤ 1; open = close = 0 is the box).',
  starter: `function shutterSample(open, close, xi) {
  // The flat top's height makes the area 1; C is quadratic on each ramp and linear on the top.
  const top = 1 / (1 - (open + close) / 2);
  return xi;
}
`,
  properties,
  reference,
};
