// For post_down.fs and post_bright.fs: the mean of 4 bilinear fetches at +-d around uv (in a
// target a quarter the size, with d a quarter of its texel, the mean of the 4x4 texels under it).
vec3 boxMean(sampler2D t, vec2 uv, vec2 d) {
  return 0.25 * (texture(t, uv + vec2(-d.x, -d.y)).rgb + texture(t, uv + vec2(d.x, -d.y)).rgb +
                 texture(t, uv + vec2(-d.x, d.y)).rgb + texture(t, uv + vec2(d.x, d.y)).rgb);
}
