#version 300 es
// bloom's glow, added onto the frame: one point per cell of the grid, u_cell pixels wide, whose
// four corners read the glow (the sum of its inputs, smaller, filtered) times u_mix. A cell
// whose corners would not change a byte of the frame is moved out of view, so that it is not
// drawn at all; for the others post_glow.fs interpolates between the corners (bilinear), from
// the terms this stage works out once per cell.
precision highp float;

in vec3 a_posL;  // the cell's centre
in vec2 a_uv;    // and where it lies on the inputs
uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_cell;
uniform float u_mix;
// At (s, t) = gl_PointCoord, whose t runs down from the top: top left + s * across + t * down
// + s * t * twist.
flat out vec3 v_topLeft, v_across, v_down, v_twist;

vec3 glowAt(vec2 uv) {
  return u_mix * (textureLod(u_texture0, uv, 0.0).rgb + textureLod(u_texture1, uv, 0.0).rgb);
}

void main() {
  vec2 toCorner = 0.5 * u_cell * u_resolution.zw;
  vec3 topLeft = glowAt(a_uv + vec2(-toCorner.x, toCorner.y));
  vec3 topRight = glowAt(a_uv + toCorner);
  vec3 bottomLeft = glowAt(a_uv - toCorner);
  vec3 bottomRight = glowAt(a_uv + vec2(toCorner.x, -toCorner.y));
  vec3 most = max(max(topLeft, topRight), max(bottomLeft, bottomRight));
  bool seen = max(most.r, max(most.g, most.b)) >= 0.5 / 255.0;
  gl_Position = seen ? vec4(a_posL, 1.0) : vec4(2.0, 2.0, 0.0, 1.0);
  gl_PointSize = u_cell;
  v_topLeft = topLeft;
  v_across = topRight - topLeft;
  v_down = bottomLeft - topLeft;
  v_twist = topLeft - topRight - bottomLeft + bottomRight;
}
