#version 300 es
// Glass and water, fragment stage: the sky seen through the surface (refracted, ratio 1 / eta)
// mixed with the sky it reflects by Schlick's Fresnel term, then the scene's linear fog.
// eta is the object's REFRACTION_INDEX. src/shading/ evaluates the same formulas on the CPU
// (glass, fresnel, fogged); keep the two in step.
precision highp float;

in vec3 v_posW;
in vec3 v_normW;

uniform samplerCube u_cubeTexture;
uniform vec3 u_posCamW;
uniform float u_refractionIndex;

#include "fog.fs.glsl"

out vec4 o_color;

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = u_posCamW - v_posW;
  vec3 V = normalize(toCamera);
  float eta = u_refractionIndex;
  vec3 reflected = reflect(-V, N);
  vec3 refracted = refract(-V, N, 1.0 / eta);
  // Schlick: F = F0 + (1 - F0)(1 - cos)^5, F0 = ((eta - 1) / (eta + 1))^2.
  float f0 = (eta - 1.0) / (eta + 1.0);
  f0 *= f0;
  float c = 1.0 - max(dot(N, V), 0.0);
  float c2 = c * c;
  float F = f0 + (1.0 - f0) * (c2 * c2 * c);
  // refract gives 0 past the critical angle (only where eta < 1): all of it is reflected.
  if (refracted == vec3(0.0)) {
    refracted = reflected;
    F = 1.0;
  }
  vec3 rgb = mix(texture(u_cubeTexture, refracted).rgb, texture(u_cubeTexture, reflected).rgb, F);
  o_color = vec4(fogged(rgb, length(toCamera)), 1.0);
}
