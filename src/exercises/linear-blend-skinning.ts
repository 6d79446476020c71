/** Exercise linear-blend-skinning (lesson skinning): one vertex moved by the weighted blend of its joints' skinning matrices. */
import fc from 'fast-check';
import { INFLUENCES, skinLBS } from '../core/skinning';
import { EPS64 } from '../core/tolerance';
import { rigidMat4 } from './arbitraries';
import { compareVector } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/**
 * src/core's `skinLBS` on a mesh of one vertex, returning [x, y, z]. The
 * unused slots (fewer than 4 influences) name joint 0 with weight 0, as a
 * mesh stores them.
 */
export function reference(rest: number[], boneMatrices: number[][], joints: number[], weights: number[]): number[] {
  const bones = new Float64Array(16 * boneMatrices.length);
  boneMatrices.forEach((m, j) => bones.set(m, 16 * j));
  const js = new Uint32Array(INFLUENCES);
  const ws = new Float32Array(INFLUENCES);
  js.set(joints);
  ws.set(weights); // exact: the weights drawn below are multiples of 2⁻¹⁶
  return Array.from(skinLBS(new Float64Array(3), Float64Array.from(rest), js, ws, bones));
}

/** Weights as multiples of 1/16 or of 2⁻¹⁶ summing to exactly 1: exact in Float32 (as a mesh stores them) and in any order of summing. */
function weightsFor(n: number): fc.Arbitrary<number[]> {
  return fc
    .tuple(fc.array(fc.integer({ min: 0, max: 100 }), { minLength: n, maxLength: n }), fc.constantFrom(16, 65536))
    .filter(([r]) => r.some((x) => x > 0))
    .map(([r, whole]) => {
      const sum = r.reduce((a, b) => a + b, 0);
      const k = r.map((x) => Math.floor((x * whole) / sum));
      // What the floors left over goes to the largest share, so the parts sum to `whole`.
      k[r.indexOf(Math.max(...r))] += whole - k.reduce((a, b) => a + b, 0);
      return k.map((x) => x / whole);
    });
}

const rest = fc.array(fc.integer({ min: -8, max: 8 }).map((k) => k / 4), { minLength: 3, maxLength: 3 });
const bone = rigidMat4(5);
const MAX_BONES = 5;

// Built once, picked by chain below: building arbitraries per drawn value is slow.
const WEIGHTS = Array.from({ length: INFLUENCES + 1 }, (_, n) => weightsFor(Math.max(n, 1)));
const BONES = Array.from({ length: MAX_BONES + 1 }, (_, n) => fc.array(bone, { minLength: n, maxLength: n }));
const JOINTS = Array.from({ length: MAX_BONES + 1 }, (_, b) =>
  Array.from({ length: INFLUENCES + 1 }, (_, n) => fc.array(fc.integer({ min: 0, max: Math.max(b - 1, 0) }), { minLength: n, maxLength: n })),
);

/** 1 to 4 influences on a skeleton of up to 5 bones, joint indices in any order (a joint may appear twice). */
const influences: fc.Arbitrary<unknown[]> = fc
  .tuple(fc.integer({ min: 1, max: MAX_BONES }), fc.integer({ min: 1, max: INFLUENCES }))
  .chain(([b, n]) => fc.tuple(rest, BONES[b], JOINTS[b][n], WEIGHTS[n]))
  .map((t): unknown[] => t);

/** Weight 1 on one slot, 0 on the others, which name bones that move elsewhere. */
const rigidSkinning: fc.Arbitrary<unknown[]> = fc
  .tuple(rest, BONES[4], fc.integer({ min: 0, max: INFLUENCES - 1 }), fc.integer({ min: 2, max: INFLUENCES }))
  .map(([v, bones, slot, n]): unknown[] => {
    const s = slot % n;
    const joints = Array.from({ length: n }, (_, k) => (k + 3 - s) % 4); // slot s names bone 3
    return [v, bones, joints, joints.map((_, k) => (k === s ? 1 : 0))];
  });

/** Tables that name bones out of order, skip some, or name one twice, on a skeleton of 5. */
const TABLES = [[4, 2], [3, 1, 4], [4, 0, 3, 2], [2, 2], [1], [0, 3, 3, 1]];
const lookUps: fc.Arbitrary<unknown[]> = fc
  .tuple(rest, BONES[MAX_BONES], fc.constantFrom(...TABLES))
  .chain(([v, bones, joints]) => WEIGHTS[joints.length].map((w): unknown[] => [v, bones, joints, w]));

/** One skinning matrix for every joint (the skeleton moves as a whole): the vertex moves rigidly with it. */
const wholeSkeleton: fc.Arbitrary<unknown[]> = fc
  .tuple(influences, bone)
  .map(([[v, bones, joints, w], m]): unknown[] => [v, (bones as number[][]).map(() => m.slice()), joints, w]);

function agrees(fn: StudentFn, input: unknown[]) {
  const [v, bones, joints, weights] = input as [number[], number[][], number[], number[]];
  const expected = reference(v, bones, joints, weights);
  const actual = fn(v, bones, joints, weights);
  const bad = compareVector(actual, expected, EPS64, 20);
  return bad ? { expected, actual, message: bad } : null;
}

const properties: Property[] = [
  {
    name: 'gives (Σ wₖ C_{joints[k]}) · rest for 1 to 4 influences, rest a point (the translation column counts)',
    arbitrary: influences,
    check: agrees,
  },
  {
    name: 'follows one joint exactly when its weight is 1 (rigid skinning), whatever bones the weight-0 slots name',
    arbitrary: rigidSkinning,
    check: agrees,
  },
  {
    name: 'looks each bone up through the joint index table: slot k uses boneMatrices[joints[k]]',
    arbitrary: lookUps,
    check: agrees,
  },
  {
    name: 'moves the vertex rigidly with the skeleton when every joint has the same skinning matrix',
    arbitrary: wholeSkeleton,
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'linear-blend-skinning',
  lesson: 'skinning',
  signature: { name: 'skinVertex', params: ['rest', 'boneMatrices', 'joints', 'weights'] },
  task: 'Return the skinned position [x, y, z] = (Σₖ weights[k] · C_{joints[k]}) · rest of one vertex, where rest is a point (w = 1), boneMatrices[j] is joint j’s skinning matrix C_j as 16 numbers column-major (row i, column j at index 4j + i, the translation at 12, 13, 14), and the weights are ≥ 0 and sum to 1 (no renormalizing).',
  starter: `function skinVertex(rest, boneMatrices, joints, weights) {
  // Influence k: the skinning matrix of joint joints[k], with the weight weights[k].
  const [x, y, z] = rest;
  return [x, y, z];
}
`,
  properties,
  reference,
};
