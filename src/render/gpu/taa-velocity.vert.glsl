// The TAA lesson's velocity pass: each vertex through the unjittered current
// and previous model-view-projection matrices; the difference of the two
// window positions, in pixels (GL order, y up), is the velocity.
precision highp float;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat4 previousModelViewProjection;
uniform vec2 size;

in vec3 position;

out vec2 vVelocity;

void main() {
  vec4 now = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  vec4 before = previousModelViewProjection * vec4(position, 1.0);
  // NDC spans 2 across the viewport: half the size per NDC unit.
  vVelocity = (now.xy / now.w - before.xy / before.w) * 0.5 * size;
  gl_Position = now;
}
