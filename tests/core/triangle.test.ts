/**
 * Triangle kernels: fixed edge cases (edges and vertices inclusive, parallel
 * and in-plane rays, zero-area triangles, touching and coplanar pairs, NaN)
 * and seeded properties cross-checked with three.js (Ray.intersectTriangle),
 * three-mesh-bvh (ExtendedTriangle.intersectsTriangle), an edge-crossing
 * oracle and a 2D separating-axis oracle.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Ray, Vector3 } from 'three';
import { ExtendedTriangle } from 'three-mesh-bvh';
import { rayTriangle, triangleTriangle } from '../../src/core/triangle';
import { EPS64, FC_PARAMS, SEED } from '../helpers/tolerance';
import { mulberry32 } from '../helpers/rng';

const v = (x: number, y: number, z: number) => Float64Array.of(x, y, z);
const A = v(0, 0, 0);
const B = v(1, 0, 0);
const C = v(0, 1, 0);

/**
 * Points in general position in [-10, 10]³: a seeded uniform draw per
 * fast-check integer (not shrunk), so fast-check never produces the exact zeros and equal
 * coordinates of touching configurations (those have fixed cases above).
 */
const seed31 = fc.noShrink(fc.integer({ min: 1, max: 0x7fffffff }));
const point = seed31.map((s) => {
  const r = mulberry32(s);
  return v(20 * r() - 10, 20 * r() - 10, 20 * r() - 10);
});
/** n points in general position from one seed (never two equal points, unlike n separate draws). */
const points = (n: number) =>
  seed31.map((s) => {
    const r = mulberry32(s);
    return Array.from({ length: n }, () => v(20 * r() - 10, 20 * r() - 10, 20 * r() - 10));
  });
const unit01 = seed31.map((s) => mulberry32(s ^ 0x5bd1e995)());

/** Twice the area of a triangle (length of the edge cross product). */
function area2(a: Float64Array, b: Float64Array, c: Float64Array): number {
  const ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const wx = c[0] - a[0], wy = c[1] - a[1], wz = c[2] - a[2];
  return Math.hypot(uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx);
}

