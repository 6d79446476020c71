import fc from 'fast-check';

/**
 * Uniform random unit quaternion [x, y, z, w] (Shoemake's method) from three
 * numbers in [0, 1]: the tests' one way to draw rotations.
 */
export function shoemake(u1: number, u2: number, u3: number): Float64Array {
  const r1 = Math.sqrt(1 - u1);
  const r2 = Math.sqrt(u1);
  return Float64Array.of(
    r1 * Math.sin(2 * Math.PI * u2),
    r1 * Math.cos(2 * Math.PI * u2),
    r2 * Math.sin(2 * Math.PI * u3),
    r2 * Math.cos(2 * Math.PI * u3),
  );
}

const unit01 = fc.double({ min: 0, max: 1, noNaN: true });
/** Arbitrary unit quaternion (fast-check biases towards 0 and 1, so axis-aligned cases come up often). */
export const unitQuatArb = fc.tuple(unit01, unit01, unit01).map(([a, b, c]) => shoemake(a, b, c));
