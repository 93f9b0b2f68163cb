#version 300 es
// Phong lighting, fragment stage: the lighting model of DESIGN.md, in world
// space. src/shading/ evaluates the same formulas on the CPU; keep the two in step.
precision highp float;

const int MAX_LIGHTS = 16;
const int DIRECTIONAL = 0;
const int SPOT = 2;

in vec3 v_posW;
in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;
uniform vec3 u_posCamW;
uniform vec3 u_ambient_color;
uniform float u_ambient_weight;
uniform float u_specular_power;

uniform int u_numLights;
uniform int u_light_type[MAX_LIGHTS];      // 0 directional, 1 point, 2 spot
uniform vec3 u_pos_dir[MAX_LIGHTS];        // directional: the direction light travels; else its position
uniform vec3 u_color[MAX_LIGHTS];          // diffuse colour
uniform vec3 u_specular_color[MAX_LIGHTS];
uniform vec3 u_spot_dir[MAX_LIGHTS];
uniform vec2 u_spot_cos[MAX_LIGHTS];       // cos(inner angle), cos(outer angle)
uniform float u_range[MAX_LIGHTS];         // 0: infinite

out vec4 o_color;

// Incident direction L, from the light towards the fragment.
vec3 lightDirection(int i) {
  if (u_light_type[i] == DIRECTIONAL) return normalize(u_pos_dir[i]);
  return normalize(v_posW - u_pos_dir[i]);
}

// The spot cone and the range falloff, which scale both terms; 1 where neither applies.
float attenuation(int i, vec3 L) {
  float a = 1.0;
  if (u_light_type[i] == SPOT) {
    vec2 c = u_spot_cos[i];
    float cosAngle = dot(L, normalize(u_spot_dir[i]));
    // smoothstep needs edge0 < edge1: a cone with inner == outer has a hard edge.
    a *= c.x > c.y ? smoothstep(c.y, c.x, cosAngle) : step(c.y, cosAngle);
  }
  if (u_light_type[i] != DIRECTIONAL && u_range[i] > 0.0) {
    float d = distance(v_posW, u_pos_dir[i]) / u_range[i];
    float f = clamp(1.0 - d * d, 0.0, 1.0);
    a *= f * f;
  }
  return a;
}

void main() {
  vec3 N = normalize(v_normW);
  vec3 V = normalize(u_posCamW - v_posW);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) {
    vec3 L = lightDirection(i);
    float lambert = dot(N, -L);
    if (lambert <= 0.0) continue;  // a face turned away gets neither term
    float a = attenuation(i, L);
    diffuse += u_color[i] * lambert * a;
    specular += u_specular_color[i] * pow(max(dot(reflect(L, N), V), 0.0), u_specular_power) * a;
  }
  vec4 T = texture(u_texture0, v_uv);
  float w = u_ambient_weight;
  // Ambient and diffuse tint the texture, specular does not; the framebuffer clamps, no gamma.
  o_color = vec4((u_ambient_color * w + diffuse * (1.0 - w)) * T.rgb + specular, T.a);
}
