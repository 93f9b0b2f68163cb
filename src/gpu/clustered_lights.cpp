#include "gpu/clustered_lights.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace phong {

namespace {

constexpr size_t kWidth = ClusteredLights::kTextureWidth;
// Texels of one light in each list (see update).
constexpr size_t kTexels[3] = {2, 3, 4}, kSpotTexels = 4;
constexpr uint32_t kDirectionalBit = 1u << 31;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

int rowsFor(size_t texels) {
  return static_cast<int>(std::max<size_t>(1, (texels + kWidth - 1) / kWidth));
}

gl::Texture integerTexture(GLenum internalFormat, GLenum format, GLenum type, int rows,
                           const void* data) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, t.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), static_cast<GLsizei>(kWidth),
               rows, 0, format, type, data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

}  // namespace

ClusterView clusterViewOf(const glm::mat4& view, const glm::mat4& projection) {
  ClusterView v;
  v.view = view;
  v.fovY = 2.0f * std::atan(1.0f / projection[1][1]);
  v.aspect = projection[1][1] / projection[0][0];
  v.nearPlane = projection[3][2] / (projection[2][2] - 1.0f);
  v.farPlane = projection[3][2] / (projection[2][2] + 1.0f);
  return v;
}

ClusteredLights::ClusteredLights(std::vector<int> lights) : lights_(std::move(lights)) {}

int ClusteredLights::listOf(const Light& l) {
  if (l.type == LightType::Spot) return 2;
  return l.type == LightType::Point && l.specularColor == l.color ? 0 : 1;
}

std::string ClusteredLights::defines(bool masked, std::span<const Light> sceneLights,
                                     std::span<const int> objectLights) {
  std::string d = "#define PHONG_CLUSTERED ivec3(" + std::to_string(kGrid.tilesX) + ", " +
                  std::to_string(kGrid.tilesY) + ", " + std::to_string(kGrid.slices) + ")\n";
  bool filled[3] = {};
  for (int l : objectLights) filled[listOf(sceneLights[static_cast<size_t>(l)])] = true;
  for (int list = 0; list < 3; ++list)
    if (filled[list]) d += "#define PHONG_CLUSTER_LIST" + std::to_string(list) + "\n";
  return d + (masked ? "#define PHONG_LIGHT_MASK\n" : "");
}

int ClusteredLights::addMask(std::span<const int> objectLights) {
  if (objectLights.size() == lights_.size()) return -1;
  const int row = static_cast<int>(mask_.size() / kWidth);
  mask_.resize(mask_.size() + static_cast<size_t>(rowsFor(lights_.size())) * kWidth, 0);
  for (int l : objectLights) {
    const auto at = std::lower_bound(lights_.begin(), lights_.end(), l);
    if (at != lights_.end() && *at == l)
      mask_[static_cast<size_t>(row) * kWidth + static_cast<size_t>(at - lights_.begin())] = 1;
  }
  return row;
}

void ClusteredLights::upload() {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  maxRows_ = std::max(1, static_cast<int>(maxSize));
  if (mask_.empty()) mask_.assign(kWidth, 0);
  maskTexture_ = integerTexture(GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                                static_cast<int>(mask_.size() / kWidth), mask_.data());
}

