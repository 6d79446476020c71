/**
 * Linear blend against dual quaternion skinning: the wiring of the three
 * figures (a twisted limb, a bent elbow, the character, all skinned on the
 * GPU); the schema is ./params.ts. The math is in src/core/skinning.ts
 * and src/core/dualquat.ts; the limb and its measurements in ./model.ts.
 */
import { DEG } from '../../src/core/angles';
import { lbsRadiusRatio } from '../../src/core/skinning';
import { css, palette } from '../../src/render/theme';
import { isFiniteNumbers } from '../../src/render/figure';
import { formatDegrees, formatNumber } from '../../src/ui/format';
import { defineLesson, type PlotSeries } from '../../src/ui/lesson';
import { childWeight, dqsJointTurn, measure, normalRuleGap, radiusCurves, RINGS, ringX, volumeCurves } from './model';
import { params, type Params } from './params';
import { createCharacterScene } from './scene-character';
import { bendTwistDualQuat, blendCalls, createLimbScene } from './scene-limb';

const LBS = css(palette.vermillion);
const DQS = css(palette.blue);
const radiusSeries: PlotSeries[] = [
  { label: 'LBS formula √(1 − 2w(1−w)(1 − cos θ)), w = ½', color: LBS },
  { label: 'LBS measured (CPU skinLBS)', color: css(palette.ink), dash: true },
  { label: 'DQS measured (CPU skinDQS)', color: DQS },
];
const volumeSeries: PlotSeries[] = [
  { label: 'LBS', color: LBS },
  { label: 'DQS', color: DQS },
];

const ratio = (x: number) => formatNumber(x, 3);

const isDualQuat = (v: unknown): v is number[] => isFiniteNumbers(v, 8);
const sameNumbers = (a: readonly number[], b: readonly number[]) => a.every((x, i) => Math.abs(x - b[i]) <= 1e-12);

/** The blend widths of the slider (0 to 4 by 0.1), the current one first. */
const widths = (first: number) => [first, ...Array.from({ length: 41 }, (_, i) => i / 10).filter((w) => w !== first)];

/**
 * The twist figure blends [identity, bendTwistDualQuat(twist, bend)] once per
 * ring (blendCalls): a case shows when it is such a pair, at whole degrees in
 * the sliders' ranges, with the Float32 weights of some ring at some width.
 */
function showBlend(input: readonly unknown[], p: Readonly<Params>): Partial<Params> | string {
  const [dqs, weights] = input;
  const why = 'The figure blends the limb’s two bones: bone 0 stays put (the identity, [0, 0, 0, 1, 0, 0, 0, 0]) and bone 1 only turns about the joint at the origin (a twist and a bend, no translation)';
  if (!Array.isArray(dqs) || dqs.length !== 2 || !dqs.every(isDualQuat) || !Array.isArray(weights) || weights.length !== 2) {
    return `${why}, so it shows only two influences; Draw with my code shows your blend on the limb’s own bones.`;
  }
  const [a, b] = dqs as number[][];
  if (!sameNumbers(a, [0, 0, 0, 1, 0, 0, 0, 0])) {
    const negated = sameNumbers(a, [0, 0, 0, -1, 0, 0, 0, 0]) && sameNumbers(b, [0, 0, 0, 1, 0, 0, 0, 0]);
    return negated
      ? `${why}, written with w = +1; this case writes bone 0 as −1. The nearest the figure comes is a twist of 360°, where bone 1 is written as the turn by 360° (w = −1) against bone 0’s +1: with Draw with my code on, set the twist to 360° to see what your blend does to q and −q.`
      : `${why}; this case’s first dual quaternion is not the identity. Draw with my code shows your blend on the limb’s own bones.`;
  }
  // bendTwistDualQuat is [cb·st, sb·st, sb·ct, cb·ct] with the half angles, cb > 0 for a bend up to 150°.
  const cb = Math.hypot(b[0], b[3]), sb = Math.hypot(b[1], b[2]);
  const bend = Math.round((2 * Math.atan2(sb, cb)) / DEG);
  // |x|: a −0 (or a round-off below 0) must not read as −360°; the exact check below rejects a true negative.
  const twist = Math.round((2 * Math.atan2(Math.abs(b[0]), b[3])) / DEG);
  if (!(bend <= 150 && twist >= 0 && twist <= 360) || !sameNumbers(b, bendTwistDualQuat(twist, bend))) {
    return `${why}, written as the turn by the twist in whole degrees from 0° to 360° and a bend from 0° to 150°; this case’s second dual quaternion is not one of those. Draw with my code shows your blend on the limb’s own bones.`;
  }
  for (const width of widths(p.width)) {
    for (let r = 0; r < RINGS; r++) {
      const w1 = Math.fround(childWeight(ringX(r), width));
      if (weights[0] === Math.fround(1 - w1) && weights[1] === w1) return { twist, bend, width, ...(p.show === 'lbs' ? { show: 'both' as const } : {}) };
    }
  }
  return `The bones are the figure’s (twist ${twist}°, bend ${bend}°), but no ring of the limb has the weights ${weights.join(' and ')} at any blend width of the slider; Draw with my code shows your blend at the limb’s own weights.`;
}

