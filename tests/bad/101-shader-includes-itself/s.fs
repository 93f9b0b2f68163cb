#version 300 es
precision highp float;
#include "a.glsl"
out vec4 o_color;
void main() { o_color = tint(); }
