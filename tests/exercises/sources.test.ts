/**
 * The sources the exercise e2e suite types into each exercise, graded here
 * first: the answer passes, the wrong one fails, as they will in the browser
 * (the same compile step: sucrase, then new Function).
 */
import { describe, expect, it } from 'vitest';
import { exerciseSources } from '../../e2e/exercises';
import { exercises } from '../../src/exercises';
import { compile } from '../../src/exercises/compile';
import { grade } from '../../src/exercises/grader';

describe('the e2e sources', () => {
  it('cover every exercise', () => {
    expect(exerciseSources.map((s) => s.id).sort()).toEqual(exercises.map((e) => e.id).sort());
  });
  for (const s of exerciseSources) {
    const exercise = exercises.find((e) => e.id === s.id);
    it(`${s.id}: the answer passes and "${s.wrong.mistake}" fails`, () => {
      expect(exercise, `no exercise ${s.id}`).toBeDefined();
      if (!exercise) return;
      expect(exercise.lesson).toBe(s.lesson);
      const answer = compile(s.answer, exercise.signature);
      expect(answer.ok, JSON.stringify(answer)).toBe(true);
      if (answer.ok) {
        const r = grade(exercise, answer.fn, { randomSeed: 1 });
        expect(r.passed, JSON.stringify(r.counterexample)).toBe(true);
      }
      const wrong = compile(s.wrong.source, exercise.signature);
      expect(wrong.ok, JSON.stringify(wrong)).toBe(true);
      if (wrong.ok) expect(grade(exercise, wrong.fn, { randomSeed: 1 }).passed).toBe(false);
    });
  }
});
