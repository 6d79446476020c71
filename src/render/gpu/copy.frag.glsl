// Shows a render target on the canvas (or copies it into another target), texel for texel.
precision highp float;

uniform highp sampler2D source;

out vec4 outColor;

void main() {
  outColor = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
}
