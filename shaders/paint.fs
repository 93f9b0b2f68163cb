#version 300 es
// Car paint, fragment stage: ambient and diffuse of the lighting model of docs/DESIGN.md, with the
// specular term replaced by the sky's reflection, mixed in by the object's REFLECTIVITY; then
// the scene's linear fog. src/shading/ evaluates the same formulas on the CPU (paint, fogged);
// keep the two in step.
//
// phong:specialise-lights
precision highp float;

#include "lighting.fs.glsl"

in vec3 v_normW;
in vec2 v_uv;

uniform sampler2D u_texture0;
uniform samplerCube u_cubeTexture;
uniform float u_reflectivity;

#ifdef PHONG_FLAT_INPUTS
#define REFLECTIVITY v_fog[1].y  // paint.vs passes it with the fog
#else
#define REFLECTIVITY u_reflectivity
#endif

out vec4 o_color;

void main() {
  vec3 N = normalize(v_normW);
  vec3 toCamera = CAMERA - v_posW;
  vec3 V = normalize(toCamera);
  vec3 diffuse, specular;  // paint has no specular term
  sumLights(N, reflect(V, N), diffuse, specular);
  vec4 T = texture(u_texture0, v_uv);
  vec3 reflection = texture(u_cubeTexture, reflect(-V, N)).rgb;
  vec3 rgb = mix(ambientAndDiffuse(diffuse, T.rgb), reflection, REFLECTIVITY);
  o_color = vec4(fogged(rgb, length(toCamera)), T.a);
}