describe('rayTriangle: fixed cases', () => {
  it('hits the inside from either face, t in units of dir', () => {
    expect(rayTriangle(v(0.25, 0.25, 2), v(0, 0, -1), A, B, C)).toBe(2);
    expect(rayTriangle(v(0.25, 0.25, -2), v(0, 0, 1), A, B, C)).toBe(2);
    // A longer dir gives a proportionally smaller t.
    expect(rayTriangle(v(0.25, 0.25, 2), v(0, 0, -4), A, B, C)).toBe(0.5);
    // Winding does not matter.
    expect(rayTriangle(v(0.25, 0.25, 2), v(0, 0, -1), A, C, B)).toBe(2);
  });

  it('edges and vertices are inclusive, just outside misses', () => {
    const down = v(0, 0, -1);
    expect(rayTriangle(v(0.5, 0, 1), down, A, B, C)).toBe(1); // edge AB (v = 0)
    expect(rayTriangle(v(0, 0.5, 1), down, A, B, C)).toBe(1); // edge AC (u = 0)
    expect(rayTriangle(v(0.5, 0.5, 1), down, A, B, C)).toBe(1); // hypotenuse (u + v = 1)
    expect(rayTriangle(v(0, 0, 1), down, A, B, C)).toBe(1); // vertices
    expect(rayTriangle(v(1, 0, 1), down, A, B, C)).toBe(1);
    expect(rayTriangle(v(0, 1, 1), down, A, B, C)).toBe(1);
    expect(rayTriangle(v(0.5, -1e-9, 1), down, A, B, C)).toBe(Infinity);
    expect(rayTriangle(v(0.5 + 1e-9, 0.5, 1), down, A, B, C)).toBe(Infinity);
  });

  it('a ray through a shared edge hits both triangles with the same t', () => {
    const D = v(1, 1, 0);
    const o = v(0.3, 0.7, 5); // on the diagonal B–C
    const d = v(0.1, -0.1, -2);
    const o2 = v(0.5, 0.5, 1); // exactly on the diagonal, straight down
    expect(rayTriangle(o2, v(0, 0, -1), A, B, C)).toBe(1);
    expect(rayTriangle(o2, v(0, 0, -1), B, D, C)).toBe(1);
    const t1 = rayTriangle(o, d, A, B, C);
    const t2 = rayTriangle(o, d, B, D, C);
    expect(Math.min(t1, t2)).toBeCloseTo(2.5, 12);
  });

  it('misses behind the origin; the origin on the triangle is t = 0', () => {
    expect(rayTriangle(v(0.25, 0.25, 2), v(0, 0, 1), A, B, C)).toBe(Infinity);
    expect(rayTriangle(v(0.25, 0.25, 0), v(0, 0, 1), A, B, C)).toBe(0);
  });

  it('parallel rays, rays in the plane, zero dir, zero-area triangles and NaN give Infinity', () => {
    expect(rayTriangle(v(0.25, 0.25, 1), v(1, 0, 0), A, B, C)).toBe(Infinity);
    expect(rayTriangle(v(-1, 0.25, 0), v(1, 0, 0), A, B, C)).toBe(Infinity); // in the plane, across the triangle
    expect(rayTriangle(v(0.25, 0.25, 1), v(0, 0, 0), A, B, C)).toBe(Infinity);
    expect(rayTriangle(v(0.5, 0, 1), v(0, 0, -1), A, B, B)).toBe(Infinity); // two equal vertices
    expect(rayTriangle(v(0.5, 0, 1), v(0, 0, -1), A, B, v(2, 0, 0))).toBe(Infinity); // collinear
    expect(rayTriangle(v(0.5, 0.5, 0.5), v(-1, -1, -1), A, A, A)).toBe(Infinity); // a point
    expect(rayTriangle(v(NaN, 0.25, 1), v(0, 0, -1), A, B, C)).toBe(Infinity);
    expect(rayTriangle(v(0.25, 0.25, 1), v(0, 0, -1), A, B, v(0, NaN, 0))).toBe(Infinity);
  });

  it('is scale invariant (no absolute epsilon): tiny and huge triangles', () => {
    const s = 1e-8;
    expect(rayTriangle(v(0.25 * s, 0.25 * s, s), v(0, 0, -s), v(0, 0, 0), v(s, 0, 0), v(0, s, 0))).toBe(1);
    const L = 1e8;
    expect(rayTriangle(v(0.25 * L, 0.25 * L, L), v(0, 0, -1), v(0, 0, 0), v(L, 0, 0), v(0, L, 0))).toBe(L);
  });

  it('reads plain arrays and leaves its inputs unchanged', () => {
    const o = [0.25, 0.25, 2];
    const d = [0, 0, -1];
    expect(rayTriangle(o, d, [0, 0, 0], [1, 0, 0], [0, 1, 0])).toBe(2);
    expect(o).toEqual([0.25, 0.25, 2]);
    expect(d).toEqual([0, 0, -1]);
  });
});

describe(`rayTriangle: properties (seed ${SEED})`, () => {
  it('a ray aimed at a barycentric point of the triangle hits it at the expected t', () => {
    fc.assert(
      fc.property(points(4), unit01, unit01, unit01.map((u) => 0.1 + 10 * u), ([a, b, c, o], s, r, len) => {
        fc.pre(area2(a, b, c) > 1e-3);
        // Uniform point in the triangle from (s, r), kept off the edges a little.
        const su = Math.sqrt(s);
        const wa = 1 - su, wb = su * (1 - r), wc = su * r;
        fc.pre(Math.min(wa, wb, wc) > 1e-6);
        const p = v(wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1], wa * a[2] + wb * b[2] + wc * c[2]);
        const d = v((p[0] - o[0]) / len, (p[1] - o[1]) / len, (p[2] - o[2]) / len);
        const dist = Math.hypot(d[0], d[1], d[2]);
        fc.pre(dist > 1e-3);
        // The ray must not graze the plane (|cos| small makes t ill-conditioned).
        const t = rayTriangle(o, d, a, b, c);
        expect(t).toBeCloseTo(len, 4);
      }),
      FC_PARAMS,
    );
  });

  it('agrees with three.js Ray.intersectTriangle (no culling) away from edges', () => {
    const ray = new Ray();
    const ta = new Vector3(), tb = new Vector3(), tc = new Vector3(), hit = new Vector3();
    fc.assert(
      fc.property(points(5), ([a, b, c, o, d]) => {
        fc.pre(area2(a, b, c) > 1e-2 && Math.hypot(d[0], d[1], d[2]) > 1e-2);
        ray.origin.set(o[0], o[1], o[2]);
        ray.direction.set(d[0], d[1], d[2]).normalize();
        ta.set(a[0], a[1], a[2]);
        tb.set(b[0], b[1], b[2]);
        tc.set(c[0], c[1], c[2]);
        const p = ray.intersectTriangle(ta, tb, tc, false, hit);
        const dn = Float64Array.of(ray.direction.x, ray.direction.y, ray.direction.z);
        const t = rayTriangle(o, dn, a, b, c);
        if (p === null) {
          // Near an edge the two may differ by round-off; otherwise a miss is a miss.
          if (t !== Infinity) {
            const q = v(o[0] + t * dn[0], o[1] + t * dn[1], o[2] + t * dn[2]);
            expect(distanceToEdges(q, a, b, c)).toBeLessThan(1e-9 * 100);
          }
        } else {
          expect(t).toBeCloseTo(hit.distanceTo(ray.origin), 6);
        }
      }),
      { ...FC_PARAMS, numRuns: 500 },
    );
  });
});

