/**
 * The exercise worker: a dedicated module Worker that strips the student's
 * types, builds their function and runs the grader on it, or calls it for the
 * figure. The page terminates it when a job overruns (an endless loop) and
 * starts a fresh one for every check, so nothing the student's code left
 * behind reaches the next.
 */
import { compile, canBuildFunctions } from './compile';
import { exercises } from './index';
import { describeError, grade, propertiesOf, studentLine, type StudentFn } from './grader';
import type { CallValue, InitMessage, Reply, Report, Request } from './protocol';

interface WorkerScope {
  onmessage: ((e: MessageEvent) => void) | null;
}
const scope = globalThis as unknown as WorkerScope;

/**
 * The built-ins the grader's comparisons call, frozen before any student
 * code runs: a source cannot make Math.abs return 0 to pass. (Object.prototype
 * and Function.prototype stay open: freezing them breaks ordinary code.)
 */
function lockBuiltIns(): void {
  const typedArray = Object.getPrototypeOf(Float64Array.prototype) as object;
  for (const o of [
    Math, JSON, Reflect, Object, Array, Array.prototype, Number, Number.prototype, String, String.prototype,
    Boolean.prototype, Symbol, Map.prototype, Set.prototype, WeakMap.prototype, typedArray, Float64Array.prototype,
    Float32Array.prototype, Int32Array.prototype, Uint32Array.prototype,
  ]) {
    Object.freeze(o);
  }
}

/** A value as plain data the page can receive and show (a function, a Proxy or a cycle becomes words). */
export function plain(v: unknown, depth = 0): unknown {
  try {
    if (v === null || typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean' || v === undefined) return v;
    if (typeof v === 'bigint') return `${v}n`;
    if (typeof v === 'function') return 'a function';
    if (depth > 6) return '…';
    if (Array.isArray(v) || ArrayBuffer.isView(v)) {
      const a = Array.from(v as ArrayLike<unknown>).slice(0, 100000);
      return a.map((x) => plain(x, depth + 1));
    }
    if (typeof v === 'object') {
      const out: Record<string, unknown> = {};
      for (const k of Object.keys(v as object).slice(0, 64)) out[k] = plain((v as Record<string, unknown>)[k], depth + 1);
      return out;
    }
    return String(v);
  } catch {
    return 'a value that cannot be shown';
  }
}

const built = new Map<string, ReturnType<typeof compile>>();

function build(id: string, source: string) {
  const exercise = exercises.find((e) => e.id === id);
  if (!exercise) throw new RangeError(`no exercise "${id}"`);
  const key = `${id}\n${source}`;
  let compiled = built.get(key);
  if (!compiled) {
    compiled = compile(source, exercise.signature);
    built.clear(); // one source at a time: the figure's calls reuse it until the student edits
    built.set(key, compiled);
  }
  return { exercise, compiled };
}

function gradeJob(r: Extract<Request, { type: 'grade' }>): Report {
  const { exercise, compiled } = build(r.id, r.source);
  const properties = propertiesOf(exercise).map((p) => p.name);
  if (!compiled.ok) return { passed: false, checks: 0, properties, compileError: true, error: compiled.error, line: compiled.line };
  const result = grade(exercise, compiled.fn, { randomSeed: r.randomSeed });
  if (result.counterexample) {
    result.counterexample.actual = plain(result.counterexample.actual);
    result.counterexample.expected = plain(result.counterexample.expected);
    result.counterexample.input = plain(result.counterexample.input) as unknown[];
  }
  return result;
}

function callJob(r: Extract<Request, { type: 'call' }>): CallValue[] | { error: string; line?: number } {
  const { compiled } = build(r.id, r.source);
  if (!compiled.ok) return { error: compiled.error, line: compiled.line };
  const fn: StudentFn = compiled.fn;
  return r.calls.map((args) => {
    try {
      return { value: plain(fn(...args)) };
    } catch (e) {
      return { error: describeError(e), line: studentLine(e) };
    }
  });
}

scope.onmessage = (e: MessageEvent<InitMessage>) => {
  if (e.data?.type !== 'init' || !(e.data.port instanceof MessagePort)) return;
  const port = e.data.port;
  // From here on the global scope hears nothing from the page, and only the port answers it.
  scope.onmessage = null;
  const canBuild = canBuildFunctions();
  lockBuiltIns();
  const send = (reply: Reply) => port.postMessage(reply);
  port.onmessage = (m: MessageEvent<Request>) => {
    const r = m.data;
    try {
      if (r.type === 'grade') send({ type: 'graded', job: r.job, report: gradeJob(r) });
      else if (r.type === 'call') {
        const out = callJob(r);
        if (Array.isArray(out)) send({ type: 'called', job: r.job, values: out });
        else send({ type: 'failed', job: r.job, ...out });
      }
    } catch (err) {
      send({ type: 'failed', job: r.job, error: describeError(err) });
    }
  };
  send({ type: 'ready', canBuild });
};
