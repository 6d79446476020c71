/**
 * The small character of the skeletal-animation lessons: a branching rig of
 * 16 joints (pelvis, chest, neck, head; shoulder, elbow and wrist of each arm;
 * hip, knee and ankle of each leg) in two rest (bind) poses, and a mesh of it
 * made of one capped tube per limb, as flat typed arrays ready for src/core
 * skinning (Float32 positions, 3 per vertex; Uint16 triangle indices).
 *
 * Frames: y up, the character faces +z, its left is +x, metres. Every joint's
 * rest frame has its local +y along its bone (towards the bone's tip) and its
 * local z equal to world z (all bones lie in the frontal plane z = 0 at rest),
 * so a rotation about local z bends a limb in the frontal plane, about local
 * x swings it forwards or back, about local y twists it along the bone.
 *
 * The local matrix of joint j is M_j = T_j R_j (see ./../core/skeleton):
 * T_j the offset from the parent's joint in the parent's frame, R_j the rest
 * rotation relative to the parent's. A pose multiplies an animated rotation
 * on the right: M′_j = T_j R_j A_j (A_j about joint j's own axes).
 *
 * Setup functions allocate; {@link poseLocal} and {@link setJointRotation}
 * (per frame) do not.
 */
import { BufferAttribute, BufferGeometry } from 'three';
import { fromAxisAngle, multiply } from '../core/quaternion';
import { forwardKinematics, inverseBindMatrices } from '../core/skeleton';

const X_AXIS = [1, 0, 0], Y_AXIS = [0, 1, 0], Z_AXIS = [0, 0, 1];
const QX = new Float64Array(4), QY = new Float64Array(4), QZ = new Float64Array(4);

/** The rest poses: arms spread level and legs apart ("crucifixion", T-pose), or standing with arms down. */
export type RestPose = 'spread' | 'standing';
export const REST_POSES: readonly RestPose[] = ['spread', 'standing'];

/** Joint indices by name. */
export const JOINT = {
  pelvis: 0,
  chest: 1,
  neck: 2,
  head: 3,
  leftShoulder: 4,
  leftElbow: 5,
  leftWrist: 6,
  rightShoulder: 7,
  rightElbow: 8,
  rightWrist: 9,
  leftHip: 10,
  leftKnee: 11,
  leftAnkle: 12,
  rightHip: 13,
  rightKnee: 14,
  rightAnkle: 15,
} as const;
export type JointName = keyof typeof JOINT;

/** The index of a joint named as in {@link JOINT} (a select's value); an unknown name gives the root, 0. */
export function jointIndex(name: string): number {
  return Object.hasOwn(JOINT, name) ? JOINT[name as JointName] : 0;
}

/** Joint count. */
export const JOINT_COUNT = 16;

/** Names for readers, by joint index. */
export const JOINT_LABELS: readonly string[] = [
  'pelvis', 'chest', 'neck', 'head',
  'left shoulder', 'left elbow', 'left wrist',
  'right shoulder', 'right elbow', 'right wrist',
  'left hip', 'left knee', 'left ankle',
  'right hip', 'right knee', 'right ankle',
];

/** parents[j] < j, −1 for the root (the pelvis): the tree of the rig. */
export const PARENTS: readonly number[] = [-1, 0, 1, 2, 1, 4, 5, 1, 7, 8, 0, 10, 11, 0, 13, 14];

/** The limbs, each a chain of joints covered by one tube: torso (with neck and head), arms, legs. */
export const LIMBS: readonly (readonly number[])[] = [
  [0, 1, 2, 3],
  [4, 5, 6],
  [7, 8, 9],
  [10, 11, 12],
  [13, 14, 15],
];
export const LIMB_LABELS: readonly string[] = ['torso', 'left arm', 'right arm', 'left leg', 'right leg'];

/** The rig in one rest pose. All arrays are per joint, indexed as {@link JOINT}. */
export interface CharacterRig {
  readonly pose: RestPose;
  readonly parents: readonly number[];
  /** Rest local matrices M_j = T_j R_j, 16 numbers (column major) per joint. */
  readonly restLocal: Float64Array;
  /** Rest world matrices M_Init(j) = M₀ … M_j along the path from the root (the bind pose). */
  readonly restWorld: Float64Array;
  /** M_Init(j)⁻¹: takes a rest-pose point into joint j's frame. */
  readonly inverseBind: Float64Array;
  /** Bone segments in the rest pose, 6 numbers per joint: the joint, then its bone's tip (the next joint of its limb, or the limb's end). */
  readonly bones: Float64Array;
  /** Bone length (joint to tip) per joint, metres. */
  readonly boneLength: Float64Array;
}

