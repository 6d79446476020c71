/**
 * Issue 11's CPU benchmarks, printed as tables (they assert nothing):
 *
 *   1. TAA quality: the PSNR of each resolve mode's frame against the
 *      64-sample reference of the same frame, for the three motions, with the
 *      raw one-sample frame for scale (lessons/taa/quality.ts, the table the
 *      lesson shows), at the lesson's defaults and at a later time;
 *   2. motion blur: the RMS error against the exact exposure for N samples,
 *      regular / stratified / random, times drawn per pixel and shared by the
 *      frame (lessons/motion-blur/model.ts errorCurves, the lesson's plot),
 *      and the core estimator on one pixel of a moving edge up to N = 256;
 *   3. the cost of the CPU resolve (src/core/taa.ts) of one 96 × 64 frame per
 *      mode against a plain copy of the frame, in ns per pixel.
 *
 *   npx vitest run -c bench/vitest.config.ts bench/taa.bench.ts
 */
import { test } from 'vitest';
import { edgeCoverage, edgeExposure, logLogSlope, rmsErrorAgainstSamples, trapezoidShutter, type TimeStrategy } from '../src/core/sampling';
import { resolve, TAA_MODES } from '../src/core/taa';
import { errorCurves, STRIPS, type PixelModel, type TimeSharing } from '../lessons/motion-blur/model';
import { frameAt, H, replayStart, runReplay, W } from '../lessons/taa/model';
import { psnrTable, QUALITY_MOTIONS } from '../lessons/taa/quality';
import { consume, timeFrames, type BenchResult } from './harness';

/** The TAA lesson's defaults (lessons/taa/lesson.ts). */
const TAA_DEFAULTS = { alpha: 0.1, speed: 2, jitter: true, t: 2.5 };
/** A second time, well after the replay of 32 frames has filled, at another phase of the swing. */
const LATER_T = 6;
/** The motion-blur lesson's defaults for the sampling figure (lessons/motion-blur/lesson.ts). */
const BLUR_DEFAULTS = { travel: 12, pixel: 'box' as PixelModel, seed: 1 };

const dB = (v: number) => (Number.isFinite(v) ? v.toFixed(2) : v > 0 ? '∞' : String(v));
const table = (header: string[], rows: string[][]) =>
  [`| ${header.join(' | ')} |`, `|${header.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');

test('TAA: PSNR against the 64-sample reference, mode × motion (prints only)', () => {
  for (const t of [TAA_DEFAULTS.t, LATER_T]) {
    const p = { ...TAA_DEFAULTS, t };
    const t0 = performance.now();
    const { rows } = psnrTable(p);
    const ms = performance.now() - t0;
    console.log(
      `\n### TAA PSNR (dB) against the 64-sample reference, 96 × 64, α ${p.alpha}, speed ${p.speed} px/frame, jitter on (Halton 2, 3; 8 positions), t = ${t} s (frames ${replayStart(frameAt(t))} … ${frameAt(t)} replayed; psnrTable took ${ms.toFixed(0)} ms)\n` +
        table(
          ['history check', ...QUALITY_MOTIONS],
          rows.map((r) => [r.key === 'raw' ? `${r.label} (raw)` : `\`${r.key}\`: ${r.label}`, ...QUALITY_MOTIONS.map((m) => dB(r.db[m]))]),
        ),
    );
  }
});

