#version 300 es
// Normal-mapped Phong, fragment stage: the lighting model of DESIGN.md, in world space, as
// phong.fs computes it, with the normal read from a tangent-space normal map (u_texture1,
// rgb * 2 - 1) and turned into world space by the tangent frame; then the scene's linear fog.
// src/shading/ evaluates the same formulas (normalMapNormal in effects.h, shade, fogged); keep
// the three in step. docs/EFFECTS.md gives them.
precision highp float;

const int MAX_LIGHTS = 16;
const int DIRECTIONAL = 0;
const int POINT = 1;
const int SPOT = 2;

in vec3 v_posW;
in vec3 v_normW;
in vec3 v_tangentW;
in vec3 v_binormW;
in vec2 v_uv;

uniform sampler2D u_texture0;  // the colour
uniform sampler2D u_texture1;  // the normal map, tangent space: x along u, y along v, z out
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

uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;

out vec4 o_color;

// Adds one light's diffuse and specular terms, for a fragment with unit normal N and
// R = reflect(V, N), V its unit view vector. The engine sets directions as unit vectors.
void addLight(int type, bool ranged, bool smoothCone, vec3 posDir, float range, vec3 color,
              vec3 specularColor, vec3 spotDir, vec2 spotCos, vec3 N, vec3 R,
              inout vec3 diffuse, inout vec3 specular) {
  // L, the incident direction from the light towards the fragment, is toward * scale.
  vec3 toward = posDir;
  float scale = 1.0;
  float distance2 = 0.0;
  if (type != DIRECTIONAL) {
    toward = v_posW - posDir;
    distance2 = dot(toward, toward);
    scale = inversesqrt(distance2);
  }
  float lambert = -dot(N, toward) * scale;  // dot(N, -L)
  // dot(reflect(L, N), V) = dot(L, reflect(V, N)).
  float RdotV = dot(toward, R) * scale;

  // The spot cone and the range falloff scale both terms.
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

  // A face turned away (lambert <= 0) gets neither term.
  diffuse += color * (max(lambert, 0.0) * a);
  specular += specularColor * ((lambert > 0.0 ? pow(max(RdotV, 0.0), u_specular_power) : 0.0) * a);
}

void main() {
  // The mapped normal: mat3(T, B, N) * (2 rgb - 1), each of T, B, N normalised first.
  mat3 tbn = mat3(normalize(v_tangentW), normalize(v_binormW), normalize(v_normW));
  vec3 N = normalize(tbn * (texture(u_texture1, v_uv).rgb * 2.0 - 1.0));
  vec3 V = normalize(u_posCamW - v_posW);
  vec3 R = reflect(V, N);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) {
    vec2 c = u_spot_cos[i];
    addLight(u_light_type[i], u_range[i] > 0.0, c.x > c.y, u_pos_dir[i], u_range[i], u_color[i],
             u_specular_color[i], u_spot_dir[i], c, N, R, diffuse, specular);
  }
  vec4 T = texture(u_texture0, v_uv);
  float w = u_ambient_weight;
  // Ambient and diffuse tint the texture, specular does not; the framebuffer clamps, no gamma.
  vec3 lit = (u_ambient_color * w + diffuse * (1.0 - w)) * T.rgb + specular;
  // Linear fog: none before u_fogStart, all of it from u_fogStart + u_fogRange on.
  float fog = clamp((distance(u_posCamW, v_posW) - u_fogStart) / u_fogRange, 0.0, 1.0);
  o_color = vec4(mix(lit, u_fogColor, fog), T.a);
}
