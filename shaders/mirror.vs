#version 300 es
// The mirror, vertex stage: world-space position and normal (surface.vs.glsl).
precision highp float;

#include "surface.vs.glsl"
