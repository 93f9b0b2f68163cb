#version 300 es
// bloom's glow over one cell, bilinear between the corners post_glow.vs read, added (blended one
// to one) onto the frame.
precision highp float;

flat in vec3 v_glow00, v_glow10, v_glow01, v_glow11;
out vec4 fragColor;

void main() {
  vec2 f = vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y);  // gl_PointCoord's y runs down
  fragColor = vec4(mix(mix(v_glow00, v_glow10, f.x), mix(v_glow01, v_glow11, f.x), f.y), 0.0);
}
