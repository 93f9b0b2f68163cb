#version 300 es
// A smaller copy (the target a quarter the size, or half): 4 bilinear fetches average the 4x4
// (2x2) texels under each texel.
precision highp float;

uniform sampler2D u_texture0;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
in vec2 v_uv;
out vec4 fragColor;

#include "post_box.fs.glsl"

void main() {
  fragColor = vec4(boxMean(u_texture0, v_uv, 0.25 * u_resolution.zw), 1.0);
}
