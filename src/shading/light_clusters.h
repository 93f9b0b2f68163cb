// Clustered light assignment (issue 9, its CPU half): the view split into screen tiles and depth
// slices, and for each such cluster the ranged lights whose sphere reaches into it. Plain CPU
// work, no GL: the renderer uploads the result for the fragment stage to loop over.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace phong {

// How the view is split: tilesX x tilesY screen tiles, `slices` depth slices spaced
// exponentially from NEAR to FAR (slice k spans near * (far/near)^(k/slices) onwards).
struct ClusterGrid {
  int tilesX = 16, tilesY = 9, slices = 24;
  int count() const { return tilesX * tilesY * slices; }
  int index(int x, int y, int slice) const { return (slice * tilesY + y) * tilesX + x; }
};

// The camera the clusters are cut from: view matrix (world to view, looking down -Z) and the
// perspective of projectionMatrix (vertical field of view, width over height, near, far).
struct ClusterView {
  glm::mat4 view{1.0f};
  float fovY = 0.785398f, aspect = 1.0f, nearPlane = 0.1f, farPlane = 100.0f;
};

// A light with a reach: it lights nothing farther than `range` from `position` (world space).
struct RangedLight {
  glm::vec3 position{0.0f};
  float range = 1.0f;
};

// Per cluster, the indices (into the lights given) of the lights that reach into it, in
// ascending order: cluster c's are indices[offsets[c] .. offsets[c + 1]).
struct LightClusters {
  ClusterGrid grid;
  std::vector<uint32_t> offsets;  // grid.count() + 1 entries
  std::vector<uint32_t> indices;
  std::span<const uint32_t> lightsIn(int cluster) const {
    return std::span<const uint32_t>(indices).subspan(
        offsets[static_cast<size_t>(cluster)],
        offsets[static_cast<size_t>(cluster) + 1] - offsets[static_cast<size_t>(cluster)]);
  }
};

// Assigns every light to the clusters its sphere overlaps (conservatively: a cluster it may
// touch is listed, one it cannot touch is not). Lights wholly behind the camera, beyond FAR or
// outside the view are in none. `out`'s storage is reused from call to call.
void assignLights(const ClusterView& view, const ClusterGrid& grid,
                  std::span<const RangedLight> lights, LightClusters& out);

// The cluster a view-space point falls in (x, y in view space, depth = -z), or -1 outside the
// view volume: what the fragment stage computes from its position.
int clusterOfViewPoint(const ClusterView& view, const ClusterGrid& grid, glm::vec3 viewPoint);

}  // namespace phong
