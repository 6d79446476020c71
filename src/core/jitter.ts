/**
 * Sub-pixel jitter for temporal anti-aliasing: a low-discrepancy sequence of
 * offsets inside one pixel (Halton, bases 2 and 3), and the projection matrix
 * that shifts the whole image by such an offset. Each frame samples the pixel
 * at another point, so averaging frames over time antialiases edges.
 *
 * Matrices are column-major 4×4 (gl-matrix, three.js `elements`).
 */

/**
 * The radical inverse of `index` in `base`: the digits of index written after
 * the point in reverse order (Halton / van der Corput).
 * @param index integer ≥ 0 (0 gives 0, so sequences usually start at 1)
 * @param base integer ≥ 2 (a prime, for Halton)
 * @returns a number in [0, 1)
 */
export function halton(index: number, base: number): number {
  let f = 1;
  let r = 0;
  let i = Math.floor(index);
  while (i > 0) {
    f /= base;
    r += f * (i % base);
    i = Math.floor(i / base);
  }
  return r;
}

/** Length of the jitter cycle: 8 samples, as most TAA implementations use. */
export const JITTER_CYCLE = 8;

/**
 * The jitter of frame `frame`, in pixels, centred on the pixel centre:
 * (halton(k, 2) − ½, halton(k, 3) − ½) with k = frame mod cycle + 1.
 * k starts at 1 because halton(0, ·) = 0 would repeat the corner.
 * @param out receives [dx, dy], each in (−½, ½), +x right and +y up (GL window coordinates)
 * @param frame integer frame number ≥ 0
 * @param cycle number of distinct offsets before the sequence repeats (≥ 1)
 */
export function jitterOffset(out: number[] | Float64Array, frame: number, cycle = JITTER_CYCLE): number[] | Float64Array {
  const k = (Math.floor(frame) % cycle) + 1;
  out[0] = halton(k, 2) - 0.5;
  out[1] = halton(k, 3) - 0.5;
  return out;
}

/**
 * A projection that moves the image by (dx, dy) pixels: P' = T · P, where T
 * translates normalized device coordinates by (2dx / width, 2dy / height).
 * Since x_ndc = x_clip / w_clip, adding t·w_clip to x_clip adds t to x_ndc:
 * row 0 of P gains t times row 3 (and row 1 likewise). Works for perspective
 * and orthographic projections alike (row 3 is (0, 0, 0, 1) for the latter).
 * @param out receives the jittered matrix; may alias `projection`
 * @param projection column-major 4×4 projection matrix
 * @param dx shift in pixels, +x right
 * @param dy shift in pixels, +y up
 * @param width viewport width in pixels (> 0)
 * @param height viewport height in pixels (> 0)
 */
export function jitterProjection(
  out: number[] | Float64Array,
  projection: ArrayLike<number>,
  dx: number,
  dy: number,
  width: number,
  height: number,
): number[] | Float64Array {
  const tx = (2 * dx) / width;
  const ty = (2 * dy) / height;
  for (let c = 0; c < 4; c++) {
    const w = projection[4 * c + 3];
    out[4 * c] = projection[4 * c] + tx * w;
    out[4 * c + 1] = projection[4 * c + 1] + ty * w;
    out[4 * c + 2] = projection[4 * c + 2];
    out[4 * c + 3] = w;
  }
  return out;
}
