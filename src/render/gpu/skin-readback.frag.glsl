precision highp float;

flat in vec3 vSkinned;

out vec4 outColor;

void main() {
  outColor = vec4(vSkinned, 1.0);
}
