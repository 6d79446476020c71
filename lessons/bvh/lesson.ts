/**
 * Bounding volume hierarchies: the wiring of the three figures (the schema,
 * every control, its range and default, is ./params.ts). The math is in
 * src/core/bvh.ts and src/core/triangle.ts; what the figures share is in
 * ./model.ts and ./meshes.ts.
 */
import { defineLesson } from '../../src/ui/lesson';
import { knotMesh, ringMesh } from './meshes';
import {
  cutAt,
  cutBounds,
  fingerStateAt,
  knotTree,
  PROBE_RAYS,
  queryStateAt,
} from './model';
import { params } from './params';
import { count, ms, ratio, volume } from './readouts';
import { createBuildScene } from './scene-build';
import { createQueryScene } from './scene-query';
import { createRefitScene } from './scene-refit';

export default defineLesson({
  id: 'bvh',
  params,
  figures: {
    build: {
      title: 'A bounding volume hierarchy over a torus knot',
      description:
        'A torus knot of 25,600 triangles with the bounding volumes of its hierarchy at one depth: axis-aligned boxes, or spheres drawn as their outlines. Depth 0 is one volume around the whole knot; each level down splits every node in two, until the leaves hold at most the chosen number of triangles. The bars beside the knot count the nodes at each depth; the chosen depth is highlighted. The split strategy (CENTER or SAH) and the leaf size change the tree.',
      controls: ['strategy', 'leafSize', 'depth', 'bounds'],
      scene: createBuildScene,
      readouts: (p) => {
        const tree = knotTree(p.strategy, p.leafSize);
        const cut = cutAt(tree.bvh, p.depth);
        const b = cutBounds(tree.bvh, cut);
        const s = tree.stats;
        return [
          { label: 'triangles', value: count(knotMesh().triangles) },
          { label: 'nodes / leaves', value: `${count(s.nodes)} / ${count(s.leaves)}` },
          { label: 'tree depth', value: String(s.depth) },
          { label: 'mean leaf size', value: `${s.meanLeafSize.toFixed(1)} triangles (largest ${s.maxLeafSize})` },
          { label: 'build time (measured on this device)', value: ms(tree.buildMs), measured: true },
          { label: `volume of the ${count(cut.count)} volumes drawn`, value: `boxes ${volume(b.boxVolume)}, spheres ${volume(b.sphereVolume)} (×${ratio(b.sphereVolume / b.boxVolume)})` },
        ];
      },
    },
    query: {
      title: 'Branch and bound: a ray and a ring against the knot',
      description:
        'The torus knot with a ray aimed at its centre and a small ring placed beside it. For the query traced, the boxes the query entered are drawn bright, those tested and rejected (missed, or for the ray beyond the nearest hit already found) faint, and the subtrees under them are never looked at. The ray’s first hit is marked. The readouts compare the box and triangle tests made with the tests brute force would make.',
      controls: ['query', 'rayAz', 'rayEl', 'ringX', 'ringY'],
      scene: createQueryScene,
      readouts: (p) => {
        const q = queryStateAt(p);
        const m1 = knotMesh().triangles, m2 = ringMesh().triangles;
        if (p.query === 'ring') {
          const tr = q.pairTrace;
          return [
            { label: 'ring touches the knot', value: q.touching ? 'yes' : 'no', emphasis: q.touching },
            { label: 'box-pair tests', value: count(tr.boxTests) },
            { label: 'triangle-pair tests', value: count(tr.triangleTests) },
            { label: `brute force M₁·M₂ = ${count(m1)} · ${count(m2)}`, value: count(m1 * m2) },
          ];
        }
        const tr = q.rayTrace;
        return [
          { label: 'first hit', value: q.hit ? `t = ${q.hit.t.toFixed(3)}, triangle ${q.hit.triangle}` : 'none: the ray misses', emphasis: q.hit !== null },
          { label: 'box tests', value: count(tr.boxTests) },
          { label: 'triangle tests', value: count(tr.triangleTests) },
          { label: 'brute force M', value: `${count(m1)} triangle tests` },
        ];
      },
    },
    refit: {
      title: 'Refit against rebuild on a curling finger',
      description:
        'A finger of three parts, 3,072 triangles, curls and straightens again over time t. First, the tree built once in the chosen pose (straight or curled), its boxes refitted to the moving vertices. Second, a tree rebuilt from scratch for the pose at t. Both show their boxes at the chosen depth; optionally, one box per part of the finger, carried rigidly by that part’s bone, is drawn in green in both. The readouts give the measured time of a refit and of a rebuild, the sum of all box surface areas and the box tests that a fixed grid of 64 parallel rays makes in each tree.',
      controls: ['t', 'restPose', 'depth', 'partBoxes'],
      clock: { param: 't', duration: 8 },
      scene: createRefitScene,
      readouts: (p) => {
        const f = fingerStateAt(p);
        return [
          { label: 'refit time (measured on this device)', value: ms(f.refitMs, 3), measured: true },
          { label: 'rebuild time (measured on this device)', value: ms(f.rebuildMs, 2), measured: true },
          { label: 'sum of box areas: refit / rebuilt', value: `${f.refitArea.toFixed(0)} / ${f.rebuiltArea.toFixed(0)} (×${ratio(f.refitArea / f.rebuiltArea)})`, emphasis: f.refitArea > 1.5 * f.rebuiltArea },
          { label: `box tests of ${PROBE_RAYS} fixed parallel rays: refit / rebuilt`, value: `${count(f.refitProbe)} / ${count(f.rebuiltProbe)} (×${ratio(f.refitProbe / f.rebuiltProbe)})` },
        ];
      },
    },
  },
  exercises: {
    'ray-box': {
      figure: 'query',
      // The query's ray always starts 2.3 from the knot's centre and points at it, and its boxes are the tree's own.
      show: () =>
        'The query figure traces its own ray (from a point 2.3 from the knot’s centre, aimed at the centre) through the boxes of its tree, so it cannot take this case’s ray and box.',
    },
  },
});
