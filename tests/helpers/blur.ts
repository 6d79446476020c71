/** The lesson's 1D rule as the post-process figure computed it before velocityBlur existed: the oracle. */
export function rowBlur(out: Float64Array, sharp: ArrayLike<number>, velocity: ArrayLike<number>): Float64Array {
  const w = sharp.length;
  for (let x = 0; x < w; x++) {
    const v = velocity[x];
    const taps = Math.max(1, Math.ceil(Math.abs(v)) + 1);
    let s = 0;
    for (let j = 0; j < taps; j++) {
      const offset = taps === 1 ? 0 : v * (j / (taps - 1) - 0.5);
      s += sharp[Math.min(w - 1, Math.max(0, Math.round(x + offset)))];
    }
    out[x] = s / taps;
  }
  return out;
}
