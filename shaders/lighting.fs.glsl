// docs/DESIGN.md's lighting model for the fragment stage of the engine's lit shaders (phong.fs,
// paint.fs, normalmap.fs include it): the object's lights and the scene's ambient and linear
// fog (fog.fs.glsl). src/shading/ evaluates the same formulas on the CPU (shade, fogged); keep
// them in step.
//
// A fragment shader with the line "// phong:specialise-lights" is compiled by the renderer once
// per light signature of the objects drawn with it (Renderer::create, lightDefines). After the
// #version line of both stages it then defines:
//   PHONG_LIGHTS: one entry per light of the object, in order,
//     LIGHT(type, ranged, smoothCone, posDir, invRange2, color, specularColor, spotDir, spotCos)
//     with constants type (0 directional, 1 point, 2 spot), ranged (RANGE > 0) and smoothCone
//     (inner > outer), and the light's values, each a constant, a uniform, or a flat input;
//   PHONG_INTEGER_POWER: the object's SPECULAR_POWER, where it is a whole number up to 255;
//   PHONG_FLAT_INPUTS, PHONG_LIGHT_VECTORS, PHONG_PASS_LIGHTS: where the vertex shader is one
//     that copies the uniforms into flat varyings (lighting.vs.glsl's passLighting).
//   PHONG_SHADOW_MAPS n: the maps the object's shadowed lights read (shadows.fs.glsl), their
//     squares PHONG_SHADOW_RECTS and PHONG_SHADOW_LAYERS; such a light is LIGHT_SHADOWED(first
//     map, taps a side, first v_shadow or -1, then LIGHT's arguments); PHONG_SHADOW_VARYINGS and
//     PHONG_PASS_SHADOWS: the v_shadow the vertex stage computes (lighting.vs.glsl);
//   PHONG_CLUSTERED ivec3(tiles x, tiles y, slices): the object also takes the lights of the
//     cluster (src/shading/light_clusters.h) its fragment falls in, read from a texture, and
//     with PHONG_LIGHT_MASK only those of them it lists (src/gpu/clustered_lights.h); of its
//     three lists, those PHONG_CLUSTER_LIST0..2 name.
// So each light costs only its own maths: no loop, no indexing, no branch on its type, and on
// llvmpipe, where a uniform read in this stage is slow, no uniform read. Without PHONG_LIGHTS
// (the shader as written, which the renderer also builds, for its messages and for objects
// whose variant failed to build) sumLights reads every light from the uniforms. Both give the
// same colour, but for shadows: only a specialised program reads the maps.
//
// Expects the inputs v_posW (world position) and, from the includer, the fragment's normal.

const int MAX_LIGHTS = 16;
const int DIRECTIONAL = 0;
const int POINT = 1;
const int SPOT = 2;

in vec3 v_posW;

uniform vec3 u_posCamW;
uniform vec3 u_ambient_color;
uniform float u_ambient_weight;
uniform float u_specular_power;

uniform int u_numLights;
uniform int u_light_type[MAX_LIGHTS];      // 0 directional, 1 point, 2 spot
uniform vec3 u_pos_dir[MAX_LIGHTS];        // directional: unit direction of travel; else position
uniform vec3 u_color[MAX_LIGHTS];          // diffuse colour
uniform vec3 u_specular_color[MAX_LIGHTS];
uniform vec3 u_spot_dir[MAX_LIGHTS];       // unit
uniform vec2 u_spot_cos[MAX_LIGHTS];       // cos(inner angle), cos(outer angle)
uniform float u_range[MAX_LIGHTS];         // 0: infinite

#ifdef PHONG_FLAT_INPUTS
// Copied by lighting.vs.glsl from the uniforms of the same names.
// (u_posCamW, u_specular_power), (u_ambient_color, u_ambient_weight)
flat in vec4 v_surroundings[2];
#define CAMERA v_surroundings[0].xyz
#define SPECULAR_POWER v_surroundings[0].w
#define AMBIENT_COLOR v_surroundings[1].xyz
#define AMBIENT_WEIGHT v_surroundings[1].w
// (u_fogColor, u_fogStart), (u_fogRange, the includer's extra value, unused)
flat in vec4 v_fog[2];
#define FOG_COLOR v_fog[0].xyz
#define FOG_START v_fog[0].w
#define FOG_RANGE v_fog[1].x
#if PHONG_LIGHT_VECTORS > 0
flat in vec4 v_light[PHONG_LIGHT_VECTORS];
#endif
#else
#define CAMERA u_posCamW
#define SPECULAR_POWER u_specular_power
#define AMBIENT_COLOR u_ambient_color
#define AMBIENT_WEIGHT u_ambient_weight
#endif

#include "fog.fs.glsl"

