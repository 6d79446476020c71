/**
 * Motion blur: the wiring of the three figures (the wagon
 * wheel, sampling the shutter on the GPU, shutter profiles and energy). The
 * math is in src/core/sampling.ts; the bar, the strips and the estimators in
 * ./model.ts; the schema in ./params.ts.
 */
import { boxShutterResponse, cdfPoints, exposureTime, SHUTTER_PRESETS, wagonWheelApparentSpeed, wagonWheelStep } from '../../src/core/sampling';
import { stepsAt } from '../../src/core/simulation';
import { css, palette } from '../../src/render/theme';
import { formatNumber } from '../../src/ui/format';
import { defineLesson, type PlotSeries } from '../../src/ui/lesson';
import {
  errorCurves,
  exposureText,
  measuredSpokeStep,
  POST_W,
  postProcess,
  postReference,
  profileOf,
  ROW_W,
  rowCentroid,
  rowEstimate,
  rowExact,
  rowPeak,
  rowSum,
  SAMPLE_COUNTS,
  STRIPS,
  wheelAngle,
  type ErrorCurves,
  type PixelModel,
  type TimeSharing,
  type Weighting,
} from './model';
import { params, type Params } from './params';
import { createPostScene } from './scene-post';
import { createSamplingScene } from './scene-sampling';
import { createShutterScene } from './scene-shutter';
import { createWheelScene } from './scene-wheel';

const STRATEGY_COLOR = [css(palette.vermillion), css(palette.green), css(palette.blue)];
const errorSeries: PlotSeries[] = [
  ...STRIPS.map((s, i) => ({ label: s, color: STRATEGY_COLOR[i] })),
  { label: 'N^−½ through random at N = 1', color: css(palette.muted), dash: true },
];
const energySeries: PlotSeries[] = [
  { label: 'sum over the row (exact)', color: css(palette.blue) },
  { label: 'brightest pixel (exact)', color: css(palette.vermillion) },
];

// The curves cost a few tens of ms: the plot and the readouts share one computation.
let cachedKey = '';
let cached: ErrorCurves | null = null;
function curvesOf(p: Params): ErrorCurves {
  const key = `${p.travel}|${p.pixel}|${p.sharing}|${p.seed}`;
  if (key !== cachedKey || !cached) {
    cached = errorCurves(p.travel, p.pixel as PixelModel, p.sharing as TimeSharing, p.seed);
    cachedKey = key;
  }
  return cached;
}

/** Errors below this are drawn at it (an exact estimate has log error −∞). */
const ERROR_FLOOR = 1e-6;
const log2N = SAMPLE_COUNTS.map((n) => Math.log2(n));
const slopeText = (s: number) => (Number.isFinite(s) ? formatNumber(s, 2) : 'exact (no error)');

function shutterRows(p: Params) {
  const profile = profileOf(p.profile, p.shape);
  const exact = rowExact(new Float64Array(ROW_W), profile, p.travel);
  const estimate = new Float64Array(ROW_W);
  const ok = rowEstimate(estimate, new Float64Array(64), Number(p.samples), 'stratified', p.weighting as Weighting, profile, p.travel, p.seed);
  return { profile, exact, estimate, ok };
}

const TRAVELS = Float64Array.from({ length: 33 }, (_, i) => i);

/** The wheel as the film shows it: the rule and the step measured between two drawn frames. */
function wheelNumbers(p: Params) {
  const k = p.spokes;
  const rule = wagonWheelStep(k, p.turns, p.fps);
  const n = stepsAt(p.wheelTime, 1 / p.fps);
  const measured = measuredSpokeStep(k, wheelAngle(p.turns, p.fps, n), wheelAngle(p.turns, p.fps, n + 1));
  return { rule, measured, n, apparent: wagonWheelApparentSpeed(k, p.turns, p.fps) };
}

function looks(rule: number): string {
  if (Math.abs(rule) < 1e-9) return 'standing still';
  if (rule === -0.5) return 'ambiguous (half a spoke a frame)';
  return rule < 0 ? 'turning backwards' : 'turning forwards';
}

