// TAA history blend, one pixel per fragment. The CPU reference is
// src/core/taa.ts: same names, same steps.
precision highp float;
precision highp int;

uniform highp sampler2D currentFrame;
uniform highp sampler2D history;
// Weight of the new frame: 1 on the first frame (no history yet), about 0.1 after.
uniform float alpha;

out vec4 outColor;

// Per-channel min and max of the 3x3 neighbourhood of p in currentFrame;
// coordinates are clamped, so edge pixels repeat (texelFetch does no filtering).
void neighbourhoodMinMax(ivec2 p, out vec4 lo, out vec4 hi) {
  ivec2 last = textureSize(currentFrame, 0) - 1;
  lo = vec4(1e38);
  hi = vec4(-1e38);
  for (int j = -1; j <= 1; j++) {
    for (int i = -1; i <= 1; i++) {
      vec4 v = texelFetch(currentFrame, clamp(p + ivec2(i, j), ivec2(0), last), 0);
      lo = min(lo, v);
      hi = max(hi, v);
    }
  }
}

// history' = mix(clamp(history, lo, hi), current, alpha): the clamp drops
// history colours the new frame does not have nearby (ghosts).
vec4 taaResolve(ivec2 p) {
  vec4 lo, hi;
  neighbourhoodMinMax(p, lo, hi);
  vec4 h = clamp(texelFetch(history, p, 0), lo, hi);
  return mix(h, texelFetch(currentFrame, p, 0), alpha);
}

void main() {
  outColor = taaResolve(ivec2(gl_FragCoord.xy));
}
