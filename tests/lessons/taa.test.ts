/**
 * The TAA lesson's model (lessons/taa/model.ts) and the keyed answers and
 * numbers of its text (lessons/taa/lesson.md), each computed here.
 */
import { describe, expect, it } from 'vitest';
import { expectWithin, lessonQuestions } from '../helpers/lesson-md';
import { createTaaPixel, effectiveFrames, historyDecay, inspectPixel, psnr, reproject, resolve, TAA_MODES } from '../../src/core/taa';
import {
  discXAt,
  frameAt,
  H,
  inspect,
  jitterAt,
  COLOURS,
  qualityAt,
  referenceFrame,
  renderFrame,
  REPLAY,
  replayStart,
  runReplay,
  startWeight,
  W,
  type ResolveParams,
} from '../../lessons/taa/model';

const lq = lessonQuestions('taa');
const base: ResolveParams = { motion: 'object', speed: 2, jitter: true, mode: 'none', alpha: 0.1, t: 2.5 };

describe('the model', () => {
  it('frames, the replay window and the jitter are functions of t', () => {
    expect(frameAt(2.5)).toBe(75);
    expect(frameAt(-1)).toBe(0);
    expect(frameAt(1e9)).toBe(240);
    // From the start of the block before n's: 33 to 64 frames, all of them before frame 64.
    expect([0, 3, 63, 64, 75, 95, 96, 240].map(replayStart)).toEqual([0, 0, 0, 32, 32, 32, 64, 192]);
    for (let n = 0; n <= 240; n++) {
      expect(n - replayStart(n) + 1).toBeLessThanOrEqual(2 * REPLAY);
      if (n >= REPLAY) expect(n - replayStart(n) + 1).toBeGreaterThanOrEqual(REPLAY + 1);
    }
    const a = runReplay(base);
    const copy = Float64Array.from(a.resolved);
    runReplay({ ...base, t: 1 });
    expect(Array.from(runReplay(base).resolved)).toEqual(Array.from(copy));
  });

  it('playing forward extends the run frame by frame and gives the same numbers as a fresh replay', () => {
    for (const mode of ['none', 'ycocg-clip'] as const) {
      const p = { ...base, mode };
      const fresh = runReplay(p);
      const resolved = Float64Array.from(fresh.resolved);
      const previous = Float64Array.from(fresh.previous);
      const mask = Uint8Array.from(fresh.mask);
      runReplay({ ...p, motion: 'static' });
      // Frames 64 … 75 one at a time (t at each frame's middle), as the clock plays them.
      for (let n = 64; n <= 75; n++) runReplay({ ...p, t: (n + 0.5) / 30 });
      const played = runReplay(p);
      expect([played.first, played.last]).toEqual([32, 75]);
      expect(Array.from(played.resolved)).toEqual(Array.from(resolved));
      expect(Array.from(played.previous)).toEqual(Array.from(previous));
      expect(Array.from(played.mask)).toEqual(Array.from(mask));
    }
  });

  it('the velocity buffer: the disc moves by the difference of its positions, the wall stands still', () => {
    const cur = new Float32Array(4 * W * H);
    const vel = new Float32Array(2 * W * H);
    renderFrame(cur, vel, base, 75);
    const dx = discXAt(base, 75);
    const inside = Math.floor(dx);
    expect(vel[2 * (36 * W + inside)]).toBeCloseTo(dx - discXAt(base, 74), 6);
    expect(vel[2 * (2 * W + 2)]).toBeCloseTo(0, 12);
    renderFrame(cur, vel, { ...base, motion: 'pan' }, 10);
    expect(vel[2 * (36 * W + inside)]).toBeCloseTo(-2, 12);
  });

  it('under a 2 px pan the two right columns have no history (the e2e spec counts 128)', () => {
    const r = runReplay({ ...base, motion: 'pan' });
    expect(r.mask.reduce((n, m) => n + (m === 2 ? 1 : 0), 0)).toBe(2 * H);
  });

  it('no rejection never moves a history; the default pixel was uncovered this frame and a clip moves it', () => {
    expect(runReplay(base).mask.some((m) => m === 1)).toBe(false);
    const none = inspect(base, 15, 36);
    expect(none.rejected).toBe(false);
    expect(none.current[1] - none.reprojected[1]).toBeGreaterThan(0.2);
    for (const mode of ['rgb-clamp', 'ycocg-clamp', 'ycocg-clip', 'variance-clip'] as const) expect(inspect({ ...base, mode }, 15, 36).rejected).toBe(true);
  });

  it('the replay’s first frame keeps at most (1 − α)^32 = 0.0343 at α = 0.1 (33 frames or more from frame 32 on)', () => {
    expect(startWeight(0.1, REPLAY + 1)).toBeCloseTo(0.9 ** 32, 12);
    expect(startWeight(0.1, REPLAY + 1)).toBeCloseTo(0.0343, 4);
  });
});

