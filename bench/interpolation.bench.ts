/**
 * Interpolation benchmarks against peers in the same run: Bézier evaluation
 * (ours vs three.js vs gl-matrix), also with plain arrays and after call sites
 * shared by many array kinds (where a single shared kernel went megamorphic),
 * arc-length inversion (ours vs three.js), and the accuracy of
 * equal-arc-length spacing at equal table sizes.
 *
 * Run: npx vitest run -c bench/vitest.config.ts bench/interpolation.bench.ts
 */
import { test } from 'vitest';
import { CubicBezierCurve3, Vector3 } from 'three';
import { vec3 } from 'gl-matrix';
import * as interpolation from '../src/core/interpolation';
import { consume, measure, printGroup, type BenchResult } from './harness';

// Imported functions are bound to locals: under vitest every use of an
// imported name is a property read on the module object (a getter), which a
// bundled page does not pay; three.js methods and gl-matrix get the same treatment.
const { arcLengthTable, bernstein, bezier, bezierCubic3, curveLength, tAtArcLength } = interpolation;
const glBezier = vec3.bezier;

/** This machine is shared and noisy: the best of three medians per implementation. */
function best(name: string, fn: (i: number) => void): BenchResult {
  let r = measure(name, fn);
  for (let k = 0; k < 2; k++) {
    const again = measure(name, fn);
    if (again.nsPerOp < r.nsPerOp) r = again;
  }
  return r;
}

/**
 * Prints a group with an extra column net of the harness's own cost per call
 * (closure call, computing t, consume), measured right after the group.
 */
function printWithOverhead(title: string, results: BenchResult[]): void {
  const overhead = best('empty', (i) => consume(tOf(i))).nsPerOp;
  printGroup(`${title}; harness overhead ${overhead.toFixed(1)} ns/op`, results, {
    'ns/op net of overhead': results.map((r) => (r.nsPerOp - overhead).toFixed(1)),
  });
}

// A 3D cubic with very uneven speed (slow near the start, fast in the middle).
const P = Float64Array.from([0, 0, 0, 0.2, 3, 0.5, 4, 3.5, 1, 4.5, 0, 0]);
const v = (i: number) => new Vector3(P[3 * i], P[3 * i + 1], P[3 * i + 2]);
const T = 1024;
const tOf = (i: number) => (i & (T - 1)) / (T - 1);

/** Bench-local cubic velocity, independent of the module: 3[(1−t)²Δ0 + 2t(1−t)Δ1 + t²Δ2]. */
function cubicSpeed(t: number): number {
  const u = 1 - t;
  let sum = 0;
  for (let k = 0; k < 3; k++) {
    const d0 = P[3 + k] - P[k];
    const d1 = P[6 + k] - P[3 + k];
    const d2 = P[9 + k] - P[6 + k];
    const d = 3 * (u * u * d0 + 2 * t * u * d1 + t * t * d2);
    sum += d * d;
  }
  return Math.sqrt(sum);
}

// 5-point Gauss–Legendre nodes and weights on [-1, 1].
const GL_X = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const GL_W = [0.5688888888888889, 0.47862867049936647, 0.47862867049936647, 0.23692688505618908, 0.23692688505618908];

/** Reference arc length of [0, t]: composite 5-point Gauss–Legendre, 400 panels. */
function trueLength(t: number): number {
  const panels = 400;
  const h = t / panels;
  let sum = 0;
  for (let p = 0; p < panels; p++) {
    const mid = (p + 0.5) * h;
    for (let q = 0; q < 5; q++) sum += GL_W[q] * cubicSpeed(mid + 0.5 * h * GL_X[q]);
  }
  return 0.5 * h * sum;
}

