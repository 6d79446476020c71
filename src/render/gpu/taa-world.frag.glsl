// The TAA lesson's world, one sample per fragment at the (jittered) pixel
// centre: the same tests as colourAt() in lessons/taa/model.ts. World y is
// up; the lesson's screen y is down, so sy = height - world y.
// shape 0: the wall (stripes and the repeating block, from the world
// position); shape 1: the disc, a quad cut to the exact circle.
// (taa-world-position.glsl comes first: precision, worldAtFragment.)

uniform mat4 modelMatrix;
uniform int shape;
uniform float height;
uniform float discRadius;
uniform vec4 blockBox;      // x0, x1, y0, y1 (screen px, y down)
uniform float blockPeriod;
uniform vec3 stripes;       // period, width, slant
uniform vec3 wallColour;
uniform vec3 stripeColour;
uniform vec3 blockColour;
uniform vec3 discColour;

layout(location = 0) out vec4 outColor;

vec3 wallAt(float X, float sy) {
  float bx = X - blockPeriod * floor(X / blockPeriod);
  if (bx >= blockBox.x && bx < blockBox.y && sy >= blockBox.z && sy < blockBox.w) return blockColour;
  float s = X + stripes.z * sy;
  if (s - stripes.x * floor(s / stripes.x) < stripes.y) return stripeColour;
  return wallColour;
}

void main() {
  vec2 world = worldAtFragment();
  if (shape == 1) {
    // Offset from the disc's centre (its model translation); inside is strictly less than r^2, as on the CPU.
    vec2 d = world - modelMatrix[3].xy;
    if (dot(d, d) >= discRadius * discRadius) discard;
    outColor = vec4(discColour, 1.0);
    return;
  }
  outColor = vec4(wallAt(world.x, height - world.y), 1.0);
}
