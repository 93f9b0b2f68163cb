#version 300 es
// bloom's glow, added onto the frame: one point per cell of the grid, u_cell pixels wide, whose
// four corners read the glow (the sum of its inputs, smaller, filtered) times u_mix for
// post_glow.fs to interpolate. A cell whose corners would not change a byte of the frame is
// moved out of view, so that it is not drawn at all.
precision highp float;

in vec3 a_posL;  // the cell's centre
in vec2 a_uv;    // and where it lies on the inputs
uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
uniform vec4 u_resolution;  // the target's w, h, 1/w, 1/h
uniform float u_cell;
uniform float u_mix;
flat out vec3 v_glow00, v_glow10, v_glow01, v_glow11;  // bottom left, bottom right, top left, ...

vec3 glowAt(vec2 uv) {
  return u_mix * (textureLod(u_texture0, uv, 0.0).rgb + textureLod(u_texture1, uv, 0.0).rgb);
}

void main() {
  vec2 toCorner = 0.5 * u_cell * u_resolution.zw;
  v_glow00 = glowAt(a_uv - toCorner);
  v_glow10 = glowAt(a_uv + vec2(toCorner.x, -toCorner.y));
  v_glow01 = glowAt(a_uv + vec2(-toCorner.x, toCorner.y));
  v_glow11 = glowAt(a_uv + toCorner);
  vec3 most = max(max(v_glow00, v_glow10), max(v_glow01, v_glow11));
  bool seen = max(most.r, max(most.g, most.b)) >= 0.5 / 255.0;
  gl_Position = seen ? vec4(a_posL, 1.0) : vec4(2.0, 2.0, 0.0, 1.0);
  gl_PointSize = u_cell;
}