// pow(x, SPECULAR_POWER). With PHONG_INTEGER_POWER by repeated squaring, keeping the factors
// the power's bits ask for (the tests are constant and fold away): a few multiplications
// instead of an exp2 and a log2.
float specularPow(float x) {
#ifdef PHONG_INTEGER_POWER
  float r = 1.0;
  // clang-format off
#define PHONG_FACTOR(bit)                           \
  if ((PHONG_INTEGER_POWER / bit) % 2 == 1) r *= x; \
  x *= x;
  PHONG_FACTOR(1) PHONG_FACTOR(2) PHONG_FACTOR(4) PHONG_FACTOR(8)
  PHONG_FACTOR(16) PHONG_FACTOR(32) PHONG_FACTOR(64) PHONG_FACTOR(128)
  // clang-format on
  return r;
#else
  return pow(x, SPECULAR_POWER);
#endif
}

// Adds one light's diffuse and specular terms, for a fragment with unit normal N and
// R = reflect(V, N), V its unit view vector. The engine sets directions as unit vectors; the
// range falloff takes 1/RANGE^2.
void addLight(int type, bool ranged, bool smoothCone, vec3 posDir, float inverseRange2,
              vec3 color, vec3 specularColor, vec3 spotDir, vec2 spotCos, vec3 N, vec3 R,
              inout vec3 diffuse, inout vec3 specular) {
  // L, the incident direction from the light towards the fragment, is toward * scale; the dot
  // products take `toward` and are scaled afterwards, which saves normalising it.
  vec3 toward = posDir;
  float scale = 1.0;
  float distance2 = 0.0;
  if (type != DIRECTIONAL) {
    toward = v_posW - posDir;
    distance2 = dot(toward, toward);
    scale = inversesqrt(distance2);
  }
  float lambert = -dot(N, toward) * scale;  // dot(N, -L)
  // dot(reflect(L, N), V) = dot(L, reflect(V, N)): both are dot(L, V) - 2 dot(N, L) dot(N, V).
  float RdotV = dot(toward, R) * scale;

  // The spot cone and the range falloff scale both terms.
  float a = 1.0;
  if (type == SPOT) {
    float cosAngle = dot(toward, spotDir) * scale;  // dot(L, spotDir)
    // smoothstep needs edge0 < edge1: a cone with inner == outer has a hard edge.
    a = smoothCone ? smoothstep(spotCos.y, spotCos.x, cosAngle) : step(spotCos.y, cosAngle);
  }
  if (type != DIRECTIONAL && ranged) {
    // (distance / range)^2, without the square root.
    float f = clamp(1.0 - distance2 * inverseRange2, 0.0, 1.0);
    a *= f * f;
  }

  // A face turned away (lambert <= 0) gets neither term.
  diffuse += color * (max(lambert, 0.0) * a);
  specular += specularColor * ((lambert > 0.0 ? specularPow(max(RdotV, 0.0)) : 0.0) * a);
}

#ifdef PHONG_SHADOW_MAPS
#include "shadows.fs.glsl"

// addLight, with what reaches the fragment of the light through its shadow maps.
void addShadowedLight(int first, int taps, int slot, int type, bool ranged, bool smoothCone,
                      vec3 posDir, float inverseRange2, vec3 color, vec3 specularColor,
                      vec3 spotDir, vec2 spotCos, vec3 N, vec3 R, inout vec3 diffuse,
                      inout vec3 specular) {
  vec3 d = vec3(0.0), s = vec3(0.0);
  addLight(type, ranged, smoothCone, posDir, inverseRange2, color, specularColor, spotDir, spotCos,
           N, R, d, s);
  if (d.r + d.g + d.b + s.r + s.g + s.b > 0.0) {
    float visible = shadowVisibility(first, taps, slot, type, posDir, N);
    d *= visible;
    s *= visible;
  }
  diffuse += d;
  specular += s;
}
#endif

#ifdef PHONG_CLUSTERED
// A fragment stage's int is mediump unless it says otherwise: 16 bits may not reach the lists'
// last entries.
precision highp int;
// Rows of this many texels (clustered_lights.h's kTextureWidth).
const int CLUSTER_ROW = 1024;
// A texel per cluster: where each of its three lists starts, and where they end. Then the
// lists, each light's texels in it, floats as bits (clustered_lights.cpp): point lights whose
// specular colour is their colour (position, 1/RANGE^2 or 0 without one), (colour, its index
// for the mask); other point and directional lights (position or direction, 1/RANGE^2 or 0),
// (colour, index | 1 << 31 for a directional one), (specular colour, -); spot lights (position,
// 1/RANGE^2 or 0), (colour, index), (specular colour, cos(outer)), (spot direction, cos(inner)).
uniform highp usampler2D u_clusterLists;
uniform mat4 u_clusterView;
uniform vec4 u_clusterFrame;  // 1/tan(half fov x), 1/tan(half fov y), first depth, slices/ln(range)
#ifdef PHONG_LIGHT_MASK
uniform highp usampler2D u_lightMask;  // a row per 1024 cluster lights; 0 where not listed
uniform int u_lightMaskRow;
#endif

uvec4 listTexel(int i) {
  uint u = uint(i);
  return texelFetch(u_clusterLists, ivec2(u % uint(CLUSTER_ROW), u / uint(CLUSTER_ROW)), 0);
}

