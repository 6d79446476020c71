/**
 * Rotation kernels against peers, measured in the same run:
 * ours (src/core, Float64Array) vs gl-matrix (Float32Array, as shipped) vs
 * three.js (Quaternion / Vector3 / Matrix4 objects).
 *
 * Inputs cycle through a preallocated pool of random unit quaternions, points
 * and matrices so the JIT cannot constant-fold; each result is consumed.
 * Every implementation sees a single array type (monomorphic call sites).
 *
 *   npx vitest run -c bench/vitest.config.ts bench/rotation.bench.ts
 */
import { test } from 'vitest';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3 } from 'three';
import * as Q from '../src/core/quaternion';
import { slerp } from '../src/core/slerp';
import { mulberry32 } from '../tests/helpers/rng';
import { SEED } from '../tests/helpers/tolerance';
import { consume, measure, printGroup, type BenchResult } from './harness';

const N = 1024; // pool size (power of two)
const MASK = N - 1;
/** Operations per measured call: amortizes the harness's closure call (its call site is megamorphic). */
const INNER = 32;
/** Interleaved passes; the best median per implementation is kept (the machine is shared). */
const PASSES = 5;

type Kernel = (i: number) => void;

/**
 * Measures each kernel (which performs INNER operations per call) in PASSES
 * interleaved passes and returns ns per single operation, best pass.
 */
function compare(kernels: [string, Kernel][]): BenchResult[] {
  const best = kernels.map(([name]) => ({ name, nsPerOp: Infinity }));
  for (let pass = 0; pass < PASSES; pass++) {
    kernels.forEach(([name, fn], k) => {
      const r = measure(name, fn, 40);
      best[k].nsPerOp = Math.min(best[k].nsPerOp, r.nsPerOp / INNER);
    });
  }
  return best;
}

