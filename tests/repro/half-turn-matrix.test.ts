/**
 * Regression: the slides' matrix → quaternion fallback for s ≈ 0 divides by
 * x, which is 0 for a half-turn about y or z. fromMat3 picks the largest of
 * Shepperd's four candidates instead; fromMat3Slides keeps the slides' form
 * for the lesson to show it failing.
 */
import { describe, expect, it } from 'vitest';
import { angleBetween, fromAxisAngle, fromMat3, fromMat3Slides, toMat3 } from '../../src/core/quaternion';

describe('half-turns about y and z (slides divide by x = 0)', () => {
  for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [Math.SQRT1_2, Math.SQRT1_2, 0]]) {
    it(`fromMat3 recovers a half-turn about (${axis.map((a) => a.toFixed(2)).join(', ')})`, () => {
      const q = fromAxisAngle(new Float64Array(4), axis, Math.PI);
      const m = toMat3(new Float64Array(9), q);
      const back = fromMat3(new Float64Array(4), m);
      expect(angleBetween(back, q)).toBeLessThan(1e-9);
    });
  }
  it("the slides' form is not finite for a half-turn about y", () => {
    const m = toMat3(new Float64Array(9), fromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI));
    const slides = fromMat3Slides(new Float64Array(4), m);
    expect(Array.from(slides).every(Number.isFinite)).toBe(false);
  });
});
