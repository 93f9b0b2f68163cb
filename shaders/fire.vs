#version 300 es
// Fire, vertex stage: the mesh's uv as it is (the displacement scrolls it, not the tiling) and the
// world position, for the fog.
precision highp float;

in vec3 a_posL;
in vec2 a_uv;

uniform mat4 u_WVP;
uniform mat4 u_W;

out vec3 v_posW;
out vec2 v_uv;

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_uv = a_uv;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
}
