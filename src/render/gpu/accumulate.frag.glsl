// Motion blur by accumulation: one pass per exposure time, each adding the
// bar's coverage at that time divided by the number of samples. The CPU
// reference is lessons/motion-blur/model.ts (barCoverage, accumulateBar) over
// src/core/sampling.ts (edgeCoverage): same names, same steps.
precision highp float;
precision highp int;

// One time per pixel per sample: texel (x, k·height + y) holds time k of pixel (x, y).
uniform highp sampler2D sampleTimes;
// Ping-pong only: the sum of the samples so far.
uniform highp sampler2D previousSum;
uniform bool usePrevious;
uniform int sampleIndex;
uniform int imageHeight;
uniform float invSamples;
uniform float barLeft;
uniform float barWidth;
uniform float travel;
uniform bool pointPixel;

out vec4 outColor;

// Coverage of pixel column [x, x + 1] at time u by a half-plane whose edge
// moves from e0 to e0 + travel: the covered fraction (box pixel), or whether
// the pixel centre is covered (point pixel).
float edgeCoverage(float x, float e0, float u) {
  float e = e0 + travel * u;
  if (pointPixel) return e > x + 0.5 ? 1.0 : 0.0;
  return clamp(e - x, 0.0, 1.0);
}

// The bar is the difference of its two edges.
float barCoverage(float x, float u) {
  return edgeCoverage(x, barLeft + barWidth, u) - edgeCoverage(x, barLeft, u);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float u = texelFetch(sampleTimes, ivec2(p.x, sampleIndex * imageHeight + p.y), 0).r;
  float c = barCoverage(float(p.x), u) * invSamples;
  vec4 add = vec4(c, c, c, invSamples);
  outColor = usePrevious ? texelFetch(previousSum, p, 0) + add : add;
}
