#version 300 es
// Car paint, fragment stage: ambient and diffuse of the lighting model of DESIGN.md (the lights
// of phong.fs, read from the uniforms), with the specular term replaced by the sky's reflection,
// mixed in by the object's REFLECTIVITY; then the scene's linear fog. src/shading/ evaluates the
// same formulas on the CPU (paint, fogged); keep the two in step.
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

out vec4 o_color;

// One light's diffuse term for a fragment with unit normal N (phong.fs's addLight without the
// specular).
vec3 diffuseOf(int i, vec3 N) {
  vec3 L = u_pos_dir[i];  // from the light towards the fragment
  float distance2 = 0.0;
  if (u_light_type[i] != DIRECTIONAL) {
    vec3 toward = v_posW - u_pos_dir[i];
    distance2 = dot(toward, toward);
    L = toward * inversesqrt(distance2);
  }
  float a = 1.0;
  if (u_light_type[i] == SPOT) {
    vec2 c = u_spot_cos[i];
    float cosAngle = dot(L, u_spot_dir[i]);
    // smoothstep needs edge0 < edge1: a cone with inner == outer has a hard edge.
    a = c.x > c.y ? smoothstep(c.y, c.x, cosAngle) : step(c.y, cosAngle);
  }
  float range = u_range[i];
  if (u_light_type[i] != DIRECTIONAL && range > 0.0) {
    float f = clamp(1.0 - distance2 / (range * range), 0.0, 1.0);
    a *= f * f;
  }
  return u_color[i] * (max(dot(N, -L), 0.0) * a);
}

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = u_posCamW - v_posW;
  vec3 V = normalize(toCamera);
  vec3 diffuse = vec3(0.0);
  for (int i = 0; i < u_numLights && i < MAX_LIGHTS; ++i) diffuse += diffuseOf(i, N);
  vec4 T = texture(u_texture0, v_uv);
  float w = u_ambient_weight;
  vec3 lit = (u_ambient_color * w + diffuse * (1.0 - w)) * T.rgb;
  vec3 reflection = texture(u_cubeTexture, reflect(-V, N)).rgb;
  vec3 rgb = mix(lit, reflection, u_reflectivity);
  // Linear fog: none before u_fogStart, all of it from u_fogStart + u_fogRange on.
  float fog = clamp((length(toCamera) - u_fogStart) / u_fogRange, 0.0, 1.0);
  o_color = vec4(mix(rgb, u_fogColor, fog), T.a);
}
