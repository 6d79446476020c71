// The TAA lesson's world, colour pass: three's own matrices, so a peer such
// as TAARenderPass can jitter them its way (the fragment shader finds the
// world point from the window position, taa-world-position.glsl).
precision highp float;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

in vec3 position;

void main() {
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
