#version 300 es
// The mirror, fragment stage: the sky's reflection only, texture(cube, reflect(-V, N)) in world
// space, then the scene's linear fog. src/shading/ evaluates the same formulas on the CPU
// (mirror, fogged); keep the two in step.
precision highp float;

in vec3 v_posW;
in vec3 v_normW;

uniform samplerCube u_cubeTexture;
uniform vec3 u_posCamW;

uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;

out vec4 o_color;

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = u_posCamW - v_posW;
  vec3 V = normalize(toCamera);
  vec3 reflection = texture(u_cubeTexture, reflect(-V, N)).rgb;
  // Linear fog: none before u_fogStart, all of it from u_fogStart + u_fogRange on.
  float fog = clamp((length(toCamera) - u_fogStart) / u_fogRange, 0.0, 1.0);
  o_color = vec4(mix(reflection, u_fogColor, fog), 1.0);
}
