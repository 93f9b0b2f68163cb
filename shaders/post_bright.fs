#version 300 es
// bloom's bright parts: what is brighter than the threshold, by how much it is.
precision highp float;

uniform sampler2D u_texture0;
uniform float u_threshold;
in vec2 v_uv;
out vec4 fragColor;

void main() {
  vec3 c = texture(u_texture0, v_uv).rgb;
  float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
  float keep = max(luminance - u_threshold, 0.0) / max(luminance, 1e-4);
  fragColor = vec4(c * keep, 1.0);
}
