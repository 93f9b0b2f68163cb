#version 300 es
// bloom's glow over one cell, bilinear between the corners post_glow.vs read, added (blended one
// to one) onto the frame.
precision highp float;

flat in vec3 v_topLeft, v_across, v_down, v_twist;
out vec4 fragColor;

void main() {
  vec2 p = gl_PointCoord;
  fragColor = vec4(v_topLeft + p.x * v_across + p.y * v_down + (p.x * p.y) * v_twist, 0.0);
}
