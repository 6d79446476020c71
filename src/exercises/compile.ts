/**
 * A student's source text → the function it defines. Types are stripped by
 * sucrase (which keeps every line where it was, so a line in an error is the
 * student's line), and the text becomes a function body with `new Function`:
 * it runs in strict mode in the global scope of wherever it is built (the
 * exercise worker), with no access to the grader's modules.
 */
import { transform } from 'sucrase';
import { describeError, studentLine, type Signature, type StudentFn } from './grader';

export type Compiled = { ok: true; fn: StudentFn } | { ok: false; error: string; line?: number };

/** Strips TypeScript types; a parse error keeps its line. */
export function stripTypes(source: string): { code: string } | { error: string; line?: number } {
  try {
    return { code: transform(source, { transforms: ['typescript'], disableESTransforms: true }).code };
  } catch (e) {
    const loc = (e as { loc?: { line?: number } }).loc;
    const message = String((e as Error).message ?? e).replace(/\s*\(\d+:\d+\)\s*$/, '');
    return { error: `SyntaxError: ${message}`, line: typeof loc?.line === 'number' ? loc.line : undefined };
  }
}

/**
 * Builds the function the source defines under the signature's name. The
 * source's top level runs once here (an endless loop there is the caller's
 * timeout to stop, as in the function itself).
 */
export function compile(source: string, signature: Signature): Compiled {
  const stripped = stripTypes(source);
  if ('error' in stripped) return { ok: false, error: stripped.error, line: stripped.line };
  const name = signature.name;
  const body = `"use strict";\n${stripped.code}\n;return typeof ${name} === "function" ? ${name} : undefined;`;
  let factory: () => unknown;
  try {
    factory = new Function(body) as () => unknown;
  } catch (e) {
    // sucrase parses loosely; what it let through and the engine refuses has no line in V8's message.
    return { ok: false, error: describeError(e), line: studentLine(e) };
  }
  let fn: unknown;
  try {
    fn = factory();
  } catch (e) {
    return { ok: false, error: describeError(e), line: studentLine(e) };
  }
  if (typeof fn !== 'function') {
    return { ok: false, error: `Define a function named ${name}: function ${name}(${signature.params.join(', ')}) { … }` };
  }
  return { ok: true, fn: fn as StudentFn };
}

/** Whether this realm may build functions from text (a host's CSP without 'unsafe-eval' forbids it). */
export function canBuildFunctions(): boolean {
  try {
    return new Function('return 1')() === 1;
  } catch {
    return false;
  }
}
