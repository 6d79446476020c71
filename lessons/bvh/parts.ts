/**
 * Drawing pieces the three figures share: a lit mesh from the flat arrays the
 * core takes, wire boxes of tree nodes (also placed by a matrix, for the ring's
 * tree), wire spheres, and the bar chart of nodes per depth. Nothing here
 * allocates per frame.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Mesh, MeshLambertMaterial } from 'three';
import type { BVH } from '../../src/core/bvh';
import type { LineBatch } from '../../src/render/markers';
import type { FlatMesh } from './meshes';

/** A lit, double-sided mesh over the flat arrays (the position array is shared, not copied). */
export function meshOf(m: FlatMesh, color: number): Mesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(m.positions, 3));
  g.setIndex(new BufferAttribute(m.index, 1));
  g.computeVertexNormals();
  return new Mesh(g, new MeshLambertMaterial({ color, side: DoubleSide }));
}

/** Copies new vertex positions (same count) into a mesh made from its own copy of the arrays, and updates its normals. */
export function updatePositions(mesh: Mesh, positions: Float32Array): void {
  const attr = mesh.geometry.attributes.position as BufferAttribute;
  (attr.array as Float32Array).set(positions);
  attr.needsUpdate = true;
  mesh.geometry.computeVertexNormals();
  mesh.geometry.computeBoundingSphere();
}

/** Adds node n's box to the batch; false once the batch is full. */
export function addNodeBox(lines: LineBatch, bvh: BVH, n: number, color: number): boolean {
  const b = bvh.boxes, o = 8 * n;
  return lines.box(b[o], b[o + 1], b[o + 2], b[o + 3], b[o + 4], b[o + 5], color);
}

const corner = new Float64Array(24);

/** Adds the box [x0, x1] × [y0, y1] × [z0, z1] placed by the column-major matrix m (an oriented box); false once full. */
export function addOrientedBox(
  lines: LineBatch,
  x0: number, y0: number, z0: number,
  x1: number, y1: number, z1: number,
  m: ArrayLike<number>,
  color: number,
): boolean {
  if (lines.count + 12 > lines.capacity) return false;
  for (let k = 0; k < 8; k++) {
    const x = k & 1 ? x1 : x0, y = k & 2 ? y1 : y0, z = k & 4 ? z1 : z0;
    corner[3 * k] = m[0] * x + m[4] * y + m[8] * z + m[12];
    corner[3 * k + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
    corner[3 * k + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  }
  // The 12 edges join corners that differ in one bit.
  for (let k = 0; k < 8; k++) {
    for (let bit = 1; bit < 8; bit <<= 1) {
      if (k & bit) continue;
      const j = k | bit;
      lines.segment(corner[3 * k], corner[3 * k + 1], corner[3 * k + 2], corner[3 * j], corner[3 * j + 1], corner[3 * j + 2], color);
    }
  }
  return true;
}

/** Adds node n's box placed by the column-major matrix m (the ring's boxes in the knot's frame); false once full. */
export function addPlacedBox(lines: LineBatch, bvh: BVH, n: number, m: ArrayLike<number>, color: number): boolean {
  const b = bvh.boxes, o = 8 * n;
  return addOrientedBox(lines, b[o], b[o + 1], b[o + 2], b[o + 3], b[o + 4], b[o + 5], m, color);
}

/** Segments of a sphere's outline. */
export const SPHERE_SEGMENTS = 24;
const COS = Float64Array.from({ length: SPHERE_SEGMENTS + 1 }, (_, i) => Math.cos((2 * Math.PI * i) / SPHERE_SEGMENTS));
const SIN = Float64Array.from({ length: SPHERE_SEGMENTS + 1 }, (_, i) => Math.sin((2 * Math.PI * i) / SPHERE_SEGMENTS));

/**
 * Adds a sphere's outline as seen by the camera: the circle of radius r about
 * the centre in the plane spanned by the unit vectors u and v (both at right
 * angles to the view direction). False once the batch is full.
 */
export function addSphereOutline(
  lines: LineBatch,
  cx: number, cy: number, cz: number, r: number,
  u: ArrayLike<number>, v: ArrayLike<number>,
  color: number,
): boolean {
  if (lines.count + SPHERE_SEGMENTS > lines.capacity) return false;
  for (let i = 0; i < SPHERE_SEGMENTS; i++) {
    const a0 = r * COS[i], b0 = r * SIN[i], a1 = r * COS[i + 1], b1 = r * SIN[i + 1];
    lines.segment(
      cx + a0 * u[0] + b0 * v[0], cy + a0 * u[1] + b0 * v[1], cz + a0 * u[2] + b0 * v[2],
      cx + a1 * u[0] + b1 * v[0], cy + a1 * u[1] + b1 * v[1], cz + a1 * u[2] + b1 * v[2],
      color,
    );
  }
  return true;
}

/**
 * Writes into u and v two unit vectors at right angles to the direction from
 * the origin to the camera at (px, py, pz), u horizontal: the plane of a
 * sphere's outline for a camera looking at the origin.
 */
export function outlineBasis(u: Float64Array, v: Float64Array, px: number, py: number, pz: number): void {
  const len = Math.hypot(px, py, pz) || 1;
  const dx = px / len, dy = py / len, dz = pz / len;
  // u = y × d (horizontal), v = d × u.
  let ux = dz, uz = -dx;
  const ul = Math.hypot(ux, uz);
  if (ul < 1e-9) {
    ux = 1;
    uz = 0;
  } else {
    ux /= ul;
    uz /= ul;
  }
  u[0] = ux; u[1] = 0; u[2] = uz;
  v[0] = dy * uz; v[1] = dz * ux - dx * uz; v[2] = -dy * ux;
}
