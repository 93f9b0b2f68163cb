#include "shading/shadow_layout.h"

#include <algorithm>
#include <cmath>

#include "shading/shadow_frustum.h"

namespace phong {

int shadowMapCount(LightType t) {
  switch (t) {
    case LightType::Directional:
      return kMaxCascades;
    case LightType::Spot:
      return 1;
    case LightType::Point:
      return 6;
  }
  return 1;
}

int shadowMapSize(const Light& light) {
  if (light.shadowSize > 0) return light.shadowSize;
  return light.type == LightType::Point ? kDefaultPointShadowSize : kDefaultShadowSize;
}

// One bilinear comparison reaches a texel from its centre; each tap more, a step further.
int filterTaps(float softness) {
  if (!(softness > 1.0f)) return 1;
  return std::clamp(static_cast<int>(std::ceil(2.0f * softness - 1.0f)), 1, 6);
}

float filterStep(float softness) {
  const int taps = filterTaps(softness);
  if (taps <= 1) return 1.0f;
  return std::max(1.0f, (2.0f * softness - 1.0f) / static_cast<float>(taps));
}

float filterReach(float softness) {
  return 0.5f * static_cast<float>(filterTaps(softness) - 1) * filterStep(softness) + 1.0f;
}

size_t ShadowLayout::bytes() const {
  return static_cast<size_t>(layerSize) * static_cast<size_t>(layerSize) *
         static_cast<size_t>(layers) * kShadowDepthBytes;
}

namespace {

// The square `index` of a layer cut into squares of one size, in Z order: the bits of index
// interleave y and x, so that squares of each size follow those of twice the size without gaps.
std::pair<int, int> zOrder(size_t index) {
  int x = 0, y = 0;
  for (int bit = 0; index != 0; ++bit, index >>= 2) {
    x |= static_cast<int>(index & 1u) << bit;
    y |= static_cast<int>((index >> 1) & 1u) << bit;
  }
  return {x, y};
}

}  // namespace

ShadowLayout layoutShadowMaps(std::span<const Light> all, std::span<const int> lights) {
  ShadowLayout layout;
  struct Wanted {
    size_t light;  // position in `lights`
    int size;
  };
  std::vector<Wanted> wanted;
  layout.lights.resize(lights.size());
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = all[static_cast<size_t>(lights[i])];
    wanted.push_back({i, shadowMapSize(l)});
    layout.layerSize = std::max(layout.layerSize, shadowMapSize(l));
  }
  std::stable_sort(wanted.begin(), wanted.end(),
                   [](const Wanted& a, const Wanted& b) { return a.size > b.size; });
  // Texels used so far, over all layers: each map starts at a multiple of its own area.
  size_t used = 0;
  const size_t layerArea = static_cast<size_t>(layout.layerSize) * layout.layerSize;
  std::vector<std::vector<MapPlace>> placed(lights.size());
  for (const Wanted& w : wanted) {
    const Light& l = all[static_cast<size_t>(lights[w.light])];
    const size_t area = static_cast<size_t>(w.size) * static_cast<size_t>(w.size);
    for (int m = 0; m < shadowMapCount(l.type); ++m) {
      const auto [cx, cy] = zOrder((used % layerArea) / area);
      placed[w.light].push_back(
          {static_cast<int>(used / layerArea), cx * w.size, cy * w.size, w.size});
      used += area;
    }
  }
  layout.layers = static_cast<int>((used + layerArea - 1) / std::max<size_t>(layerArea, 1));
  for (size_t i = 0; i < lights.size(); ++i) {
    layout.lights[i] = {static_cast<int>(layout.maps.size()), static_cast<int>(placed[i].size())};
    layout.maps.insert(layout.maps.end(), placed[i].begin(), placed[i].end());
  }
  return layout;
}

bool castsShadows(const Object& o, const RenderStates& states, glm::vec3 boxMin, glm::vec3 boxMax,
                  glm::vec3 camera) {
  if (!o.castShadow || !states.depthTest || states.blend) return false;
  const bool holdsCamera = glm::all(glm::lessThanEqual(boxMin, camera)) &&
                           glm::all(glm::lessThanEqual(camera, boxMax));
  return !holdsCamera;
}

}  // namespace phong
