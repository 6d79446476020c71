// The base colour with stripes around the limb (they show the twist), lit by a
// light at the camera, both sides shaded the same.
precision highp float;

uniform vec3 baseColor;
uniform vec3 stripeColor;
uniform float stripes;

in vec3 vNormal;
in vec2 vUv;

out vec4 outColor;

void main() {
  float l = length(vNormal);
  vec3 n = l > 1e-8 ? vNormal / l : vec3(0.0, 0.0, 1.0);
  float light = 0.45 + 0.55 * abs(n.z);
  // Every other stripe shades the base colour towards stripeColor.
  vec3 c = fract(vUv.x * stripes) < 0.5 ? baseColor : mix(baseColor, stripeColor, 0.45);
  outColor = vec4(c * light, 1.0);
}
