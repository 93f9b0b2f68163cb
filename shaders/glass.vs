#version 300 es
// Glass and water, vertex stage: world-space position and normal (surface.vs.glsl).
precision highp float;

#include "surface.vs.glsl"
