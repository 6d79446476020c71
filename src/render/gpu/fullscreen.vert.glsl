// One triangle that covers the viewport: (-1,-1), (3,-1), (-1,3) in clip space.
// Fewer vertices than a quad and no diagonal seam between two triangles.
precision highp float;

in vec3 position;

void main() {
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