/**
 * Show in the figure (shutter-inverse-cdf): the case's trapezoid as its preset, or else as the complex profile
 * through (0, 0), (open, 1), (1 − close, 1), (1, 0) (normalised like the trapezoid); its points move in steps of
 * 0.01. The figure's ticks are its own times from its own ξ, not the case's ξ.
 */
function showTrapezoid(input: readonly unknown[]): Partial<Params> | string {
  const [open, close] = input as number[];
  const preset = (Object.keys(SHUTTER_PRESETS) as (keyof typeof SHUTTER_PRESETS)[]).find((k) => SHUTTER_PRESETS[k].open === open && SHUTTER_PRESETS[k].close === close);
  if (preset) return { profile: preset, weighting: 'importance' };
  const onGrid = (x: number) => Math.abs(100 * x - Math.round(100 * x)) < 1e-9;
  if (!onGrid(open) || !onGrid(close)) return 'The complex profile’s points move in steps of 0.01, and this case’s open or close is between them.';
  const o = Math.round(100 * open) / 100;
  const c = Math.round(100 * close) / 100;
  const shape: number[][] = [o > 0 ? [0, 0] : [0, 1]];
  if (o > 0) shape.push([o, 1]);
  if (1 - c > o) shape.push([Math.round(100 * (1 - c)) / 100, 1]);
  shape.push(c > 0 ? [1, 0] : [1, 1]);
  return { profile: 'complex', shape, weighting: 'importance' };
}

/**
 * The figure's profile as a trapezoid (open, close), or null: a preset, or the complex profile through
 * (0, 0 or h), (open, h), (1 − close, h), (1, 0 or h) with one height h (the points move in steps of 0.01).
 */
function trapezoidOf(profile: string, shape: readonly (readonly number[])[]): { open: number; close: number } | null {
  if (profile !== 'complex') return SHUTTER_PRESETS[profile as keyof typeof SHUTTER_PRESETS] ?? null;
  const m = shape.length;
  if (m < 2 || shape[0][0] !== 0 || shape[m - 1][0] !== 1) return null;
  const h = Math.max(...shape.map((q) => q[1]));
  if (!(h > 0)) return null;
  const first = shape[0][1] === 0 ? 1 : shape[0][1] === h ? 0 : -1;
  const last = shape[m - 1][1] === 0 ? m - 2 : shape[m - 1][1] === h ? m - 1 : -1;
  if (first < 0 || last < first) return null;
  for (let i = first; i <= last; i++) if (shape[i][1] !== h) return null;
  const cent = (x: number) => Math.round(100 * x) / 100;
  return { open: cent(shape[first][0]), close: cent(1 - shape[last][0]) };
}

const xiScratch = new Float64Array(64);
/**
 * Draw with my code: shutterSample(open, close, ξ) at the figure's ξ (its stratified points, one per tick, as
 * rowEstimate draws them) when the ticks are times with density W of a trapezoid; none otherwise.
 */
function shutterCalls(p: Readonly<Params>): unknown[][] {
  const trapezoid = trapezoidOf(p.profile, p.shape);
  if (!trapezoid || p.weighting === 'uniform') return [];
  const n = Number(p.samples);
  cdfPoints(xiScratch, n, 'stratified', p.seed);
  return Array.from(xiScratch.subarray(0, n), (xi) => [trapezoid.open, trapezoid.close, xi]);
}

