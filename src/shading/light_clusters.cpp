#include "shading/light_clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace phong {

namespace {

// The view's shape: the slopes of its sides and its depth range.
struct Frame {
  float tanX, tanY, nearPlane, farPlane, logRatio;
};

Frame frameOf(const ClusterView& v) {
  const float tanY = std::tan(v.fovY * 0.5f);
  return {tanY * v.aspect, tanY, v.nearPlane, v.farPlane, std::log(v.farPlane / v.nearPlane)};
}

// The slice a depth (> 0) falls in, clamped to the grid.
int sliceOf(const Frame& f, const ClusterGrid& g, float depth) {
  const float s = std::log(std::max(depth, f.nearPlane) / f.nearPlane) / f.logRatio;
  return std::clamp(static_cast<int>(std::floor(s * static_cast<float>(g.slices))), 0,
                    g.slices - 1);
}

float sliceStart(const Frame& f, const ClusterGrid& g, int slice) {
  return f.nearPlane *
         std::exp(f.logRatio * static_cast<float>(slice) / static_cast<float>(g.slices));
}

// The tile an NDC coordinate falls in, clamped to `tiles`.
int tileOf(float ndc, int tiles) {
  return std::clamp(static_cast<int>(std::floor((ndc + 1.0f) * 0.5f * static_cast<float>(tiles))),
                    0, tiles - 1);
}

// The slopes a / depth that a disc (centre a, depth d, radius r) wholly ahead of the eye covers:
// between its two tangents from the eye.
std::pair<float, float> slopeBounds(float a, float d, float r) {
  const float angle = std::atan2(a, d);
  const float half = std::asin(std::min(1.0f, r / std::sqrt(a * a + d * d)));
  return {std::tan(angle - half), std::tan(angle + half)};
}

// The view-space box of a cluster: its tile's NDC range at both of its slice's depths.
bool sphereTouchesCluster(const Frame& f, const ClusterGrid& g, int x, int y, int slice,
                          glm::vec3 centre, float radius) {
  const float n = sliceStart(f, g, slice), far = sliceStart(f, g, slice + 1);
  auto side = [](int tile, int tiles, float slope, float depthA, float depthB, float& lo,
                 float& hi) {
    const float a = (static_cast<float>(tile) / static_cast<float>(tiles) * 2.0f - 1.0f) * slope;
    const float b =
        (static_cast<float>(tile + 1) / static_cast<float>(tiles) * 2.0f - 1.0f) * slope;
    lo = std::min(a * depthA, a * depthB);
    hi = std::max(b * depthA, b * depthB);
  };
  float x0, x1, y0, y1;
  side(x, g.tilesX, f.tanX, n, far, x0, x1);
  side(y, g.tilesY, f.tanY, n, far, y0, y1);
  const glm::vec3 lo(x0, y0, -far), hi(x1, y1, -n);
  const glm::vec3 nearest = glm::clamp(centre, lo, hi);
  const glm::vec3 d = centre - nearest;
  // A hair of slack, so that a point on a cluster border is in both clusters' lists.
  const float reach = radius * 1.0001f + 1e-5f * far;
  return d.x * d.x + d.y * d.y + d.z * d.z <= reach * reach;
}

}  // namespace

void assignLights(const ClusterView& view, const ClusterGrid& grid,
                  std::span<const RangedLight> lights, LightClusters& out) {
  const Frame f = frameOf(view);
  out.grid = grid;
  // (cluster, light) pairs, lights in ascending order; counted into offsets below.
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (size_t i = 0; i < lights.size(); ++i) {
    const glm::vec3 c = glm::vec3(view.view * glm::vec4(lights[i].position, 1.0f));
    const float r = lights[i].range;
    const float depth = -c.z;
    const float first = std::max(depth - r, f.nearPlane), last = std::min(depth + r, f.farPlane);
    if (!(r > 0.0f) || first > last) continue;
    int x0 = 0, x1 = grid.tilesX - 1, y0 = 0, y1 = grid.tilesY - 1;
    if (depth > r * 1.0001f) {  // wholly ahead of the eye: its screen bounds from its tangents
      const auto [sx0, sx1] = slopeBounds(c.x, depth, r);
      const auto [sy0, sy1] = slopeBounds(c.y, depth, r);
      if (sx1 < -f.tanX || sx0 > f.tanX || sy1 < -f.tanY || sy0 > f.tanY) continue;
      x0 = tileOf(sx0 / f.tanX, grid.tilesX);
      x1 = tileOf(sx1 / f.tanX, grid.tilesX);
      y0 = tileOf(sy0 / f.tanY, grid.tilesY);
      y1 = tileOf(sy1 / f.tanY, grid.tilesY);
    }
    const int s0 = sliceOf(f, grid, first), s1 = sliceOf(f, grid, last);
    for (int s = s0; s <= s1; ++s)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          if (sphereTouchesCluster(f, grid, x, y, s, c, r))
            pairs.emplace_back(static_cast<uint32_t>(grid.index(x, y, s)),
                               static_cast<uint32_t>(i));
  }
  out.offsets.assign(static_cast<size_t>(grid.count()) + 1, 0);
  for (const auto& p : pairs) ++out.offsets[p.first + 1];
  for (size_t k = 1; k < out.offsets.size(); ++k) out.offsets[k] += out.offsets[k - 1];
  out.indices.resize(pairs.size());
  std::vector<uint32_t> next(out.offsets.begin(), out.offsets.end() - 1);
  for (const auto& p : pairs) out.indices[next[p.first]++] = p.second;
}

int clusterOfViewPoint(const ClusterView& view, const ClusterGrid& grid, glm::vec3 p) {
  const Frame f = frameOf(view);
  const float depth = -p.z;
  if (!(depth >= f.nearPlane && depth <= f.farPlane)) return -1;
  const float nx = p.x / (depth * f.tanX), ny = p.y / (depth * f.tanY);
  if (std::abs(nx) > 1.0f || std::abs(ny) > 1.0f) return -1;
  return grid.index(tileOf(nx, grid.tilesX), tileOf(ny, grid.tilesY), sliceOf(f, grid, depth));
}

}  // namespace phong
