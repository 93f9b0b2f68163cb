#version 300 es
// bloom's glow, added onto the frame: a grid over the target whose corners read the glow (the
// sum of its inputs, smaller, filtered) times u_mix; what lies between them is interpolated.
precision highp float;

in vec3 a_posL;
in vec2 a_uv;
uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
uniform float u_mix;
out vec3 v_glow;

void main() {
  vec3 glow = textureLod(u_texture0, a_uv, 0.0).rgb + textureLod(u_texture1, a_uv, 0.0).rgb;
  v_glow = glow * u_mix;
  gl_Position = vec4(a_posL, 1.0);
}
