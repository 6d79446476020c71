/**
 * Triangle kernels of collision detection: a ray against a triangle and a
 * triangle against a triangle, in Float64. They are the "primitive tests" at
 * the bottom of a bounding volume hierarchy (see ./bvh): a BVH only decides
 * which pairs to hand to these two functions.
 *
 * Vectors are `ArrayLike<number>` of length 3 (Float64Array, plain arrays, or
 * subarrays of a mesh's Float32Array). Nothing allocates.
 *
 * Degenerate input has a documented answer: a zero-area triangle (two equal
 * vertices or three collinear ones) is a segment or a point, never a surface,
 * so no ray hits it and no triangle intersects it.
 *
 * The degeneracy tests compare squared products of lengths (no square roots
 * in the inner loop), so edge and direction lengths must lie within about
 * 1e-50 … 1e50 (products of three squared lengths stay normal Float64
 * numbers); outside that range a triangle or ray may count as degenerate.
 */

/**
 * Relative threshold below which a determinant or normal counts as zero: a
 * ray parallel to the triangle's plane, or a triangle of zero area. Measured
 * against the product of the lengths involved, so it does not depend on the
 * mesh's units.
 */
export const TRIANGLE_DEGENERATE_EPS = 1e-12;

/**
 * Relative tolerance of "a vertex lies on the other triangle's plane" in
 * {@link triangleTriangle}: signed distances smaller than this times the size
 * of the triangles are snapped to zero, so touching configurations built from
 * exact coordinates (shared vertices, an edge on a face) count as touching
 * despite round-off.
 */
export const TRIANGLE_PLANE_EPS = 1e-12;

/**
 * Möller–Trumbore ray–triangle intersection. Returns the ray parameter t ≥ 0
 * of the hit point origin + t·dir (t in units of dir: dir need not be unit
 * length), or `Infinity` when the ray misses.
 *
 * Both faces count (no back-face culling). Edges and vertices are inclusive:
 * a hit with barycentric u, v ≥ 0 and u + v ≤ 1 counts, so a ray through a
 * shared edge hits both triangles with the same t. A ray parallel to the
 * plane (even lying in it), a zero direction and a zero-area triangle give
 * `Infinity`. A hit behind the origin (t < 0) is a miss; t = 0 (the origin on
 * the triangle) is a hit.
 */
export function rayTriangle(
  origin: ArrayLike<number>,
  dir: ArrayLike<number>,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  c: ArrayLike<number>,
): number {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  return rayTriangleCoords(
    origin[0], origin[1], origin[2], dir[0], dir[1], dir[2],
    ax, ay, az, b[0], b[1], b[2], c[0], c[1], c[2],
  );
}

/**
 * {@link rayTriangle} on scalar coordinates: the form the BVH's inner loop
 * calls (no vector objects to fill). Same contract.
 */
export function rayTriangleCoords(
  ox: number, oy: number, oz: number,
  dx: number, dy: number, dz: number,
  ax: number, ay: number, az: number,
  bx: number, by: number, bz: number,
  cx: number, cy: number, cz: number,
): number {
  const e1x = bx - ax;
  const e1y = by - ay;
  const e1z = bz - az;
  const e2x = cx - ax;
  const e2y = cy - ay;
  const e2z = cz - az;
  // p = dir × e2; det = e1 · p = dir · (e2 × e1), zero when dir is in the plane.
  const px = dy * e2z - dz * e2y;
  const py = dz * e2x - dx * e2z;
  const pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  // Parallel ray, zero dir or zero area: |det| = |dir|·|e1 × e2|·|cos| is
  // negligible against |dir|·|e1|·|e2|. Squared to avoid square roots.
  const scale =
    (dx * dx + dy * dy + dz * dz) * (e1x * e1x + e1y * e1y + e1z * e1z) * (e2x * e2x + e2y * e2y + e2z * e2z);
  if (!(det * det > TRIANGLE_DEGENERATE_EPS * TRIANGLE_DEGENERATE_EPS * scale)) return Infinity;
  const inv = 1 / det;
  const sx = ox - ax;
  const sy = oy - ay;
  const sz = oz - az;
  const u = (sx * px + sy * py + sz * pz) * inv;
  if (u < 0 || u > 1) return Infinity;
  // q = s × e1
  const qx = sy * e1z - sz * e1y;
  const qy = sz * e1x - sx * e1z;
  const qz = sx * e1y - sy * e1x;
  const v = (dx * qx + dy * qy + dz * qz) * inv;
  if (v < 0 || u + v > 1) return Infinity;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  // `t >= 0` is false for NaN too (NaN coordinates never hit); + 0 turns −0 into 0.
  return t >= 0 ? t + 0 : Infinity;
}

