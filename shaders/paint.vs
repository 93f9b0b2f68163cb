#version 300 es
// Car paint, vertex stage: world-space position and normal (and the tiled uv) for the
// fragment stage, as phong.vs computes them; with PHONG_FLAT_INPUTS the draw's lighting values
// and the paint's reflectivity (lighting.vs.glsl).
precision highp float;

#include "lighting.vs.glsl"

in vec3 a_posL;
in vec2 a_uv;
in vec3 a_normL;

uniform mat4 u_WVP;
uniform mat4 u_W;
// transpose(inverse(mat3(u_W))), set by the engine: right for a non-uniform SCALE too.
uniform mat3 u_normalMatrix;
uniform float u_tilingFactor;
uniform float u_reflectivity;

out vec3 v_posW;
out vec3 v_normW;
out vec2 v_uv;

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = u_normalMatrix * a_normL;
  v_uv = a_uv * u_tilingFactor;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
#ifdef PHONG_FLAT_INPUTS
  passLighting(u_reflectivity, v_posW, v_normW);
#endif
}
