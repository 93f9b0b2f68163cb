#version 300 es
// A smaller copy (the target a quarter the size, or half): 4 bilinear fetches average the 4x4
// (2x2) texels under each texel; of each, only what is brighter than u_threshold (0: all).
precision highp float;

uniform sampler2D u_texture0;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_threshold;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec2 d = 0.25 * u_resolution.zw;
  vec3 c = 0.25 * (texture(u_texture0, v_uv + vec2(-d.x, -d.y)).rgb +
                   texture(u_texture0, v_uv + vec2(d.x, -d.y)).rgb +
                   texture(u_texture0, v_uv + vec2(-d.x, d.y)).rgb +
                   texture(u_texture0, v_uv + vec2(d.x, d.y)).rgb);
  float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
  float keep = u_threshold > 0.0 ? max(luminance - u_threshold, 0.0) / max(luminance, 1e-4) : 1.0;
  fragColor = vec4(c * keep, 1.0);
}
