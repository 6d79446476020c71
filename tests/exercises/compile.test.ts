import { describe, expect, it } from 'vitest';
import { compile } from '../../src/exercises/compile';
import { studentLine } from '../../src/exercises/grader';
import { grade } from '../../src/exercises/grader';
import { exercises } from '../../src/exercises';

const sig = { name: 'lerp', params: ['a', 'b', 't'] };

describe('compile', () => {
  it('builds a function from JavaScript, a const arrow, and TypeScript with types', () => {
    for (const src of [
      'function lerp(a, b, t) { return a + (b - a) * t; }',
      'const lerp = (a, b, t) => a + (b - a) * t;',
      'function lerp(a: number, b: number, t: number): number {\n  const d: number = b - a;\n  return a + d * t;\n}\ninterface Unused { x: number }',
      'function helper(x) { return x; }\nfunction lerp(a, b, t) { return helper(a) * (1 - t) + b * t; }',
    ]) {
      const c = compile(src, sig);
      expect(c.ok, JSON.stringify(c)).toBe(true);
      if (c.ok) expect(c.fn(1, 3, 0.5)).toBe(2);
    }
  });

  it('names the line of a syntax error', () => {
    const c = compile('function lerp(a, b, t) {\n  const x = ;\n  return x;\n}', sig);
    expect(c).toMatchObject({ ok: false, line: 2 });
    expect(c.ok || c.error).toMatch(/^SyntaxError/);
    const d = compile('function lerp(a, b, t) {\n  return a.map(v => v * t;\n}', sig);
    expect(d).toMatchObject({ ok: false, line: 2 });
  });

  it('says which function to define when the name is missing', () => {
    const c = compile('function mix(a, b, t) { return a; }', sig);
    expect(c.ok).toBe(false);
    expect(c.ok || c.error).toContain('function lerp(a, b, t)');
  });

  it('reports an error thrown at the top level, with its line', () => {
    const c = compile('const k = 1;\nnull.x;\nfunction lerp() {}', sig);
    expect(c).toMatchObject({ ok: false, line: 2 });
    expect(c.ok || c.error).toMatch(/^TypeError/);
  });

  it("finds the student's line in a runtime error's stack", () => {
    const c = compile('function lerp(a, b, t) {\n  const q = undefined;\n  return q.x;\n}', sig);
    expect(c.ok).toBe(true);
    if (!c.ok) return;
    try {
      c.fn(1, 2, 3);
      expect.unreachable();
    } catch (e) {
      expect(studentLine(e)).toBe(3);
    }
  });

  it('runs the code in strict mode (an undeclared variable throws)', () => {
    const c = compile('function lerp(a, b, t) { x = a; return x; }', sig);
    expect(c.ok).toBe(true);
    if (c.ok) expect(() => c.fn(1, 2, 3)).toThrow(ReferenceError);
  });
});

describe('every starter', () => {
  for (const exercise of exercises) {
    it(`${exercise.id}: compiles, defines ${exercise.signature.name}, and is not an answer`, () => {
      const c = compile(exercise.starter, exercise.signature);
      expect(c.ok, JSON.stringify(c)).toBe(true);
      if (!c.ok) return;
      expect(exercise.starter).toContain(exercise.signature.name);
      expect(grade(exercise, c.fn, { randomSeed: 1 }).passed).toBe(false);
    });
  }
});
