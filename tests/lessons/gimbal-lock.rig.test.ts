/**
 * The gimbal rig's geometry, in Node (it was a browserless test in
 * e2e/gimbal-lock.spec.ts, where it still paid for a browser context): the
 * scene places ring n with the orientation ringFrames gives and draws its
 * axis along coordinate axis intrinsicAxes[n] of that frame, which must be
 * gimbalAxes' axis n.
 */
import { describe, expect, it } from 'vitest';
import { ringFrames } from '../../lessons/gimbal-lock/model';
import { EULER_SEQUENCES, gimbalAxes, parseSequence } from '../../src/core/euler';
import { rotatePoint } from '../../src/core/quaternion';
import { mulberry32 } from '../helpers/rng';
import { EPS64 } from '../helpers/tolerance';

const RIG_SEED = 20240611;

describe('gimbal-lock rig', () => {
  it(`turns each ring about the axis gimbalAxes gives, for every order (seed ${RIG_SEED})`, () => {
    const r = mulberry32(RIG_SEED);
    const frames = [new Float64Array(4), new Float64Array(4), new Float64Array(4)];
    const axes = new Float64Array(9);
    const drawn = new Float64Array(3);
    for (const seq of EULER_SEQUENCES) {
      const { intrinsicAxes } = parseSequence(seq);
      for (let k = 0; k < 50; k++) {
        const angles = [(r() - 0.5) * 2 * Math.PI, (r() - 0.5) * Math.PI, (r() - 0.5) * 2 * Math.PI];
        ringFrames(frames[0], frames[1], frames[2], angles, seq);
        gimbalAxes(axes, angles, seq);
        for (let n = 0; n < 3; n++) {
          const e = [0, 0, 0];
          e[intrinsicAxes[n]] = 1;
          rotatePoint(drawn, frames[n], e);
          for (let c = 0; c < 3; c++) expect(Math.abs(drawn[c] - axes[3 * n + c]), `${seq} ring ${n} ${angles.join(', ')}`).toBeLessThan(EPS64);
        }
      }
    }
  });
});
