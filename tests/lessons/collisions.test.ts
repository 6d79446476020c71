/**
 * The collisions lesson: its lanes (lessons/collisions/model.ts) against the
 * core detectors, the numbers its prose states at the defaults, and every
 * keyed answer, recomputed from src/core/collision.ts.
 */
import { describe, expect, it } from 'vitest';
import { expectWithin, lessonQuestions } from '../helpers/lesson-md';
import {
  adaptiveMissProbability,
  adaptiveSteps,
  broadPhasePairs,
  conservativeSteps,
  createTunnelRun,
  discreteHit,
  kineticEnergy,
  missProbability,
  sphereImpulse,
  sweptSphereSphere,
  tunnelSpeed,
} from '../../src/core/collision';
import { createRandom } from '../../src/core/random';
import { stepsAt } from '../../src/core/simulation';
import {
  allowedPairs,
  ballAt,
  CONTACT_TOL,
  createLaneRun,
  GROUP_MASKS,
  groupsOf,
  LANE_FRAMES,
  REFINE,
  runLane,
  SAMPLE_KIND,
  tunnelOf,
  type GroupPreset,
  type LaneMethod,
} from '../../lessons/collisions/model';
import { MAX_BODIES, pairsAt, PAIRS_DT } from '../../lessons/collisions/pairs-model';
import { adaptiveReadouts, laneReadouts, MC_TRIALS, missCurves, PLOT_SPEEDS, responseOf, pairsReadouts, ruleLimit } from '../../lessons/collisions/readouts';

const { md, numeric, keyed } = lessonQuestions('collisions');

/** The schema's defaults for the tunnel, adaptive and response figures (lesson.ts). */
const DEFAULTS = { speed: 20, thickness: 0.1, radius: 0.1, fps: 30, phase: 0.6, method: 'discrete', band: 0.2, m1: 1, m2: 3, restitution: 0.8, v1: 4, v2: -1, bodies: 24, groups: 'all', pairsTime: 0 };

const SEED = 20261216;

describe(`collisions lesson: the lanes agree with the core detectors (seed ${SEED})`, () => {
  it('discrete, adaptive and conservative lanes find the wall exactly when the core does, with the same samples', () => {
    const rand = createRandom(SEED);
    const run = createLaneRun();
    const out = createTunnelRun();
    let misses = 0;
    for (let n = 0; n < 2000; n++) {
      const p = {
        speed: rand.range(0.5, 60),
        thickness: rand.range(0.01, 1),
        radius: rand.range(0.02, 0.5),
        fps: Math.round(rand.range(10, 120)),
        phase: rand.range(0, 0.99),
      };
      const e = rand.range(0, 1);
      const tun = tunnelOf(p);
      const start = ballAt(tun, tun.phase * tun.dt);
      const steps = LANE_FRAMES - 1;

      runLane(run, 'discrete', tun, e);
      expect(run.hit).toBe(discreteHit(start, tun.v, tun.dt, tun.r, 0, tun.h, steps));
      if (run.hit < 0) misses++;

      runLane(run, 'adaptive', tun, e);
      adaptiveSteps(out, start, tun.v, tun.dt, tun.r, 0, tun.h, e, REFINE, steps);
      expect(run.hit >= 0).toBe(out.hit);
      if (out.hit) expect(run.count).toBe(out.samples);

      runLane(run, 'conservative', tun, e);
      conservativeSteps(out, start, tun.v, tun.dt, tun.r, 0, tun.h, tun.v, CONTACT_TOL, steps);
      expect(out.hit).toBe(true);
      expect(run.hit).toBe(run.count - 1);
      expect(run.count).toBe(out.samples);
    }
    // The random cases include tunnelling, or the test would not test it.
    expect(misses).toBeGreaterThan(100);
  });

  it('the continuous lane ends at the time of impact, where the ball just touches the wall, and never misses', () => {
    const rand = createRandom(SEED + 1);
    const run = createLaneRun();
    for (let n = 0; n < 500; n++) {
      const tun = tunnelOf({ speed: rand.range(0.5, 60), thickness: rand.range(0.01, 1), radius: rand.range(0.02, 0.5), fps: 30, phase: rand.range(0, 0.99) });
      runLane(run, 'continuous', tun, 0);
      expect(run.hit).toBeGreaterThanOrEqual(0);
      if (run.kinds[run.hit] === SAMPLE_KIND.swept) expect(ballAt(tun, run.times[run.hit])).toBeCloseTo(-tun.r, 9);
    }
  });

  it('speed 0 or bad input draws the frames without a hit, and never NaN', () => {
    const run = createLaneRun();
    for (const m of ['discrete', 'adaptive', 'conservative', 'continuous'] as LaneMethod[]) {
      runLane(run, m, tunnelOf({ speed: 0, thickness: 0.1, radius: 0.1, fps: 30, phase: 0 }), 0.2);
      expect(run.count).toBe(LANE_FRAMES);
      expect(run.hit).toBe(-1);
    }
  });
});

