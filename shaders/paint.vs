#version 300 es
// Car paint, vertex stage: world-space position and normal (and the tiled uv) for the
// fragment stage, as phong.vs computes them.
//
// With PHONG_FLAT_INPUTS (see paint.fs) this stage also hands the fragment stage the draw's
// lighting values as flat varyings, copied bit for bit from the uniforms as phong.vs does:
// camera, ambient and specular power in v_surroundings, the fog (and the reflectivity) in v_fog,
// and in v_light the light values that PHONG_PASS_LIGHTS lists.
precision highp float;

in vec3 a_posL;
in vec2 a_uv;
in vec3 a_normL;

uniform mat4 u_WVP;
uniform mat4 u_W;
// transpose(inverse(mat3(u_W))), set by the engine: right for a non-uniform SCALE too.
uniform mat3 u_normalMatrix;
uniform float u_tilingFactor;

out vec3 v_posW;
out vec3 v_normW;
out vec2 v_uv;

#ifdef PHONG_FLAT_INPUTS
// As phong.vs declares them (the renderer's PHONG_PASS_LIGHTS reads these), and the paint's
// reflectivity.
const int MAX_LIGHTS = 16;
uniform vec3 u_posCamW;
uniform vec3 u_ambient_color;
uniform float u_ambient_weight;
uniform float u_specular_power;
uniform vec3 u_pos_dir[MAX_LIGHTS];
uniform vec3 u_color[MAX_LIGHTS];
uniform vec3 u_specular_color[MAX_LIGHTS];
uniform vec3 u_spot_dir[MAX_LIGHTS];
uniform vec2 u_spot_cos[MAX_LIGHTS];
uniform float u_range[MAX_LIGHTS];
uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;
uniform float u_reflectivity;

// (camera position, specular power), (ambient colour, ambient weight).
flat out vec4 v_surroundings[2];
// (fog colour, fog start), (fog range, reflectivity, unused).
flat out vec4 v_fog[2];
#if PHONG_LIGHT_VECTORS > 0
flat out vec4 v_light[PHONG_LIGHT_VECTORS];
#endif
#endif

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = u_normalMatrix * a_normL;
  v_uv = a_uv * u_tilingFactor;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
#ifdef PHONG_FLAT_INPUTS
  v_surroundings[0] = vec4(u_posCamW, u_specular_power);
  v_surroundings[1] = vec4(u_ambient_color, u_ambient_weight);
  v_fog[0] = vec4(u_fogColor, u_fogStart);
  v_fog[1] = vec4(u_fogRange, u_reflectivity, 0.0, 0.0);
  PHONG_PASS_LIGHTS
#endif
}