// Scratch for triangleTriangle (never escapes).
const sd = new Float64Array(3); // signed distances of one triangle's vertices to the other's plane
const sp = new Float64Array(3); // their projections on the line where the planes meet
const iv = new Float64Array(4); // the two intervals on that line

/**
 * Do two triangles (a0, a1, a2) and (b0, b1, b2) intersect? Closed
 * triangles: touching counts (a shared vertex, a vertex on the other's face,
 * a shared edge, coplanar triangles that overlap or touch).
 *
 * Möller's interval test: each triangle must straddle or touch the other's
 * plane; the two triangles then cut the line where the planes meet in two
 * intervals, and they intersect exactly when the intervals overlap. Coplanar
 * triangles fall back to a 2D test (an edge of one crosses an edge of the
 * other, or one contains a vertex of the other). A zero-area triangle gives
 * false. Non-finite coordinates give false.
 */
export function triangleTriangle(
  a0: ArrayLike<number>,
  a1: ArrayLike<number>,
  a2: ArrayLike<number>,
  b0: ArrayLike<number>,
  b1: ArrayLike<number>,
  b2: ArrayLike<number>,
): boolean {
  return triangleTriangleCoords(
    a0[0], a0[1], a0[2], a1[0], a1[1], a1[2], a2[0], a2[1], a2[2],
    b0[0], b0[1], b0[2], b1[0], b1[1], b1[2], b2[0], b2[1], b2[2],
  );
}

/**
 * {@link triangleTriangle} on scalar coordinates, the form the BVH's leaf
 * loop calls. Same contract.
 */
