#version 300 es
// The course's terrain, fragment stage: three ground textures tiled by u_tilingFactor, mixed by
// the blend map's r, g, b weights; lit with ambient + diffuse only (rough ground: no specular),
// with the lights of lighting.fs.glsl; then the scene's linear fog. src/shading/ evaluates the
// same formulas on the CPU (terrainTexel, shade without specular, fogged); keep them in step.
//
// phong:specialise-lights
precision highp float;

#include "lighting.fs.glsl"

in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;  // the blend map, over the whole terrain (not tiled)
uniform sampler2D u_texture1;  // weighted by the blend map's red
uniform sampler2D u_texture2;  // ... green
uniform sampler2D u_texture3;  // ... blue
uniform float u_tilingFactor;

out vec4 o_color;

// (r T1 + g T2 + b T3) / (r + g + b); opaque black where the blend map is black.
vec4 terrainTexel(vec3 blend, vec4 t1, vec4 t2, vec4 t3) {
  float sum = blend.r + blend.g + blend.b;
  if (sum <= 0.0) return vec4(0.0, 0.0, 0.0, 1.0);
  return (blend.r * t1 + blend.g * t2 + blend.b * t3) / sum;
}

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = CAMERA - v_posW;
  vec3 diffuse, specular;  // rough ground: no specular term
  sumLights(N, reflect(normalize(toCamera), N), diffuse, specular);
  vec2 tiled = v_uv * u_tilingFactor;
  vec4 T = terrainTexel(texture(u_texture0, v_uv).rgb, texture(u_texture1, tiled),
                        texture(u_texture2, tiled), texture(u_texture3, tiled));
  o_color = vec4(fogged(ambientAndDiffuse(diffuse, T.rgb), length(toCamera)), T.a);
}
