/**
 * Exercises: the student writes a lesson's function, and the lesson's own
 * properties grade it (issue 19). An exercise is data (its id, signature,
 * task and properties); `grade` runs the properties against any function
 * with the same signature: src/core's reference under vitest, and later the
 * student's code inside a Worker.
 *
 * Pure TypeScript and fast-check: no DOM, so the same module runs in Node
 * and in a worker.
 */
import fc from 'fast-check';

/** A function as the student writes it: plain JavaScript values in, a new value out. */
export type StudentFn = (...args: any[]) => unknown;

/** The function the student writes: its name and its parameters' names. */
export interface Signature {
  name: string;
  params: readonly string[];
}

/** What a failed check shows: the reference's value, the student's, and why they differ. */
export interface Failure {
  expected: unknown;
  actual: unknown;
  message: string;
}

/**
 * One property, in words for the student. `arbitrary` generates the
 * function's arguments (a tuple in the signature's order), with the edge
 * cases mixed in as constants; `check` calls the student's function (as often
 * as it needs; every call gets fresh copies of the arguments it is given) and
 * says what is wrong, or null.
 */
export interface Property {
  name: string;
  arbitrary: fc.Arbitrary<unknown[]>;
  check(fn: StudentFn, input: unknown[]): Failure | null;
}

export interface Exercise {
  id: string;
  lesson: string;
  signature: Signature;
  /** One sentence. */
  task: string;
  /**
   * The source text the editor starts with: it defines the function by the
   * signature's name and compiles, and its body is a beginning, not an answer
   * (the grader rejects it).
   */
  starter: string;
  properties: Property[];
  /** src/core's function in the exercise's style (returns a new value): what `expected` comes from. */
  reference: StudentFn;
}

export interface GradeOptions {
  /** The fixed seed, the same for every student, run first. */
  seed?: number;
  /** The seed of the second, random run; drawn when absent. */
  randomSeed?: number;
  /** Inputs per property, split between the fixed and the random run. */
  runs?: number;
}

export interface Counterexample {
  /** The shrunk arguments, in the signature's order. */
  input: unknown[];
  expected: unknown;
  actual: unknown;
  message: string;
}

export interface GradeResult {
  passed: boolean;
  /** Inputs checked, over every property run. */
  checks: number;
  /** The names of the properties that were checked, in order. */
  properties: string[];
  /** The property that failed, in words. */
  property?: string;
  counterexample?: Counterexample;
  /** The seed of the run that failed (or of the fixed run when all passed). */
  seed: number;
  /** fast-check's path to the shrunk counterexample: with `seed`, it replays the failure. */
  path?: string;
  /** What the student's function threw on the counterexample. */
  error?: string;
  /** The line of the student's source it threw from, when the stack tells. */
  line?: number;
}

/** The seed every student's first run uses, so two students see the same counterexample. */
export const FIXED_SEED = 19;
export const DEFAULT_RUNS = 200;

/** Name of the property every exercise has, added by {@link propertiesOf}: no argument changed, none given back as the result. */
export const UNCHANGED_ARGUMENTS = 'returns a new value and does not change its arguments';

/** A throw from the student's function, kept apart from a throw of the grader's own code. */
export class StudentError extends Error {
  constructor(readonly thrown: unknown) {
    super(describeError(thrown));
    this.name = 'StudentError';
  }
}

/** "TypeError: x is not a function", whatever was thrown. */
export function describeError(e: unknown): string {
  if (e instanceof Error) return `${e.name}: ${e.message}`;
  try {
    return `threw ${String(e)}`;
  } catch {
    return 'threw a value that cannot be shown';
  }
}

/** Lines `new Function` and compile's prefix put before the student's first line ("function anonymous(", ") {", "use strict"). */
const LINE_OFFSET = 3;

/**
 * The student's line in the first frame of a stack that is in code built by
 * compile (V8: "<anonymous>:L:C" inside "eval at"; Firefox: "> Function:L:C").
 */
export function studentLine(error: unknown): number | undefined {
  let stack = '';
  try {
    stack = typeof (error as Error)?.stack === 'string' ? (error as Error).stack! : '';
  } catch {
    return undefined;
  }
  const m = /(?:<anonymous>|> Function|Function code):(\d+)(?::\d+)?/.exec(stack);
  if (!m) return undefined;
  const line = Number(m[1]) - LINE_OFFSET;
  return line >= 1 ? line : undefined;
}

/**
 * A deep copy of plain data (arrays, plain objects, numbers): every call of
 * the student's function gets its own, so what it does to its arguments
 * cannot reach a later check or the reference.
 */
export function clone<T>(v: T): T {
  if (Array.isArray(v)) return v.map(clone) as T;
  if (ArrayBuffer.isView(v)) return (v as unknown as { slice(): T }).slice();
  if (v !== null && typeof v === 'object') {
    const out: Record<string, unknown> = {};
    for (const k of Object.keys(v)) out[k] = clone((v as Record<string, unknown>)[k]);
    return out as T;
  }
  return v;
}

