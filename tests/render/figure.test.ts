import { describe, expect, it } from 'vitest';
import { isFiniteNumbers } from '../../src/render/figure';

describe('isFiniteNumbers (a student value a scene may draw)', () => {
  it('takes exactly n finite numbers and nothing else', () => {
    expect(isFiniteNumbers([0, -1.5, 2], 3)).toBe(true);
    expect(isFiniteNumbers([0, 1], 3)).toBe(false);
    expect(isFiniteNumbers([0, NaN, 1], 3)).toBe(false);
    expect(isFiniteNumbers([0, Infinity, 1], 3)).toBe(false);
    expect(isFiniteNumbers([0, '1', 1], 3)).toBe(false);
    expect(isFiniteNumbers(new Float64Array(3), 3)).toBe(false);
    expect(isFiniteNumbers(undefined, 3)).toBe(false);
    expect(isFiniteNumbers('abc', 3)).toBe(false);
  });
});