export default defineLesson({
  id: 'motion-blur',
  params,
  figures: {
    wheel: {
      title: 'The wagon wheel: a spoked wheel filmed at a frame rate',
      description:
        'A wheel with identical spokes, one of them coloured, turns at the speed set and is shown only at the frame times n/F. Depending on the speed, the spokes seem to stand still, creep forwards or turn backwards, while the coloured spoke shows the true turning (below half a turn per frame; above that it aliases too). Small dots mark where the coloured spoke was in the four frames before, and faint thin spokes show the next frame. With a shutter angle above 0 each frame is the average over a box exposure centred on the frame time, so the spokes are smeared; the readouts give the exposure and the fraction of the spoke pattern\'s contrast it keeps, besides the apparent step per frame predicted by the rule and the one measured between two drawn frames.',
      controls: ['wheelTime', 'turns', 'spokes', 'fps', 'shutter'],
      scene: createWheelScene,
      clock: { param: 'wheelTime', duration: 4 },
      inactive: (p) => (p.turns === 0 ? { shutter: 'the wheel stands still: there is nothing to blur' } : {}),
      readouts: (p) => {
        const w = wheelNumbers(p);
        const exposure = exposureTime(p.shutter, p.fps);
        return [
          { label: 'time t, frame shown n = round(tF)', value: `${formatNumber(p.wheelTime, 3)} s, frame ${w.n}` },
          { label: 'rule δ = frac(kf/F + ½) − ½', value: `${formatNumber(w.rule, 3)} spoke periods/frame` },
          { label: 'measured between frames n and n + 1', value: `${formatNumber(w.measured, 3)} spoke periods/frame` },
          { label: 'true speed', value: `${formatNumber(p.turns, 2)} turns/s` },
          { label: 'apparent speed δ·F/k', value: `${formatNumber(w.apparent, 3)} turns/s` },
          { label: 'the spokes look', value: looks(w.rule), emphasis: w.rule < 0 },
          { label: 'exposure of a 180° shutter', value: `1/${formatNumber(1 / exposureTime(180, p.fps), 0)} s` },
          { label: 'this shutter exposes', value: exposureText(exposure) },
          { label: 'spoke contrast kept, |sinc(k·f·T)|', value: formatNumber(Math.abs(boxShutterResponse(p.spokes * p.turns, exposure)), 3) },
        ];
      },
    },
    sampling: {
      title: 'A moving bar sampled in time: regular, stratified and random',
      description:
        'A bright bar six pixels wide moves to the right while the shutter is open. The top strip is its exact exposure: a ramp up, a plateau and a ramp down. Below, three strips of 48 by 8 pixels, each pixel the mean of its coverage at N exposure times, accumulated on the GPU in a 32-bit float buffer: regular times (the same in every pixel, so the bar appears as N sharp copies), stratified times (one in each of N equal slices of the exposure) and random times. With times drawn for each pixel the error is noise; with times shared by the whole frame each strip is N shifted copies of the bar. The plot shows the error against N on logarithmic axes for the three strategies.',
      controls: ['samples', 'sharing', 'travel', 'pixel', 'seed'],
      scene: createSamplingScene,
      plots: [
        {
          id: 'error-vs-samples',
          title: 'Error against the number of samples (RMS over the strip, 8 seeds)',
          x: { label: 'log₂ N' },
          y: { label: 'log₁₀ RMS error' },
          series: errorSeries,
          data: (p) => {
            const c = curvesOf(p);
            const lg = (v: number) => Math.round(Math.log10(Math.max(ERROR_FLOOR, v)) * 1e4) / 1e4;
            const r0 = c.rms[2][0];
            return {
              x: log2N,
              y: [...c.rms.map((r) => Array.from(r, lg)), SAMPLE_COUNTS.map((n) => lg(r0 / Math.sqrt(n)))],
            };
          },
          cursor: (p) => Math.log2(Number(p.samples)),
          summary: (p) => {
            const c = curvesOf(p);
            return `Slopes in log-log: regular ${slopeText(c.slopes[0])}, stratified ${slopeText(c.slopes[1])}, random ${slopeText(c.slopes[2])} (independent random samples: −0.5).`;
          },
        },
      ],
      readouts: (p) => {
        const c = curvesOf(p);
        const at = (i: number, n: number) => c.rms[i][SAMPLE_COUNTS.indexOf(n as (typeof SAMPLE_COUNTS)[number])];
        const ratio = at(2, 4) > 0 ? at(2, 4) / at(2, 16) : Number.NaN;
        return [
          { label: 'slope, regular', value: slopeText(c.slopes[0]) },
          { label: 'slope, stratified', value: slopeText(c.slopes[1]) },
          { label: 'slope, random', value: slopeText(c.slopes[2]) },
          { label: 'random: error at N = 4 ÷ error at N = 16', value: Number.isFinite(ratio) ? formatNumber(ratio, 2) : '—' },
        ];
      },
    },
    shutter: {
      title: 'Shutter profiles, two estimators and the energy of a moving bar',
      description:
        'Above, the shutter profile W(u) over the open shutter, u from 0 to 1, with the N exposure times as ticks; with the complex profile its points can be dragged, or moved with keys 1 to 6 and the arrow keys. With density-W times the ticks crowd where the shutter is more open; with uniform times they are evenly spread and their heights are their weights. Below, a bar four pixels wide moving across a row of 40 pixels: the exact exposure as a line and the N-sample estimate as columns. The plot shows that the sum over the row stays 4 at every speed while the brightest pixel gets dimmer.',
      controls: ['weighting', 'profile', 'shape', 'samples', 'travel', 'seed'],
      scene: createShutterScene,
      plots: [
        {
          id: 'energy',
          title: 'Energy against speed: the sum stays, the peak falls',
          x: { label: 'distance moved while open', unit: 'px' },
          y: { label: 'exposure' },
          series: energySeries,
          data: (p) => {
            const profile = profileOf(p.profile, p.shape);
            const row = new Float64Array(ROW_W);
            const sums: number[] = [];
            const peaks: number[] = [];
            for (const t of TRAVELS) {
              rowExact(row, profile, t);
              sums.push(Math.round(rowSum(row) * 1e4) / 1e4);
              peaks.push(Math.round(rowPeak(row) * 1e4) / 1e4);
            }
            return { x: TRAVELS, y: [sums, peaks] };
          },
          cursor: (p) => p.travel,
          summary: (p) => {
            const { exact } = shutterRows(p);
            return `The row sums to ${formatNumber(rowSum(exact), 3)} at every speed; the brightest pixel is ${formatNumber(rowPeak(exact), 3)} at ${p.travel} px.`;
          },
        },
      ],
      readouts: (p) => {
        const { exact, estimate, ok } = shutterRows(p);
        let sq = 0;
        for (let x = 0; x < ROW_W; x++) sq += (estimate[x] - exact[x]) ** 2;
        return [
          { label: 'Σ exact over the row', value: formatNumber(rowSum(exact), 3) },
          { label: 'Σ estimate over the row', value: ok ? formatNumber(rowSum(estimate), 3) : '—' },
          { label: 'centroid, exact (px)', value: formatNumber(rowCentroid(exact), 3) },
          { label: 'centroid, estimate (px)', value: ok ? formatNumber(rowCentroid(estimate), 3) : '—', emphasis: p.weighting === 'both' },
          { label: 'RMS error of the estimate', value: ok ? formatNumber(Math.sqrt(sq / ROW_W), 4) : 'every sample fell where the shutter is closed' },
        ];
      },
    },
    post: {
      title: 'Motion blur as a post-process, against the accumulated reference',
      description:
        'One row of pixels: a bright bar moving to the right in front of a static bar of half brightness. A line shows the exact exposure, which accumulating many instants of the shutter converges to: a long dim streak, which, past 14 pixels of travel, also passes over the static bar. Columns show the post-process: one sharp frame at mid-exposure, each pixel averaged along its own velocity from the velocity buffer shown at the bottom. Between them, a strip of cells shows the same row blurred on the GPU by the fragment shader velocity-blur.frag.glsl, one cell per pixel, from the background colour (0) to the ink colour (1); it matches the columns. The blur stays inside the bar as it is at mid-exposure, so the streak is too short and energy is lost, and the static bar stays sharp where the streak should pass over it. Readouts give the energy of both and the error.',
      controls: ['travel'],
      scene: createPostScene,
      readouts: (p) => {
        const ref = postReference(new Float64Array(POST_W), p.travel);
        const post = postProcess(new Float64Array(POST_W), new Float64Array(POST_W), new Float64Array(POST_W), p.travel);
        let sq = 0;
        for (let x = 0; x < POST_W; x++) sq += (post[x] - ref[x]) ** 2;
        return [
          { label: 'Σ reference', value: formatNumber(rowSum(ref), 3) },
          { label: 'Σ post-process', value: formatNumber(rowSum(post), 3) },
          { label: 'energy kept by the post-process', value: `${formatNumber((100 * rowSum(post)) / rowSum(ref), 1)} %`, emphasis: rowSum(post) < 0.99 * rowSum(ref) },
          { label: 'RMS error against the reference', value: formatNumber(Math.sqrt(sq / POST_W), 4) },
        ];
      },
    },
  },
  exercises: {
    'shutter-inverse-cdf': {
      figure: 'shutter',
      show: showTrapezoid,
      calls: shutterCalls,
    },
  },
});