test('rotation kernels: ours vs gl-matrix vs three.js (prints only)', () => {
  const rnd = mulberry32(SEED);

  // ---- pools
  const ourQ: Float64Array[] = [];
  const ourP: Float64Array[] = [];
  const ourM: Float64Array[] = [];
  const glQ: Float32Array[] = [];
  const glP: Float32Array[] = [];
  const glM: Float32Array[] = [];
  const thQ: Quaternion[] = [];
  const thP: Vector3[] = [];
  const thM: Matrix4[] = [];
  const ts = new Float64Array(N);
  for (let i = 0; i < N; i++) {
    // Shoemake's uniform random rotation
    const u1 = rnd();
    const u2 = rnd();
    const u3 = rnd();
    const r1 = Math.sqrt(1 - u1);
    const r2 = Math.sqrt(u1);
    const q = Q.fromValues(
      r1 * Math.sin(2 * Math.PI * u2),
      r1 * Math.cos(2 * Math.PI * u2),
      r2 * Math.sin(2 * Math.PI * u3),
      r2 * Math.cos(2 * Math.PI * u3),
    );
    const p = Float64Array.of(rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1);
    const m = Q.toMat3(new Float64Array(9), q) as Float64Array;
    ourQ.push(q);
    ourP.push(p);
    ourM.push(m);
    glQ.push(glQuat.fromValues(q[0], q[1], q[2], q[3]) as Float32Array);
    glP.push(glVec3.fromValues(p[0], p[1], p[2]) as Float32Array);
    glM.push(glMat3.fromQuat(glMat3.create(), glQ[i]) as Float32Array);
    thQ.push(new Quaternion(q[0], q[1], q[2], q[3]));
    thP.push(new Vector3(p[0], p[1], p[2]));
    thM.push(new Matrix4().makeRotationFromQuaternion(thQ[i]));
    ts[i] = rnd();
  }

  // ---- outputs (reused)
  const ourOutQ = Q.create();
  const ourOutP = new Float64Array(3);
  const ourOutM = new Float64Array(9);
  const glOutQ = glQuat.create() as Float32Array;
  const glOutP = glVec3.create() as Float32Array;
  const glOutM = glMat3.create() as Float32Array;
  const thOutQ = new Quaternion();
  const thOutP = new Vector3();
  const thOutM = new Matrix4();

  // Plain local bindings: vitest's module transform turns every imported
  // name into a property read on each call; the peers are loaded natively.
  const { multiply, rotatePoint, toMat3, fromMat3, fromMat3Unchecked } = Q;
  const slerpQ = slerp;
  const glMultiply = glQuat.multiply;
  const glTransformQuat = glVec3.transformQuat;
  const glFromQuat = glMat3.fromQuat;
  const glFromMat3 = glQuat.fromMat3;
  const glSlerp = glQuat.slerp;

  const groups: [string, BenchResult[], Record<string, string[]>][] = [];

  groups.push([
    'quaternion multiply a·b',
    compare([
      ['ours multiply (Float64Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) multiply(ourOutQ, ourQ[k & MASK], ourQ[(k + 1) & MASK]);
        consume(ourOutQ[0]);
      }],
      ['gl-matrix quat.multiply (Float32Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) glMultiply(glOutQ, glQ[k & MASK], glQ[(k + 1) & MASK]);
        consume(glOutQ[0]);
      }],
      ['three Quaternion.multiplyQuaternions', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutQ.multiplyQuaternions(thQ[k & MASK], thQ[(k + 1) & MASK]);
        consume(thOutQ.x);
      }],
    ]),
    {},
  ]);

  groups.push([
    'rotate a point by a unit quaternion',
    compare([
      ['ours rotatePoint (Float64Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) rotatePoint(ourOutP, ourQ[k & MASK], ourP[(k + 7) & MASK]);
        consume(ourOutP[0]);
      }],
      ['gl-matrix vec3.transformQuat (Float32Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) glTransformQuat(glOutP, glP[(k + 7) & MASK], glQ[k & MASK]);
        consume(glOutP[0]);
      }],
      ['three Vector3.copy(p).applyQuaternion(q)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutP.copy(thP[(k + 7) & MASK]).applyQuaternion(thQ[k & MASK]);
        consume(thOutP.x);
      }],
    ]),
    { note: ['', '', 'in-place API, so includes a copy'] },
  ]);

  groups.push([
    'quaternion → rotation matrix',
    compare([
      ['ours toMat3 (3×3, Float64Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) toMat3(ourOutM, ourQ[k & MASK]);
        consume(ourOutM[0]);
      }],
      ['gl-matrix mat3.fromQuat (3×3, Float32Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) glFromQuat(glOutM, glQ[k & MASK]);
        consume(glOutM[0]);
      }],
      ['three Matrix4.makeRotationFromQuaternion', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutM.makeRotationFromQuaternion(thQ[k & MASK]);
        consume(thOutM.elements[0]);
      }],
    ]),
    { note: ['', '', 'writes a 4×4 (via compose)'] },
  ]);

  groups.push([
    'rotation matrix → quaternion',
    compare([
      ['ours fromMat3 (checked + normalized)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) fromMat3(ourOutQ, ourM[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['ours fromMat3Unchecked (Shepperd only)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) fromMat3Unchecked(ourOutQ, ourM[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['gl-matrix quat.fromMat3 (Float32Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) glFromMat3(glOutQ, glM[k & MASK]);
        consume(glOutQ[0]);
      }],
      ['three Quaternion.setFromRotationMatrix(Matrix4)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutQ.setFromRotationMatrix(thM[k & MASK]);
        consume(thOutQ.x);
      }],
    ]),
    {
      note: [
        'validates (MᵀM = I, det = 1; throws otherwise), normalizes',
        'no validation, like the peers',
        'no validation',
        'no validation',
      ],
    },
  ]);

  // The same conversions fed plain number[] matrices, as a harness that builds its inputs with array literals does (three's
  // Matrix4.elements is a plain array too). Measured after the Float64Array group, so from here on the functions' call
  // sites have seen both array kinds: the cost of sharing one function between kinds shows here, not above.
  const plainM: number[][] = ourM.map((m) => Array.from(m));
  groups.push([
    'rotation matrix → quaternion, plain number[] inputs (call sites now see two array kinds)',
    compare([
      ['ours fromMat3 (checked), number[]', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) fromMat3(ourOutQ, plainM[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['ours fromMat3Unchecked, number[]', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) fromMat3Unchecked(ourOutQ, plainM[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['ours fromMat3Unchecked, Float64Array again', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) fromMat3Unchecked(ourOutQ, ourM[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['three Quaternion.setFromRotationMatrix(Matrix4)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutQ.setFromRotationMatrix(thM[k & MASK]);
        consume(thOutQ.x);
      }],
    ]),
    { note: ['validates, normalizes; copies into a Float64Array first', 'no validation; copies into a Float64Array first', 'after number[] calls: loads still see one kind', 'elements: a plain array'] },
  ]);

  groups.push([
    'slerp (shortest path)',
    compare([
      ['ours slerp (Float64Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) slerpQ(ourOutQ, ourQ[k & MASK], ourQ[(k + 3) & MASK], ts[k & MASK]);
        consume(ourOutQ[0]);
      }],
      ['gl-matrix quat.slerp (Float32Array)', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) glSlerp(glOutQ, glQ[k & MASK], glQ[(k + 3) & MASK], ts[k & MASK]);
        consume(glOutQ[0]);
      }],
      ['three Quaternion.slerpQuaternions', (i) => {
        for (let k = i * INNER, e = k + INNER; k < e; k++) thOutQ.slerpQuaternions(thQ[k & MASK], thQ[(k + 3) & MASK], ts[k & MASK]);
        consume(thOutQ.x);
      }],
    ]),
    {},
  ]);

  for (const [title, results, extra] of groups) printGroup(title, results, extra);
});
