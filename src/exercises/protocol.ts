/**
 * The messages between a lesson page and the exercise worker. The page
 * sends `init` once to the worker's global scope, carrying a MessagePort;
 * everything after goes over that port, which the student's code has no
 * handle on (so a source that posts its own "passed" cannot reach the page).
 */
import type { GradeResult } from './grader';

export interface InitMessage {
  type: 'init';
  port: MessagePort;
}

export type Request =
  | { type: 'grade'; job: number; id: string; source: string; randomSeed?: number }
  /** Calls the student's function on each argument tuple (for the figure). */
  | { type: 'call'; job: number; id: string; source: string; calls: unknown[][] };

/** What the page shows after a check: a grade, or why the code did not run. */
export interface Report extends Partial<GradeResult> {
  passed: boolean;
  checks: number;
  properties: string[];
  /** The code did not compile or define the function: nothing was checked. */
  compileError?: boolean;
}

/** One call's outcome: the student's value (as plain data), or what it threw. */
export type CallValue = { value: unknown } | { error: string; line?: number };

export type Reply =
  | { type: 'ready'; canBuild: boolean }
  | { type: 'graded'; job: number; report: Report }
  | { type: 'called'; job: number; values: CallValue[] }
  | { type: 'failed'; job: number; error: string; line?: number };
