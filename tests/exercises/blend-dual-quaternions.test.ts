import { exercise } from '../../src/exercises/blend-dual-quaternions';
import { gradesExercise } from './harness';

type D = number[];
const dot4 = (a: D, b: D) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];

/** Σ wₖ q̂ₖ with the signs chosen against the pivot (or not, when pivot is null). */
function sum(dqs: D[], weights: number[], pivot: number | null): D {
  const out = new Array<number>(8).fill(0);
  dqs.forEach((q, k) => {
    const w = pivot !== null && dot4(q, dqs[pivot]) < 0 ? -weights[k] : weights[k];
    for (let i = 0; i < 8; i++) out[i] += w * q[i];
  });
  return out;
}
const heaviest = (w: number[]) => w.indexOf(Math.max(...w));
const realLength = (q: D) => Math.hypot(q[0], q[1], q[2], q[3]);

gradesExercise(
  exercise,
  {
    'all eight numbers divided by the real part’s length (no dual-part correction)': (dqs: D[], weights: number[]) => {
      const s = sum(dqs, weights, heaviest(weights));
      const l = realLength(s);
      return s.map((x) => x / l);
    },
  },
  {
    'no antipodality: q and −q cancel': (dqs: D[], weights: number[]) => {
      const s = sum(dqs, weights, null);
      const l = realLength(s);
      return s.map((x) => x / l);
    },
    'normalized by the length of all eight numbers': (dqs: D[], weights: number[]) => {
      const s = sum(dqs, weights, heaviest(weights));
      const l = Math.hypot(...s);
      return s.map((x) => x / l);
    },
    'signs chosen against the first influence, not the one of largest weight': [
      (dqs: D[], weights: number[]) => {
        const s = sum(dqs, weights, 0);
        const l = realLength(s);
        return s.map((x) => x / l);
      },
      'chooses each sign against the influence of largest weight (q and −q blend to q)',
    ],
    'not normalized at all': (dqs: D[], weights: number[]) => sum(dqs, weights, heaviest(weights)),
    'only the real part normalized (the dual part left as summed)': (dqs: D[], weights: number[]) => {
      const s = sum(dqs, weights, heaviest(weights));
      const l = realLength(s);
      return s.map((x, i) => (i < 4 ? x / l : x));
    },
  },
);
