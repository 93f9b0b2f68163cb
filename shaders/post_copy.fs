#version 300 es
// A copy of the input, texel for texel (the target its size): what bloom's frame pass draws
// where the target takes no blit.
precision highp float;

uniform sampler2D u_texture0;
out vec4 fragColor;

void main() {
  fragColor = vec4(texelFetch(u_texture0, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
