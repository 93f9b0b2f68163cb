// The vertex stage's part of lighting.fs.glsl (phong.vs, paint.vs, normalmap.vs include it).
// When the renderer specialises a shader for an object's lights it may define
// PHONG_FLAT_INPUTS: passLighting then hands the fragment stage the draw's lighting values as
// flat varyings, copied bit for bit from the uniforms: camera, ambient and specular power in
// v_surroundings, the fog in v_fog, and in v_light the light values that PHONG_PASS_LIGHTS
// lists. On llvmpipe a uniform read in the fragment stage costs far more than a flat input.
#ifdef PHONG_FLAT_INPUTS
// As lighting.fs.glsl declares them.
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

// (camera position, specular power), (ambient colour, ambient weight).
flat out vec4 v_surroundings[2];
// (fog colour, fog start), (fog range, extra, unused).
flat out vec4 v_fog[2];
#if PHONG_LIGHT_VECTORS > 0
flat out vec4 v_light[PHONG_LIGHT_VECTORS];
#endif

// `extra` is a value of the includer's own (paint: its reflectivity), read as v_fog[1].y.
void passLighting(float extra) {
  v_surroundings[0] = vec4(u_posCamW, u_specular_power);
  v_surroundings[1] = vec4(u_ambient_color, u_ambient_weight);
  v_fog[0] = vec4(u_fogColor, u_fogStart);
  v_fog[1] = vec4(u_fogRange, extra, 0.0, 0.0);
  PHONG_PASS_LIGHTS
}
#endif
