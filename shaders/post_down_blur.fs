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

// The two taps n steps either side.
vec3 pair(vec2 step, float n) {
  return texture(u_texture0, v_uv + n * step).rgb + texture(u_texture0, v_uv - n * step).rgb;
}

void main() {
  vec2 step = u_data[0] * vec2(u_data[1], u_data[2]) * u_resolution.zw;
  vec3 sum = 924.0 * texture(u_texture0, v_uv).rgb + 792.0 * pair(step, 1.0) +
             495.0 * pair(step, 2.0) + 220.0 * pair(step, 3.0) + 66.0 * pair(step, 4.0);
  fragColor = vec4(sum / 4070.0, 1.0);
}