// Rest positions of the joints and the limb ends (tips of the leaf bones), x y z.
const HEAD_TIP = [0, 1.78, 0];
const SPREAD = {
  joints: [
    [0, 1.0, 0], [0, 1.25, 0], [0, 1.5, 0], [0, 1.6, 0],
    [0.2, 1.45, 0], [0.48, 1.45, 0], [0.74, 1.45, 0],
    [-0.2, 1.45, 0], [-0.48, 1.45, 0], [-0.74, 1.45, 0],
    [0.1, 0.95, 0], [0.189, 0.529, 0], [0.279, 0.109, 0],
    [-0.1, 0.95, 0], [-0.189, 0.529, 0], [-0.279, 0.109, 0],
  ],
  tips: [HEAD_TIP, [0.88, 1.45, 0], [-0.88, 1.45, 0], [0.298, 0.021, 0], [-0.298, 0.021, 0]],
};
const STANDING = {
  joints: [
    [0, 1.0, 0], [0, 1.25, 0], [0, 1.5, 0], [0, 1.6, 0],
    [0.2, 1.45, 0], [0.21, 1.17, 0], [0.22, 0.91, 0],
    [-0.2, 1.45, 0], [-0.21, 1.17, 0], [-0.22, 0.91, 0],
    [0.09, 0.95, 0], [0.09, 0.52, 0], [0.09, 0.09, 0],
    [-0.09, 0.95, 0], [-0.09, 0.52, 0], [-0.09, 0.09, 0],
  ],
  tips: [HEAD_TIP, [0.222, 0.77, 0], [-0.222, 0.77, 0], [0.09, 0.0, 0], [-0.09, 0.0, 0]],
};

/**
 * Tube radius along each limb, as (t, r) knots: t = k at the limb's k-th
 * joint, t = (number of joints) at its end, linear between; a hemisphere of
 * the end radius caps each end.
 */
const PROFILES: readonly (readonly (readonly [number, number])[])[] = [
  [[0, 0.12], [1, 0.15], [1.8, 0.13], [2, 0.055], [3, 0.065], [3.4, 0.1], [4, 0.08]],
  [[0, 0.06], [1, 0.045], [2, 0.036], [2.5, 0.042], [3, 0.034]],
  [[0, 0.06], [1, 0.045], [2, 0.036], [2.5, 0.042], [3, 0.034]],
  [[0, 0.075], [1, 0.055], [2, 0.04], [3, 0.04]],
  [[0, 0.075], [1, 0.055], [2, 0.04], [3, 0.04]],
];

/** The limb (index into {@link LIMBS}) of each joint, and its place in that chain. */
const LIMB_OF: number[] = [];
const PLACE_IN_LIMB: number[] = [];
LIMBS.forEach((chain, l) => chain.forEach((j, k) => { LIMB_OF[j] = l; PLACE_IN_LIMB[j] = k; }));

/** Rest position of joint j's bone tip in a pose table. */
function tipOf(table: typeof SPREAD, j: number): number[] {
  const chain = LIMBS[LIMB_OF[j]];
  const k = PLACE_IN_LIMB[j];
  return k + 1 < chain.length ? table.joints[chain[k + 1]] : table.tips[LIMB_OF[j]];
}

/**
 * The rig in a rest pose: rest local and world matrices, inverse bind
 * matrices and bone segments. Setup (allocates).
 */
