#version 300 es
// dof: the sharp picture where the depth is the focus distance, the blurred one away from it.
precision highp float;

uniform sampler2D u_texture0;  // the picture
uniform highp sampler2D u_texture1;  // its depth: highp, or a GL may read it at 16 bits
uniform sampler2D u_texture2;  // the picture blurred (smaller, filtered up)
uniform float u_near;
uniform float u_far;
uniform float u_fade;
uniform float u_clarity;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_texture1, texel, 0).r;
  float z = u_far * u_near / (u_far - depth * (u_far - u_near));
  float k = clamp(abs(z - u_clarity) / u_fade, 0.0, 1.0);
  vec3 sharp = texelFetch(u_texture0, texel, 0).rgb;
  vec3 blurred = texture(u_texture2, v_uv).rgb;
  fragColor = vec4(mix(sharp, blurred, k), 1.0);
}
