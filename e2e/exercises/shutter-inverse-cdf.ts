import type { ExerciseSources } from './types';

/** A student's inverse CDF, written from the trapezoid's area (ramps, then the flat top), and a wrong one. */
export const shutterInverseCdf: ExerciseSources = {
  id: 'shutter-inverse-cdf',
  lesson: 'motion-blur',
  answer: `function shutterSample(open: number, close: number, xi: number): number {
  const top = 1 / (1 - (open + close) / 2);
  const rise = (top * open) / 2; // the area under the opening ramp
  const fall = (top * close) / 2; // and under the closing one
  let u: number;
  if (xi < rise) u = Math.sqrt((2 * open * xi) / top);
  else if (xi > 1 - fall) u = 1 - Math.sqrt((2 * close * (1 - xi)) / top);
  else u = open + (xi - rise) / top;
  return Math.min(1, Math.max(0, u));
}`,
  wrong: {
    mistake: 'the top’s height taken as 1: W is not scaled to area 1',
    source: `function shutterSample(open, close, xi) {
  const top = 1;
  const rise = (top * open) / 2;
  const fall = (top * close) / 2;
  let u;
  if (xi < rise) u = Math.sqrt((2 * open * xi) / top);
  else if (xi > 1 - fall) u = 1 - Math.sqrt((2 * close * (1 - xi)) / top);
  else u = open + (xi - rise) / top;
  return Math.min(1, Math.max(0, u));
}`,
  },
};
