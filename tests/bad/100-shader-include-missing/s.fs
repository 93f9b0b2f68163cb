#version 300 es
precision highp float;
#include "common.glsl"
out vec4 o_color;
void main() { o_color = tint(); }
