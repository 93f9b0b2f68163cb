#version 300 es
// The mirror, fragment stage: the sky's reflection only, texture(cube, reflect(-V, N)) in world
// space, then the scene's linear fog. src/shading/ evaluates the same formulas on the CPU
// (mirror, fogged); keep the two in step.
precision highp float;

in vec3 v_posW;
in vec3 v_normW;

uniform samplerCube u_cubeTexture;
uniform vec3 u_posCamW;

#include "fog.fs.glsl"

out vec4 o_color;

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = u_posCamW - v_posW;
  vec3 V = normalize(toCamera);
  vec3 reflection = texture(u_cubeTexture, reflect(-V, N)).rgb;
  o_color = vec4(fogged(reflection, length(toCamera)), 1.0);
}
