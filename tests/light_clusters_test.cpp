// Clustered light assignment: every point a light reaches lies in a cluster that lists it, and
// a light is kept out of the clusters it cannot reach (behind the camera, beyond FAR, aside).
#include "shading/light_clusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

namespace phong {
namespace {

ClusterView camera() {
  ClusterView v;
  v.view = glm::lookAt(glm::vec3(0.0f, 3.0f, 8.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  v.fovY = 0.9f;
  v.aspect = 960.0f / 720.0f;
  v.nearPlane = 0.1f;
  v.farPlane = 60.0f;
  return v;
}

bool lists(const LightClusters& c, int cluster, uint32_t light) {
  const auto in = c.lightsIn(cluster);
  return std::binary_search(in.begin(), in.end(), light);
}

TEST(LightClusters, EveryPointALightReachesIsInAClusterThatListsIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-12.0f, 12.0f), range(0.2f, 3.0f), unit(-1.0f, 1.0f);
  std::vector<RangedLight> lights(300);
  for (RangedLight& l : lights) l = {{pos(rng), pos(rng) * 0.3f, pos(rng)}, range(rng)};
  const ClusterView view = camera();
  const ClusterGrid grid;
  LightClusters clusters;
  assignLights(view, grid, lights, clusters);
  ASSERT_EQ(clusters.offsets.size(), static_cast<size_t>(grid.count()) + 1);
  int checked = 0;
  for (uint32_t i = 0; i < lights.size(); ++i) {
    for (int k = 0; k < 200; ++k) {
      glm::vec3 d(unit(rng), unit(rng), unit(rng));
      if (glm::dot(d, d) > 1.0f) continue;
      const glm::vec3 world = lights[i].position + d * lights[i].range;
      const int cluster =
          clusterOfViewPoint(view, grid, glm::vec3(view.view * glm::vec4(world, 1.0f)));
      if (cluster < 0) continue;
      ++checked;
      ASSERT_TRUE(lists(clusters, cluster, i)) << "light " << i << " not in cluster " << cluster;
    }
  }
  EXPECT_GT(checked, 5000);
  // Each cluster's lights are in ascending order, each once.
  for (int c = 0; c < grid.count(); ++c) {
    const auto in = clusters.lightsIn(c);
    EXPECT_TRUE(std::adjacent_find(in.begin(), in.end(), std::greater_equal<>()) == in.end());
  }
  // Small lights reach few clusters: the assignment is not everything everywhere.
  EXPECT_LT(clusters.indices.size(), lights.size() * 60);
}

TEST(LightClusters, LightsBehindTheCameraBeyondFarOrAsideAreInNone) {
  const ClusterView view = camera();
  const ClusterGrid grid;
  const std::vector<RangedLight> lights = {
      {{0.0f, 3.0f, 12.0f}, 1.0f},     // behind the camera
      {{0.0f, -30.0f, -80.0f}, 2.0f},  // beyond FAR
      {{40.0f, 0.0f, 0.0f}, 1.0f},     // far to the right, outside the view
      {{0.0f, 0.0f, 0.0f}, 0.0f},      // no reach
  };
  LightClusters clusters;
  assignLights(view, grid, lights, clusters);
  EXPECT_TRUE(clusters.indices.empty()) << clusters.indices.size();
}

TEST(LightClusters, ALightAroundTheCameraIsInEveryNearCluster) {
  const ClusterView view = camera();
  const ClusterGrid grid;
  const std::vector<RangedLight> lights = {{{0.0f, 3.0f, 8.0f}, 2.0f}};
  LightClusters clusters;
  assignLights(view, grid, lights, clusters);
  for (int y = 0; y < grid.tilesY; ++y)
    for (int x = 0; x < grid.tilesX; ++x) EXPECT_TRUE(lists(clusters, grid.index(x, y, 0), 0));
  // ... and in no slice that starts beyond its reach.
  for (int x = 0; x < grid.tilesX; ++x)
    EXPECT_FALSE(lists(clusters, grid.index(x, 0, grid.slices - 1), 0));
}

TEST(LightClusters, ALightOnOneSideIsNotInTheOtherSidesTiles) {
  const ClusterView view = camera();
  const ClusterGrid grid;
  // Left of the view's centre, in front of the target.
  const std::vector<RangedLight> lights = {{{-4.0f, 0.0f, 0.0f}, 0.5f}};
  LightClusters clusters;
  assignLights(view, grid, lights, clusters);
  ASSERT_FALSE(clusters.indices.empty());
  for (int s = 0; s < grid.slices; ++s)
    for (int y = 0; y < grid.tilesY; ++y)
      for (int x = grid.tilesX / 2; x < grid.tilesX; ++x)
        EXPECT_FALSE(lists(clusters, grid.index(x, y, s), 0)) << x << " " << y << " " << s;
}

}  // namespace
}  // namespace phong
