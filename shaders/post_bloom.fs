#version 300 es
// bloom's last pass: the picture plus its blurred bright parts (smaller, filtered up) times
// u_mix.
precision highp float;

uniform sampler2D u_texture0;  // the picture, read texel for texel
uniform sampler2D u_texture1;
uniform float u_mix;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec3 c = texelFetch(u_texture0, ivec2(gl_FragCoord.xy), 0).rgb;
  fragColor = vec4(c + texture(u_texture1, v_uv).rgb * u_mix, 1.0);
}
