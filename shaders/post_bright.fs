#version 300 es
// bloom's bright parts at an eighth of the size: each texel the mean of its four quadrants (4x4
// texels of the input each, from 4 bilinear fetches), each quadrant keeping only what is
// brighter than u_threshold.
precision highp float;

uniform sampler2D u_texture0;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_threshold;
in vec2 v_uv;
out vec4 fragColor;

#include "post_box.fs.glsl"

vec3 bright(vec2 centre, vec2 d) {
  vec3 c = boxMean(u_texture0, centre, d);
  float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
  return c * (max(luminance - u_threshold, 0.0) / max(luminance, 1e-4));
}

void main() {
  vec2 q = 0.25 * u_resolution.zw, d = 0.125 * u_resolution.zw;
  fragColor = vec4(0.25 * (bright(v_uv + vec2(-q.x, -q.y), d) + bright(v_uv + vec2(q.x, -q.y), d) +
                           bright(v_uv + vec2(-q.x, q.y), d) + bright(v_uv + vec2(q.x, q.y), d)),
                   1.0);
}
