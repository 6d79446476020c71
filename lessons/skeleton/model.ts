/**
 * The kinematic chain lesson's model: a planar chain of three bones (joints
 * p₀…p₃, each tied to its parent by M_j = T_j R_j) and the character's tree.
 * The forward kinematics is src/core/skeleton.ts; this file builds the local
 * matrices from the sliders and writes the slides' form p_j = M_j · p_{j−1}
 * for comparison. Setup helpers allocate; the per-frame ones write into out.
 */
import { DEG } from '../../src/core/angles';
import { forwardKinematics, skinningMatrices } from '../../src/core/skeleton';
import { characterRig, createJointRotations, JOINT, JOINT_COUNT, poseLocal, setJointRotation, type CharacterRig } from '../../src/render/character';

/** Bone lengths of the planar chain: joint j sits CHAIN_LENGTHS[j − 1] along its parent's local x. */
export const CHAIN_LENGTHS: readonly number[] = [1, 0.8, 0.6];
/** Parents of the chain p₀ → p₁ → p₂ → p₃ (p₃ is the tip: it has a frame but no rotation slider). */
export const CHAIN_PARENTS: readonly number[] = [-1, 0, 1, 2];
export const CHAIN_JOINTS = 4;

/** M = T(tx, ty) R_z(angle), written at joint j of out (column major). */
export function planarLocal(out: Float64Array, j: number, tx: number, ty: number, angle: number): Float64Array {
  const c = Math.cos(angle), s = Math.sin(angle);
  const o = 16 * j;
  out[o] = c; out[o + 1] = s; out[o + 2] = 0; out[o + 3] = 0;
  out[o + 4] = -s; out[o + 5] = c; out[o + 6] = 0; out[o + 7] = 0;
  out[o + 8] = 0; out[o + 9] = 0; out[o + 10] = 1; out[o + 11] = 0;
  out[o + 12] = tx; out[o + 13] = ty; out[o + 14] = 0; out[o + 15] = 1;
  return out;
}

/**
 * The chain's local matrices from its joint angles (radians): M₀ = R(θ₀) at
 * the origin, M_j = T(L_{j−1}, 0) R(θ_j), and the tip M₃ = T(L₂, 0).
 */
export function chainLocal(out: Float64Array, theta0: number, theta1: number, theta2: number): Float64Array {
  planarLocal(out, 0, 0, 0, theta0);
  planarLocal(out, 1, CHAIN_LENGTHS[0], 0, theta1);
  planarLocal(out, 2, CHAIN_LENGTHS[1], 0, theta2);
  planarLocal(out, 3, CHAIN_LENGTHS[2], 0, 0);
  return out;
}

/** The right positions p_j = M₀ … M_j · 0 (x, y per joint) from world matrices. */
export function chainPositions(out: Float64Array, world: ArrayLike<number>): Float64Array {
  for (let j = 0; j < CHAIN_JOINTS; j++) {
    out[2 * j] = world[16 * j + 12];
    out[2 * j + 1] = world[16 * j + 13];
  }
  return out;
}

/**
 * The slides' recursion p₀ = M₀ · 0, p_j = M_j · p_{j−1} (x, y per joint): it
 * turns the parent's world position by the child's own rotation and adds the
 * child's own offset, so the parents' rotations never reach the offsets.
 */
export function slideChainPositions(out: Float64Array, local: ArrayLike<number>): Float64Array {
  out[0] = local[12];
  out[1] = local[13];
  for (let j = 1; j < CHAIN_JOINTS; j++) {
    const o = 16 * j;
    const x = out[2 * j - 2], y = out[2 * j - 1];
    out[2 * j] = local[o] * x + local[o + 4] * y + local[o + 12];
    out[2 * j + 1] = local[o + 1] * x + local[o + 5] * y + local[o + 13];
  }
  return out;
}

/** Distance between the tips that the two forms give. */
export function tipGap(right: ArrayLike<number>, slide: ArrayLike<number>): number {
  const k = 2 * (CHAIN_JOINTS - 1);
  return Math.hypot(right[k] - slide[k], right[k + 1] - slide[k + 1]);
}

/** The sliders of the tree figure, degrees. */
export interface TreePose {
  chest: number;
  neck: number;
  shoulder: number;
  elbow: number;
  hip: number;
  knee: number;
}

