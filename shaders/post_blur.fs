#version 300 es
// One direction of a separable Gaussian blur: 9 taps in 5 bilinear fetches.
// u_data: the step in texels, then the direction (1, 0) or (0, 1).
precision highp float;

uniform sampler2D u_texture0;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_data[3];
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec2 step = u_data[0] * vec2(u_data[1], u_data[2]) * u_resolution.zw;
  vec3 sum = texture(u_texture0, v_uv).rgb * 0.2270270270;
  sum += texture(u_texture0, v_uv + step * 1.3846153846).rgb * 0.3162162162;
  sum += texture(u_texture0, v_uv - step * 1.3846153846).rgb * 0.3162162162;
  sum += texture(u_texture0, v_uv + step * 3.2307692308).rgb * 0.0702702703;
  sum += texture(u_texture0, v_uv - step * 3.2307692308).rgb * 0.0702702703;
  fragColor = vec4(sum, 1.0);
}
