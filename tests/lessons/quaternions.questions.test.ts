/**
 * The quaternions lesson's questions and worked numbers against the core:
 * each keyed answer is read from lesson.md and recomputed here (the spin
 * questions are in quaternions.spin.test.ts).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEG } from '../../src/core/angles';
import { angleBetween, fromAxisAngle, fromMat3, fromMat3Slides, fromMat3Unchecked, multiply, rotatePoint, shepperdCandidates, toAxisAngle, toMat3 } from '../../src/core/quaternion';
import { negate, pureQuat, sameComponents, sandwich } from '../../lessons/quaternions/model';

const md = readFileSync(new URL('../../lessons/quaternions/lesson.md', import.meta.url), 'utf8');

function numeric(prompt: string): { answer: number; tol: number } {
  const esc = prompt.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  const m = new RegExp(`::: question numeric (-?[\\d.]+) ± ([\\d.]+)[^\\n]*\\n${esc}`).exec(md);
  expect(m, `the question "${prompt}" in lesson.md`).not.toBeNull();
  return { answer: Number(m![1]), tol: Number(m![2]) };
}

function keyed(prompt: string): string[] {
  const i = md.indexOf(`::: question choice\n${prompt}`);
  expect(i, `the question "${prompt}" in lesson.md`).toBeGreaterThanOrEqual(0);
  const block = md.slice(i, md.indexOf('\n:::', i + 20));
  return [...block.matchAll(/^- \[x\] (.*?) ::/gm)].map((m) => m[1]);
}

const within = (value: number, q: { answer: number; tol: number }) => expect(Math.abs(value - q.answer)).toBeLessThanOrEqual(q.tol);
const X = [1, 0, 0], Y = [0, 1, 0], Z = [0, 0, 1];
const rot = (axis: number[], deg: number) => fromAxisAngle(new Float64Array(4), axis, deg * DEG);
const q4 = () => new Float64Array(4);
const expectQuat = (q: ArrayLike<number>, xyzw: number[]) => xyzw.forEach((v, i) => expect(q[i]).toBeCloseTo(v, 12));

describe('quaternions lesson: the product questions', () => {
  it('quarter turns about x and y: same scalar part, z differs in sign; two rotations by 120°', () => {
    expect(keyed('$q_1$ is a quarter turn about $x$ and $q_2$ a quarter turn about $y$.')).toEqual([
      'Same scalar part; the vector parts differ by $2\\,\\mathbf{v}_1 \\times \\mathbf{v}_2$',
    ]);
    // The question must come before the figure whose readout answers it.
    expect(md.indexOf('$q_1$ is a quarter turn about $x$ and $q_2$ a quarter turn about $y$. Predict')).toBeLessThan(md.indexOf('::: figure product'));
    const q1 = rot(X, 90), q2 = rot(Y, 90);
    expectQuat(multiply(q4(), q1, q2), [0.5, 0.5, 0.5, 0.5]);
    expectQuat(multiply(q4(), q2, q1), [0.5, 0.5, -0.5, 0.5]);
    const ax = new Float64Array(3);
    expect(toAxisAngle(ax, multiply(q4(), q1, q2)) / DEG).toBeCloseTo(120, 9);
    expect(toAxisAngle(ax, multiply(q4(), q2, q1)) / DEG).toBeCloseTo(120, 9);
    expect(angleBetween(multiply(q4(), q1, q2), multiply(q4(), q2, q1))).toBeGreaterThan(0.1);
  });

  it('perpendicular half turns: the quaternions anticommute, the rotations commute (both the half turn about z)', () => {
    expect(keyed('$q_1$ is a half turn about $x$ and $q_2$ a half turn about $y$.')).toEqual([
      'Yes: $q_1 q_2 = -q_2 q_1$, and both are the half turn about $z$',
    ]);
    const q1 = rot(X, 180), q2 = rot(Y, 180);
    const a = multiply(q4(), q1, q2), b = multiply(q4(), q2, q1);
    expect(sameComponents(a, b)).toBe(false);
    expect(sameComponents(a, negate(q4(), b))).toBe(true);
    expect(angleBetween(a, rot(Z, 180))).toBeLessThan(1e-12);
    // As maps of points they agree.
    const p = [0.3, -1.2, 0.7];
    const pa = rotatePoint(new Float64Array(3), a, p), pb = rotatePoint(new Float64Array(3), b, p);
    for (let i = 0; i < 3; i++) expect(pa[i]).toBeCloseTo(pb[i], 12);
    expect(md).not.toContain('For rotations, that means they turn about the same axis.');
  });
});

describe('quaternions lesson: rotating a point', () => {
  it('A and C are equally long at 45° when p is perpendicular to the axis', () => {
    const q = numeric('The point $\\mathbf p$ is at right angles to the axis, so $B = 0$.');
    // |A| = |cos θ||p|, |C| = sin θ |n × p| = sin θ |p|: scan for the first crossing.
    let found = NaN;
    for (let d = 0; d <= 180; d += 0.01) if (Math.abs(Math.cos(d * DEG)) <= Math.sin(d * DEG)) { found = d; break; }
    within(found, q);
  });

  it('the half angle: q i = c i + c j (45°), q k has the scalar part −0.707, the sandwich gives j and k', () => {
    const c = Math.SQRT1_2;
    const q = rot(Z, 90);
    expectQuat(multiply(q4(), q, pureQuat(q4(), X)), [c, c, 0, 0]);
    expectQuat(multiply(q4(), q, pureQuat(q4(), Z)), [0, 0, c, -c]);
    expectQuat(sandwich(q4(), q, X), [0, 1, 0, 0]);
    expectQuat(sandwich(q4(), q, Z), [0, 0, 1, 0]);
    expect(md).toContain('a **scalar part** $-0.707$ has');
  });

  it('the scalar part of q p for 120° about z and p on the axis is −0.866', () => {
    const q = numeric('$q$ is the rotation by $120°$ about $z$ and $p = (0, \\mathbf e_z)$');
    within(multiply(q4(), rot(Z, 120), pureQuat(q4(), Z))[3], q);
    expectQuat(sandwich(q4(), rot(Z, 120), Z), [0, 0, 1, 0]);
  });

  it('the wrong form at θ = 0 is the half turn about n', () => {
    expect(keyed('Someone uses the slides\' wrong form')).toEqual(['It is already turned by half a turn about $\\mathbf{n}$']);
    const n = [0, 0.6, 0.8];
    const wrong = [Math.cos(0) * n[0], Math.cos(0) * n[1], Math.cos(0) * n[2], Math.sin(0)];
    expect(angleBetween(wrong, fromAxisAngle(q4(), n, Math.PI))).toBeLessThan(1e-12);
  });
});

describe('quaternions lesson: axis and angle', () => {
  it('(−½; ½, ½, ½) turns by 240° about the diagonal, that is 120° the short way', () => {
    const q = numeric('A quaternion is $q = (-\\tfrac12;\\ \\tfrac12, \\tfrac12, \\tfrac12)$.');
    const ax = new Float64Array(3);
    const theta = toAxisAngle(ax, [0.5, 0.5, 0.5, -0.5]) / DEG;
    expect(theta).toBeCloseTo(240, 9);
    within(360 - theta, q);
    expect(toAxisAngle(ax, [-0.5, -0.5, -0.5, 0.5]) / DEG).toBeCloseTo(120, 9);
    for (const v of ax) expect(v).toBeCloseTo(-1 / Math.sqrt(3), 12);
  });

  it('a turn of 1e-8 rad: s rounds to 1, so 2 arccos s says 0 while atan2 keeps the angle', () => {
    const q = rot(Z, 1e-8 / DEG);
    expect(q[3]).toBe(1);
    expect(2 * Math.acos(q[3])).toBe(0);
    expect(toAxisAngle(new Float64Array(3), q)).toBeCloseTo(1e-8, 20);
  });
});

describe('quaternions lesson: composition and conversion', () => {
  it('a first, then b (world axes) is b a', () => {
    expect(keyed('A character must first turn by $a$ and then by $b$')).toEqual(['The product $b\\,a$']);
    const a = rot(X, 90), b = rot(Y, 90), p = [0.2, 0.5, -0.9];
    const step = rotatePoint(new Float64Array(3), b, rotatePoint(new Float64Array(3), a, p));
    const once = rotatePoint(new Float64Array(3), multiply(q4(), b, a), p);
    for (let i = 0; i < 3; i++) expect(once[i]).toBeCloseTo(step[i], 12);
  });

  it('the half turn about y has the candidate 4y² = 4, the others 0; the question comes before the figure', () => {
    const q = numeric('Predict, before the figure below shows it: for a half-turn about the $y$ axis');
    expect(md.indexOf('Predict, before the figure below shows it')).toBeLessThan(md.indexOf('::: figure convert'));
    const m = toMat3(new Float64Array(9), rot(Y, 180));
    const cand = q4();
    const pick = shepperdCandidates(cand, m);
    within(cand[pick], q);
    expect(pick).toBe(1);
    for (const i of [0, 2, 3]) expect(cand[i]).toBeCloseTo(0, 12);
  });

  it('the slides’ fallback works for the x axis only among x, z and (0, 1, 1)/√2', () => {
    expect(keyed('For a half-turn about which axis does the slides\' fallback')).toEqual(['The $x$ axis']);
    const ok = (axis: number[]) => {
      const q = rot(axis, 180);
      const r = fromMat3Slides(q4(), toMat3(new Float64Array(9), q));
      return r.every(Number.isFinite) && angleBetween(r, q) < 1e-9;
    };
    expect(ok(X)).toBe(true);
    expect(ok(Z)).toBe(false);
    expect(ok([0, Math.SQRT1_2, Math.SQRT1_2])).toBe(false);
  });

  it('the cost counts: rotatePoint 15 multiplications + 3 doublings, multiply 16, toMat3 9 + 3 doublings', () => {
    const src = readFileSync(new URL('../../src/core/quaternion.ts', import.meta.url), 'utf8');
    const body = (name: string) => {
      const i = src.indexOf(`export function ${name}(`);
      return src.slice(i, src.indexOf('\n}\n', i));
    };
    // Multiplications between two names (a doubling is written "2 *"); the signature has no "*".
    const count = (code: string) => {
      const all = code.match(/\w+\s*\*\s*[\w(]/g) ?? [];
      const doublings = all.filter((m) => /^2\s*\*/.test(m)).length;
      return { mults: all.length - doublings, doublings };
    };
    expect(count(body('rotatePoint'))).toEqual({ mults: 15, doublings: 3 });
    expect(count(body('multiply'))).toEqual({ mults: 16, doublings: 0 });
    expect(count(body('toMat3'))).toEqual({ mults: 9, doublings: 0 }); // its doublings are written x + x
    expect(md).toContain('`rotatePoint` above spends 15 multiplications');
    expect(md).toContain('$9 + 9N$');
    // 3×3 matrix products: 27 multiplications; matrix × point: 9. Break-even from the second point.
    const n = 2;
    expect(9 + 9 * n).toBeLessThan(15 * n);
    expect(9 + 9 * 1).toBeGreaterThan(15 * 1);
  });

  it('fromMat3 throws for a scaled or a mirrored matrix; fromMat3Unchecked answers without a word', () => {
    expect(md).toContain('`fromMat3`, which the figures use, first checks that the matrix is a rotation');
    const r = toMat3(new Float64Array(9), rot([0.6, 0, 0.8], 70));
    const scaled = r.map((v) => 2 * v);
    const mirrored = Float64Array.from(r);
    for (const i of [0, 1, 2]) mirrored[i] = -mirrored[i]; // first column negated: determinant −1
    expect(() => fromMat3(q4(), scaled)).toThrow(RangeError);
    expect(() => fromMat3(q4(), mirrored)).toThrow(RangeError);
    expect(fromMat3Unchecked(q4(), scaled).every(Number.isFinite)).toBe(true);
    expect(fromMat3Unchecked(q4(), mirrored).every(Number.isFinite)).toBe(true);
  });
});