export function characterRig(pose: RestPose): CharacterRig {
  const table = pose === 'standing' ? STANDING : SPREAD;
  const restWorld = new Float64Array(16 * JOINT_COUNT);
  const bones = new Float64Array(6 * JOINT_COUNT);
  const boneLength = new Float64Array(JOINT_COUNT);
  const angle = new Float64Array(JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const p = table.joints[j];
    const t = tipOf(table, j);
    const dx = t[0] - p[0], dy = t[1] - p[1];
    boneLength[j] = Math.hypot(dx, dy, t[2] - p[2]);
    // The rotation about z that takes +y onto the bone (every rest bone lies in z = 0).
    angle[j] = Math.atan2(-dx, dy);
    const c = Math.cos(angle[j]), s = Math.sin(angle[j]);
    const o = 16 * j;
    restWorld.set([c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, p[0], p[1], p[2], 1], o);
    bones.set([p[0], p[1], p[2], t[0], t[1], t[2]], 6 * j);
  }
  // M_j = M_Init(parent)⁻¹ M_Init(j): rotations about z compose by adding angles.
  const restLocal = new Float64Array(16 * JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) {
    const pa = PARENTS[j];
    const o = 16 * j;
    if (pa < 0) {
      restLocal.set(restWorld.subarray(o, o + 16), o);
      continue;
    }
    const a = angle[j] - angle[pa];
    const c = Math.cos(a), s = Math.sin(a);
    const cp = Math.cos(angle[pa]), sp = Math.sin(angle[pa]);
    const p = table.joints[j], q = table.joints[pa];
    const wx = p[0] - q[0], wy = p[1] - q[1];
    // Offset in the parent's frame: R_parentᵀ (p_j − p_parent).
    restLocal.set([c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, cp * wx + sp * wy, -sp * wx + cp * wy, p[2] - q[2], 1], o);
  }
  // The world matrices again from the locals, so they agree to round-off with what forward kinematics gives.
  forwardKinematics(restWorld, PARENTS, restLocal);
  const inverseBind = inverseBindMatrices(new Float64Array(16 * JOINT_COUNT), restWorld);
  return { pose, parents: PARENTS, restLocal, restWorld, inverseBind, bones, boneLength };
}

/**
 * Per-joint animated rotations A_j as unit quaternions [x, y, z, w], 4 numbers
 * per joint (identity: the rest pose). Fresh array (setup).
 */
export function createJointRotations(): Float64Array {
  const q = new Float64Array(4 * JOINT_COUNT);
  for (let j = 0; j < JOINT_COUNT; j++) q[4 * j + 3] = 1;
  return q;
}

/**
 * Writes joint j's animated rotation from angles in radians about its own
 * axes: first `twist` about the bone (local y), then `swing` about local x,
 * then `bend` about local z (A = R_z(bend) R_x(swing) R_y(twist)). Returns out.
 */
export function setJointRotation(out: Float64Array, j: number, bend: number, swing = 0, twist = 0): Float64Array {
  fromAxisAngle(QZ, Z_AXIS, bend);
  fromAxisAngle(QX, X_AXIS, swing);
  fromAxisAngle(QY, Y_AXIS, twist);
  multiply(QZ, QZ, QX);
  multiply(QZ, QZ, QY);
  out.set(QZ, 4 * j);
  return out;
}

/**
 * The animated local matrices M′_j = M_j · A_j (rest local times the joint's
 * rotation quaternion, 4 numbers per joint). No allocation. out may not alias
 * rig.restLocal. Returns out.
 */
export function poseLocal(out: Float64Array, rig: CharacterRig, rotations: ArrayLike<number>): Float64Array {
  const L = rig.restLocal;
  for (let j = 0; j < JOINT_COUNT; j++) {
    const x = rotations[4 * j], y = rotations[4 * j + 1], z = rotations[4 * j + 2], w = rotations[4 * j + 3];
    // Rotation matrix of the quaternion, column major (unit quaternions assumed; normalised here against drift).
    const n = x * x + y * y + z * z + w * w;
    const s = n > 0 ? 2 / n : 0;
    const r00 = 1 - s * (y * y + z * z), r10 = s * (x * y + w * z), r20 = s * (x * z - w * y);
    const r01 = s * (x * y - w * z), r11 = 1 - s * (x * x + z * z), r21 = s * (y * z + w * x);
    const r02 = s * (x * z + w * y), r12 = s * (y * z - w * x), r22 = 1 - s * (x * x + y * y);
    const o = 16 * j;
    for (let r = 0; r < 3; r++) {
      const l0 = L[o + r], l1 = L[o + 4 + r], l2 = L[o + 8 + r];
      out[o + r] = l0 * r00 + l1 * r10 + l2 * r20;
      out[o + 4 + r] = l0 * r01 + l1 * r11 + l2 * r21;
      out[o + 8 + r] = l0 * r02 + l1 * r12 + l2 * r22;
    }
    out[o + 3] = 0; out[o + 7] = 0; out[o + 11] = 0;
    out[o + 12] = L[o + 12]; out[o + 13] = L[o + 13]; out[o + 14] = L[o + 14]; out[o + 15] = 1;
  }
  return out;
}