describe('the rejection mask', () => {
  it('a still scene that has converged shows almost no moved history under any check (rounding-size clamps are not shown)', () => {
    for (const mode of ['rgb-clamp', 'ycocg-clamp', 'ycocg-clip'] as const) {
      const r = runReplay({ ...base, motion: 'static', mode });
      let moved = 0;
      for (const m of r.mask) if (m === 1) moved++;
      expect(moved, mode).toBeLessThan(0.01 * W * H);
    }
  });
  it('the swinging disc under a clip moves the history of its trail', () => {
    const r = runReplay({ ...base, mode: 'ycocg-clip' });
    let moved = 0;
    for (const m of r.mask) if (m === 1) moved++;
    // 43 pixels at the defaults: the disc's trail, not the whole converged wall.
    expect(moved).toBeGreaterThan(20);
  });
});

describe('numbers in the text', () => {
  it('effective frames: 19 at α = 0.1, 49 at α = 0.04', () => {
    expect(effectiveFrames(0.1)).toBeCloseTo(19, 12);
    expect(effectiveFrames(0.04)).toBeCloseTo(49, 12);
  });

  it('half-lives: 6.6 frames at α = 0.1, 17.0 at α = 0.04', () => {
    expect(Math.log(0.5) / Math.log(0.9)).toBeCloseTo(6.58, 2);
    expect(Math.log(0.5) / Math.log(0.96)).toBeCloseTo(16.98, 2);
  });

  it('the PSNR table at frame 75, α = 0.1, 2 px per frame', () => {
    const table: Record<string, number[]> = {
      static: [29.16, 29.09, 29.09, 29.09, 28.08],
      pan: [25.49, 25.49, 25.49, 25.49, 25.59],
      object: [25.21, 26.44, 26.01, 26.2, 26.48],
    };
    for (const [motion, row] of Object.entries(table)) {
      TAA_MODES.forEach((mode, i) => {
        const q = qualityAt({ ...base, motion: motion as ResolveParams['motion'], mode });
        expect(q.resolved, `${motion} ${mode}`).toBeCloseTo(row[i], 2);
        expect(q.raw).toBeGreaterThan(15.5);
        expect(q.raw).toBeLessThan(16);
      });
    }
  });

  it('a fractional pan (1.5 px per frame) blurs the history: several dB below the whole-pixel pan', () => {
    const whole = qualityAt({ ...base, motion: 'pan', mode: 'ycocg-clip' }).resolved;
    const half = qualityAt({ ...base, motion: 'pan', mode: 'ycocg-clip', speed: 1.5 });
    expect(whole).toBeCloseTo(25.49, 2);
    expect(half.resolved).toBeCloseTo(17.83, 2);
  });

  it('the readout at the default frame 75: replayed from 32, the first frame weighs 0.9^43 = 0.0108', () => {
    const r = runReplay(base);
    expect([r.first, r.last]).toEqual([32, 75]);
    expect(startWeight(0.1, r.last - r.first + 1).toFixed(4)).toBe('0.0108');
    expect(lq.md).toContain('0.0108');
  });

  it('the one-sample frame scores 15.5 to 15.9 dB under every motion', () => {
    for (const motion of ['static', 'pan', 'object'] as const) {
      const raw = qualityAt({ ...base, motion }).raw;
      expect(raw, motion).toBeGreaterThan(15.5);
      expect(raw, motion).toBeLessThan(15.95);
    }
  });

  it('under the pan, frame 75 is striped wall only (block and disc have left the view); its left third scores as well as the still scene', () => {
    const r = runReplay({ ...base, motion: 'pan', mode: 'ycocg-clip' });
    const isColour = (k: number, c: readonly number[]) => Math.abs(r.current[k] - c[0]) < 1e-6 && Math.abs(r.current[k + 1] - c[1]) < 1e-6 && Math.abs(r.current[k + 2] - c[2]) < 1e-6;
    for (let k = 0; k < 4 * W * H; k += 4) expect(isColour(k, COLOURS.block) || isColour(k, COLOURS.disc)).toBe(false);
    // PSNR of the left 32 columns, still against panned.
    const third = (p: ResolveParams) => {
      const a = runReplay(p).resolved;
      const ref = referenceFrame(p);
      const w = W / 3;
      const x = new Float64Array(4 * w * H);
      const y = new Float64Array(4 * w * H);
      for (let row = 0; row < H; row++) {
        x.set(a.subarray(4 * row * W, 4 * (row * W + w)), 4 * row * w);
        y.set(ref.subarray(4 * row * W, 4 * (row * W + w)), 4 * row * w);
      }
      return psnr(x, y, w, H);
    };
    const pan = third({ ...base, motion: 'pan', mode: 'ycocg-clip' });
    const still = third({ ...base, motion: 'static', mode: 'ycocg-clip' });
    expect(Math.abs(pan - still)).toBeLessThan(0.1);
  });

  it('16 jitter positions: still 29.16 → 30.77 dB (α = 0.1) and 28.69 → 31.90 dB (α = 0.04); the pan 25.49 → 24.94 dB', () => {
    const still = { ...base, motion: 'static' as const, mode: 'none' as const };
    expect(qualityAt(still).resolved).toBeCloseTo(29.16, 2);
    expect(qualityAt({ ...still, jitter16: true }).resolved).toBeCloseTo(30.77, 2);
    expect(qualityAt({ ...still, alpha: 0.04 }).resolved).toBeCloseTo(28.69, 2);
    expect(qualityAt({ ...still, alpha: 0.04, jitter16: true }).resolved).toBeCloseTo(31.9, 2);
    expect(qualityAt({ ...still, motion: 'pan', jitter16: true }).resolved).toBeCloseTo(24.94, 2);
    // The jitter cycles through Halton points 1 … 16: frame 8 is point 9, not point 1 again.
    const a = new Float64Array(2);
    const b = new Float64Array(2);
    jitterAt(a, { ...still, jitter16: true }, 8);
    jitterAt(b, { ...still, jitter16: true }, 0);
    expect(Array.from(a)).not.toEqual(Array.from(b));
    jitterAt(a, still, 8);
    jitterAt(b, still, 0);
    expect(Array.from(a)).toEqual(Array.from(b));
  });

  it('without jitter a still scene gains nothing: resolved = raw = 20.07 dB', () => {
    const q = qualityAt({ ...base, motion: 'static', jitter: false, mode: 'ycocg-clip' });
    expect(q.resolved).toBeCloseTo(20.07, 2);
    expect(q.resolved - q.raw).toBeCloseTo(0, 9);
    // Every mode but the variance clip; the variance clip's narrower box blurs towards the mean and gains a little.
    for (const mode of ['none', 'rgb-clamp', 'ycocg-clamp'] as const) expect(qualityAt({ ...base, motion: 'static', jitter: false, mode }).resolved).toBeCloseTo(20.07, 2);
    expect(qualityAt({ ...base, motion: 'static', jitter: false, mode: 'variance-clip' }).resolved).toBeGreaterThan(20.07 + 0.1);
  });
});

