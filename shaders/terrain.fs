#version 300 es
// The course's terrain, fragment stage: three ground textures tiled by u_tilingFactor, mixed by
// the blend map's r, g, b weights; lit with ambient + diffuse only (rough ground: no specular),
// with the lights of phong.fs; then the scene's linear fog. src/shading/ evaluates the same
// formulas on the CPU (terrainTexel, shade without specular, fogged); keep the two in step.
precision highp float;

const int MAX_LIGHTS = 16;
const int DIRECTIONAL = 0;
const int SPOT = 2;

in vec3 v_posW;
in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;  // the blend map, over the whole terrain (not tiled)
uniform sampler2D u_texture1;  // weighted by the blend map's red
uniform sampler2D u_texture2;  // ... green
uniform sampler2D u_texture3;  // ... blue
uniform float u_tilingFactor;
uniform vec3 u_posCamW;
uniform vec3 u_ambient_color;
uniform float u_ambient_weight;

uniform int u_numLights;
uniform int u_light_type[MAX_LIGHTS];      // 0 directional, 1 point, 2 spot
uniform vec3 u_pos_dir[MAX_LIGHTS];        // directional: the direction light travels; else its position
uniform vec3 u_color[MAX_LIGHTS];          // diffuse colour
uniform vec3 u_spot_dir[MAX_LIGHTS];
uniform vec2 u_spot_cos[MAX_LIGHTS];       // cos(inner angle), cos(outer angle)
uniform float u_range[MAX_LIGHTS];         // 0: infinite

uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;

out vec4 o_color;

// Incident direction L, from the light towards the fragment.
vec3 lightDirection(int i) {
  if (u_light_type[i] == DIRECTIONAL) return normalize(u_pos_dir[i]);
  return normalize(v_posW - u_pos_dir[i]);
}

// The spot cone and the range falloff; 1 where neither applies.
float attenuation(int i, vec3 L) {
  float a = 1.0;
  if (u_light_type[i] == SPOT) {
    vec2 c = u_spot_cos[i];
    float cosAngle = dot(L, normalize(u_spot_dir[i]));
    a *= c.x > c.y ? smoothstep(c.y, c.x, cosAngle) : step(c.y, cosAngle);
  }
  if (u_light_type[i] != DIRECTIONAL && u_range[i] > 0.0) {
    float d = distance(v_posW, u_pos_dir[i]) / u_range[i];
    float f = clamp(1.0 - d * d, 0.0, 1.0);
    a *= f * f;
  }
  return a;
}

// (r T1 + g T2 + b T3) / (r + g + b); opaque black where the blend map is black.
vec4 terrainTexel(vec3 blend, vec4 t1, vec4 t2, vec4 t3) {
  float sum = blend.r + blend.g + blend.b;
  if (sum <= 0.0) return vec4(0.0, 0.0, 0.0, 1.0);
  return (blend.r * t1 + blend.g * t2 + blend.b * t3) / sum;
}

void main() {
  vec3 N = normalize(v_normW);
  vec3 diffuse = vec3(0.0);
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) {
    vec3 L = lightDirection(i);
    float lambert = dot(N, -L);
    if (lambert <= 0.0) continue;
    diffuse += u_color[i] * lambert * attenuation(i, L);
  }
  vec2 tiled = v_uv * u_tilingFactor;
  vec4 T = terrainTexel(texture(u_texture0, v_uv).rgb, texture(u_texture1, tiled),
                        texture(u_texture2, tiled), texture(u_texture3, tiled));
  float w = u_ambient_weight;
  vec3 lit = (u_ambient_color * w + diffuse * (1.0 - w)) * T.rgb;
  // Linear fog: none before u_fogStart, all of it from u_fogStart + u_fogRange on.
  float fog = clamp((distance(u_posCamW, v_posW) - u_fogStart) / u_fogRange, 0.0, 1.0);
  o_color = vec4(mix(lit, u_fogColor, fog), T.a);
}
