/**
 * A skeleton as a hierarchy of joints: forward kinematics (local frames to
 * world frames) and the skinning matrices C_j = world_j · inverseBind_j.
 *
 * Storage: every per-joint matrix is a 4×4 column-major block of 16 numbers
 * (see ./mat4), all joints in one Float64Array (joint j at offset 16 j).
 * `parents[j]` is the parent's index, −1 for a root, and must be < j, so one
 * pass in index order sees every parent before its children.
 *
 * Correction to the slides: they write p_j = M_j · p_{j−1}, which applies
 * the local transform of joint j to the parent's position expressed in world
 * space — the wrong order for a chain of local frames. Each M_j maps joint
 * j's frame into its parent's, so the world position is
 * p_j = M₀ M₁ … M_j · 0 (the translation column of the world matrix),
 * which is what {@link forwardKinematics} and {@link jointPositions} compute.
 *
 * Style (gl-matrix): out first and returned; nothing allocates. Float64.
 */

import { SINGULAR_RELATIVE_DET, invert } from './mat4';

/** Parent indices: −1 for a root, otherwise an earlier joint. */
export type Parents = ArrayLike<number>;
/** Matrices, 16 numbers per joint, written by a function. */
export type MatrixArray = Float64Array | Float32Array | number[];

const M4 = new Float64Array(16);

/** Number of joints of `parents`, after checking that every parent comes first. */
export function checkParents(parents: Parents): number {
  const n = parents.length;
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    if (!(p === -1 || (Number.isInteger(p) && p >= 0 && p < j))) {
      throw new RangeError(
        `skeleton: joint ${j} has parent ${p}; a parent must be −1 (root) or an earlier joint (0…${j - 1})`,
      );
    }
  }
  return n;
}

/** Checks that `m` holds at least `count` matrices (16 numbers each). */
function checkMatrices(fn: string, name: string, m: ArrayLike<number>, count: number): void {
  if (m.length < 16 * count) {
    throw new RangeError(`${fn}: ${name} holds ${m.length} numbers, ${16 * count} needed for ${count} joints`);
  }
}

/**
 * out[o..o+16) = a[ao..ao+16) · b[bo..bo+16). Every entry of a is read before
 * the first write and b one column at a time, so out may alias a or b at the
 * same offset.
 */
function multiplyAt(
  out: MatrixArray,
  o: number,
  a: ArrayLike<number>,
  ao: number,
  b: ArrayLike<number>,
  bo: number,
): void {
  const a00 = a[ao], a10 = a[ao + 1], a20 = a[ao + 2], a30 = a[ao + 3];
  const a01 = a[ao + 4], a11 = a[ao + 5], a21 = a[ao + 6], a31 = a[ao + 7];
  const a02 = a[ao + 8], a12 = a[ao + 9], a22 = a[ao + 10], a32 = a[ao + 11];
  const a03 = a[ao + 12], a13 = a[ao + 13], a23 = a[ao + 14], a33 = a[ao + 15];
  for (let c = 0; c < 16; c += 4) {
    const b0 = b[bo + c], b1 = b[bo + c + 1], b2 = b[bo + c + 2], b3 = b[bo + c + 3];
    out[o + c] = a00 * b0 + a01 * b1 + a02 * b2 + a03 * b3;
    out[o + c + 1] = a10 * b0 + a11 * b1 + a12 * b2 + a13 * b3;
    out[o + c + 2] = a20 * b0 + a21 * b1 + a22 * b2 + a23 * b3;
    out[o + c + 3] = a30 * b0 + a31 * b1 + a32 * b2 + a33 * b3;
  }
}

/**
 * Forward kinematics: world_j = world_parent(j) · local_j, world_root =
 * local_root, in index order. `local[16 j…]` maps joint j's frame into its
 * parent's (or the world for a root). out may alias local. Returns outWorld.
 *
 * @throws RangeError when a parent does not come before its child, or an
 *   array is too short.
 */
export function forwardKinematics<T extends MatrixArray>(outWorld: T, parents: Parents, local: ArrayLike<number>): T {
  const n = checkParents(parents);
  checkMatrices('forwardKinematics', 'local', local, n);
  checkMatrices('forwardKinematics', 'outWorld', outWorld, n);
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    const o = 16 * j;
    if (p < 0) {
      for (let i = 0; i < 16; i++) outWorld[o + i] = local[o + i];
    } else {
      multiplyAt(outWorld, o, outWorld, 16 * p, local, o);
    }
  }
  return outWorld;
}

/**
 * Skinning matrices C_j = world_j · inverseBind_j: a rest-pose vertex is
 * taken into joint j's rest frame (inverseBind_j = world_j(rest)⁻¹), then out
 * with the joint's current world matrix. Computed once per frame per joint.
 * The joint count is world.length / 16. out may alias either input. Returns out.
 *
 * @throws RangeError when inverseBind or out is shorter than world.
 */
export function skinningMatrices<T extends MatrixArray>(out: T, world: ArrayLike<number>, inverseBind: ArrayLike<number>): T {
  const n = Math.floor(world.length / 16);
  checkMatrices('skinningMatrices', 'inverseBind', inverseBind, n);
  checkMatrices('skinningMatrices', 'out', out, n);
  for (let j = 0; j < n; j++) multiplyAt(out, 16 * j, world, 16 * j, inverseBind, 16 * j);
  return out;
}

/**
 * Inverse bind matrices from the rest pose's world matrices (one inverse per
 * joint; setup, not per frame). out may alias restWorld. Returns out.
 *
 * @throws RangeError naming the joint whose rest matrix is singular.
 */
export function inverseBindMatrices<T extends MatrixArray>(out: T, restWorld: ArrayLike<number>): T {
  const n = Math.floor(restWorld.length / 16);
  checkMatrices('inverseBindMatrices', 'out', out, n);
  for (let j = 0; j < n; j++) {
    const o = 16 * j;
    for (let i = 0; i < 16; i++) M4[i] = restWorld[o + i];
    if (invert(M4, M4) === null) {
      throw new RangeError(
        `inverseBindMatrices: the rest matrix of joint ${j} is singular (relative det ≤ ${SINGULAR_RELATIVE_DET})`,
      );
    }
    for (let i = 0; i < 16; i++) out[o + i] = M4[i];
  }
  return out;
}

/**
 * World positions of the joints, p_j = world_j · 0 = the translation column
 * (3 numbers per joint). Returns out.
 */
export function jointPositions<T extends Float64Array | Float32Array | number[]>(out: T, world: ArrayLike<number>): T {
  const n = Math.floor(world.length / 16);
  if (out.length < 3 * n) throw new RangeError(`jointPositions: out holds ${out.length} numbers, ${3 * n} needed`);
  for (let j = 0; j < n; j++) {
    out[3 * j] = world[16 * j + 12];
    out[3 * j + 1] = world[16 * j + 13];
    out[3 * j + 2] = world[16 * j + 14];
  }
  return out;
}
