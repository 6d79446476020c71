/**
 * Reading a lesson's questions from its lesson.md, so a test can recompute
 * each keyed answer: a changed formula or a changed sentence fails the test.
 */
import { readFileSync } from 'node:fs';
import { expect } from 'vitest';

export interface LessonQuestions {
  md: string;
  /** Keyed answer and tolerance of the numeric question whose prompt starts with `prompt`. */
  numeric(prompt: string): { answer: number; tol: number };
  /** Keyed options (text before "::") of the choice question whose prompt starts with `prompt`. */
  keyed(prompt: string): string[];
  /** Every option of that choice question, with whether it is keyed. */
  options(prompt: string): { text: string; keyed: boolean }[];
}

export function lessonQuestions(slug: string): LessonQuestions {
  const md = readFileSync(new URL(`../../lessons/${slug}/lesson.md`, import.meta.url), 'utf8');
  const choice = (prompt: string) => {
    const i = md.indexOf(`::: question choice\n${prompt}`);
    expect(i, `the question "${prompt}" in lessons/${slug}/lesson.md`).toBeGreaterThanOrEqual(0);
    return md.slice(i, md.indexOf('\n:::', i + 20));
  };
  return {
    md,
    numeric(prompt) {
      const esc = prompt.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
      const m = new RegExp(`::: question numeric (-?[\\d.]+) ± ([\\d.]+)[^\\n]*\\n${esc}`).exec(md);
      expect(m, `the question "${prompt}" in lessons/${slug}/lesson.md`).not.toBeNull();
      return { answer: Number(m![1]), tol: Number(m![2]) };
    },
    keyed: (prompt) => [...choice(prompt).matchAll(/^- \[x\] (.*?) ::/gm)].map((m) => m[1]),
    options: (prompt) => [...choice(prompt).matchAll(/^- \[( |x)\] (.*?) ::/gm)].map((m) => ({ text: m[2], keyed: m[1] === 'x' })),
  };
}

/** Expects value within the question's tolerance of its keyed answer. */
export function expectWithin(value: number, q: { answer: number; tol: number }): void {
  expect(Math.abs(value - q.answer)).toBeLessThanOrEqual(q.tol);
}