describe('collisions lesson: the numbers the prose states at the defaults', () => {
  const tun = tunnelOf(DEFAULTS);

  it('v·Δt = 0.667 m against 2r + h = 0.3 m: P(miss) = 0.55, possible above 9 m/s; the slides’ rule above 15 m/s, P = 0.25', () => {
    expect(md).toContain('travels $0.667$ m between frames against an overlap interval of $0.3$ m');
    expect(tun.step).toBeCloseTo(0.667, 3);
    expect(md).toContain('$1 - 0.3/0.667 = 0.55$');
    expect(missProbability(0.1, 0.1, 20, 1 / 30)).toBeCloseTo(0.55, 12);
    expect(md).toContain('$v = (2r + h)/\\Delta t = 9$ m/s');
    expect(tunnelSpeed(0.1, 0.1, 1 / 30)).toBeCloseTo(9, 12);
    expect(md).toContain('15 m/s with the figure\'s\n$e = 0.2$ m, against 9 m/s');
    expect(tunnelSpeed(0.1, 0.1, 1 / 30, 0.2)).toBeCloseTo(15, 12);
    expect(md).toContain('$1 - 0.5/0.667 = 0.25$, down from 0.55');
    expect(adaptiveMissProbability(0.1, 0.1, 20, 1 / 30, 0.2, REFINE)).toBeCloseTo(0.25, 12);
  });

  it('at the defaults discrete testing and the slides’ rule miss, conservative advancement and the sweep find the wall', () => {
    const run = createLaneRun();
    expect(runLane(run, 'discrete', tun, 0.2).hit).toBe(-1);
    expect(runLane(run, 'adaptive', tun, 0.2).hit).toBe(-1);
    expect(runLane(run, 'conservative', tun, 0.2).hit).toBe(2);
    expect(runLane(run, 'continuous', tun, 0.2).hit).toBe(2);
    // "The rule's last frame before the wall lands just outside the band": gap 0.267 m > e = 0.2 m.
    expect(-tun.r - ballAt(tun, (tun.phase + 1) * tun.dt)).toBeCloseTo(0.2667, 3);
    expect(laneReadouts({ ...DEFAULTS }).find((r) => r.label === 'discrete')?.value).toBe('missed: passed through the wall');
    const rows = adaptiveReadouts({ ...DEFAULTS });
    expect(rows[0].value).toContain('missed');
    expect(rows[2].value).toContain('found at sample 3');
  });

  it('the response at the defaults: J = 6.75 N·s, −2.75 and 1.25 m/s, momentum 1, energy 9.5 → 6.125 J', () => {
    const r = responseOf(DEFAULTS);
    expect(md).toContain('the impulse is 6.75 N·s, the velocities become $-2.75$ and $1.25$ m/s, the momentum stays 1 kg·m/s');
    expect(md).toContain('from 9.5 J to 6.125 J');
    expect(r.j).toBeCloseTo(6.75, 12);
    expect(r.v1).toBeCloseTo(-2.75, 12);
    expect(r.v2).toBeCloseTo(1.25, 12);
    expect(r.pBefore).toBeCloseTo(1, 12);
    expect(r.pAfter).toBeCloseTo(1, 12);
    expect(r.eBefore).toBeCloseTo(9.5, 12);
    expect(r.eAfter).toBeCloseTo(6.125, 12);
  });

  it('ΔE = ½μ(1 − e²)v_n² for every case, and momentum is kept (seeded)', () => {
    const rand = createRandom(SEED + 2);
    for (let n = 0; n < 500; n++) {
      const p = { m1: rand.range(0.1, 10), m2: rand.range(0.1, 10), restitution: rand.range(0, 1), v1: rand.range(-10, 10), v2: rand.range(-10, 10) };
      const r = responseOf(p);
      const vn = p.v2 - p.v1;
      const mu = (p.m1 * p.m2) / (p.m1 + p.m2);
      const lost = vn < 0 ? 0.5 * mu * (1 - p.restitution ** 2) * vn * vn : 0;
      expect(r.eBefore - r.eAfter).toBeCloseTo(lost, 9);
      expect(r.pAfter).toBeCloseTo(r.pBefore, 9);
    }
  });

  it('the constants the prose names: 400 phases per speed, refined steps of Δt/4, half a million pairs for a thousand bodies', () => {
    expect(md).toContain(`a Monte Carlo estimate over ${MC_TRIALS} seeded random phases per speed`);
    expect(md).toContain(`refine the steps (here to $\\Delta t/${REFINE}$)`);
    expect((1000 * 999) / 2).toBe(499500);
    expect(md).toContain('about half a million for a thousand');
  });

  it('24 bodies make 276 pairs', () => {
    expect(md).toContain('276 for the 24 balls of the figure');
    expect(pairsReadouts({ bodies: 24, groups: 'all', pairsTime: 0 })[0].value).toBe('276');
  });
});