/** The joints the tree sliders turn, and about which local axis. */
export const TREE_SLIDERS = {
  chest: { joint: JOINT.chest, axis: 'bend' },
  neck: { joint: JOINT.neck, axis: 'bend' },
  shoulder: { joint: JOINT.leftShoulder, axis: 'bend' },
  elbow: { joint: JOINT.leftElbow, axis: 'bend' },
  hip: { joint: JOINT.rightHip, axis: 'swing' },
  knee: { joint: JOINT.rightKnee, axis: 'swing' },
} as const;

/** Writes the animated rotations A_j of the tree sliders (other joints stay at rest). Returns out. */
export function treeRotations(out: Float64Array, pose: Readonly<TreePose>): Float64Array {
  for (let j = 0; j < JOINT_COUNT; j++) {
    out[4 * j] = 0; out[4 * j + 1] = 0; out[4 * j + 2] = 0; out[4 * j + 3] = 1;
  }
  for (const key of Object.keys(TREE_SLIDERS) as (keyof TreePose)[]) {
    const { joint, axis } = TREE_SLIDERS[key];
    const a = pose[key] * DEG;
    if (axis === 'bend') setJointRotation(out, joint, a);
    else setJointRotation(out, joint, 0, a);
  }
  return out;
}

/** Everything the tree figure and its readouts show for one pose. */
export interface TreeState {
  readonly rig: CharacterRig;
  readonly rotations: Float64Array;
  /** M′_j, 16 per joint. */
  readonly local: Float64Array;
  /** M_Global(j), 16 per joint. */
  readonly world: Float64Array;
  /** C_j = M_Global(j) M_Init(j)⁻¹, 16 per joint. */
  readonly skin: Float64Array;
}

/** Fresh buffers for the tree (setup). */
export function createTreeState(): TreeState {
  const n = 16 * JOINT_COUNT;
  return {
    rig: characterRig('spread'),
    rotations: createJointRotations(),
    local: new Float64Array(n),
    world: new Float64Array(n),
    skin: new Float64Array(n),
  };
}

/** Poses the tree: M′_j, M_Global(j) and C_j for every joint. No allocation. Returns s. */
export function poseTree(s: TreeState, pose: Readonly<TreePose>): TreeState {
  treeRotations(s.rotations, pose);
  poseLocal(s.local, s.rig, s.rotations);
  forwardKinematics(s.world, s.rig.parents, s.local);
  skinningMatrices(s.skin, s.world, s.rig.inverseBind);
  return s;
}

/** Indices of the joints whose world matrix differs between two posed trees (beyond round-off). */
export function movedJoints(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-12): number[] {
  const out: number[] = [];
  for (let j = 0; j < JOINT_COUNT; j++) {
    for (let i = 0; i < 16; i++) {
      if (Math.abs(a[16 * j + i] - b[16 * j + i]) > eps) {
        out.push(j);
        break;
      }
    }
  }
  return out;
}

/** Which matrix of the chosen joint a panel shows. */
export const MATRIX_KINDS = ['local', 'init', 'global', 'skin'] as const;
export type MatrixKind = (typeof MATRIX_KINDS)[number];
const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** j written as a subscript: 12 → ₁₂. */
export const subscript = (j: number) => String(j).replace(/\d/g, (d) => SUB[Number(d)]);

/** The readout label of one matrix of joint j, e.g. "C₅ = M_Global(5) M_Init(5)⁻¹". */
export function matrixLabel(kind: MatrixKind, j: number): string {
  const s = subscript(j);
  if (kind === 'local') return `M′${s} (local, animated)`;
  if (kind === 'init') return `M_Init(${j}) (bind pose)`;
  if (kind === 'global') return `M_Global(${j}) = M′₀ ⋯ M′${s}`;
  return `C${s} = M_Global(${j}) M_Init(${j})⁻¹`;
}

/** The 16 numbers of one matrix of joint j (a view into the state's arrays). */
export function matrixOf(s: TreeState, kind: MatrixKind, j: number): Float64Array {
  const src = kind === 'local' ? s.local : kind === 'init' ? s.rig.restWorld : kind === 'global' ? s.world : s.skin;
  return src.subarray(16 * j, 16 * j + 16);
}