/** The blend width shapes nothing while both limbs are at rest (it is shared by the two limb figures). */
const widthAtRest = (p: Readonly<Params>) =>
  p.twist % 360 === 0 && p.bend === 0 && p.elbow === 0 ? { width: 'both limbs are at rest: every blend width gives the rest shape' } : {};

export default defineLesson({
  id: 'lbs-vs-dqs',
  params,
  figures: {
    twist: {
      title: 'A twisted limb under LBS and DQS, skinned on the GPU',
      description:
        'A striped cylinder with two bones meeting at its middle. The second bone twists about the limb axis and can also bend. In the LBS view, linear blend skinning: as the twist nears 180 degrees (with no bend) the middle of the limb pinches to a point, like the twisted ends of a candy wrapper. In the DQS view, dual quaternion skinning: the cross-section keeps its size at every twist. A plot shows the radius of the cross-section at the joint against the twist angle: the LBS formula, the radius measured on the skinned mesh, and DQS at 1.',
      controls: ['twist', 'bend', 'width', 'show'],
      inactive: widthAtRest,
      scene: createLimbScene('twist'),
      plots: [
        {
          id: 'joint-radius',
          title: 'Radius of the joint’s cross-section against the twist',
          x: { label: 'twist θ', unit: '°' },
          y: { label: 'r′/r' },
          series: radiusSeries,
          data: (p) => radiusCurves(p.width, p.bend),
          cursor: (p) => p.twist,
          summary: (p) =>
            `At a twist of ${formatDegrees(p.twist)} LBS shrinks the joint to ${ratio(lbsRadiusRatio(0.5, p.twist * DEG))} of its radius (the curve touches 0 at 180°); DQS keeps 1 at every twist.` +
            (p.bend > 0 ? ' With a bend the measured LBS curve leaves the formula, which is for a twist alone: below it up to about 90°, above it beyond, where the bent ring no longer closes.' : ''),
        },
      ],
      readouts: (p) => {
        const m = measure(p.width, p.twist, p.bend);
        return [
          { label: 'LBS r′/r, formula (w = ½, twist alone)', value: ratio(lbsRadiusRatio(0.5, p.twist * DEG)) },
          { label: 'LBS r′/r, measured (CPU)', value: ratio(m.lbs.radius), emphasis: m.lbs.radius < 0.5 },
          { label: 'DQS r′/r, measured (CPU)', value: ratio(m.dqs.radius) },
          { label: 'DQS turns the joint ring by (twist alone)', value: formatDegrees(dqsJointTurn(p.twist), 1) },
        ];
      },
    },
    elbow: {
      title: 'A bent elbow under LBS and DQS, skinned on the GPU',
      description:
        'The same limb seen from the side, its second bone bent upwards at the joint. In the LBS view, linear blend skinning: the joint thins and the limb loses volume on the inside of the bend. In the DQS view, dual quaternion skinning: the cross-section keeps its size, the volume stays almost constant, and the outside of the elbow bulges beyond the tube. A plot shows the volume of the skinned limb, as a fraction of its rest volume, against the bend angle for both methods.',
      controls: ['elbow', 'width', 'show'],
      inactive: widthAtRest,
      scene: createLimbScene('elbow'),
      plots: [
        {
          id: 'volume',
          title: 'Volume of the skinned limb / rest volume, against the bend',
          x: { label: 'bend', unit: '°' },
          y: { label: 'V′/V' },
          series: volumeSeries,
          data: (p) => volumeCurves(p.width),
          cursor: (p) => p.elbow,
          summary: (p) => {
            const m = measure(p.width, 0, p.elbow);
            return `At a bend of ${formatDegrees(p.elbow)} LBS keeps ${ratio(m.lbs.volume)} of the volume and DQS ${ratio(m.dqs.volume)}.`;
          },
        },
      ],
      readouts: (p) => {
        const m = measure(p.width, 0, p.elbow);
        return [
          { label: 'LBS volume / rest', value: ratio(m.lbs.volume), emphasis: m.lbs.volume < 0.97 },
          { label: 'DQS volume / rest', value: ratio(m.dqs.volume) },
          { label: 'LBS joint r′/r', value: ratio(m.lbs.radius) },
          { label: 'DQS joint r′/r', value: ratio(m.dqs.radius) },
          { label: 'LBS normals, A n against A⁻ᵀ n: largest angle', value: formatDegrees(normalRuleGap(p.width, p.elbow), 1) },
          { label: 'Largest bulge beyond the tube, LBS / DQS', value: `${ratio(m.lbs.bulge)} r / ${ratio(m.dqs.bulge)} r` },
        ];
      },
    },
    character: {
      title: 'The small character with twisted forearms, LBS against DQS on the GPU',
      description:
        'The small character of the skeleton lessons, arms spread, weights from the two nearest bones. Both forearms twist about their own bones and the elbows bend. In the LBS view, linear blend skinning: the elbows thin and, near a half turn of twist, pinch. In the DQS view, dual quaternion skinning: the elbows keep their thickness.',
      controls: ['armTwist', 'armBend'],
      scene: createCharacterScene,
    },
  },
  exercises: {
    'blend-dual-quaternions': { figure: 'twist', show: showBlend, calls: blendCalls },
  },
});
