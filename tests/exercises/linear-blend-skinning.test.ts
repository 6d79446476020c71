import { exercise } from '../../src/exercises/linear-blend-skinning';
import { gradesExercise } from './harness';
import { rejectsStarter } from './rejects-starter';

type V = number[];

/** M·(x, y, z, w) for a column-major 4×4 M, the first three coordinates. */
const apply = (m: V, v: V, w = 1): V => [0, 1, 2].map((i) => m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * w);
const transposed = (m: V): V => m.map((_, k) => m[4 * (k % 4) + Math.floor(k / 4)]);

/** Σ over the influences of what `term` gives for each, scaled by `weight`. */
const blendPoints = (term: (m: V, v: V) => V, weight: (w: V, k: number) => number) => (rest: V, bones: V[], joints: number[], weights: V) =>
  joints.reduce<V>((acc, j, k) => {
    const p = term(bones[j], rest);
    return acc.map((x, i) => x + weight(weights, k) * p[i]);
  }, [0, 0, 0]);

const ANY = 'gives (Σ wₖ C_{joints[k]}) · rest for 1 to 4 influences, rest a point (the translation column counts)';
const RIGID = 'follows one joint exactly when its weight is 1 (rigid skinning), whatever bones the weight-0 slots name';
const TABLE = 'looks each bone up through the joint index table: slot k uses boneMatrices[joints[k]]';
const WHOLE = 'moves the vertex rigidly with the skeleton when every joint has the same skinning matrix';

gradesExercise(
  exercise,
  {
    'blends the matrices first, then applies the blend once (as the GPU does)': (rest: V, bones: V[], joints: number[], weights: V) => {
      const m = new Array<number>(16).fill(0);
      joints.forEach((j, k) => bones[j].forEach((x, i) => (m[i] += weights[k] * x)));
      return apply(m, rest);
    },
    'blends the positions each bone would give (the same sum, the other way round)': blendPoints(apply, (w, k) => w[k]),
    'renormalizes the weights by their sum (harmless for convex weights)': (rest: V, bones: V[], joints: number[], weights: V) => {
      const sum = weights.reduce((a, b) => a + b, 0);
      return blendPoints(apply, (w, k) => w[k] / sum)(rest, bones, joints, weights);
    },
  },
  {
    'weights not applied: a plain average of the influences': [blendPoints(apply, (w) => 1 / w.length), RIGID],
    'translation column dropped (rest blended as a direction, w = 0)': [blendPoints((m, v) => apply(m, v, 0), (w, k) => w[k]), WHOLE],
    'the first influence only': [(rest: V, bones: V[], joints: number[]) => apply(bones[joints[0]], rest), RIGID],
    'each matrix read row-major (transposed)': [blendPoints((m, v) => apply(transposed(m), v), (w, k) => w[k]), WHOLE],
    'bone k for slot k, the joint index table ignored': [
      (rest: V, bones: V[], joints: number[], weights: V) => blendPoints(apply, (w, k) => w[k])(rest, bones, joints.map((_, k) => k), weights),
      TABLE,
    ],
    'divides by the number of influences as well (a mean of the weighted positions)': [blendPoints(apply, (w, k) => w[k] / w.length), ANY],
    'adds the rest position to the blend (skinning matrices taken as offsets from the rest pose)': [
      (rest: V, bones: V[], joints: number[], weights: V) => blendPoints(apply, (w, k) => w[k])(rest, bones, joints, weights).map((x, i) => x + rest[i]),
      WHOLE,
    ],
  },
);

rejectsStarter(exercise);
