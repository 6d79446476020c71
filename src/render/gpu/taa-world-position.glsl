// The world point a fragment samples, from its window position: the pixel
// centre (jittered or not, by the projection) through the inverse of the
// camera's projection × view. Interpolating a position from the vertices
// would inherit the rasteriser's snapping of vertices to its sub-pixel grid
// (1/16 px on some GPUs), which moves shape edges by a few hundredths of a
// pixel; this is exact up to float rounding. Orthographic camera: the depth
// does not change x and y.
precision highp float;

uniform vec4 viewport;     // x, y, width, height of the viewport (drawing-buffer px)
uniform mat4 clipToWorld;  // inverse(projectionMatrix * viewMatrix), set before each draw

vec2 worldAtFragment() {
  vec2 ndc = 2.0 * (gl_FragCoord.xy - viewport.xy) / viewport.zw - 1.0;
  vec4 p = clipToWorld * vec4(ndc, 0.0, 1.0);
  return p.xy / p.w;
}
