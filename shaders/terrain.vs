#version 300 es
// The course's terrain, vertex stage: world-space position and normal, and the mesh's own uv
// (the fragment stage tiles it for the ground textures, not for the blend map); with
// PHONG_FLAT_INPUTS the draw's lighting values (lighting.vs.glsl).
precision highp float;

#include "lighting.vs.glsl"

in vec3 a_posL;
in vec2 a_uv;
in vec3 a_normL;

uniform mat4 u_WVP;
uniform mat4 u_W;
// transpose(inverse(mat3(u_W))), set by the engine.
uniform mat3 u_normalMatrix;

out vec3 v_posW;
out vec3 v_normW;
out vec2 v_uv;

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = u_normalMatrix * a_normL;
  v_uv = a_uv;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
#ifdef PHONG_FLAT_INPUTS
  passLighting(0.0, v_posW, v_normW);
#endif
}