export function triangleTriangleCoords(
  a0x: number, a0y: number, a0z: number,
  a1x: number, a1y: number, a1z: number,
  a2x: number, a2y: number, a2z: number,
  b0x: number, b0y: number, b0z: number,
  b1x: number, b1y: number, b1z: number,
  b2x: number, b2y: number, b2z: number,
): boolean {
  // Plane of B: n2 · x + d2 = 0.
  const f1x = b1x - b0x;
  const f1y = b1y - b0y;
  const f1z = b1z - b0z;
  const f2x = b2x - b0x;
  const f2y = b2y - b0y;
  const f2z = b2z - b0z;
  const n2x = f1y * f2z - f1z * f2y;
  const n2y = f1z * f2x - f1x * f2z;
  const n2z = f1x * f2y - f1y * f2x;
  const n2sq = n2x * n2x + n2y * n2y + n2z * n2z;
  const f1sq = f1x * f1x + f1y * f1y + f1z * f1z;
  const f2sq = f2x * f2x + f2y * f2y + f2z * f2z;
  // Zero-area B (also catches NaN: the comparison is false).
  if (!(n2sq > TRIANGLE_DEGENERATE_EPS * TRIANGLE_DEGENERATE_EPS * f1sq * f2sq)) return false;
  // Plane of A.
  const e1x = a1x - a0x;
  const e1y = a1y - a0y;
  const e1z = a1z - a0z;
  const e2x = a2x - a0x;
  const e2y = a2y - a0y;
  const e2z = a2z - a0z;
  const n1x = e1y * e2z - e1z * e2y;
  const n1y = e1z * e2x - e1x * e2z;
  const n1z = e1x * e2y - e1y * e2x;
  const n1sq = n1x * n1x + n1y * n1y + n1z * n1z;
  const e1sq = e1x * e1x + e1y * e1y + e1z * e1z;
  const e2sq = e2x * e2x + e2y * e2y + e2z * e2z;
  if (!(n1sq > TRIANGLE_DEGENERATE_EPS * TRIANGLE_DEGENERATE_EPS * e1sq * e2sq)) return false;

  // Size of the configuration, for the "on the plane" tolerance.
  const size = Math.sqrt(Math.max(e1sq, e2sq, f1sq, f2sq));

  // Signed distances (times |n2|) of A's vertices to B's plane.
  const d2 = -(n2x * b0x + n2y * b0y + n2z * b0z);
  const tolB = TRIANGLE_PLANE_EPS * Math.sqrt(n2sq) * size;
  let da0 = n2x * a0x + n2y * a0y + n2z * a0z + d2;
  let da1 = n2x * a1x + n2y * a1y + n2z * a1z + d2;
  let da2 = n2x * a2x + n2y * a2y + n2z * a2z + d2;
  if (Math.abs(da0) <= tolB) da0 = 0;
  if (Math.abs(da1) <= tolB) da1 = 0;
  if (Math.abs(da2) <= tolB) da2 = 0;
  // All strictly on one side: no contact.
  if ((da0 > 0 && da1 > 0 && da2 > 0) || (da0 < 0 && da1 < 0 && da2 < 0)) return false;

  // Signed distances (times |n1|) of B's vertices to A's plane.
  const d1 = -(n1x * a0x + n1y * a0y + n1z * a0z);
  const tolA = TRIANGLE_PLANE_EPS * Math.sqrt(n1sq) * size;
  let db0 = n1x * b0x + n1y * b0y + n1z * b0z + d1;
  let db1 = n1x * b1x + n1y * b1y + n1z * b1z + d1;
  let db2 = n1x * b2x + n1y * b2y + n1z * b2z + d1;
  if (Math.abs(db0) <= tolA) db0 = 0;
  if (Math.abs(db1) <= tolA) db1 = 0;
  if (Math.abs(db2) <= tolA) db2 = 0;
  if ((db0 > 0 && db1 > 0 && db2 > 0) || (db0 < 0 && db1 < 0 && db2 < 0)) return false;
  // NaN distances fail every comparison above; refuse them here.
  if (da0 !== da0 || da1 !== da1 || da2 !== da2 || db0 !== db0 || db1 !== db1 || db2 !== db2) return false;

  // Coplanar (within tolerance): the 2D test in the plane of the largest normal component.
  if ((da0 === 0 && da1 === 0 && da2 === 0) || (db0 === 0 && db1 === 0 && db2 === 0)) {
    return coplanarTriangles(
      n1x, n1y, n1z,
      a0x, a0y, a0z, a1x, a1y, a1z, a2x, a2y, a2z,
      b0x, b0y, b0z, b1x, b1y, b1z, b2x, b2y, b2z,
    );
  }

  // Direction of the line where the planes meet; project on its largest axis
  // (the interval order along the line is kept, and it is cheaper than a dot).
  const lx = Math.abs(n1y * n2z - n1z * n2y);
  const ly = Math.abs(n1z * n2x - n1x * n2z);
  const lz = Math.abs(n1x * n2y - n1y * n2x);
  const axis = lx >= ly && lx >= lz ? 0 : ly >= lz ? 1 : 2;
  const pa0 = axis === 0 ? a0x : axis === 1 ? a0y : a0z;
  const pa1 = axis === 0 ? a1x : axis === 1 ? a1y : a1z;
  const pa2 = axis === 0 ? a2x : axis === 1 ? a2y : a2z;
  const pb0 = axis === 0 ? b0x : axis === 1 ? b0y : b0z;
  const pb1 = axis === 0 ? b1x : axis === 1 ? b1y : b1z;
  const pb2 = axis === 0 ? b2x : axis === 1 ? b2y : b2z;

  sd[0] = da0; sd[1] = da1; sd[2] = da2;
  sp[0] = pa0; sp[1] = pa1; sp[2] = pa2;
  planeInterval(iv, 0);
  sd[0] = db0; sd[1] = db1; sd[2] = db2;
  sp[0] = pb0; sp[1] = pb1; sp[2] = pb2;
  planeInterval(iv, 2);
  // Closed intervals overlap (touching counts).
  return iv[0] <= iv[3] && iv[2] <= iv[1];
}

/**
 * The interval [out[k], out[k+1]] that a triangle (vertices with signed
 * distances sd to the other plane, projections sp on the line) cuts from the
 * line: the vertices on the plane and the points where edges cross it.
 */
function planeInterval(out: Float64Array, k: number): void {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < 3; i++) {
    const j = i === 2 ? 0 : i + 1;
    const di = sd[i];
    const dj = sd[j];
    if (di === 0) {
      const p = sp[i];
      if (p < lo) lo = p;
      if (p > hi) hi = p;
    } else if ((di > 0 && dj < 0) || (di < 0 && dj > 0)) {
      const p = sp[i] + ((sp[j] - sp[i]) * di) / (di - dj);
      if (p < lo) lo = p;
      if (p > hi) hi = p;
    }
  }
  out[k] = lo;
  out[k + 1] = hi;
}

/** 2D coordinates of the coplanar test (never escape). */
const c2 = new Float64Array(12);

