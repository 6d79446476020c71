// The TAA lesson's velocity pass: current minus previous window position in
// pixels (dx, dy; y up), with the disc cut to the same circle as in colour.
// (taa-world-position.glsl comes first: precision, worldAtFragment.)

uniform mat4 modelMatrix;
uniform float discRadius;  // 0: not a disc (the wall)

in vec2 vVelocity;

layout(location = 0) out vec4 outVelocity;

void main() {
  if (discRadius > 0.0) {
    vec2 d = worldAtFragment() - modelMatrix[3].xy;
    if (dot(d, d) >= discRadius * discRadius) discard;
  }
  outVelocity = vec4(vVelocity, 0.0, 1.0);
}
