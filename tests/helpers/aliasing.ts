/**
 * The wgpu-matrix aliasing check for out-first functions: the result is the
 * same with a fresh out and with out aliasing each input of out's length, the
 * function returns out, and the other inputs are left unchanged.
 */
import { expect } from 'vitest';

type Arg = unknown;

function clone(a: Arg): Arg {
  if (a instanceof Float64Array) return Float64Array.from(a);
  if (Array.isArray(a)) return a.slice();
  return a;
}

function isVector(a: Arg, n: number): a is Float64Array | number[] {
  return (a instanceof Float64Array || Array.isArray(a)) && a.length === n;
}

/**
 * Runs fn(out, ...args) with a fresh out (pre-filled with garbage, so a
 * function that reads out fails), then with out === args[i] for every args[i]
 * of length outLength, and expects identical results and untouched inputs.
 * Returns the fresh result.
 */
export function expectAliasSafe(
  name: string,
  fn: (out: Float64Array, ...args: never[]) => unknown,
  args: Arg[],
  outLength: number,
): Float64Array {
  const call = fn as (out: Float64Array, ...args: Arg[]) => unknown;
  const before = args.map(clone);
  const fresh = new Float64Array(outLength).fill(-123.5);
  expect(call(fresh, ...args), `${name} returns out`).toBe(fresh);
  expect(args, `${name} leaves its inputs unchanged`).toEqual(before);
  args.forEach((a, i) => {
    if (!isVector(a, outLength)) return;
    const copies = args.map(clone);
    const out = copies[i] as Float64Array;
    expect(call(out, ...copies), `${name} with out === input ${i} returns out`).toBe(out);
    expect(Array.from(out), `${name} with out === input ${i}`).toEqual(Array.from(fresh));
    copies.forEach((c, j) => {
      if (j !== i) expect(c, `${name} with out === input ${i} leaves input ${j} unchanged`).toEqual(before[j]);
    });
  });
  return fresh;
}
