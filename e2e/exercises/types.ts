/**
 * What the exercise e2e suite types into each exercise, and what the unit
 * tests grade in Node first (tests/exercises/sources.test.ts): a correct
 * answer written as a student would (differently from src/core's), and one
 * plausible wrong one.
 */
export interface ExerciseSources {
  id: string;
  lesson: string;
  /** Passes: TypeScript or JavaScript, defining the function by its name. */
  answer: string;
  /**
   * Fails with a counterexample. "Show in the figure" puts that case in the figure, or, where
   * the figure cannot hold it (`shows: 'sentence'`), says why in a sentence and changes nothing;
   * `'either'` where the random second run decides which counterexample comes out.
   */
  wrong: { mistake: string; source: string; shows?: 'figure' | 'sentence' | 'either' };
}