/** Distance from p to the nearest edge of the triangle. */
function distanceToEdges(p: Float64Array, a: Float64Array, b: Float64Array, c: Float64Array): number {
  const seg = (u: Float64Array, w: Float64Array) => {
    const ex = w[0] - u[0], ey = w[1] - u[1], ez = w[2] - u[2];
    const s = Math.max(0, Math.min(1, ((p[0] - u[0]) * ex + (p[1] - u[1]) * ey + (p[2] - u[2]) * ez) / (ex * ex + ey * ey + ez * ez)));
    return Math.hypot(p[0] - u[0] - s * ex, p[1] - u[1] - s * ey, p[2] - u[2] - s * ez);
  };
  return Math.min(seg(a, b), seg(b, c), seg(c, a));
}

describe('triangleTriangle: fixed cases', () => {
  const T = [A, B, C] as const;
  const tt = (p: readonly Float64Array[], q: readonly Float64Array[]) => triangleTriangle(p[0], p[1], p[2], q[0], q[1], q[2]);

  it('crossing and separated triangles', () => {
    expect(tt(T, [v(0.2, 0.2, -1), v(0.2, 0.2, 1), v(2, 2, 0.5)])).toBe(true); // pierces
    expect(tt(T, [v(0.2, 0.2, 0.1), v(0.3, 0.2, 1), v(0.2, 0.3, 1)])).toBe(false); // above
    expect(tt(T, [v(2, 2, -1), v(2, 2, 1), v(3, 2, 0)])).toBe(false); // straddles the plane, outside
    // Straddles the plane, and the line of the planes crosses both triangles' planes apart.
    expect(tt(T, [v(0.9, 0.9, -1), v(0.9, 0.9, 1), v(2, 0.9, 0)])).toBe(false);
  });

  it('touching: a shared vertex, a vertex on the face, a shared edge, an edge on the face', () => {
    expect(tt(T, [v(0, 0, 0), v(-1, 0, 1), v(0, -1, 1)])).toBe(true); // shared vertex
    expect(tt(T, [v(0.25, 0.25, 0), v(0.25, 0.25, 1), v(1, 1, 1)])).toBe(true); // vertex on face
    expect(tt(T, [v(0, 0, 0), v(1, 0, 0), v(0.5, 0, 1)])).toBe(true); // shared edge, perpendicular
    expect(tt(T, [v(0, 0, 0), v(1, 0, 0), v(0.5, -1, 0.5)])).toBe(true); // shared edge, folded
    expect(tt(T, [v(0.1, 0.1, 0), v(0.2, 0.1, 0), v(0.15, 0.15, 1)])).toBe(true); // edge lying in the face
    expect(tt(T, [v(0.5, 0.5, 0), v(1, 1, 1), v(1, 1, -1)])).toBe(true); // vertex on the hypotenuse, others out
    expect(tt(T, [v(0.5 + 1e-6, 0.5 + 1e-6, 0), v(1, 1, 1), v(1, 1, -1)])).toBe(false); // just beyond it
  });

  it('coplanar: overlapping, contained, touching at an edge or vertex, disjoint', () => {
    expect(tt(T, [v(0.5, 0.5, 0), v(-0.5, 0.5, 0), v(0.5, -0.5, 0)])).toBe(true); // overlapping
    expect(tt(T, [v(0.1, 0.1, 0), v(0.2, 0.1, 0), v(0.1, 0.2, 0)])).toBe(true); // B inside A
    expect(tt([v(0.1, 0.1, 0), v(0.2, 0.1, 0), v(0.1, 0.2, 0)], T)).toBe(true); // A inside B
    expect(tt(T, [v(1, 0, 0), v(0, 1, 0), v(1, 1, 0)])).toBe(true); // shared edge (a quad's two halves)
    expect(tt(T, [v(1, 0, 0), v(2, 0, 0), v(2, 1, 0)])).toBe(true); // shared vertex
    expect(tt(T, [v(0.5, 0, 0), v(1, -1, 0), v(0, -1, 0)])).toBe(true); // vertex on an edge
    expect(tt(T, [v(1, 1, 0), v(2, 1, 0), v(1, 2, 0)])).toBe(false); // disjoint
    expect(tt(T, [v(0.6, 0.6, 0), v(2, 0.6, 0), v(0.6, 2, 0)])).toBe(false); // disjoint, close to the hypotenuse
  });

  it('zero-area triangles and NaN never intersect', () => {
    expect(tt(T, [v(0.2, 0.2, -1), v(0.2, 0.2, 1), v(0.2, 0.2, 1)])).toBe(false); // a segment through A
    expect(tt(T, [v(0.2, 0.2, 0), v(0.2, 0.2, 0), v(0.2, 0.2, 0)])).toBe(false); // a point on A
    expect(tt([A, B, v(2, 0, 0)], [v(0.5, 0, -1), v(0.5, 0, 1), v(0.5, 1, 0)])).toBe(false); // collinear A
    expect(tt(T, [v(NaN, 0.2, -1), v(0.2, 0.2, 1), v(2, 2, 0.5)])).toBe(false);
  });

  it('is symmetric in the two triangles and in the vertex order', () => {
    const q = [v(0.2, 0.2, -1), v(0.2, 0.2, 1), v(2, 2, 0.5)];
    expect(tt(q, T)).toBe(true);
    expect(tt([C, A, B], [q[2], q[1], q[0]])).toBe(true);
  });
});