/** Coplanar triangles: drop the axis of the largest normal component and test in 2D. */
function coplanarTriangles(
  nx: number, ny: number, nz: number,
  a0x: number, a0y: number, a0z: number,
  a1x: number, a1y: number, a1z: number,
  a2x: number, a2y: number, a2z: number,
  b0x: number, b0y: number, b0z: number,
  b1x: number, b1y: number, b1z: number,
  b2x: number, b2y: number, b2z: number,
): boolean {
  const ax = Math.abs(nx);
  const ay = Math.abs(ny);
  const az = Math.abs(nz);
  if (ax >= ay && ax >= az) {
    c2[0] = a0y; c2[1] = a0z; c2[2] = a1y; c2[3] = a1z; c2[4] = a2y; c2[5] = a2z;
    c2[6] = b0y; c2[7] = b0z; c2[8] = b1y; c2[9] = b1z; c2[10] = b2y; c2[11] = b2z;
  } else if (ay >= az) {
    c2[0] = a0x; c2[1] = a0z; c2[2] = a1x; c2[3] = a1z; c2[4] = a2x; c2[5] = a2z;
    c2[6] = b0x; c2[7] = b0z; c2[8] = b1x; c2[9] = b1z; c2[10] = b2x; c2[11] = b2z;
  } else {
    c2[0] = a0x; c2[1] = a0y; c2[2] = a1x; c2[3] = a1y; c2[4] = a2x; c2[5] = a2y;
    c2[6] = b0x; c2[7] = b0y; c2[8] = b1x; c2[9] = b1y; c2[10] = b2x; c2[11] = b2y;
  }
  // An edge of A crosses or touches an edge of B.
  for (let i = 0; i < 3; i++) {
    const i2 = i === 2 ? 0 : i + 1;
    for (let j = 0; j < 3; j++) {
      const j2 = j === 2 ? 0 : j + 1;
      if (
        segmentsTouch2D(
          c2[2 * i], c2[2 * i + 1], c2[2 * i2], c2[2 * i2 + 1],
          c2[6 + 2 * j], c2[6 + 2 * j + 1], c2[6 + 2 * j2], c2[6 + 2 * j2 + 1],
        )
      ) {
        return true;
      }
    }
  }
  // Otherwise one contains the other entirely: test one vertex of each.
  return (
    pointInTriangle2D(c2[6], c2[7], c2[0], c2[1], c2[2], c2[3], c2[4], c2[5]) ||
    pointInTriangle2D(c2[0], c2[1], c2[6], c2[7], c2[8], c2[9], c2[10], c2[11])
  );
}

/** Twice the signed area of (p, q, r) in 2D: > 0 when r is left of p→q. */
function orient2D(px: number, py: number, qx: number, qy: number, rx: number, ry: number): number {
  return (qx - px) * (ry - py) - (qy - py) * (rx - px);
}

/** Closed segments p0p1 and q0q1 share a point (collinear overlaps included). */
function segmentsTouch2D(
  p0x: number, p0y: number, p1x: number, p1y: number,
  q0x: number, q0y: number, q1x: number, q1y: number,
): boolean {
  const o1 = orient2D(p0x, p0y, p1x, p1y, q0x, q0y);
  const o2 = orient2D(p0x, p0y, p1x, p1y, q1x, q1y);
  const o3 = orient2D(q0x, q0y, q1x, q1y, p0x, p0y);
  const o4 = orient2D(q0x, q0y, q1x, q1y, p1x, p1y);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  // An endpoint on the other segment (orientation zero and inside its box).
  if (o1 === 0 && onSegmentBox(p0x, p0y, p1x, p1y, q0x, q0y)) return true;
  if (o2 === 0 && onSegmentBox(p0x, p0y, p1x, p1y, q1x, q1y)) return true;
  if (o3 === 0 && onSegmentBox(q0x, q0y, q1x, q1y, p0x, p0y)) return true;
  if (o4 === 0 && onSegmentBox(q0x, q0y, q1x, q1y, p1x, p1y)) return true;
  return false;
}

/** r (collinear with p, q) lies within the bounding box of segment pq. */
function onSegmentBox(px: number, py: number, qx: number, qy: number, rx: number, ry: number): boolean {
  return (
    rx >= Math.min(px, qx) && rx <= Math.max(px, qx) && ry >= Math.min(py, qy) && ry <= Math.max(py, qy)
  );
}

/** p lies in the closed triangle (a, b, c) in 2D, either winding. */
function pointInTriangle2D(
  px: number, py: number, ax: number, ay: number, bx: number, by: number, cx: number, cy: number,
): boolean {
  const o1 = orient2D(ax, ay, bx, by, px, py);
  const o2 = orient2D(bx, by, cx, cy, px, py);
  const o3 = orient2D(cx, cy, ax, ay, px, py);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}
