#version 300 es
// The engine's post effect passes: one quad over the whole target.
precision highp float;

in vec3 a_posL;
in vec2 a_uv;
out vec2 v_uv;

void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_posL, 1.0);
}
