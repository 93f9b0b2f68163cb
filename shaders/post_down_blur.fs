#version 300 es
// post_blur's Gaussian in one direction over a copy of the input half its size, without drawing
// that copy: 9 filtered fetches a target texel apart, each at the corner of 2x2 input texels
// (their mean, a texel of the half-size copy), weighed as post_blur's 5 fetches weigh its 9 taps.
// u_data: the step in target texels, then the direction (1, 0) or (0, 1).
precision highp float;

uniform sampler2D u_texture0;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_data[3];
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec2 step = u_data[0] * vec2(u_data[1], u_data[2]) * u_resolution.zw;
  vec3 sum = texture(u_texture0, v_uv).rgb * (924.0 / 4070.0);
  sum += (texture(u_texture0, v_uv + step).rgb + texture(u_texture0, v_uv - step).rgb) * (792.0 / 4070.0);
  sum += (texture(u_texture0, v_uv + 2.0 * step).rgb + texture(u_texture0, v_uv - 2.0 * step).rgb) * (495.0 / 4070.0);
  sum += (texture(u_texture0, v_uv + 3.0 * step).rgb + texture(u_texture0, v_uv - 3.0 * step).rgb) * (220.0 / 4070.0);
  sum += (texture(u_texture0, v_uv + 4.0 * step).rgb + texture(u_texture0, v_uv - 4.0 * step).rgb) * (66.0 / 4070.0);
  fragColor = vec4(sum, 1.0);
}