test('motion blur: RMS error against the exact exposure by samples N, three strategies (prints only)', () => {
  for (const pixel of ['box', 'point'] as PixelModel[]) {
    for (const sharing of ['pixel', 'frame'] as TimeSharing[]) {
      const c = errorCurves(BLUR_DEFAULTS.travel, pixel, sharing, BLUR_DEFAULTS.seed);
      const header = ['strategy', ...c.ns.map((n) => `N = ${n}`), 'log-log slope'];
      const rows = STRIPS.map((s, i) => [s, ...Array.from(c.rms[i], (v) => v.toExponential(2)), Number.isFinite(c.slopes[i]) ? c.slopes[i].toFixed(2) : 'exact']);
      const note = pixel === BLUR_DEFAULTS.pixel && sharing === 'pixel' ? ' (the lesson’s default plot)' : '';
      console.log(
        `\n### Motion blur: RMS error of the 48 × 8 strip per strategy against the exact exposure, bar moving ${BLUR_DEFAULTS.travel} px, ${pixel} pixels, times ${sharing === 'pixel' ? 'drawn per pixel' : 'shared by the frame'}, 8 seeds${note}\n` +
          table(header, rows),
      );
    }
  }

  // Past the lesson's 64: the core estimator alone, one box pixel that the edge crosses
  // half-way through the exposure, many trials (regular is deterministic: one trial is exact).
  const ns = [1, 4, 16, 64, 256];
  const profile = trapezoidShutter(0, 0);
  const x = 10;
  const e0 = 4;
  const travel = BLUR_DEFAULTS.travel;
  const f = (u: number) => edgeCoverage(x, e0, travel, u, 'box');
  const exact = edgeExposure(x, e0, travel, 'box');
  const scratch = new Float64Array(256);
  const rows: string[][] = [];
  for (const s of ['regular', 'stratified', 'random'] as TimeStrategy[]) {
    const rms = rmsErrorAgainstSamples(new Float64Array(ns.length), ns, f, exact, profile, s, 'importance', 2000, BLUR_DEFAULTS.seed, scratch);
    const slope = Array.prototype.every.call(rms, (v: number) => v > 0) ? logLogSlope(ns, rms).toFixed(2) : 'exact';
    rows.push([s, ...Array.from(rms, (v) => v.toExponential(2)), slope]);
  }
  console.log(
    `\n### Motion blur, core estimator to N = 256: one box pixel [${x}, ${x + 1}] crossed by an edge moving ${e0} → ${e0 + travel} px, box shutter, RMS over 2000 seeds\n` +
      table(['strategy', ...ns.map((n) => `N = ${n}`), 'log-log slope'], rows),
  );
});

test('TAA: CPU resolve of one 96 × 64 frame per mode against a plain copy (prints only)', () => {
  // Real inputs: the last frame of the lesson's default replay (the disc swinging) and its history.
  const r = runReplay({ ...TAA_DEFAULTS, motion: 'object', mode: 'ycocg-clip' });
  const current = Float32Array.from(r.current);
  const velocity = Float32Array.from(r.velocity);
  const history = Float64Array.from(r.previous);
  const out = new Float64Array(4 * W * H);
  const n = 4 * W * H;
  const copy = () => {
    // The floor: read the frame, write the same Float64 output the resolve writes.
    for (let k = 0; k < n; k++) out[k] = current[k];
    consume(out[n >> 1]);
  };
  const results: BenchResult[] = [];
  const time = (name: string, frame: () => void) => timeFrames(name, frame, 150, 1 << 14);
  for (let pass = 0; pass < 3; pass++) {
    const round: BenchResult[] = [time('plain copy (Float32 → Float64 loop)', copy)];
    for (const mode of TAA_MODES)
      round.push(
        time(`resolve \`${mode}\``, () => {
          resolve(out, current, history, velocity, W, H, TAA_DEFAULTS.alpha, mode);
          consume(out[n >> 1]);
        }),
      );
    round.forEach((b, k) => {
      if (!results[k] || b.nsPerOp < results[k].nsPerOp) results[k] = b;
    });
  }
  const pixels = W * H;
  const copyNs = results[0].nsPerOp;
  console.log(
    `\n### CPU resolve of one ${W} × ${H} frame (src/core/taa.ts resolve, its input checks included) against a plain copy of the frame, best of 3 passes of 7 rounds\n` +
      table(
        ['implementation', 'ms per frame', 'ns per pixel', 'ratio to copy'],
        results.map((b) => [b.name, (b.nsPerOp / 1e6).toFixed(3), (b.nsPerOp / pixels).toFixed(1), (b.nsPerOp / copyNs).toFixed(1)]),
      ),
  );
});
