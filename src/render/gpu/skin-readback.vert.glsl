// Readback of the skinned positions: vertex i is one point at pixel
// (i % width, i / width) of a float target, its colour the skinned position
// (skinning.glsl, the display shader's code path, is prepended).
uniform int width;
uniform int height;

in vec3 position;

flat out vec3 vSkinned;

void main() {
  int i = gl_VertexID;
  vec2 pixel = vec2(float(i % width), float(i / width)) + 0.5;
  gl_Position = vec4(2.0 * pixel / vec2(float(width), float(height)) - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
  vSkinned = skinPosition(position);
}
