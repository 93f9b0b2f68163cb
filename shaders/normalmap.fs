#version 300 es
// Normal-mapped Phong, fragment stage: the lighting model of docs/DESIGN.md, in world space, as
// phong.fs computes it, with the normal read from a tangent-space normal map (u_texture1,
// rgb * 2 - 1) and turned into world space by the tangent frame; then the scene's linear fog.
// src/shading/ evaluates the same formulas (normalMapNormal in effects.h, shade, fogged); keep
// the three in step. docs/EFFECTS.md gives them.
//
// phong:specialise-lights
precision highp float;

#include "lighting.fs.glsl"

in vec3 v_normW;
in vec2 v_uv;
in vec3 v_tangentW;
in vec3 v_binormW;

uniform sampler2D u_texture0;  // the colour
uniform sampler2D u_texture1;  // the normal map, tangent space: x along u, y along v, z out

out vec4 o_color;

void main() {
  // The mapped normal: mat3(T, B, N) * (2 rgb - 1), each of T, B, N normalised first.
  mat3 tbn = mat3(normalize(v_tangentW), normalize(v_binormW), normalize(v_normW));
  vec3 N = normalize(tbn * (texture(u_texture1, v_uv).rgb * 2.0 - 1.0));
  vec3 toCamera = CAMERA - v_posW;
  vec3 V = normalize(toCamera);
  vec3 diffuse, specular;
  sumLights(N, reflect(V, N), diffuse, specular);
  vec4 T = texture(u_texture0, v_uv);
  vec3 lit = ambientAndDiffuse(diffuse, T.rgb) + specular;
  o_color = vec4(fogged(lit, length(toCamera)), T.a);
}
