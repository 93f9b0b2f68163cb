#version 300 es
// A copy; into a target half the size, bilinear filtering averages 2x2 texels.
precision highp float;

uniform sampler2D u_texture0;
in vec2 v_uv;
out vec4 fragColor;

void main() { fragColor = vec4(texture(u_texture0, v_uv).rgb, 1.0); }
