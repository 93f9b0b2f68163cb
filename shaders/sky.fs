#version 300 es
// The sky, fragment stage: the cube texture along the world direction, unlit and unfogged (a fog
// colour over the whole sky would hide it; see docs/MATERIALS.md). src/shading/ has the same
// lookup on the CPU (cubeCoord).
precision highp float;

in vec3 v_dirW;

uniform samplerCube u_cubeTexture;

out vec4 o_color;

void main() { o_color = texture(u_cubeTexture, v_dirW); }
