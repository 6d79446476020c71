// The figure's skinned mesh: skinning.glsl is prepended by skinning.ts.
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

in vec3 position;
in vec3 normal;
in vec2 uv;

out vec3 vNormal;
out vec2 vUv;

void main() {
  vec3 p = skinPosition(position);
  // The view is rigid, so its 3x3 part turns normals; a normal LBS collapsed stays 0.
  vNormal = mat3(modelViewMatrix) * skinNormal(normal);
  vUv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(p, 1.0);
}
