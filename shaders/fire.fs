#version 300 es
// Fire, fragment stage: the course's uv displacement. A displacement map scrolled along v with
// time moves the lookup of the fire's colour by up to u_dMax (the object's FIRE_DMAX); an alpha
// mask, read where the fragment is (not displaced), keeps the flame's outline still while its
// inside flickers. Unlit; meant to be blended (STATES with BLEND), then the scene's linear fog.
// src/shading/effects.h evaluates the same formulas (fireTexel); docs/EFFECTS.md gives them.
precision highp float;

in vec3 v_posW;
in vec2 v_uv;

uniform sampler2D u_texture0;  // the fire's colour, with its alpha
uniform sampler2D u_texture1;  // the displacement map: r, g move u, v
uniform sampler2D u_texture2;  // the alpha mask: r
uniform float u_time;          // seconds
uniform float u_dMax;          // FIRE_DMAX, default 0.1
uniform vec3 u_posCamW;

#include "fog.fs.glsl"

out vec4 o_color;

void main() {
  vec2 disp = texture(u_texture1, vec2(v_uv.x, v_uv.y + u_time)).rg;
  vec2 offset = (2.0 * disp - 1.0) * u_dMax;
  vec4 colour = texture(u_texture0, v_uv + offset);
  float alpha = colour.a * texture(u_texture2, v_uv).r;
  o_color = vec4(fogged(colour.rgb, distance(u_posCamW, v_posW)), alpha);
}
