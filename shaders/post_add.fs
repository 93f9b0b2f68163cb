#version 300 es
// The first input plus the second times u_mix, both filtered to the target's size.
precision highp float;

uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
uniform float u_mix;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  fragColor = vec4(texture(u_texture0, v_uv).rgb + texture(u_texture1, v_uv).rgb * u_mix, 1.0);
}