// The cluster of the fragment, as clusterOfViewPoint computes it.
int fragmentCluster() {
  const ivec3 grid = PHONG_CLUSTERED;
  vec3 p = (u_clusterView * vec4(v_posW, 1.0)).xyz;
  float depth = max(-p.z, u_clusterFrame.z);
  vec2 ndc = p.xy / depth * u_clusterFrame.xy;
  ivec2 tile = clamp(ivec2(floor((ndc + 1.0) * 0.5 * vec2(grid.xy))), ivec2(0), grid.xy - 1);
  int slice = clamp(int(floor(log(depth / u_clusterFrame.z) * u_clusterFrame.w)), 0, grid.z - 1);
  return (slice * grid.y + tile.y) * grid.x + tile.x;
}

// Whether the object lists the light whose second texel is `b`.
bool listed(uvec4 b) {
#ifdef PHONG_LIGHT_MASK
  uint k = b.w & 0x7fffffffu;
  uint row = uint(CLUSTER_ROW);
  return texelFetch(u_lightMask, ivec2(k % row, uint(u_lightMaskRow) + k / row), 0).r != 0u;
#else
  return true;
#endif
}

void addClusterLights(vec3 N, vec3 R, inout vec3 diffuse, inout vec3 specular) {
  uvec4 lists = listTexel(fragmentCluster());
#ifdef PHONG_CLUSTER_LIST0
  for (int i = int(lists.x); i < int(lists.y); i += 2) {
    uvec4 b = listTexel(i + 1);
    if (!listed(b)) continue;
    vec4 a = uintBitsToFloat(listTexel(i));
    vec3 color = uintBitsToFloat(b.xyz);
    addLight(POINT, true, false, a.xyz, a.w, color, color, vec3(0.0), vec2(0.0), N, R, diffuse,
             specular);
  }
#endif
#ifdef PHONG_CLUSTER_LIST1
  for (int i = int(lists.y); i < int(lists.z); i += 3) {
    uvec4 b = listTexel(i + 1);
    if (!listed(b)) continue;
    vec4 a = uintBitsToFloat(listTexel(i));
    vec3 color = uintBitsToFloat(b.xyz), specularColor = uintBitsToFloat(listTexel(i + 2).xyz);
    addLight(b.w >= 0x80000000u ? DIRECTIONAL : POINT, true, false, a.xyz, a.w, color,
             specularColor, vec3(0.0), vec2(0.0), N, R, diffuse, specular);
  }
#endif
#ifdef PHONG_CLUSTER_LIST2
  for (int i = int(lists.z); i < int(lists.w); i += 4) {
    uvec4 b = listTexel(i + 1);
    if (!listed(b)) continue;
    vec4 a = uintBitsToFloat(listTexel(i)), c = uintBitsToFloat(listTexel(i + 2)),
         d = uintBitsToFloat(listTexel(i + 3));
    addLight(SPOT, true, d.w > c.w, a.xyz, a.w, uintBitsToFloat(b.xyz), c.rgb, d.xyz,
             vec2(d.w, c.w), N, R, diffuse, specular);
  }
#endif
}
#endif

// The sums of the object's lights' diffuse and specular terms at a fragment with unit normal N
// and R = reflect(V, N). A shader that uses only the diffuse sum costs no specular maths: the
// compiler drops what is never read.
void sumLights(vec3 N, vec3 R, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
#ifdef PHONG_LIGHTS
#define LIGHT(type, ranged, smoothCone, posDir, invRange2, color, specularColor, spotDir, spotCos) \
  addLight(type, ranged, smoothCone, posDir, invRange2, color, specularColor, spotDir, spotCos, N, \
           R, diffuse, specular);
#ifdef PHONG_SHADOW_MAPS
#define LIGHT_SHADOWED(first, taps, slot, type, ranged, smoothCone, posDir, invRange2, color,   \
                       specularColor, spotDir, spotCos)                                        \
  addShadowedLight(first, taps, slot, type, ranged, smoothCone, posDir, invRange2, color,       \
                   specularColor, spotDir, spotCos, N, R, diffuse, specular);
#endif
  PHONG_LIGHTS
#ifdef PHONG_CLUSTERED
  addClusterLights(N, R, diffuse, specular);
#endif
#else
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) {
    vec2 c = u_spot_cos[i];
    float r = u_range[i];
    addLight(u_light_type[i], r > 0.0, c.x > c.y, u_pos_dir[i], 1.0 / (r * r), u_color[i],
             u_specular_color[i], u_spot_dir[i], c, N, R, diffuse, specular);
  }
#endif
}

// The ambient and diffuse light on a texel of colour `texel`: (ambient w + diffuse (1 - w)).
vec3 ambientAndDiffuse(vec3 diffuse, vec3 texel) {
  float w = AMBIENT_WEIGHT;
  return (AMBIENT_COLOR * w + diffuse * (1.0 - w)) * texel;
}