test('interpolation benchmarks', () => {
  // (1) A point on a cubic, stride 3.
  {
    const out = new Float64Array(3);
    const curve = new CubicBezierCurve3(v(0), v(1), v(2), v(3));
    const target = new Vector3();
    const a = P.subarray(0, 3);
    const b = P.subarray(3, 6);
    const c = P.subarray(6, 9);
    const d = P.subarray(9, 12);
    const results = [
      best('ours bezier (de Casteljau, any degree)', (i) => consume(bezier(out, P, 3, tOf(i))[0])),
      best('three.js CubicBezierCurve3.getPoint', (i) => consume(curve.getPoint(tOf(i), target).x)),
      best('gl-matrix vec3.bezier (Bernstein, cubic only)', (i) => consume(glBezier(out, a, b, c, d, tOf(i))[0])),
    ];
    printWithOverhead('Cubic Bézier point, stride 3 (ns/op)', results);
  }

  // (1b) The same cubic as another harness used it: plain-array inputs, and a
  // call site shared by several curves (array kinds, strides, degrees), which
  // makes the element loads in the shared kernels polymorphic.
  {
    const arr = Array.from(P);
    const outArr = [0, 0, 0];
    const out = new Float64Array(3);
    const curve = new CubicBezierCurve3(v(0), v(1), v(2), v(3));
    const target = new Vector3();
    const results = [
      best('ours bezier, number[] points and out (monomorphic)', (i) => consume(bezier(outArr, arr, 3, tOf(i))[0])),
    ];
    // Pollute: the lesson's figures call the same functions with 2D points,
    // integer-valued arrays (SMI elements), subarrays, Float32Array and other degrees.
    const shapes: [number[] | Float64Array | Float32Array, number][] = [
      [[0, 0, 1, 1, 2, 0], 2],
      [[0, 0.5, 1.5, 2.5, 3, 4, 5, 6], 2],
      [Float64Array.from([0, 1, 2, 3, 4, 5, 6, 7]), 2],
      [new Float64Array(24).subarray(2, 14), 3],
      [Float32Array.from(P), 3],
      [[0, 1, 2], 1],
      [Float64Array.from({ length: 18 }, (_, j) => j), 3],
    ];
    for (let r = 0; r < 20000; r++) {
      const [pts, stride] = shapes[r % shapes.length];
      consume(bezier(r & 1 ? out : outArr, pts, stride, tOf(r))[0]);
      consume(interpolation.bezierDerivative(out, pts, stride, tOf(r))[0]);
    }
    results.push(
      best('ours bezier, Float64Array, after shared call sites', (i) => consume(bezier(out, P, 3, tOf(i))[0])),
      best('ours bezier, number[], after shared call sites', (i) => consume(bezier(outArr, arr, 3, tOf(i))[0])),
      best('ours bezierCubic3 (3D cubic, Float64Array, no dispatch)', (i) => consume(bezierCubic3(out, P, tOf(i))[0])),
      best('three.js CubicBezierCurve3.getPoint', (i) => consume(curve.getPoint(tOf(i), target).x)),
    );
    printWithOverhead('Cubic Bézier point, plain arrays and shared call sites (ns/op)', results);
  }

  // (2) A degree-5 curve: three.js and gl-matrix have no general degree, so
  // ours is compared with the Bernstein-sum form built on our bernstein().
  {
    const P5 = Float64Array.from({ length: 18 }, (_, j) => Math.sin(j * 1.7) * 3);
    const out = new Float64Array(3);
    const results = [
      best('ours bezier, degree 5', (i) => consume(bezier(out, P5, 3, tOf(i))[0])),
      best('Bernstein sum Σ bernstein(5, i, t) Pᵢ', (i) => {
        const t = tOf(i);
        let x = 0;
        let y = 0;
        let z = 0;
        for (let j = 0; j <= 5; j++) {
          const w = bernstein(5, j, t);
          x += w * P5[3 * j];
          y += w * P5[3 * j + 1];
          z += w * P5[3 * j + 2];
        }
        consume(x + y + z);
      }),
    ];
    printWithOverhead('Degree-5 Bézier point, stride 3 (ns/op)', results);
  }

  // (3) Arc length → t with the same 200-chord table.
  {
    const curve = new CubicBezierCurve3(v(0), v(1), v(2), v(3));
    curve.arcLengthDivisions = 200;
    curve.updateArcLengths();
    const table = arcLengthTable(P, 3, 200);
    const total = curveLength(table);
    const results = [
      best('ours tAtArcLength (200 samples)', (i) => consume(tAtArcLength(table, tOf(i) * total))),
      // distance 0 is falsy in three.js, so it maps u · (its total length).
      best('three.js curve.getUtoTmapping (200 divisions)', (i) => consume(curve.getUtoTmapping(tOf(i), 0))),
    ];
    printWithOverhead('Arc length → t, table of 200 chords (ns/op)', results);
  }

  // (4) Accuracy of equal-arc-length spacing at equal table sizes.
  {
    const L = trueLength(1);
    const targets = 20;
    const rows: string[][] = [];
    for (const N of [50, 200, 1000]) {
      const table = arcLengthTable(P, 3, N);
      const ours = curveLength(table);
      const curve = new CubicBezierCurve3(v(0), v(1), v(2), v(3));
      curve.arcLengthDivisions = N;
      curve.updateArcLengths();
      let errOurs = 0;
      let errThree = 0;
      let errUniform = 0;
      for (let j = 0; j < targets; j++) {
        const u = (j + 0.5) / targets;
        const goal = u * L;
        errOurs = Math.max(errOurs, Math.abs(trueLength(tAtArcLength(table, u * ours)) - goal) / L);
        errThree = Math.max(errThree, Math.abs(trueLength(curve.getUtoTmapping(u, 0)) - goal) / L);
        errUniform = Math.max(errUniform, Math.abs(trueLength(u) - goal) / L);
      }
      rows.push([
        String(N),
        errOurs.toExponential(3),
        errThree.toExponential(3),
        (errOurs / errThree).toFixed(3),
        errUniform.toExponential(3),
        ((L - ours) / L).toExponential(3),
      ]);
    }
    const header = [
      'table samples N',
      'ours max abs(s_true(t) − s_target) / L',
      'three.js same',
      'ratio ours / three',
      'no reparameterization (t = u)',
      'table length error (L − s_N) / L',
    ];
    const lines = [
      `\n### Equal-arc-length spacing error, ${targets} targets, reference length L = ${L.toFixed(12)} (Gauss–Legendre)`,
      `| ${header.join(' | ')} |`,
      `|${header.map(() => '---').join('|')}|`,
      ...rows.map((r) => `| ${r.join(' | ')} |`),
    ];
    console.log(lines.join('\n'));
  }
});
