#include "gpu/clustered_lights.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace phong {

namespace {

constexpr size_t kWidth = ClusteredLights::kTextureWidth;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

int rowsFor(size_t texels) { return static_cast<int>(std::max<size_t>(1, (texels + kWidth - 1) / kWidth)); }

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

float lightType(LightType t) {
  return t == LightType::Directional ? 0.0f : t == LightType::Point ? 1.0f : 2.0f;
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

std::string ClusteredLights::define() const {
  return "#define PHONG_CLUSTERED ivec3(" + std::to_string(grid_.tilesX) + ", " +
         std::to_string(grid_.tilesY) + ", " + std::to_string(grid_.slices) + ")\n";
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
  lightsTexture_ = integerTexture(GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                                  rowsFor(4 * lights_.size()), nullptr);
  if (mask_.empty()) mask_.assign(kWidth, 0);
  maskTexture_ = integerTexture(GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                                static_cast<int>(mask_.size() / kWidth), mask_.data());
}

void ClusteredLights::update(std::span<const Light> sceneLights, const glm::mat4& view,
                             const glm::mat4& projection, double seconds) {
  // The lights' values, four texels each.
  values_.assign(static_cast<size_t>(rowsFor(4 * lights_.size())) * kWidth * 4, 0);
  ranged_.clear();
  for (size_t k = 0; k < lights_.size(); ++k) {
    const Light& light = sceneLights[static_cast<size_t>(lights_[k])];
    const LightState s = lightAt(light, seconds);
    const bool directional = s.type == LightType::Directional;
    const glm::vec3 posDir = directional ? s.direction : s.position;
    const float range = directional ? 0.0f : s.range;
    const float texels[16] = {posDir.x,          posDir.y,          posDir.z,          range,
                              s.color.r,         s.color.g,         s.color.b,         lightType(s.type),
                              s.specularColor.r, s.specularColor.g, s.specularColor.b, s.cosInner,
                              s.spotDirection.x, s.spotDirection.y, s.spotDirection.z, s.cosOuter};
    for (size_t i = 0; i < 16; ++i) values_[16 * k + i] = bits(texels[i]);
    // An unranged light reaches every cluster.
    ranged_.push_back({s.position, range > 0.0f ? range : std::numeric_limits<float>::infinity()});
  }
  glBindTexture(GL_TEXTURE_2D, lightsTexture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(kWidth),
                  rowsFor(4 * lights_.size()), GL_RGBA_INTEGER, GL_UNSIGNED_INT, values_.data());

  const ClusterView cv = clusterViewOf(view, projection);
  assignLights(cv, grid_, ranged_, clusters_);
  // One list: the offsets (absolute, into this same list), then the indices.
  const size_t head = clusters_.offsets.size();
  const size_t capacity = static_cast<size_t>(maxRows_) * kWidth;
  truncated_ = head + clusters_.indices.size() > capacity;
  lists_.resize(std::min(head + clusters_.indices.size(), capacity));
  for (size_t c = 0; c < head; ++c)
    lists_[c] = static_cast<uint32_t>(
        std::min<size_t>(head + clusters_.offsets[c], lists_.size()));
  std::copy_n(clusters_.indices.begin(), lists_.size() - head, lists_.begin() + static_cast<long>(head));
  const int rows = rowsFor(lists_.size());
  lists_.resize(static_cast<size_t>(rows) * kWidth, 0);
  if (rows > listRows_) {  // grown by doubling, so a few frames settle its size
    listRows_ = std::min(std::max(rows, 2 * listRows_), maxRows_);
    listsTexture_ = integerTexture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, listRows_, nullptr);
  }
  glBindTexture(GL_TEXTURE_2D, listsTexture_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(kWidth), rows, GL_RED_INTEGER,
                  GL_UNSIGNED_INT, lists_.data());
  glBindTexture(GL_TEXTURE_2D, 0);

  view_ = view;
  const float tanY = std::tan(cv.fovY * 0.5f);
  frame_ = {1.0f / (tanY * cv.aspect), 1.0f / tanY, cv.nearPlane,
            static_cast<float>(grid_.slices) / std::log(cv.farPlane / cv.nearPlane)};
}

}  // namespace phong
