#version 300 es
// Unlit: the texture alone, for comparison with the lit shaders.
precision highp float;

in vec2 v_uv;

uniform sampler2D u_texture0;

out vec4 o_color;

void main() {
  o_color = texture(u_texture0, v_uv);
}
