#version 300 es
// Phong lighting, fragment stage: the lighting model of docs/DESIGN.md, in world space, then the
// scene's linear fog (lighting.fs.glsl, which also says what the marker line below asks for).
//
// phong:specialise-lights
precision highp float;

#include "lighting.fs.glsl"

in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;

out vec4 o_color;

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = CAMERA - v_posW;
  vec3 V = normalize(toCamera);
  vec3 diffuse, specular;
  sumLights(N, reflect(V, N), diffuse, specular);
  vec4 T = texture(u_texture0, v_uv);
  // Ambient and diffuse tint the texture, specular does not; the framebuffer clamps, no gamma.
  vec3 lit = ambientAndDiffuse(diffuse, T.rgb) + specular;
  o_color = vec4(fogged(lit, length(toCamera)), T.a);
}