/** The character's skin in the rest pose of its rig. */
export interface CharacterMesh {
  /** Rest positions, 3 per vertex. */
  readonly positions: Float32Array;
  /** Rest normals (unit), 3 per vertex. */
  readonly normals: Float32Array;
  /** Triangles, 3 vertex indices each, counter-clockwise seen from outside. */
  readonly indices: Uint16Array;
  /** The limb (index into {@link LIMBS}) each vertex belongs to. */
  readonly limb: Uint8Array;
  /** Rigid skinning's joint per vertex: the nearest bone of its own limb. */
  readonly rigidJoint: Uint8Array;
  readonly vertexCount: number;
}

/** Mesh resolution: vertices around each ring, and the largest spacing of rings along a limb (metres). */
export interface MeshDetail {
  readonly around: number;
  readonly spacing: number;
}
export const DEFAULT_DETAIL: MeshDetail = { around: 14, spacing: 0.035 };
const CAP_RINGS = 3;

function profileRadius(profile: readonly (readonly [number, number])[], t: number): number {
  if (t <= profile[0][0]) return profile[0][1];
  for (let k = 1; k < profile.length; k++) {
    const [t1, r1] = profile[k];
    if (t <= t1) {
      const [t0, r0] = profile[k - 1];
      return r0 + ((t - t0) / (t1 - t0)) * (r1 - r0);
    }
  }
  return profile[profile.length - 1][1];
}

/**
 * The skin: per limb one straight tube along its chain of bones (all rest
 * limbs are straight), radius from the limb's profile, capped by hemispheres;
 * tubes overlap where limbs meet, as in a toy. About 2,000 vertices at the
 * default detail. Setup (allocates).
 */