describe('the questions', () => {
  it('Q6: TAA follows the velocity back, motion blur averages along it (the keyed option)', () => {
    expect(lq.keyed('A game has both TAA')).toEqual(['TAA follows it backwards to fetch the history; motion blur averages colours along it']);
    // reproject reads the history at x + ½ − v: backwards along the velocity.
    const out = reproject(new Float64Array(8), Float64Array.from([0, 0, 0, 1, 1, 1, 1, 1]), Float64Array.from([0, 0, 1, 0]), 2, 1, new Float64Array(8));
    expect(out[4]).toBe(0);
  });

  it('Q1: velocity (3, −2) at pixel (10, 20) fetches the history at y = 22.5, texel (7, 22) exactly', () => {
    const w = 16;
    const h = 32;
    const history = new Float64Array(4 * w * h).map((_, i) => i);
    const current = new Float64Array(4 * w * h);
    const velocity = new Float64Array(2 * w * h);
    velocity[2 * (20 * w + 10)] = 3;
    velocity[2 * (20 * w + 10) + 1] = -2;
    const d = inspectPixel(createTaaPixel(), current, history, velocity, w, h, 10, 20, 0.1, 'none');
    expect(d.previous[1]).toBe(22.5);
    expectWithin(d.previous[1], lq.numeric('At pixel $(10, 20)$'));
    expect(d.previous[0]).toBe(7.5);
    expect(Array.from(d.reprojected)).toEqual(Array.from(history.slice(4 * (22 * w + 7), 4 * (22 * w + 7) + 4)));
  });

  it('Q2: a flat neighbourhood clips any history to its colour, and the pixel takes it', () => {
    const w = 3;
    const h = 3;
    const c = [0.2, 0.6, 0.4, 1];
    const current = new Float64Array(4 * w * h).map((_, i) => c[i % 4]);
    const history = new Float64Array(4 * w * h).map((_, i) => [0.9, 0.1, 0.3, 1][i % 4]);
    const out = resolve(new Float64Array(4 * w * h), current, history, new Float64Array(2 * w * h), w, h, 0.1, 'ycocg-clip');
    for (let k = 0; k < 3; k++) expect(out[4 * 4 + k]).toBeCloseTo(c[k], 12);
    expect(lq.keyed('A pixel\'s nine current neighbours')).toEqual(['Exactly $\\mathbf c$']);
    // The wrong option: the history unchanged would give 0.1·c + 0.9·h instead.
    expect(Math.abs(out[4 * 4] - (0.1 * 0.2 + 0.9 * 0.9))).toBeGreaterThan(0.5);
  });

  it('Q3: α = 0.2 is worth 9 frames', () => {
    expectWithin(effectiveFrames(0.2), lq.numeric('A renderer uses $\\alpha = 0.2$'));
  });

  it('Q4: with α = 0.1 the stale weight first drops below 1 % after 44 frames', () => {
    expect(historyDecay(0.1, 43)).toBeGreaterThan(0.01);
    expect(historyDecay(0.1, 44)).toBeLessThan(0.01);
    expectWithin(Math.ceil(Math.log(0.01) / Math.log(0.9)), lq.numeric('With $\\alpha = 0.1$ and no rejection'));
  });

  it('Q5: a half-pixel pan averages two history texels with weights ½ and ½ (a blur repeated every frame)', () => {
    const w = 4;
    const h = 1;
    const history = Float64Array.from([0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1]);
    const velocity = new Float64Array(2 * w * h).map((_, i) => (i % 2 === 0 ? 0.5 : 0));
    const out = reproject(new Float64Array(4 * w * h), history, velocity, w, h, new Float64Array(4 * w * h));
    // Pixel 2 reads half of texel 1 (white) and half of texel 2 (black).
    expect(out[8]).toBeCloseTo(0.5, 12);
    expect(lq.keyed('The camera pans at exactly half a pixel')).toEqual(['softer, because the history is re-filtered every frame']);
  });
});
