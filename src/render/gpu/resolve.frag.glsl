// The TAA lesson's resolve, one pixel per fragment: reproject the history
// along the velocity, check it against the current 3x3 neighbourhood
// (mode 0 none, 1 RGB clamp, 2 YCoCg clamp, 3 YCoCg clip, 4 variance clip)
// and blend with weight alpha on the current frame. The CPU reference is
// resolve() in src/core/taa.ts: same steps, same choices.
// Coordinates are texel coordinates of the inputs; velocity is the current
// minus the previous position in texels along the same axes.
precision highp float;
precision highp int;

uniform highp sampler2D currentFrame;
uniform highp sampler2D history;
uniform highp sampler2D velocity;
uniform float alpha;
uniform int mode;
uniform float gamma;

layout(location = 0) out vec4 outColor;

vec3 rgbToYCoCg(vec3 c) {
  return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 yCoCgToRgb(vec3 c) {
  return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

// Bilinear history at previous position p (texels), clamp to edge, as a
// lerp of lerps so equal texels give their value exactly.
vec4 sampleHistory(vec2 p, ivec2 size) {
  vec2 f = p - 0.5;
  vec2 f0 = floor(f);
  vec2 t = f - f0;
  ivec2 i0 = ivec2(f0);
  ivec2 last = size - 1;
  ivec2 a = clamp(i0, ivec2(0), last);
  ivec2 b = clamp(i0 + 1, ivec2(0), last);
  vec4 h00 = texelFetch(history, ivec2(a.x, a.y), 0);
  vec4 h10 = texelFetch(history, ivec2(b.x, a.y), 0);
  vec4 h01 = texelFetch(history, ivec2(a.x, b.y), 0);
  vec4 h11 = texelFetch(history, ivec2(b.x, b.y), 0);
  vec4 top = h00 + (h10 - h00) * t.x;
  vec4 bottom = h01 + (h11 - h01) * t.x;
  return top + (bottom - top) * t.y;
}

void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(currentFrame, 0);
  ivec2 last = size - 1;
  vec4 current = texelFetch(currentFrame, q, 0);
  vec2 v = texelFetch(velocity, q, 0).xy;
  vec2 p = vec2(q) + 0.5 - v;
  // Off the frame in the previous frame: no history, take the current pixel.
  if (!(p.x >= 0.0 && p.x <= float(size.x) && p.y >= 0.0 && p.y <= float(size.y))) {
    outColor = current;
    return;
  }
  vec4 reprojected = sampleHistory(p, size);
  if (mode == 0) {
    outColor = alpha * current + (1.0 - alpha) * reprojected;
    return;
  }
  bool ycocg = mode != 1;
  // The 3x3 neighbourhood, edges repeated: nine samples always.
  vec3 nb[9];
  vec3 lo = vec3(1e38);
  vec3 hi = vec3(-1e38);
  for (int j = 0; j < 3; j++) {
    for (int i = 0; i < 3; i++) {
      vec3 c = texelFetch(currentFrame, clamp(q + ivec2(i - 1, j - 1), ivec2(0), last), 0).rgb;
      if (ycocg) c = rgbToYCoCg(c);
      nb[3 * j + i] = c;
      lo = min(lo, c);
      hi = max(hi, c);
    }
  }
  if (mode == 4) {
    // Mean relative to the minimum: nine equal values give that value, sigma 0.
    vec3 sum = vec3(0.0);
    for (int s = 0; s < 9; s++) sum += nb[s] - lo;
    vec3 mu = lo + sum / 9.0;
    vec3 sq = vec3(0.0);
    for (int s = 0; s < 9; s++) sq += (nb[s] - mu) * (nb[s] - mu);
    vec3 e = gamma * sqrt(sq / 9.0);
    lo = mu - e;
    hi = mu + e;
  }
  vec3 before = ycocg ? rgbToYCoCg(reprojected.rgb) : reprojected.rgb;
  vec3 after = before;
  bool rejected = false;
  if (mode == 1 || mode == 2) {
    after = min(max(before, lo), hi);
    rejected = any(notEqual(after, before));
  } else {
    // Clip towards the box centre: h <- c + (h - c)/m; inside stays put.
    bool outside = any(lessThan(before, lo)) || any(greaterThan(before, hi));
    if (outside) {
      vec3 centre = lo + 0.5 * (hi - lo);
      vec3 half_ = 0.5 * (hi - lo);
      vec3 off = abs(before - centre);
      float m = 1.0;
      bool flat_ = false;
      for (int k = 0; k < 3; k++) {
        if (off[k] == 0.0) continue;
        if (half_[k] == 0.0) flat_ = true;
        else m = max(m, off[k] / half_[k]);
      }
      if (flat_) {
        after = centre;
        rejected = true;
      } else if (m > 1.0) {
        after = centre + (before - centre) / m;
        rejected = true;
      }
    }
  }
  // A history the mode left alone keeps its own RGB (no YCoCg round trip).
  vec3 treated = !rejected ? reprojected.rgb : (ycocg ? yCoCgToRgb(after) : after);
  outColor = alpha * current + (1.0 - alpha) * vec4(treated, reprojected.a);
}
