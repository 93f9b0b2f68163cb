// The vertex stage's part of lighting.fs.glsl (phong.vs, paint.vs, normalmap.vs include it).
// When the renderer specialises a shader for an object's lights it may define
// PHONG_FLAT_INPUTS: passLighting then hands the fragment stage the draw's lighting values as
// flat varyings, copied bit for bit from the uniforms: camera, ambient and specular power in
// v_surroundings, the fog in v_fog, and in v_light the light values that PHONG_PASS_LIGHTS
// lists. On llvmpipe a uniform read in the fragment stage costs far more than a flat input.
// With PHONG_SHADOW_VARYINGS it also computes the shadow maps' coordinates of the vertex that
// PHONG_PASS_SHADOWS lists (shadows.fs.glsl reads them).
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

#ifdef PHONG_SHADOW_VARYINGS
// As shadows.fs.glsl declares them.
uniform vec4 u_shadowMatrix[4 * PHONG_SHADOW_MAPS];
uniform vec4 u_shadowInfo[PHONG_SHADOW_MAPS];
// Per directional light its cascades' (u, v, depth) of the point moved along the normal by the
// map's normal offset, as shadows.fs.glsl does; per spot light its map's (u, v, depth, w) of the
// point and how they change per unit of normal offset.
out vec4 v_shadow[PHONG_SHADOW_VARYINGS];

vec4 shadowCoord(int map, vec3 p) {
  int m = 4 * map;
  return mat4(u_shadowMatrix[m], u_shadowMatrix[m + 1], u_shadowMatrix[m + 2],
              u_shadowMatrix[m + 3]) * vec4(p, 1.0);
}

// The four cascades' (u, v, depth) in three vectors: what each costs the fragment stage is what
// it interpolates.
void passDirectionalShadow(int slot, int first, vec3 direction, vec3 posW, vec3 N) {
  float cosine = clamp(-dot(N, direction), 0.0, 1.0);
  float slope = sqrt(1.0 - cosine * cosine);
  vec3 c[4];
  for (int k = 0; k < 4; ++k)
    c[k] = shadowCoord(first + k, posW + N * (u_shadowInfo[first + k].y * slope)).xyz;
  v_shadow[slot] = vec4(c[0], c[1].x);
  v_shadow[slot + 1] = vec4(c[1].yz, c[2].xy);
  v_shadow[slot + 2] = vec4(c[2].z, c[3]);
}

// A spot light's normal offset grows with the distance to the light, which is not linear over a
// triangle: the fragment stage scales the second of its two vectors by it.
void passSpotShadow(int slot, int first, vec3 posW, vec3 N) {
  v_shadow[slot] = shadowCoord(first, posW);
  v_shadow[slot + 1] = shadowCoord(first, posW + N * u_shadowInfo[first].y) - v_shadow[slot];
}
#endif

// `extra` is a value of the includer's own (paint: its reflectivity), read as v_fog[1].y; posW
// and normalW the vertex's world position and normal (the shadows' normal offset).
void passLighting(float extra, vec3 posW, vec3 normalW) {
  v_surroundings[0] = vec4(u_posCamW, u_specular_power);
  v_surroundings[1] = vec4(u_ambient_color, u_ambient_weight);
  v_fog[0] = vec4(u_fogColor, u_fogStart);
  v_fog[1] = vec4(u_fogRange, extra, 0.0, 0.0);
  PHONG_PASS_LIGHTS
#ifdef PHONG_SHADOW_VARYINGS
  vec3 N = normalize(normalW);
  PHONG_PASS_SHADOWS
#endif
}
#endif
