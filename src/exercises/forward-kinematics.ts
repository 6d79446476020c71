/** Exercise forward-kinematics (lesson skeleton): the world matrix of every joint from the local ones, down the tree. */
import fc from 'fast-check';
import { forwardKinematics as coreForwardKinematics } from '../core/skeleton';
import { EPS64 } from '../core/tolerance';
import { rigidMat4 } from './arbitraries';
import { compareVector, show } from './compare';
import type { Exercise, Property, StudentFn } from './grader';

/** src/core's `forwardKinematics` in the exercise's style: one 16-number array per joint, new arrays back. */
export function reference(parents: number[], local: number[][]): number[][] {
  // Copied with set: Array.prototype.flat costs some 40 µs here, most of a full check's time.
  const flat = new Float64Array(16 * parents.length);
  local.forEach((m, j) => flat.set(m, 16 * j));
  const world = coreForwardKinematics(new Float64Array(16 * parents.length), parents, flat);
  return parents.map((_, j) => Array.from(world.subarray(16 * j, 16 * j + 16)));
}

const MAX_JOINTS = 8;
const rigid = rigidMat4();

/**
 * Skeletons of minJoints to maxJoints joints. A pick p < j makes p the parent
 * of joint j (−1: another root); a pick ≥ j makes it the joint before (a
 * chain), so a failing tree shrinks towards a chain.
 */
function skeleton(minJoints: number, maxJoints: number): fc.Arbitrary<unknown[]> {
  return fc
    .tuple(
      fc.array(rigid, { minLength: minJoints, maxLength: maxJoints }),
      fc.array(fc.integer({ min: -1, max: MAX_JOINTS }), { minLength: MAX_JOINTS, maxLength: MAX_JOINTS }),
    )
    .map(([local, picks]): unknown[] => [local.map((_, j) => (j === 0 ? -1 : picks[j] >= j ? j - 1 : picks[j])), local]);
}

/** Given parents (a shape the lesson names), a local matrix for each joint. */
function shaped(shapes: number[][]): fc.Arbitrary<unknown[]> {
  return fc
    .tuple(fc.constantFrom(...shapes), fc.array(rigid, { minLength: MAX_JOINTS, maxLength: MAX_JOINTS }))
    .map(([parents, local]): unknown[] => [parents, local.slice(0, parents.length)]);
}

/** A chain, a star on the root, two roots, a branch off a joint that is not the one before, a long chain. */
const SHAPES = [
  [-1, 0, 1, 2],
  [-1, 0, 0, 0],
  [-1, 0, -1, 2],
  [-1, 0, 1, 0, 3],
  [-1, 0, 1, 2, 3, 4, 5, 6],
];

/** Every joint a root: 1 to 4 of them. */
const roots = fc.array(rigid, { minLength: 1, maxLength: 4 }).map((local): unknown[] => [local.map(() => -1), local]);
const shortChains = shaped([[-1, 0], [-1, 0, 1]]);
const trees = fc.oneof(skeleton(3, MAX_JOINTS), shaped(SHAPES));

function agrees(fn: StudentFn, input: unknown[]) {
  const [parents, local] = input as [number[], number[][]];
  const expected = reference(parents, local);
  const actual = fn(parents, local);
  if (!Array.isArray(actual)) return { expected, actual, message: `expected an array of ${parents.length} matrices, got ${show(actual)}` };
  if (actual.length !== parents.length) return { expected, actual, message: `expected ${parents.length} matrices (one per joint), got ${actual.length}` };
  // Positions add up down the chain: the tolerance grows with the offsets.
  const scale = local.reduce((s, m) => s + Math.abs(m[12]) + Math.abs(m[13]) + Math.abs(m[14]), 0);
  for (let j = 0; j < parents.length; j++) {
    const bad = compareVector(actual[j], expected[j], EPS64, scale);
    if (bad) return { expected, actual, message: `the world matrix of joint ${j} (parent ${parents[j]}): ${bad}` };
  }
  return null;
}

const properties: Property[] = [
  {
    name: 'gives a root (parent −1) its own local matrix as its world matrix',
    arbitrary: roots,
    check: agrees,
  },
  {
    name: 'multiplies parent world · local, so a joint’s offset is turned by the rotations above it',
    arbitrary: shortChains,
    check: agrees,
  },
  {
    name: 'goes down the whole tree: world = the local matrices multiplied from the root down to the joint',
    arbitrary: trees,
    check: agrees,
  },
];

export const exercise: Exercise = {
  id: 'forward-kinematics',
  lesson: 'skeleton',
  signature: { name: 'forwardKinematics', params: ['parents', 'local'] },
  task: 'Return the world matrix of every joint, world[j] = world[parents[j]] · local[j] (local[j] itself for a root, parents[j] = −1; every parent comes before its children), each a 4×4 matrix as 16 numbers column-major (row i, column j at index 4j + i, the translation at 12, 13, 14).',
  starter: `function forwardKinematics(parents, local) {
  // local[j] takes a point from joint j's axes into its parent's; a parent comes before its children.
  const world = [];
  for (let j = 0; j < parents.length; j++) world.push(local[j].slice());
  return world;
}
`,
  properties,
  reference,
};
