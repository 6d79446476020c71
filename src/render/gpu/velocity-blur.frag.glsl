// Motion blur as a post-process, one pixel per fragment: average the sharp
// frame at K = ceil(|v|) + 1 taps spread along the pixel's own velocity,
// centred on it, each tap the nearest pixel, clamped to the image. The CPU
// reference is velocityBlur() in src/core/sampling.ts: same functions
// (blurTaps, tapPixel), same steps.
// Inputs are in GL's order (row 0 at the bottom, velocity y up). The taps are
// placed in the image's rows (row 0 at the top, y down), as the core does, so
// a tap that lands exactly on a pixel edge goes right and down the image on
// both: the flip would otherwise send it up.
precision highp float;
precision highp int;

uniform highp sampler2D sharpFrame;
// Distance travelled during the exposure, in pixels (2 channels: dx, dy).
uniform highp sampler2D velocity;

layout(location = 0) out vec4 outColor;

// The core's MAX_BLUR_VELOCITY + 1: a longer velocity (which the core rejects) gets this many taps.
const int MAX_TAPS = 1024;

// K = ceil(|v|) + 1, with ceil(|v|) found on q = |v|^2 and whole numbers, not
// on a rounded square root: (3, 4) gives 6 taps here and on the CPU.
int blurTaps(vec2 v) {
  float q = dot(v, v);
  float n = ceil(sqrt(q));
  if (n > 0.0 && (n - 1.0) * (n - 1.0) >= q) n -= 1.0;
  else if (n * n < q) n += 1.0;
  return int(n) + 1;
}

// The pixel of tap j of k along one axis: floor(x + 1/2 + v (j/(k-1) - 1/2)),
// as floor(num / den) with whole-number checks, so an edge case (a tap on a
// pixel edge) is decided by exact products, not by the division's rounding.
float tapPixel(float x, float v, float j, float k) {
  if (k == 1.0) return x;
  float n = k - 1.0;
  float den = 2.0 * n;
  float num = (2.0 * x + 1.0) * n + v * (2.0 * j - n);
  float i = floor(num / den);
  if ((i + 1.0) * den <= num) i += 1.0;
  else if (i * den > num) i -= 1.0;
  return i;
}

void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(sharpFrame, 0);
  ivec2 last = size - 1;
  vec2 vGL = texelFetch(velocity, q, 0).xy;
  // To the image's rows: y down.
  float x = float(q.x);
  float y = float(last.y - q.y);
  vec2 v = vec2(vGL.x, -vGL.y);
  int k = min(blurTaps(v), MAX_TAPS);
  float kf = float(k);
  vec4 sum = vec4(0.0);
  for (int j = 0; j < MAX_TAPS; j++) {
    if (j >= k) break;
    float jf = float(j);
    int tx = clamp(int(tapPixel(x, v.x, jf, kf)), 0, last.x);
    int ty = clamp(int(tapPixel(y, v.y, jf, kf)), 0, last.y);
    // Back to GL's rows to read.
    sum += texelFetch(sharpFrame, ivec2(tx, last.y - ty), 0);
  }
  outColor = sum / kf;
}
