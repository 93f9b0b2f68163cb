#version 300 es
// Car paint, fragment stage: ambient and diffuse of the lighting model of DESIGN.md (the lights
// of phong.fs), with the specular term replaced by the sky's reflection, mixed in by the
// object's REFLECTIVITY; then the scene's linear fog. src/shading/ evaluates the same formulas
// on the CPU (paint, fogged); keep the two in step.
//
// phong:specialise-lights
// The marker line above asks the renderer to specialise this shader for each object's lights,
// as it does phong.fs (see there): PHONG_LIGHTS lists one LIGHT(...) per light, and with
// PHONG_FLAT_INPUTS paint.vs hands the values over in flat varyings. PHONG_INTEGER_POWER is
// defined too, and unused: paint has no specular term. Without PHONG_LIGHTS the loop below
// reads every light from the uniforms. Both give the same colour.
precision highp float;

const int MAX_LIGHTS = 16;
const int DIRECTIONAL = 0;
const int SPOT = 2;

in vec3 v_posW;
in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;
uniform samplerCube u_cubeTexture;
uniform vec3 u_posCamW;
uniform vec3 u_ambient_color;
uniform float u_ambient_weight;
uniform float u_reflectivity;

uniform int u_numLights;
uniform int u_light_type[MAX_LIGHTS];  // 0 directional, 1 point, 2 spot
uniform vec3 u_pos_dir[MAX_LIGHTS];    // directional: unit direction of travel; else position
uniform vec3 u_color[MAX_LIGHTS];      // diffuse colour
uniform vec3 u_spot_dir[MAX_LIGHTS];   // unit
uniform vec2 u_spot_cos[MAX_LIGHTS];   // cos(inner angle), cos(outer angle)
uniform float u_range[MAX_LIGHTS];     // 0: infinite

uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;

#ifdef PHONG_FLAT_INPUTS
// Copied by paint.vs from the uniforms of the same names.
// (u_posCamW, u_specular_power), (u_ambient_color, u_ambient_weight)
flat in vec4 v_surroundings[2];
#define CAMERA v_surroundings[0].xyz
#define AMBIENT_COLOR v_surroundings[1].xyz
#define AMBIENT_WEIGHT v_surroundings[1].w
// (u_fogColor, u_fogStart), (u_fogRange, u_reflectivity, unused)
flat in vec4 v_fog[2];
#define FOG_COLOR v_fog[0].xyz
#define FOG_START v_fog[0].w
#define FOG_RANGE v_fog[1].x
#define REFLECTIVITY v_fog[1].y
#if PHONG_LIGHT_VECTORS > 0
flat in vec4 v_light[PHONG_LIGHT_VECTORS];
#endif
#else
#define CAMERA u_posCamW
#define AMBIENT_COLOR u_ambient_color
#define AMBIENT_WEIGHT u_ambient_weight
#define FOG_COLOR u_fogColor
#define FOG_START u_fogStart
#define FOG_RANGE u_fogRange
#define REFLECTIVITY u_reflectivity
#endif

out vec4 o_color;

// Adds one light's diffuse term (phong.fs's addLight without the specular), for a fragment with
// unit normal N. The engine sets directions as unit vectors.
void addDiffuse(int type, bool ranged, bool smoothCone, vec3 posDir, float range, vec3 color,
                vec3 spotDir, vec2 spotCos, vec3 N, inout vec3 diffuse) {
  // L, from the light towards the fragment, is toward * scale.
  vec3 toward = posDir;
  float scale = 1.0;
  float distance2 = 0.0;
  if (type != DIRECTIONAL) {
    toward = v_posW - posDir;
    distance2 = dot(toward, toward);
    scale = inversesqrt(distance2);
  }
  float a = 1.0;
  if (type == SPOT) {
    float cosAngle = dot(toward, spotDir) * scale;  // dot(L, spotDir)
    // smoothstep needs edge0 < edge1: a cone with inner == outer has a hard edge.
    a = smoothCone ? smoothstep(spotCos.y, spotCos.x, cosAngle) : step(spotCos.y, cosAngle);
  }
  if (type != DIRECTIONAL && ranged) {
    float f = clamp(1.0 - distance2 / (range * range), 0.0, 1.0);
    a *= f * f;
  }
  diffuse += color * (max(-dot(N, toward) * scale, 0.0) * a);  // dot(N, -L)
}

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = CAMERA - v_posW;
  vec3 V = normalize(toCamera);
  vec3 diffuse = vec3(0.0);
#ifdef PHONG_LIGHTS
#define LIGHT(type, ranged, smoothCone, posDir, range, color, specularColor, spotDir, spotCos) \
  addDiffuse(type, ranged, smoothCone, posDir, range, color, spotDir, spotCos, N, diffuse);
  PHONG_LIGHTS
#else
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) {
    vec2 c = u_spot_cos[i];
    addDiffuse(u_light_type[i], u_range[i] > 0.0, c.x > c.y, u_pos_dir[i], u_range[i], u_color[i],
               u_spot_dir[i], c, N, diffuse);
  }
#endif
  vec4 T = texture(u_texture0, v_uv);
  float w = AMBIENT_WEIGHT;
  vec3 lit = (AMBIENT_COLOR * w + diffuse * (1.0 - w)) * T.rgb;
  vec3 reflection = texture(u_cubeTexture, reflect(-V, N)).rgb;
  vec3 rgb = mix(lit, reflection, REFLECTIVITY);
  // Linear fog: none before u_fogStart, all of it from u_fogStart + u_fogRange on.
  float fog = clamp((length(toCamera) - FOG_START) / FOG_RANGE, 0.0, 1.0);
  o_color = vec4(mix(rgb, FOG_COLOR, fog), T.a);
}
