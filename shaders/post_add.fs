#version 300 es
// The first input plus the second times u_mix.
precision highp float;

uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
uniform float u_mix;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec3 c = texture(u_texture0, v_uv).rgb + texture(u_texture1, v_uv).rgb * u_mix;
  fragColor = vec4(c, 1.0);
}
