/**
 * BVH against three-mesh-bvh, measured in the same run, each library on its
 * own copy of the geometry (three-mesh-bvh reorders its copy's index:
 * indirect: false, its default; ours keeps a permutation of its own):
 *
 * 1. build of a 420k-triangle horn torus, CENTER split, median of builds,
 *    the two libraries interleaved;
 * 2. first-hit raycast of 1,000 seeded rays (DoubleSide; MeshBVH.raycastFirst,
 *    the path three.js's firstHitOnly raycast takes);
 * 3. a torus knot against itself under 36 seeded rigid placements;
 * 4. brute force for scale (a few rays / pairs, extrapolated);
 * 5. bytes of tree storage per triangle;
 * and ours with SAH against CENTER (build time, box and triangle tests per ray).
 *
 * Times on a shared machine swing by ±20 % between runs: passes are
 * interleaved and the best median kept; compare ratios from one run only.
 *
 *   npx vitest run -c bench/vitest.config.ts bench/bvh.bench.ts
 */
import { test } from 'vitest';
import { DoubleSide, Matrix4, Quaternion, Ray, TorusGeometry, TorusKnotGeometry, Vector3 } from 'three';
import { CENTER, ExtendedTriangle, MeshBVH } from 'three-mesh-bvh';
import * as B from '../src/core/bvh';
import * as T from '../src/core/triangle';
import { mulberry32 } from '../tests/helpers/rng';
import { SEED } from '../tests/helpers/tolerance';
import { consume, printGroup, type BenchResult } from './harness';

/** Interleaved passes; the best median per implementation is kept (the machine is shared). */
const PASSES = 5;

function median(xs: number[]): number {
  const s = xs.slice().sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** Median ms of `rounds` calls of fn (each call timed alone). */
function timeCalls(fn: () => void, rounds: number): number {
  const ts: number[] = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = performance.now();
    fn();
    ts.push(performance.now() - t0);
  }
  return median(ts);
}

const ratio = (x: number, ref: number) => (x / ref).toFixed(2);