describe('collisions lesson: the miss-rate plot', () => {
  it(`the Monte Carlo curves (${MC_TRIALS} phases a speed) stay within 4σ of their formulas`, () => {
    const d = missCurves(DEFAULTS);
    expect(d.x).toBe(PLOT_SPEEDS);
    const [formula, mc, slides, slidesMc, safe] = d.y;
    for (let i = 0; i < PLOT_SPEEDS.length; i++) {
      const sd = (p: number) => 4 * Math.sqrt((p * (1 - p)) / MC_TRIALS) + 1e-9;
      expect(Math.abs(mc[i] - formula[i])).toBeLessThanOrEqual(sd(formula[i]));
      expect(Math.abs(slidesMc[i] - slides[i])).toBeLessThanOrEqual(sd(slides[i]));
      expect(safe[i]).toBe(0);
      expect(slides[i]).toBeLessThanOrEqual(formula[i] + 1e-12);
    }
    // Seeded: the same curves on every load.
    expect(Array.from(missCurves(DEFAULTS).y[1])).toEqual(Array.from(mc));
  });
});

describe('collisions lesson: groups and the pairs figure', () => {
  it('the masks of every preset are symmetric where it matters: allowedPairs equals the brute force after its mask rejects', () => {
    const boxes = new Float64Array(6 * 30);
    for (const preset of Object.keys(GROUP_MASKS) as GroupPreset[]) {
      const g = new Uint32Array(30);
      const m = new Uint32Array(30);
      groupsOf(g, m, 30, preset);
      const stats = { pairsConsidered: 0, maskRejects: 0, boxTests: 0, pairs: 0 };
      broadPhasePairs(boxes, g, m, 'brute', stats);
      expect(stats.boxTests).toBe(allowedPairs(g, m, 30));
    }
  });

  it('pairsAt: sweep and prune and brute force return the same pairs; a state is a function of (N, groups, t)', () => {
    for (const groups of Object.keys(GROUP_MASKS)) {
      for (const t of [0, 3.3, 17.25]) {
        const a = pairsAt({ bodies: MAX_BODIES, groups, pairsTime: t });
        const pairs = Array.from(a.pairs);
        expect(a.sap.pairs).toBe(a.brute.pairs);
        expect(a.sap.boxTests).toBeLessThanOrEqual(a.brute.boxTests);
        pairsAt({ bodies: 10, groups, pairsTime: 1 });
        expect(Array.from(pairsAt({ bodies: MAX_BODIES, groups, pairsTime: t }).pairs)).toEqual(pairs);
      }
    }
    // The balls stay in the box, and the state is the one after round(t/dt) steps.
    const v = pairsAt({ bodies: MAX_BODIES, groups: 'all', pairsTime: 20 });
    for (let i = 0; i < MAX_BODIES; i++) {
      expect(v.boxes[6 * i]).toBeGreaterThanOrEqual(-1e-9);
      expect(v.boxes[6 * i + 1]).toBeGreaterThanOrEqual(-1e-9);
    }
    expect(stepsAt(20, PAIRS_DT)).toBe(1200);
  });
});

