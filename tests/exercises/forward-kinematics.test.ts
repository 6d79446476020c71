import { exercise } from '../../src/exercises/forward-kinematics';
import { gradesExercise } from './harness';
import { rejectsStarter } from './rejects-starter';

type M = number[];

/** a·b for 4×4 column-major matrices, entry by entry. */
const mul = (a: M, b: M): M => Array.from({ length: 16 }, (_, k) => {
  const r = k % 4;
  const c = (k - r) / 4;
  return a[r] * b[4 * c] + a[4 + r] * b[4 * c + 1] + a[8 + r] * b[4 * c + 2] + a[12 + r] * b[4 * c + 3];
});
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Builds each world matrix from the ones before, with a rule for one joint. */
const byJoint = (rule: (world: M[], parents: number[], local: M[], j: number) => M) => (parents: number[], local: M[]) => {
  const world: M[] = [];
  for (let j = 0; j < parents.length; j++) world.push(rule(world, parents, local, j));
  return world;
};

const ROOT = 'gives a root (parent −1) its own local matrix as its world matrix';
const ORDER = 'multiplies parent world · local, so a joint’s offset is turned by the rotations above it';
const TREE = 'goes down the whole tree: world = the local matrices multiplied from the root down to the joint';

gradesExercise(
  exercise,
  {
    'in index order, parent world · local': byJoint((world, parents, local, j) => (parents[j] < 0 ? local[j].slice() : mul(world[parents[j]], local[j]))),
    'recursively, walking up to the root and multiplying M₀ M₁ … M_j (no memo)': (parents: number[], local: M[]) => {
      const worldOf = (j: number): M => (parents[j] < 0 ? local[j].slice() : mul(worldOf(parents[j]), local[j]));
      return parents.map((_, j) => worldOf(j));
    },
  },
  {
    'multiplies local · parent world (the slides’ order)': [
      byJoint((world, parents, local, j) => (parents[j] < 0 ? local[j].slice() : mul(local[j], world[parents[j]]))),
      ORDER,
    ],
    'uses the parent’s local matrix instead of its world matrix (one level deep)': [
      byJoint((_, parents, local, j) => (parents[j] < 0 ? local[j].slice() : mul(local[parents[j]], local[j]))),
      TREE,
    ],
    'forgets the root: leaves its world matrix the identity': [
      byJoint((world, parents, local, j) => (parents[j] < 0 ? IDENTITY.slice() : mul(world[parents[j]], local[j]))),
      ROOT,
    ],
    'takes the joint before as the parent (a chain, parents ignored)': [
      byJoint((world, _, local, j) => (j === 0 ? local[0].slice() : mul(world[j - 1], local[j]))),
      TREE,
    ],
    'world = local (no product)': [(_: number[], local: M[]) => local.map((m) => m.slice()), ORDER],
    'adds the translations down the chain but keeps each joint’s own rotation (positions passed down, not matrices)': [
      byJoint((world, parents, local, j) => {
        if (parents[j] < 0) return local[j].slice();
        const m = local[j].slice();
        for (let i = 12; i < 15; i++) m[i] += world[parents[j]][i];
        return m;
      }),
      ORDER,
    ],
  },
);

rejectsStarter(exercise);