export function characterMesh(rig: CharacterRig, detail: MeshDetail = DEFAULT_DETAIL): CharacterMesh {
  const around = Math.max(3, Math.floor(detail.around));
  const spacing = detail.spacing > 0 ? detail.spacing : DEFAULT_DETAIL.spacing;
  const pos: number[] = [], nrm: number[] = [], idx: number[] = [], limbOf: number[] = [], rigid: number[] = [];
  const B = rig.bones;
  LIMBS.forEach((chain, l) => {
    const profile = PROFILES[l];
    const first = 6 * chain[0], last = 6 * chain[chain.length - 1];
    const ax = B[first], ay = B[first + 1], az = B[first + 2];
    const ex = B[last + 3], ey = B[last + 4], ez = B[last + 5];
    const len = Math.hypot(ex - ax, ey - ay, ez - az);
    const dx = (ex - ax) / len, dy = (ey - ay) / len, dz = (ez - az) / len;
    // Ring frame: u in the frontal plane across the limb, v = forward (+z).
    const ux = dy, uy = -dx, uz = 0;
    const vx = 0, vy = 0, vz = 1;
    // Chain parameter t at each joint: arc length of the joints along the axis.
    const tAt: number[] = [0];
    for (let k = 0; k < chain.length; k++) tAt.push(tAt[k] + rig.boneLength[chain[k]]);
    const sToT = (s: number) => {
      for (let k = 0; k < chain.length; k++) if (s <= tAt[k + 1]) return k + (s - tAt[k]) / (tAt[k + 1] - tAt[k]);
      return chain.length;
    };
    // Rings: (s along the axis, radius, axial normal component).
    const rings: [number, number, number][] = [];
    const r0 = profileRadius(profile, 0), r1 = profileRadius(profile, chain.length);
    for (let c = CAP_RINGS; c >= 1; c--) {
      const phi = (c / (CAP_RINGS + 1)) * (Math.PI / 2);
      rings.push([-r0 * Math.sin(phi), r0 * Math.cos(phi), -Math.sin(phi)]);
    }
    const steps = Math.max(2, Math.ceil(len / spacing));
    for (let i = 0; i <= steps; i++) {
      const s = (i / steps) * len;
      rings.push([s, profileRadius(profile, sToT(s)), 0]);
    }
    for (let c = 1; c <= CAP_RINGS; c++) {
      const phi = (c / (CAP_RINGS + 1)) * (Math.PI / 2);
      rings.push([len + r1 * Math.sin(phi), r1 * Math.cos(phi), Math.sin(phi)]);
    }
    const base = pos.length / 3;
    const push = (x: number, y: number, z: number, nx: number, ny: number, nz: number) => {
      pos.push(x, y, z);
      nrm.push(nx, ny, nz);
      limbOf.push(l);
      // Nearest bone of this limb (ties to the earlier joint).
      let best = chain[0], bestD = Infinity;
      for (const j of chain) {
        const o = 6 * j;
        const sx = B[o + 3] - B[o], sy = B[o + 4] - B[o + 1], sz = B[o + 5] - B[o + 2];
        const px = x - B[o], py = y - B[o + 1], pz = z - B[o + 2];
        const l2 = sx * sx + sy * sy + sz * sz;
        const u = Math.min(1, Math.max(0, (px * sx + py * sy + pz * sz) / l2));
        const d = (px - u * sx) ** 2 + (py - u * sy) ** 2 + (pz - u * sz) ** 2;
        if (d < bestD - 1e-12) { bestD = d; best = j; }
      }
      rigid.push(best);
    };
    // Poles first and last, rings between.
    push(ax - r0 * dx, ay - r0 * dy, az - r0 * dz, -dx, -dy, -dz);
    for (const [s, r, na] of rings) {
      const cx = ax + s * dx, cy = ay + s * dy, cz = az + s * dz;
      const nr = Math.sqrt(1 - na * na);
      for (let a = 0; a < around; a++) {
        const th = (a / around) * 2 * Math.PI;
        const c = Math.cos(th), sn = Math.sin(th);
        const rx = c * ux + sn * vx, ry = c * uy + sn * vy, rz = c * uz + sn * vz;
        push(cx + r * rx, cy + r * ry, cz + r * rz, nr * rx + na * dx, nr * ry + na * dy, nr * rz + na * dz);
      }
    }
    push(ex + r1 * dx, ey + r1 * dy, ez + r1 * dz, dx, dy, dz);
    const ringAt = (k: number, a: number) => base + 1 + k * around + (a % around);
    const top = base + 1 + rings.length * around;
    // u × v = −d: the ring order runs clockwise seen from the limb's end, so triangles are wound against it to face outwards.
    for (let a = 0; a < around; a++) idx.push(base, ringAt(0, a), ringAt(0, a + 1));
    for (let k = 0; k + 1 < rings.length; k++) {
      for (let a = 0; a < around; a++) {
        const p00 = ringAt(k, a), p01 = ringAt(k, a + 1), p10 = ringAt(k + 1, a), p11 = ringAt(k + 1, a + 1);
        idx.push(p00, p11, p01, p00, p10, p11);
      }
    }
    for (let a = 0; a < around; a++) idx.push(top, ringAt(rings.length - 1, a + 1), ringAt(rings.length - 1, a));
  });
  if (pos.length / 3 > 0xffff) throw new RangeError(`characterMesh: ${pos.length / 3} vertices do not fit 16-bit indices`);
  return {
    positions: Float32Array.from(pos),
    normals: Float32Array.from(nrm),
    indices: Uint16Array.from(idx),
    limb: Uint8Array.from(limbOf),
    rigidJoint: Uint8Array.from(rigid),
    vertexCount: pos.length / 3,
  };
}

/**
 * A three.js geometry over a copy of the mesh's rest positions and normals
 * (dynamic: a scene writes skinned positions into `attributes.position.array`
 * and sets `needsUpdate`), its indices, and a `color` attribute (white) for
 * per-vertex colours. Setup (allocates).
 */
export function characterGeometry(mesh: CharacterMesh): BufferGeometry {
  const g = new BufferGeometry();
  const position = new BufferAttribute(mesh.positions.slice(), 3);
  position.setUsage(35048 /* DynamicDrawUsage */);
  const normal = new BufferAttribute(mesh.normals.slice(), 3);
  normal.setUsage(35048);
  const color = new BufferAttribute(new Float32Array(3 * mesh.vertexCount).fill(1), 3);
  color.setUsage(35048);
  g.setAttribute('position', position);
  g.setAttribute('normal', normal);
  g.setAttribute('color', color);
  g.setIndex(new BufferAttribute(mesh.indices, 1));
  g.computeBoundingSphere();
  return g;
}