/** Deep equality of plain data, with NaN equal to NaN and 0 unequal to −0 (an argument changed from 0 to −0 is changed). */
export function sameData(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => sameData(x, b[i]));
  if (a !== null && b !== null && typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const ka = Object.keys(a);
    const kb = Object.keys(b);
    return ka.length === kb.length && ka.every((k) => sameData((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
  }
  return false;
}

/** The student's function, called on fresh copies, with its throws wrapped as {@link StudentError}. */
function guarded(fn: StudentFn): StudentFn {
  return (...args) => {
    try {
      return fn(...clone(args));
    } catch (e) {
      throw new StudentError(e);
    }
  };
}

/**
 * The property every exercise has: the arguments are the same after the call
 * as before it. Runs over the inputs of all the exercise's other properties.
 */
function unchangedArguments(exercise: Exercise): Property {
  const params = exercise.signature.params;
  return {
    name: UNCHANGED_ARGUMENTS,
    arbitrary: fc.oneof(...exercise.properties.map((p) => p.arbitrary)),
    check(fn, input) {
      const args = clone(input);
      let result: unknown;
      try {
        result = fn(...args);
      } catch (e) {
        throw new StudentError(e);
      }
      // "Returns a new value": not an argument itself, nor a point inside one (points[0]).
      if (result !== null && typeof result === 'object') {
        for (let i = 0; i < args.length; i++) {
          const arg = args[i];
          const inside = Array.isArray(arg) && arg.some((x) => x === result);
          if (arg === result || inside) {
            const name = params[i] ?? `argument ${i + 1}`;
            return { expected: 'a new array', actual: inside ? `an element of ${name}` : name, message: `it returns ${inside ? `an element of ${name}` : name} itself, not a new array (the caller's ${name} would change with it)` };
          }
        }
      }
      for (let i = 0; i < input.length; i++) {
        if (!sameData(args[i], input[i])) {
          return { expected: input[i], actual: args[i], message: `${params[i] ?? `argument ${i + 1}`} was changed by the call` };
        }
      }
      return null;
    },
  };
}

/** The properties `grade` runs, in order: the exercise's own, then {@link UNCHANGED_ARGUMENTS}. */
export function propertiesOf(exercise: Exercise): Property[] {
  return [...exercise.properties, unchangedArguments(exercise)];
}

interface Outcome {
  failure: Failure | null;
  error?: string;
  line?: number;
}

/** One check on one input: a throw from anywhere is a failure, never a pass. */
function runCheck(property: Property, fn: StudentFn, input: unknown[]): Outcome {
  // The mutation check needs the student's own arguments; the others get a guarded function.
  const f = property.name === UNCHANGED_ARGUMENTS ? fn : guarded(fn);
  try {
    return { failure: property.check(f, clone(input)) };
  } catch (e) {
    if (e instanceof StudentError) {
      return { failure: { expected: 'a value', actual: 'an error', message: `your function threw ${e.message}` }, error: e.message, line: studentLine(e.thrown) };
    }
    return { failure: { expected: 'a value', actual: 'an error', message: `the check threw ${describeError(e)}` }, error: describeError(e) };
  }
}

function runProperty(property: Property, fn: StudentFn, seed: number, numRuns: number, path?: string) {
  return fc.check(
    fc.property(property.arbitrary, (input) => runCheck(property, fn, input).failure === null),
    path === undefined ? { seed, numRuns } : { seed, numRuns, path },
  );
}

/**
 * Grades fn against every property of the exercise: first under the fixed
 * seed, then under a random one, `runs` inputs per property in all. Stops at
 * the first property that fails and reports its shrunk counterexample with
 * the reference's value and fn's, and the seed and path that replay it.
 */
export function grade(exercise: Exercise, fn: StudentFn, options: GradeOptions = {}): GradeResult {
  const seed = options.seed ?? FIXED_SEED;
  const randomSeed = options.randomSeed ?? Math.floor(Math.random() * 0x7fffffff);
  const runs = options.runs ?? DEFAULT_RUNS;
  const fixedRuns = Math.ceil(runs / 2);
  const properties = propertiesOf(exercise);
  const names = properties.map((p) => p.name);
  let checks = 0;
  for (const property of properties) {
    for (const [s, n] of [
      [seed, fixedRuns],
      [randomSeed, runs - fixedRuns],
    ] as const) {
      if (n === 0) continue;
      const details = runProperty(property, fn, s, n);
      checks += details.numRuns;
      if (details.failed && details.counterexample) {
        const input = details.counterexample[0];
        const outcome = runCheck(property, fn, input);
        const failure = outcome.failure ?? { expected: '?', actual: '?', message: 'failed once, passed when run again: does your function give the same answer every time?' };
        return {
          passed: false,
          checks,
          properties: names,
          property: property.name,
          counterexample: { input: clone(input), expected: failure.expected, actual: failure.actual, message: failure.message },
          seed: details.seed,
          path: details.counterexamplePath ?? undefined,
          error: outcome.error,
          line: outcome.line,
        };
      }
    }
  }
  return { passed: true, checks, properties: names, seed };
}

/**
 * Replays a failure reported by {@link grade}: the same property, seed and
 * path give the same shrunk counterexample. Returns it, or null when the
 * property now holds on that input.
 */
export function replay(exercise: Exercise, fn: StudentFn, property: string, seed: number, path: string): Counterexample | null {
  const p = propertiesOf(exercise).find((q) => q.name === property);
  if (!p) throw new RangeError(`replay: ${exercise.id} has no property "${property}"`);
  const details = runProperty(p, fn, seed, DEFAULT_RUNS, path);
  if (!details.failed || !details.counterexample) return null;
  const input = details.counterexample[0];
  const failure = runCheck(p, fn, input).failure;
  return failure && { input: clone(input), ...failure };
}
