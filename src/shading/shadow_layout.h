// Where a scene's shadow maps lie and how they are filtered: plain numbers, no GL. Every map is a
// square of a power-of-two size in a layer of one depth texture array (src/gpu/shadow_maps.h):
// a directional light has kMaxCascades of them, a spot light one, a point light six (the cube's
// faces, +X, -X, +Y, -Y, +Z, -Z).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "scene/scene.h"

namespace phong {

inline constexpr int kDefaultShadowSize = 1024;      // a directional or spot light's maps
inline constexpr int kDefaultPointShadowSize = 512;  // each face of a point light's
inline constexpr int kShadowDepthBytes = 4;          // a DEPTH_COMPONENT24 texel as stored

// How many maps a light of type `t` takes.
int shadowMapCount(LightType t);
// The side of each of `light`'s maps: its SHADOW_SIZE, or the default for its type.
int shadowMapSize(const Light& light);

// The filter of SHADOW_SOFTNESS r (texels): taps x taps comparisons `filterStep` texels apart,
// each a bilinear 2 x 2, together reaching about r texels from the point. Up to r = 1: one
// comparison; 1.5: 2 x 2 taps a texel apart (a tent over 3 x 3 texels); wider ones up to 6 x 6
// taps spread over 2r - 1.
int filterTaps(float softness);
float filterStep(float softness);
// How far past its centre a filter reaches, in texels (the guard band a map keeps free).
float filterReach(float softness);

struct MapPlace {
  int layer = 0;
  int x = 0, y = 0;  // its corner in the layer, texels
  int size = 0;
};

struct ShadowLayout {
  int layerSize = 0;  // every layer's side: the largest map's
  int layers = 0;
  std::vector<MapPlace> maps;
  // Per light given to layoutShadowMaps, in that order: its first map and how many.
  struct Range {
    int first = 0, count = 0;
  };
  std::vector<Range> lights;
  size_t bytes() const;  // the depth texture array's size
};

// The maps of `lights` (indices into `all`), largest first, each placed in the first free square
// of its size: no two overlap and no layer has a gap before its last map.
ShadowLayout layoutShadowMaps(std::span<const Light> all, std::span<const int> lights);

// Whether `o` casts shadows: CAST_SHADOW 1, drawn with the depth test, not blended, and not a sky
// (its world box `boxMin`..`boxMax` does not hold the camera).
bool castsShadows(const Object& o, const RenderStates& states, glm::vec3 boxMin, glm::vec3 boxMax,
                  glm::vec3 camera);

}  // namespace phong
