#version 300 es
// Unlit: the texture alone, for comparison with the lit shaders.
precision highp float;

in vec3 a_posL;
in vec2 a_uv;

uniform mat4 u_WVP;
uniform float u_tilingFactor;

out vec2 v_uv;

void main() {
  v_uv = a_uv * u_tilingFactor;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
}
