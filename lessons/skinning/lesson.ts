/**
 * Skinning and weights: the schema and the wiring of the two figures. The
 * math is src/core/skinning.ts (LBS, automatic weights) and
 * src/core/skeleton.ts; the character is src/render/character.ts.
 */
import { JOINT, JOINT_LABELS, jointIndex, LIMB_LABELS, type JointName } from '../../src/render/character';
import { formatNumber } from '../../src/ui/format';
import { defineLesson } from '../../src/ui/lesson';
import { angleParam } from '../../src/ui/param-builders';
import type { ParamValues } from '../../src/ui/params';
import {
  computeInfluences,
  createCharacter,
  createInfluences,
  influencesOf,
  leakCount,
  METHOD_OPTIONS,
  nearestVertex,
  REST_OPTIONS,
  weightOf,
  type WeightMethod,
} from './model';
import { createRigidScene } from './scene-rigid';
import { createWeightsScene } from './scene-weights';

const JOINT_OPTIONS = Object.fromEntries(
  (Object.keys(JOINT) as JointName[]).map((k) => [k, `${JOINT[k]}: ${JOINT_LABELS[JOINT[k]]}`]),
) as Record<JointName, string>;

// One character per rest pose for the readouts (built once; the vertex count is the same in both).
const chars = { spread: createCharacter('spread'), standing: createCharacter('standing') };
const VERTICES = chars.spread.mesh.vertexCount;
/** A vertex on the torso's side under the left arm: where the standing pose's weights leak. */
const DEFAULT_VERTEX = nearestVertex(chars.spread.mesh, 0, 0.15, 1.3, 0.03);
const inf = createInfluences(VERTICES);

const params = {
  arm: angleParam('Arms raised sideways (from hanging)', 40, { min: 0, max: 170 }),
  elbow: angleParam('Elbows bent', 70, { min: 0, max: 150 }),
  legs: angleParam('Legs spread (from straight down)', 20, { min: 0, max: 60 }),
  restPose: { type: 'select', label: 'Rest pose the weights are made in', options: REST_OPTIONS, default: 'spread' },
  method: { type: 'select', label: 'Automatic weights', options: METHOD_OPTIONS, default: 'nearest' },
  radius: { type: 'range', label: 'Envelope radius (method B)', min: 0.04, max: 0.4, step: 0.01, default: 0.16, unit: ' m' },
  joint: { type: 'select', label: 'Joint whose weights are shown', options: JOINT_OPTIONS, default: 'leftShoulder' },
  vertex: { type: 'range', label: 'Vertex', min: 0, max: VERTICES - 1, step: 1, default: DEFAULT_VERTEX },
} as const;

export type Params = ParamValues<typeof params>;

function influencesFor(p: Params) {
  const c = p.restPose === 'standing' ? chars.standing : chars.spread;
  computeInfluences(inf, c.mesh, c.rig, p.method as WeightMethod, p.radius);
  return c;
}

export default defineLesson({
  id: 'skinning',
  params,
  figures: {
    rigid: {
      title: 'Rigid and soft skinning at the elbow',
      description:
        'The left arm of a small character, twice, in the same pose. First, rigid skinning: every vertex moves with the nearest bone of its own limb, so at a bent elbow the forearm’s tube cuts into the upper arm’s and leaves a sharp crease. Second, soft skinning: every vertex blends the motions of its two nearest bones with weights that sum to one, so the skin bends smoothly round the elbow. The sliders raise the arms and bend the elbows; drag or use the arrow keys to turn the views.',
      controls: ['arm', 'elbow'],
      scene: createRigidScene,
    },
    weights: {
      title: 'Automatic weights as a heat map',
      description:
        'The character coloured by the weight one joint has at each vertex, grey for no weight, shades of blue for more, the shade furthest from the background for full weight. Left: the rest pose the weights were computed in; right: the mesh skinned into the pose of the sliders. The chosen vertex is marked in both; click the skin or use the Vertex slider to choose another, and its joints and weights are listed. In the standing rest pose, torso vertices near the arms take weight from the arm bones, and inner thighs from the other leg, so moving an arm drags the side of the body with it.',
      controls: ['restPose', 'method', 'radius', 'joint', 'vertex', 'arm', 'elbow', 'legs'],
      scene: createWeightsScene,
      readouts: (p) => {
        const c = influencesFor(p);
        const v = Math.round(p.vertex);
        const list = influencesOf(inf, v).map(([j, w]) => `${JOINT_LABELS[j]} ${formatNumber(w, 3)}`);
        const sum = influencesOf(inf, v).reduce((s, [, w]) => s + w, 0);
        const leaks = leakCount(inf, c.mesh);
        return [
          { label: `vertex ${v} (${LIMB_LABELS[c.mesh.limb[v]]}): its joints j(k) and weights w_k`, value: list.join(' · ') },
          { label: 'Σ w_k', value: formatNumber(sum, 3) },
          { label: `weight of the ${JOINT_LABELS[jointIndex(p.joint)]} here`, value: formatNumber(weightOf(inf, v, jointIndex(p.joint)), 3) },
          { label: 'vertices weighted across branches (torso skin may share a shoulder or hip)', value: `${leaks} of ${VERTICES}`, emphasis: leaks > VERTICES / 10 },
        ];
      },
    },
  },
});
