// The scene's linear fog, for the fragment stage of the engine's shaders (lighting.fs.glsl,
// mirror.fs, glass.fs and fire.fs include it); fogged in src/shading/ is the same formula.
// Without a #FOG the renderer starts the fog far beyond anything drawn. An includer that has
// the values in flat inputs defines FOG_COLOR, FOG_START and FOG_RANGE first.
uniform vec3 u_fogColor;
uniform float u_fogStart;
uniform float u_fogRange;

#ifndef FOG_COLOR
#define FOG_COLOR u_fogColor
#define FOG_START u_fogStart
#define FOG_RANGE u_fogRange
#endif

// `rgb` seen through the fog from `distance` away: none before FOG_START, all of it from
// FOG_START + FOG_RANGE on.
vec3 fogged(vec3 rgb, float distance) {
  float fog = clamp((distance - FOG_START) / FOG_RANGE, 0.0, 1.0);
  return mix(rgb, FOG_COLOR, fog);
}
