#version 300 es
// Normal-mapped Phong, vertex stage: world-space position and the mesh's tangent frame for the
// fragment stage. Tangent (d pos / du) and binormal (d pos / dv) lie along the surface and go
// with mat3(u_W); the normal goes with u_normalMatrix, as in phong.vs. With PHONG_FLAT_INPUTS
// also the draw's lighting values (lighting.vs.glsl).
precision highp float;

#include "lighting.vs.glsl"

in vec3 a_posL;
in vec2 a_uv;
in vec3 a_normL;
in vec3 a_tangentL;
in vec3 a_binormL;

uniform mat4 u_WVP;
uniform mat4 u_W;
// transpose(inverse(mat3(u_W))), set by the engine.
uniform mat3 u_normalMatrix;
uniform float u_tilingFactor;

out vec3 v_posW;
out vec3 v_normW;
out vec3 v_tangentW;
out vec3 v_binormW;
out vec2 v_uv;

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = u_normalMatrix * a_normL;
  v_tangentW = mat3(u_W) * a_tangentL;
  v_binormW = mat3(u_W) * a_binormL;
  v_uv = a_uv * u_tilingFactor;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
#ifdef PHONG_FLAT_INPUTS
  passLighting(0.0, v_posW, v_normW);
#endif
}