describe(`triangleTriangle: properties (seed ${SEED})`, () => {
  const pair = points(6)
    .map((p) => [p.slice(0, 3), p.slice(3)] as const)
    .filter(([[a, b, c], [d, e, f]]) => area2(a, b, c) > 1e-2 && area2(d, e, f) > 1e-2);

  it('agrees with three-mesh-bvh ExtendedTriangle.intersectsTriangle on random triangles', () => {
    const e1 = new ExtendedTriangle();
    const e2 = new ExtendedTriangle();
    let hits = 0;
    fc.assert(
      fc.property(pair, ([[a, b, c], [d, e, f]]) => {
        e1.a.set(a[0], a[1], a[2]); e1.b.set(b[0], b[1], b[2]); e1.c.set(c[0], c[1], c[2]);
        e2.a.set(d[0], d[1], d[2]); e2.b.set(e[0], e[1], e[2]); e2.c.set(f[0], f[1], f[2]);
        e1.needsUpdate = true;
        e2.needsUpdate = true;
        const ours = triangleTriangle(a, b, c, d, e, f);
        if (ours) hits++;
        // Third argument (suppress its coplanar warning) is missing from its typings.
        expect(ours).toBe((e1.intersectsTriangle as unknown as (o: ExtendedTriangle, t: null, quiet: boolean) => boolean)(e2, null, true));
      }),
      { ...FC_PARAMS, numRuns: 1000 },
    );
    // The oracle must see both answers (the random boxes are small enough to meet often).
    expect(hits).toBeGreaterThan(50);
  });

  it('equals the edge oracle: non-coplanar triangles meet iff an edge of one crosses the other', () => {
    const edgeHits = (p: Float64Array, q: Float64Array, a: Float64Array, b: Float64Array, c: Float64Array) => {
      const d = v(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
      return rayTriangle(p, d, a, b, c) <= 1;
    };
    fc.assert(
      fc.property(pair, ([[a, b, c], [d, e, f]]) => {
        const oracle =
          edgeHits(a, b, d, e, f) || edgeHits(b, c, d, e, f) || edgeHits(c, a, d, e, f) ||
          edgeHits(d, e, a, b, c) || edgeHits(e, f, a, b, c) || edgeHits(f, d, a, b, c);
        expect(triangleTriangle(a, b, c, d, e, f)).toBe(oracle);
        expect(triangleTriangle(d, e, f, a, b, c)).toBe(oracle);
        expect(triangleTriangle(b, c, a, f, d, e)).toBe(oracle);
      }),
      { ...FC_PARAMS, numRuns: 1000 },
    );
  });

  it('coplanar pairs: agree with a 2D oracle (an edge crossing or a contained vertex)', () => {
    const flat = (p: Float64Array): [number, number] => [p[0], p[1]];
    const area2D = (a: number[], b: number[], c: number[]) => Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    const pair2 = points(6)
      .map((p) => [p.slice(0, 3).map(flat), p.slice(3).map(flat)] as const)
      .filter(([[a, b, c], [d, e, f]]) => area2D(a, b, c) > 1e-2 && area2D(d, e, f) > 1e-2);
    fc.assert(
      fc.property(pair2, ([[a, b, c], [d, e, f]]) => {
        // Sample containment of points on a fine barycentric lattice as the oracle of overlap.
        const lift = (p: [number, number]) => v(p[0], p[1], 0);
        const ours = triangleTriangle(lift(a), lift(b), lift(c), lift(d), lift(e), lift(f));
        const inside = (p: number[], x: number[], y: number[], z: number[]) => {
          const o1 = (y[0] - x[0]) * (p[1] - x[1]) - (y[1] - x[1]) * (p[0] - x[0]);
          const o2 = (z[0] - y[0]) * (p[1] - y[1]) - (z[1] - y[1]) * (p[0] - y[0]);
          const o3 = (x[0] - z[0]) * (p[1] - z[1]) - (x[1] - z[1]) * (p[0] - z[0]);
          return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
        };
        // Lattice points of each triangle inside the other ⇒ they overlap (a sufficient witness).
        let witness = false;
        const N = 12;
        for (let i = 0; i <= N && !witness; i++) {
          for (let j = 0; i + j <= N && !witness; j++) {
            const wa = i / N, wb = j / N, wc = 1 - wa - wb;
            const p = [wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1]];
            const q = [wa * d[0] + wb * e[0] + wc * f[0], wa * d[1] + wb * e[1] + wc * f[1]];
            witness = inside(p, d, e, f) || inside(q, a, b, c);
          }
        }
        if (witness) expect(ours).toBe(true);
        // Separating axis on the six edge normals ⇒ disjoint (exact for triangles).
        const sep = separated2D([a, b, c], [d, e, f]);
        if (sep) expect(ours).toBe(false);
        else expect(ours).toBe(true);
      }),
      { ...FC_PARAMS, numRuns: 500 },
    );
  });

  it('is invariant under a rigid motion of both triangles (away from touching)', () => {
    fc.assert(
      fc.property(pair, unit01, point, ([[a, b, c], [d, e, f]], ang, off) => {
        const s = Math.sin(2 * Math.PI * ang), co = Math.cos(2 * Math.PI * ang);
        const m = (p: Float64Array) => v(co * p[0] - s * p[2] + off[0], p[1] + off[1], s * p[0] + co * p[2] + off[2]);
        const before = triangleTriangle(a, b, c, d, e, f);
        const after = triangleTriangle(m(a), m(b), m(c), m(d), m(e), m(f));
        // A pair within round-off of touching may flip; random data almost never is.
        expect(after).toBe(before);
      }),
      FC_PARAMS,
    );
  });
});

/** Separating axis test in 2D over the edge normals of both triangles (closed: touching is not separated). */
function separated2D(p: [number, number][], q: [number, number][]): boolean {
  for (const tri of [p, q]) {
    for (let i = 0; i < 3; i++) {
      const a = tri[i], b = tri[(i + 1) % 3];
      const nx = b[1] - a[1], ny = a[0] - b[0];
      let pmin = Infinity, pmax = -Infinity, qmin = Infinity, qmax = -Infinity;
      for (const x of p) { const d = nx * x[0] + ny * x[1]; pmin = Math.min(pmin, d); pmax = Math.max(pmax, d); }
      for (const x of q) { const d = nx * x[0] + ny * x[1]; qmin = Math.min(qmin, d); qmax = Math.max(qmax, d); }
      const tol = EPS64 * (Math.abs(pmin) + Math.abs(pmax) + Math.abs(qmin) + Math.abs(qmax));
      if (pmax < qmin - tol || qmax < pmin - tol) return true;
    }
  }
  return false;
}