describe('collisions lesson: every keyed answer', () => {
  it('the bullet and the door: 0.988', () => {
    expectWithin(missProbability(0.01, 0.04, 300, 1 / 60), numeric('A bullet, a ball of radius 1 cm'));
    expect(missProbability(0.1, 0.1, 30, 1 / 60)).toBeCloseTo(0.4, 12);
  });

  it('the lowest safe frame rate: 100 fps', () => {
    const q = numeric('A ball of radius 0.1 m flies at 30 m/s');
    const fps = 30 / 0.3;
    expectWithin(fps, q);
    expect(missProbability(0.1, 0.1, 30, 1 / fps)).toBe(0);
    expect(missProbability(0.1, 0.1, 30, 1 / (fps - 1))).toBeGreaterThan(0);
  });

  it('the two spheres touch at τ = 0.55 (and the quadratic’s other root is 0.95)', () => {
    const tau = sweptSphereSphere([0, 0, 0], [4, 0, 0], 0.5, [3, 0.6, 0], [3, 0.6, 0], 0.5);
    expectWithin(tau, numeric('Sphere $a$ of radius 0.5 moves'));
    expect(16 * 0.95 ** 2 - 24 * 0.95 + 8.36).toBeCloseTo(0, 12);
    expect(16 * tau ** 2 - 24 * tau + 8.36).toBeCloseTo(0, 12);
  });

  it('the slides’ rule with e = 0.5 m is sure up to 24 m/s', () => {
    const q = numeric('With the slides\' rule, a band $e = 0.5$ m');
    const v = tunnelSpeed(0.1, 0.1, 1 / 30, 0.5);
    expectWithin(v, q);
    expect(adaptiveMissProbability(0.1, 0.1, v, 1 / 30, 0.5, REFINE)).toBe(0);
    expect(adaptiveMissProbability(0.1, 0.1, v + 0.5, 1 / 30, 0.5, REFINE)).toBeGreaterThan(0);
  });

  it('2 kg at 3 m/s into 1 kg at rest, e = 0.5: 2.25 J lost, velocities 1.5 and 3 m/s, J = 3 N·s', () => {
    const r = responseOf({ m1: 2, m2: 1, restitution: 0.5, v1: 3, v2: 0 });
    expectWithin(r.eBefore - r.eAfter, numeric('A 2 kg ball at 3 m/s'));
    expect(r.j).toBeCloseTo(3, 12);
    expect(r.v1).toBeCloseTo(1.5, 12);
    expect(r.v2).toBeCloseTo(3, 12);
    expect(r.eAfter).toBeCloseTo(6.75, 12);
  });

  it('the wall takes the momentum: the ball comes back at 3 m/s after an impulse of 4.5 N·s', () => {
    expect(keyed('A 0.5 kg ball hits a wall')).toEqual(['Into the wall, and whatever holds the wall in place']);
    const va = new Float64Array(3), vb = new Float64Array(3);
    const j = sphereImpulse(va, vb, [6, 0, 0], [0, 0, 0], 0.5, Infinity, [1, 0, 0], 0.5);
    expect(j).toBeCloseTo(4.5, 12);
    expect(va[0]).toBeCloseTo(-3, 12);
    expect(vb[0]).toBe(0);
    // Its energy did go: ½·0.5·(36 − 9).
    expect(kineticEnergy([6, 0, 0], 0.5, [0, 0, 0], Infinity) - kineticEnergy(va, 0.5, vb, Infinity)).toBeCloseTo(6.75, 12);
  });

  it('30 bodies in three groups that meet only the others: 300 pairs left of 435', () => {
    const g = new Uint32Array(30), m = new Uint32Array(30);
    groupsOf(g, m, 30, 'across');
    expectWithin(allowedPairs(g, m, 30), numeric('Thirty bodies are split into three groups of ten'));
    expect(pairsReadouts({ bodies: 30, groups: 'across', pairsTime: 0 })[1].value).toBe('300');
  });
});

describe('collisions lesson: where the slides\u2019 rule starts to miss', () => {
  // r = h = 0.1 m, 30 fps; REFINE = 4 sub-steps. The readout names the lower of the two limits.
  it('a narrow band is jumped above (e + 2r + h)/Δt; a wide one lets a refined step jump the wall above 4(2r + h)/Δt', () => {
    const dt = 1 / 30;
    expect(ruleLimit(0.1, 0.1, dt, 0.2)).toBe('15.0 m/s = (e + 2r + h)/Δt');
    expect(adaptiveMissProbability(0.1, 0.1, 14.9, dt, 0.2, 4)).toBe(0);
    expect(adaptiveMissProbability(0.1, 0.1, 15.1, dt, 0.2, 4)).toBeGreaterThan(0);
    // e = 1 m: (e + 2r + h)/Δt = 39 m/s, but 4(2r + h)/Δt = 36 m/s comes first.
    expect(ruleLimit(0.1, 0.1, dt, 1)).toBe('36.0 m/s = 4(2r + h)/Δt: a refined step jumps the wall');
    expect(adaptiveMissProbability(0.1, 0.1, 35.9, dt, 1, 4)).toBe(0);
    expect(adaptiveMissProbability(0.1, 0.1, 38.5, dt, 1, 4)).toBeGreaterThan(0);
  });
});