void ClusteredLights::update(std::span<const Light> sceneLights, const glm::mat4& view,
                             const glm::mat4& projection, glm::vec2 depths, double seconds) {
  // Each light's texels, 4 uints each, floats as bits, by its list: a point light whose
  // specular colour is its colour (position, 1/RANGE^2 or 0 without a RANGE), (colour, its index
  // for the mask); another point or a directional light (position or direction, 1/RANGE^2 or 0),
  // (colour, index | directional), (specular colour, -); a spot light (position, 1/RANGE^2 or 0),
  // (colour, index), (specular colour, cos(outer)), (spot direction, cos(inner)).
  entries_.assign(lights_.size() * kSpotTexels * 4, 0);
  ranged_.clear();
  kinds_.resize(lights_.size());
  for (size_t k = 0; k < lights_.size(); ++k) {
    const LightState s = lightAt(sceneLights[static_cast<size_t>(lights_[k])], seconds);
    const bool directional = s.type == LightType::Directional;
    const glm::vec3 at = directional ? s.direction : s.position;
    const float range = directional ? 0.0f : s.range;
    // 1/RANGE^2 held finite for a tiny RANGE, so that a fragment at the light gets 0 * it.
    const float reach =
        range > 0.0f ? std::min(1.0f / (range * range), std::numeric_limits<float>::max()) : 0.0f;
    const uint32_t index = static_cast<uint32_t>(k) | (directional ? kDirectionalBit : 0u);
    const uint32_t texels[16] = {
        bits(at.x),              bits(at.y),
        bits(at.z),              bits(reach),
        bits(s.color.r),         bits(s.color.g),
        bits(s.color.b),         index,
        bits(s.specularColor.r), bits(s.specularColor.g),
        bits(s.specularColor.b), bits(s.cosOuter),
        bits(s.spotDirection.x), bits(s.spotDirection.y),
        bits(s.spotDirection.z), bits(s.cosInner)};
    std::copy(std::begin(texels), std::end(texels), entries_.begin() + static_cast<long>(16 * k));
    kinds_[k] = static_cast<uint8_t>(listOf(sceneLights[static_cast<size_t>(lights_[k])]));
    // An unranged light reaches every cluster.
    ranged_.push_back({s.position, range > 0.0f ? range : std::numeric_limits<float>::infinity()});
  }

  ClusterView cv = clusterViewOf(view, projection);
  const float fromDepth = std::clamp(depths.x, cv.nearPlane, cv.farPlane);
  const float toDepth = std::clamp(depths.y, cv.nearPlane, cv.farPlane);
  if (fromDepth < toDepth * 0.999f) {
    cv.nearPlane = fromDepth;
    cv.farPlane = toDepth;
  }
  assignLights(cv, kGrid, ranged_, clusters_);

  // A texel per cluster (where each of its three lists starts, and where they end), then the
  // lists, each light's texels copied in.
  const size_t count = static_cast<size_t>(kGrid.count());
  const size_t capacity = static_cast<size_t>(maxRows_) * kWidth * 4;
  lists_.assign(count * 4, 0);
  lists_.reserve(count * 4 + clusters_.indices.size() * 4 * kSpotTexels);
  // Past what the largest texture holds (16 M texels on llvmpipe) the rest is dropped.
  for (size_t c = 0; c < count; ++c) {
    const std::span<const uint32_t> in = clusters_.lightsIn(static_cast<int>(c));
    for (size_t list = 0; list < 3; ++list) {
      lists_[4 * c + list] = static_cast<uint32_t>(lists_.size() / 4);
      const size_t texels = kTexels[list];
      for (uint32_t k : in) {
        if (kinds_[k] != list) continue;
        if (lists_.size() + 4 * texels > capacity) break;
        const auto from = entries_.begin() + static_cast<long>(16 * k);
        lists_.insert(lists_.end(), from, from + static_cast<long>(4 * texels));
      }
    }
    lists_[4 * c + 3] = static_cast<uint32_t>(lists_.size() / 4);
  }
  const int rows = rowsFor(lists_.size() / 4);
  lists_.resize(static_cast<size_t>(rows) * kWidth * 4, 0);
  if (rows > listRows_) {  // grown by doubling, so a few frames settle its size
    listRows_ = std::min(std::max(rows, 2 * listRows_), maxRows_);
    listsTexture_ =
        integerTexture(GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, listRows_, nullptr);
  }
  glBindTexture(GL_TEXTURE_2D, listsTexture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(kWidth), rows, GL_RGBA_INTEGER,
                  GL_UNSIGNED_INT, lists_.data());
  glBindTexture(GL_TEXTURE_2D, 0);

  view_ = view;
  const float tanY = std::tan(cv.fovY * 0.5f);
  frame_ = {1.0f / (tanY * cv.aspect), 1.0f / tanY, cv.nearPlane,
            static_cast<float>(kGrid.slices) / std::log(cv.farPlane / cv.nearPlane)};
}

}  // namespace phong
