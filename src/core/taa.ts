/**
 * Temporal anti-aliasing, the history blend: each frame the new (jittered)
 * image is blended into a running history, after the history is clamped to
 * the colour range of the new image around each pixel, so that stale colours
 * (ghosts) cannot survive. This is the CPU reference of
 * src/render/gpu/taa.frag.glsl: same names, same steps, in Float64.
 *
 * Images are flat RGBA arrays, row-major, row 0 first (GL's bottom row: the
 * row order does not matter to the math), 4 numbers per pixel.
 */

/**
 * Per-channel minimum and maximum of the 3×3 neighbourhood of pixel (x, y)
 * of `image`; neighbours outside the image repeat the edge pixel (texelFetch
 * of a clamped coordinate on the GPU).
 * @param lo receives 4 minima
 * @param hi receives 4 maxima
 * @param image RGBA, width × height × 4 numbers
 * @param x column, integer in [0, width)
 * @param y row, integer in [0, height)
 */
export function neighbourhoodMinMax(
  lo: number[] | Float64Array,
  hi: number[] | Float64Array,
  image: ArrayLike<number>,
  width: number,
  height: number,
  x: number,
  y: number,
): void {
  for (let c = 0; c < 4; c++) {
    lo[c] = Infinity;
    hi[c] = -Infinity;
  }
  for (let j = -1; j <= 1; j++) {
    const yy = Math.min(Math.max(y + j, 0), height - 1);
    for (let i = -1; i <= 1; i++) {
      const xx = Math.min(Math.max(x + i, 0), width - 1);
      const k = 4 * (yy * width + xx);
      for (let c = 0; c < 4; c++) {
        const v = image[k + c];
        if (v < lo[c]) lo[c] = v;
        if (v > hi[c]) hi[c] = v;
      }
    }
  }
}

// Scratch for the neighbourhood bounds: taaResolve allocates nothing per call.
const lo = new Float64Array(4);
const hi = new Float64Array(4);

/**
 * One TAA resolve: for every pixel p,
 *   history'(p) = mix(clamp(history(p), min₃ₓ₃ current, max₃ₓ₃ current), current(p), alpha)
 * with mix(a, b, t) = a·(1 − t) + b·t, GLSL's formula.
 * @param out receives the new history, width × height × 4; may alias `history`
 *   (each pixel reads only its own history texel), must not alias `current`
 *   (neighbours of later pixels would be overwritten)
 * @param current the new frame, RGBA
 * @param history the previous history, RGBA
 * @param alpha weight of the new frame in [0, 1]; 1 = no history (first frame), ≈ 0.1 typical
 * @throws Error when out is current
 */
export function taaResolve<T extends number[] | Float64Array>(
  out: T,
  current: ArrayLike<number>,
  history: ArrayLike<number>,
  width: number,
  height: number,
  alpha: number,
): T {
  if ((out as ArrayLike<number>) === current) throw new Error('taaResolve: out must not be the current frame');
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      neighbourhoodMinMax(lo, hi, current, width, height, x, y);
      const k = 4 * (y * width + x);
      for (let c = 0; c < 4; c++) {
        const h = Math.min(Math.max(history[k + c], lo[c]), hi[c]);
        out[k + c] = h * (1 - alpha) + current[k + c] * alpha;
      }
    }
  }
  return out;
}
