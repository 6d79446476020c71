/**
 * The meshes of the lesson, as the flat arrays the BVH core takes (positions
 * xyz per vertex, three vertex indices per triangle): a torus knot of 25,600
 * triangles (the mesh the tree is built over), a small ring (the second mesh
 * of the mesh-against-mesh query) and a three-part finger (the articulated
 * model of the refit figure), whose pose is a deterministic function of the
 * curl angle.
 */
import { CylinderGeometry, TorusGeometry, TorusKnotGeometry, type BufferGeometry } from 'three';

export interface FlatMesh {
  positions: Float32Array;
  index: Uint16Array | Uint32Array;
  /** Number of triangles (index.length / 3). */
  triangles: number;
}

function flat(g: BufferGeometry): FlatMesh {
  const positions = Float32Array.from(g.attributes.position.array as ArrayLike<number>);
  const src = g.index!.array;
  const index = src instanceof Uint32Array ? Uint32Array.from(src) : Uint16Array.from(src as Uint16Array);
  g.dispose();
  return { positions, index, triangles: index.length / 3 };
}

/** The knot: radius 1, tube 0.3, 400 × 32 segments (25,600 triangles). */
export const KNOT = { radius: 1, tube: 0.3, tubular: 400, radial: 32 } as const;
/** The ring moved against the knot: radius 0.35, tube 0.1, 12 × 24 segments (576 triangles). */
export const RING = { radius: 0.35, tube: 0.1, radial: 12, tubular: 24 } as const;
/** The finger: a tube of radius 0.2 and length 4 along y (y from −2 to 2), 16 × 96 segments, open ends (3,072 triangles). */
export const FINGER = { radius: 0.2, length: 4, radial: 16, along: 96 } as const;

let knot: FlatMesh | null = null;
let ring: FlatMesh | null = null;
let finger: FlatMesh | null = null;

/** The torus knot (made once, shared by the figures). */
export function knotMesh(): FlatMesh {
  return (knot ??= flat(new TorusKnotGeometry(KNOT.radius, KNOT.tube, KNOT.tubular, KNOT.radial)));
}

/** The small ring of the mesh-against-mesh query, in its own frame (centred at the origin, in the xy-plane). */
export function ringMesh(): FlatMesh {
  return (ring ??= flat(new TorusGeometry(RING.radius, RING.tube, RING.radial, RING.tubular)));
}

/** The finger in its straight rest pose (made once; poses are written into other arrays by fingerPose). */
export function fingerMesh(): FlatMesh {
  return (finger ??= flat(new CylinderGeometry(FINGER.radius, FINGER.radius, FINGER.length, FINGER.radial, FINGER.along, true)));
}

/** The finger's two joints, at y = −2/3 and y = 2/3: three parts of equal length. */
export const JOINTS: readonly number[] = [-FINGER.length / 6, FINGER.length / 6];
/** Half-width of the skinned band around each joint, where a vertex blends the two parts' motions. */
export const BLEND = 0.12;

function smoothstep(x: number): number {
  const s = Math.min(1, Math.max(0, x));
  return s * s * (3 - 2 * s);
}

/**
 * Poses the finger: each joint bends by `curl` radians about the z axis (the
 * second part turns by curl about the first joint, the third by 2·curl in
 * all), with linear blend skinning in a band of ±BLEND around each joint so
 * the skin stays connected. Writes the posed vertices of `rest` into out
 * (length of rest). Returns out.
 */
export function fingerPose(out: Float32Array, rest: Float32Array, curl: number): Float32Array {
  if (out.length !== rest.length) throw new RangeError(`fingerPose: out has ${out.length} numbers, rest ${rest.length}`);
  const c = Number.isFinite(curl) ? curl : 0;
  const cs = Math.cos(c), sn = Math.sin(c);
  const j1 = JOINTS[0], j2 = JOINTS[1];
  for (let i = 0; i < rest.length; i += 3) {
    const x = rest[i], y = rest[i + 1], z = rest[i + 2];
    const w1 = smoothstep((y - (j1 - BLEND)) / (2 * BLEND));
    const w2 = smoothstep((y - (j2 - BLEND)) / (2 * BLEND));
    // Part 2: turn by curl about joint 1 (x, j1).
    const ax = -sn * (y - j1) + cs * x;
    const ay = j1 + cs * (y - j1) + sn * x;
    // Part 3: turn about joint 2 first, then carry it with part 2's motion.
    const bx0 = -sn * (y - j2) + cs * x;
    const by0 = j2 + cs * (y - j2) + sn * x;
    const bx = -sn * (by0 - j1) + cs * bx0;
    const by = j1 + cs * (by0 - j1) + sn * bx0;
    const u0 = 1 - w1, u1 = w1 - w2, u2 = w2;
    out[i] = u0 * x + u1 * ax + u2 * bx;
    out[i + 1] = u0 * y + u1 * ay + u2 * by;
    out[i + 2] = z;
  }
  return out;
}

/**
 * The rigid motion of part k (0 = base, 1 = middle, 2 = tip) at a curl, as a
 * column-major 4×4 matrix (the motion fingerPose gives that part's vertices
 * outside the skinned bands): part 1 turns by curl about joint 1, part 2 by
 * curl about joint 2 and then with part 1. Returns out.
 */
export function partMatrix(out: Float64Array, part: number, curl: number): Float64Array {
  const c = Number.isFinite(curl) ? curl : 0;
  out.fill(0);
  out[10] = 1;
  out[15] = 1;
  // Rotation by angle a about the z axis through (0, j): p ↦ R(a)(p − j) + j.
  const turns = part <= 0 ? 0 : part === 1 ? 1 : 2;
  const a = turns * c;
  const cs = Math.cos(a), sn = Math.sin(a);
  out[0] = cs;
  out[1] = sn;
  out[4] = -sn;
  out[5] = cs;
  if (turns === 0) return out;
  // Part 1: about joint 1. Part 2: about joint 2, then about joint 1: the translation of the composition.
  const j1 = JOINTS[0], j2 = JOINTS[1];
  const c1 = Math.cos(c), s1 = Math.sin(c);
  if (turns === 1) {
    out[12] = s1 * j1;
    out[13] = j1 - c1 * j1;
    return out;
  }
  // Inner: q = R(c)(p − (0, j2)) + (0, j2); outer: R(c)(q − (0, j1)) + (0, j1). Translation = outer applied to inner's.
  const tx = s1 * j2, ty = j2 - c1 * j2;
  out[12] = c1 * tx - s1 * (ty - j1);
  out[13] = s1 * tx + c1 * (ty - j1) + j1;
  return out;
}

/**
 * Padding of the part boxes: in the skinned bands a vertex blends two bones'
 * motions and can leave both parts' boxes by up to about 0.001 (tested).
 */
export const PART_PAD = 0.005;

/**
 * The three parts' boxes in the straight rest pose, [min x, y, z, max x, y, z]
 * each: y from joint to joint, widened by the skinned band and PART_PAD.
 * Moved by partMatrix, together they hold the posed skin.
 */
export function partRestBoxes(): Float64Array {
  const r = FINGER.radius + PART_PAD, h = FINGER.length / 2 + PART_PAD;
  const ys = [-h, JOINTS[0], JOINTS[1], h];
  const out = new Float64Array(18);
  for (let k = 0; k < 3; k++) {
    out.set([-r, Math.max(-h, ys[k] - BLEND - PART_PAD), -r, r, Math.min(h, ys[k + 1] + BLEND + PART_PAD), r], 6 * k);
  }
  return out;
}
