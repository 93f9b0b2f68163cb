#version 300 es
// bw: the picture's luminance (Rec. 709 weights).
precision highp float;

uniform sampler2D u_texture0;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec3 c = texelFetch(u_texture0, ivec2(gl_FragCoord.xy), 0).rgb;
  fragColor = vec4(vec3(dot(c, vec3(0.2126, 0.7152, 0.0722))), 1.0);
}
