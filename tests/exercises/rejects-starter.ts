/**
 * The starter an exercise's editor opens with is plain JavaScript that
 * defines the function by the signature's name, and the grader rejects it
 * (a beginning, not an answer).
 */
import { describe, expect, it } from 'vitest';
import { grade, type Exercise, type StudentFn } from '../../src/exercises/grader';

export function rejectsStarter(exercise: Exercise): void {
  describe(`the starter of ${exercise.id}`, () => {
    it('is plain JavaScript that defines the function, and the grader rejects it', () => {
      const { name } = exercise.signature;
      // new Function parses JavaScript only: a type annotation would be a SyntaxError here.
      const fn = new Function(`${exercise.starter}\nreturn ${name};`)() as StudentFn;
      expect(typeof fn).toBe('function');
      expect(fn.length).toBe(exercise.signature.params.length);
      const r = grade(exercise, fn, { randomSeed: 1 });
      expect(r.passed, 'the grader passed the starter').toBe(false);
      expect(r.error, `the starter threw ${r.error}`).toBeUndefined();
    });
  });
}
