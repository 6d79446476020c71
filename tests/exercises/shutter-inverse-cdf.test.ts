import { exercise } from '../../src/exercises/shutter-inverse-cdf';
import { gradesExercise } from './harness';
import { rejectsStarter } from './rejects-starter';

const clamp01 = (u: number) => Math.min(1, Math.max(0, u));
const topOf = (open: number, close: number) => 1 / (1 - (open + close) / 2);

/** The textbook inverse, with a rule for each ramp and for the top; `rise`/`fall` get the area under that ramp. */
function piecewise(
  rise: (xi: number, open: number, top: number) => number,
  fall: (rest: number, close: number, top: number) => number,
  flat: (xi: number, open: number, close: number, top: number) => number = (xi, open, _, top) => open / 2 + xi / top,
) {
  return (open: number, close: number, xi: number) => {
    const top = topOf(open, close);
    if (xi < (top * open) / 2) return clamp01(rise(xi, open, top));
    if (xi > 1 - (top * close) / 2) return clamp01(fall(1 - xi, close, top));
    return clamp01(flat(xi, open, close, top));
  };
}

const RAMPS = 'gives the time u with C(u) = xi: a square root on each ramp, linear on the flat top';
const BOX = 'gives u = xi for the box shutter (open = close = 0) and handles an instant open or close without dividing by 0';
const TRIANGLE = 'handles the triangles (open + close = 1), the linear open W = 2u and the linear close, also at the peak';
const APART = 'keeps the ramps apart: the opening ramp at the start of the exposure, the closing one at its end';
const ENDS = 'gives 0 at xi = 0 and 1 at xi = 1, and never a time outside [0, 1]';

const correct = piecewise(
  (xi, open, top) => Math.sqrt((2 * open * xi) / top),
  (rest, close, top) => 1 - Math.sqrt((2 * close * rest) / top),
);

gradesExercise(
  exercise,
  {
    'the square roots and the line, the ramps tested against the CDF at their ends': correct,
    'bisection on the CDF written out (60 halvings)': (open: number, close: number, xi: number) => {
      const top = topOf(open, close);
      const cdf = (u: number) =>
        u < open ? (top * u * u) / (2 * open) : u > 1 - close ? 1 - (top * (1 - u) ** 2) / (2 * close) : top * (u - open / 2);
      let lo = 0;
      let hi = 1;
      for (let i = 0; i < 60; i++) {
        const mid = (lo + hi) / 2;
        if (cdf(mid) < xi) lo = mid;
        else hi = mid;
      }
      return (lo + hi) / 2;
    },
  },
  {
    'returns xi itself (the box shutter, whatever the profile)': [(_o: number, _c: number, xi: number) => xi, RAMPS],
    'the wrong root of the quadratic on the closing ramp (1 + √…)': [
      piecewise((xi, open, top) => Math.sqrt((2 * open * xi) / top), (rest, close, top) => 1 + Math.sqrt((2 * close * rest) / top)),
      ENDS,
    ],
    'the wrong root of the quadratic on the opening ramp (−√…)': [
      piecewise((xi, open, top) => -Math.sqrt((2 * open * xi) / top), (rest, close, top) => 1 - Math.sqrt((2 * close * rest) / top)),
      RAMPS,
    ],
    'open and close mixed up': [(open: number, close: number, xi: number) => correct(close, open, xi), APART],
    'each ramp scaled by its own width, the ramp ends tested with ≤ (0/0 at an instant open or close)': [
      (open: number, close: number, xi: number) => {
        const top = topOf(open, close);
        const atOpen = (top * open) / 2;
        const atClose = 1 - (top * close) / 2;
        if (xi <= atOpen) return open * Math.sqrt(xi / atOpen);
        if (xi >= atClose) return 1 - close * Math.sqrt((1 - xi) / (1 - atClose));
        return open + ((xi - atOpen) / (atClose - atOpen)) * (1 - open - close);
      },
      BOX,
    ],
    'the flat top interpolated between the ramp ends (0/0 at the peak of a triangle)': [
      piecewise(
        (xi, open, top) => Math.sqrt((2 * open * xi) / top),
        (rest, close, top) => 1 - Math.sqrt((2 * close * rest) / top),
        (xi, open, close, top) => open + ((xi - (top * open) / 2) / (1 - (top * (open + close)) / 2)) * (1 - open - close),
      ),
      TRIANGLE,
    ],
    'the flat top without the normalization (W taken as 1 there)': [
      piecewise(
        (xi, open) => Math.sqrt(2 * open * xi),
        (rest, close) => 1 - Math.sqrt(2 * close * rest),
        (xi, open) => open / 2 + xi,
      ),
      RAMPS,
    ],
  },
);

rejectsStarter(exercise);
