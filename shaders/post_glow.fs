#version 300 es
// bloom's glow as post_glow.vs interpolates it, added (blended one to one) onto the frame.
precision highp float;

in vec3 v_glow;
out vec4 fragColor;

void main() {
  fragColor = vec4(v_glow, 0.0);
}