test('BVH: ours vs three-mesh-bvh (prints only)', () => {
  // Plain local bindings: vitest's module transform turns every imported
  // name into a property read on each call; the peer is loaded natively.
  const { buildBVH, raycastFirst, intersectsBVH, bvhByteLength, bvhStats } = B;
  const rayTriangle = T.rayTriangle;
  const rnd = mulberry32(SEED);

  // ------------------------------------------------------------ 1. build
  const torus = new TorusGeometry(5, 5, 700, 300);
  const torusPos = Float32Array.from(torus.getAttribute('position').array as Float32Array);
  const torusIndex = Uint32Array.from(torus.index!.array as ArrayLike<number>);
  const triCount = torusIndex.length / 3;
  let zeroArea = 0;
  const va = new Float64Array(3), vb = new Float64Array(3), vc = new Float64Array(3);
  for (let t = 0; t < triCount; t++) {
    for (let k = 0; k < 3; k++) {
      va[k] = torusPos[3 * torusIndex[3 * t] + k];
      vb[k] = torusPos[3 * torusIndex[3 * t + 1] + k];
      vc[k] = torusPos[3 * torusIndex[3 * t + 2] + k];
    }
    const ux = vb[0] - va[0], uy = vb[1] - va[1], uz = vb[2] - va[2];
    const wx = vc[0] - va[0], wy = vc[1] - va[1], wz = vc[2] - va[2];
    if (uy * wz - uz * wy === 0 && uz * wx - ux * wz === 0 && ux * wy - uy * wx === 0) zeroArea++;
  }
  const theirTorus = torus.clone();
  const theirIndexArray = theirTorus.index!.array as Uint32Array;
  const freshIndex = theirIndexArray.slice();

  let ours = buildBVH(torusPos, torusIndex);
  let theirs = new MeshBVH(theirTorus, { strategy: CENTER, indirect: false });
  // PASSES interleaved passes of BUILDS builds each; the best pass median is kept.
  const BUILDS = 3;
  let buildOurs = Infinity;
  let buildTheirs = Infinity;
  for (let pass = 0; pass < PASSES; pass++) {
    const o: number[] = [];
    const t: number[] = [];
    for (let k = 0; k < BUILDS; k++) {
      o.push(timeCalls(() => { ours = buildBVH(torusPos, torusIndex); }, 1));
      // Their build reorders the index in place: restore the original order (untimed).
      theirIndexArray.set(freshIndex);
      t.push(timeCalls(() => { theirs = new MeshBVH(theirTorus, { strategy: CENTER, indirect: false }); }, 1));
    }
    buildOurs = Math.min(buildOurs, median(o));
    buildTheirs = Math.min(buildTheirs, median(t));
  }
  const stats = bvhStats(ours);
  const theirBytes = (theirs as unknown as { _roots: ArrayBuffer[] })._roots.reduce((s, r) => s + r.byteLength, 0);
  const ourBytes = bvhByteLength(ours);

  // ------------------------------------------------------------ 2. raycast
  const NR = 1000;
  const origins: Float64Array[] = [];
  const dirs: Float64Array[] = [];
  const rays: Ray[] = [];
  for (let i = 0; i < NR; i++) {
    // From a sphere of radius 25 around the torus towards a point near it.
    const z = 2 * rnd() - 1, phi = 2 * Math.PI * rnd(), rr = Math.sqrt(1 - z * z);
    const o = Float64Array.of(25 * rr * Math.cos(phi), 25 * rr * Math.sin(phi), 25 * z);
    const target = [24 * rnd() - 12, 24 * rnd() - 12, 14 * rnd() - 7];
    const d = Float64Array.of(target[0] - o[0], target[1] - o[1], target[2] - o[2]);
    const len = Math.hypot(d[0], d[1], d[2]);
    d[0] /= len; d[1] /= len; d[2] /= len;
    origins.push(o);
    dirs.push(d);
    rays.push(new Ray(new Vector3(o[0], o[1], o[2]), new Vector3(d[0], d[1], d[2])));
  }
  // Agreement first (and warm-up).
  let rayHits = 0;
  let rayDisagree = 0;
  for (let i = 0; i < NR; i++) {
    const a = raycastFirst(ours, origins[i], dirs[i]);
    const b = theirs.raycastFirst(rays[i], DoubleSide);
    if (a) rayHits++;
    if ((a === null) !== (b === null) || (a && b && Math.abs(a.t - b.distance) > 1e-4)) rayDisagree++;
  }
  const rayOurs: number[] = [];
  const rayTheirs: number[] = [];
  for (let pass = 0; pass < PASSES; pass++) {
    rayOurs.push(timeCalls(() => {
      let s = 0;
      for (let i = 0; i < NR; i++) { const h = raycastFirst(ours, origins[i], dirs[i]); if (h) s += h.t; }
      consume(s);
    }, 7));
    rayTheirs.push(timeCalls(() => {
      let s = 0;
      for (let i = 0; i < NR; i++) { const h = theirs.raycastFirst(rays[i], DoubleSide); if (h) s += h.distance; }
      consume(s);
    }, 7));
  }
  const rayNsOurs = (Math.min(...rayOurs) * 1e6) / NR;
  const rayNsTheirs = (Math.min(...rayTheirs) * 1e6) / NR;

  // ------------------------------------------------------------ 3. mesh against mesh
  const knot = new TorusKnotGeometry(1.5, 0.4, 200, 30);
  const knotPos = Float32Array.from(knot.getAttribute('position').array as Float32Array);
  const knotIndex = Uint32Array.from(knot.index!.array as ArrayLike<number>);
  const knotTris = knotIndex.length / 3;
  const oursKnot = buildBVH(knotPos, knotIndex);
  const theirKnotA = knot.clone();
  const theirKnotB = knot.clone();
  const theirBvhA = new MeshBVH(theirKnotA, { strategy: CENTER, indirect: false });
  theirKnotB.boundsTree = new MeshBVH(theirKnotB, { strategy: CENTER, indirect: false });
  const NP = 36;
  const mats: Float64Array[] = [];
  const threeMats: Matrix4[] = [];
  const q = new Quaternion();
  for (let i = 0; i < NP; i++) {
    const axis = new Vector3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize();
    q.setFromAxisAngle(axis, 2 * Math.PI * rnd());
    // Offsets from 0 to ~6 (the knot's size): overlapping, grazing and apart.
    const dist = 6.5 * Math.sqrt(rnd());
    const dir = new Vector3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize().multiplyScalar(dist);
    const m = new Matrix4().compose(dir, q, new Vector3(1, 1, 1));
    threeMats.push(m);
    mats.push(Float64Array.from(m.elements));
  }
  let pairHits = 0;
  let pairDisagree = 0;
  for (let i = 0; i < NP; i++) {
    const a = intersectsBVH(oursKnot, oursKnot, mats[i]);
    const b = theirBvhA.intersectsGeometry(theirKnotB, threeMats[i]);
    if (a) pairHits++;
    if (a !== b) pairDisagree++;
  }
  const pairOurs: number[] = [];
  const pairTheirs: number[] = [];
  for (let pass = 0; pass < PASSES; pass++) {
    pairOurs.push(timeCalls(() => {
      let s = 0;
      for (let i = 0; i < NP; i++) if (intersectsBVH(oursKnot, oursKnot, mats[i])) s++;
      consume(s);
    }, 5));
    pairTheirs.push(timeCalls(() => {
      let s = 0;
      for (let i = 0; i < NP; i++) if (theirBvhA.intersectsGeometry(theirKnotB, threeMats[i])) s++;
      consume(s);
    }, 5));
  }
  // three-mesh-bvh's other way in: bvhcast, its dual-tree traversal, with a triangle callback.
  const castTriangles = { intersectsTriangles: (t1: ExtendedTriangle, t2: ExtendedTriangle) => t1.intersectsTriangle(t2) };
  let castDisagree = 0;
  for (let i = 0; i < NP; i++) {
    if (theirBvhA.bvhcast(theirKnotB.boundsTree as MeshBVH, threeMats[i], castTriangles) !== intersectsBVH(oursKnot, oursKnot, mats[i])) castDisagree++;
  }
  const pairCast: number[] = [];
  for (let pass = 0; pass < PASSES; pass++) {
    pairCast.push(timeCalls(() => {
      let s = 0;
      for (let i = 0; i < NP; i++) if (theirBvhA.bvhcast(theirKnotB.boundsTree as MeshBVH, threeMats[i], castTriangles)) s++;
      consume(s);
    }, 5));
  }
  const pairUsOurs = (Math.min(...pairOurs) * 1e3) / NP;
  const pairUsTheirs = (Math.min(...pairTheirs) * 1e3) / NP;
  const pairUsCast = (Math.min(...pairCast) * 1e3) / NP;

  // ------------------------------------------------------------ ours with SAH, for the lesson's comparison
  // Build time, and the work per ray counted by traceRaycast (deterministic,
  // unlike times on a shared machine).
  let oursSah = buildBVH(torusPos, torusIndex, { strategy: 'sah' });
  const sahBuild = timeCalls(() => { oursSah = buildBVH(torusPos, torusIndex, { strategy: 'sah' }); }, 3);
  const work = (tree: B.BVH) => {
    const trace = B.createRaycastTrace(tree);
    for (let i = 0; i < NR; i++) B.traceRaycast(tree, origins[i], dirs[i], 0, Infinity, trace);
    return [(trace.boxTests / NR).toFixed(1), (trace.triangleTests / NR).toFixed(1)];
  };
  const workCenter = work(ours);
  const workSah = work(oursSah);
  const sahStats = bvhStats(oursSah);

  // ------------------------------------------------------------ 4. brute force for scale
  const BR = 3;
  const t0 = performance.now();
  let sink = 0;
  for (let i = 0; i < BR; i++) {
    let best = Infinity;
    for (let t = 0; t < triCount; t++) {
      for (let k = 0; k < 3; k++) {
        va[k] = torusPos[3 * torusIndex[3 * t] + k];
        vb[k] = torusPos[3 * torusIndex[3 * t + 1] + k];
        vc[k] = torusPos[3 * torusIndex[3 * t + 2] + k];
      }
      const s = rayTriangle(origins[i], dirs[i], va, vb, vc);
      if (s < best) best = s;
    }
    sink += best === Infinity ? 0 : best;
  }
  consume(sink);
  const bruteRayNs = ((performance.now() - t0) * 1e6) / BR;
  // All pairs of the knot against itself: time 200 × all pairs, extrapolate.
  const knotFlat = new Float64Array(9 * knotTris);
  for (let t = 0; t < knotTris; t++) {
    for (let k = 0; k < 3; k++) for (let c = 0; c < 3; c++) knotFlat[9 * t + 3 * k + c] = knotPos[3 * knotIndex[3 * t + k] + c];
  }
  const tt = T.triangleTriangleCoords;
  const moved = new Float64Array(9);
  const m0 = mats[0];
  const SUB = 200;
  const t1 = performance.now();
  let cnt = 0;
  for (let j = 0; j < SUB; j++) {
    for (let k = 0; k < 3; k++) {
      const x = knotFlat[9 * j + 3 * k], y = knotFlat[9 * j + 3 * k + 1], z = knotFlat[9 * j + 3 * k + 2];
      moved[3 * k] = m0[0] * x + m0[4] * y + m0[8] * z + m0[12];
      moved[3 * k + 1] = m0[1] * x + m0[5] * y + m0[9] * z + m0[13];
      moved[3 * k + 2] = m0[2] * x + m0[6] * y + m0[10] * z + m0[14];
    }
    for (let i = 0; i < 9 * knotTris; i += 9) {
      const p = knotFlat;
      if (tt(p[i], p[i + 1], p[i + 2], p[i + 3], p[i + 4], p[i + 5], p[i + 6], p[i + 7], p[i + 8],
        moved[0], moved[1], moved[2], moved[3], moved[4], moved[5], moved[6], moved[7], moved[8])) cnt++;
    }
  }
  consume(cnt);
  const brutePairMs = ((performance.now() - t1) / SUB) * knotTris;

  // ------------------------------------------------------------ report
  const results = (a: number, b: number): BenchResult[] => [
    { name: 'ours', nsPerOp: a },
    { name: 'three-mesh-bvh 0.9.17', nsPerOp: b },
  ];
  printGroup(
    `1. build, CENTER, horn torus TorusGeometry(5, 5, 700, 300): ${triCount} triangles (${zeroArea} of zero area); ns/op column in ms, best of ${PASSES} interleaved medians of ${BUILDS} builds`,
    results(buildOurs, buildTheirs),
    { 'ratio ours / theirs': [ratio(buildOurs, buildTheirs), ''], nodes: [String(stats.nodes), ''], depth: [String(stats.depth), ''] },
  );
  printGroup(
    `2. first-hit raycast, ${NR} seeded rays (${rayHits} hit; ${rayDisagree} disagree), DoubleSide; ns per ray, best of ${PASSES} medians`,
    results(rayNsOurs, rayNsTheirs),
    { 'ratio ours / theirs': [ratio(rayNsOurs, rayNsTheirs), ''], 'brute force ns/ray (3 rays)': [bruteRayNs.toFixed(0), ''] },
  );
  printGroup(
    `3. mesh against mesh: TorusKnotGeometry(1.5, 0.4, 200, 30), ${knotTris} triangles, against itself under ${NP} rigid placements (${pairHits} intersect; intersectsGeometry disagrees ${pairDisagree}, bvhcast ${castDisagree}); µs per query`,
    [...results(pairUsOurs, pairUsTheirs), { name: 'three-mesh-bvh 0.9.17 bvhcast + intersectsTriangle', nsPerOp: pairUsCast }],
    {
      'ratio ours / theirs': [ratio(pairUsOurs, pairUsTheirs), '', ratio(pairUsOurs, pairUsCast)],
      'brute force ms/query (all pairs, extrapolated)': [brutePairMs.toFixed(0), '', ''],
    },
  );
  printGroup(
    'ours, CENTER against SAH on the same torus: build (ns/op column in ms) and work per ray of the 1,000 rays',
    [
      { name: 'CENTER', nsPerOp: buildOurs },
      { name: 'SAH (32 bins on each axis)', nsPerOp: sahBuild },
    ],
    {
      'box tests / ray': [workCenter[0], workSah[0]],
      'triangle tests / ray': [workCenter[1], workSah[1]],
      depth: [String(stats.depth), String(sahStats.depth)],
    },
  );
  printGroup(
    `5. memory: bytes of tree storage per triangle (ours: nodes + permutation; theirs: _roots buffers, index reordered in place); ns/op column = bytes/triangle`,
    results(ourBytes / triCount, theirBytes / triCount),
    { 'ratio ours / theirs': [ratio(ourBytes, theirBytes), ''], 'total MB': [(ourBytes / 1e6).toFixed(1), (theirBytes / 1e6).toFixed(1)] },
  );
});
