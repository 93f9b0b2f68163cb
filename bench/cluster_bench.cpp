// CPU time of the clustered light assignment per frame, by number of ranged lights spread over a
// floor in view (each pixel reached by a handful), against 100 lights measured in the same run.
#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "shading/light_clusters.h"

namespace {

void BM_AssignLights(benchmark::State& state) {
  const auto count = static_cast<size_t>(state.range(0));
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> across(-20.0f, 20.0f), height(0.2f, 2.0f);
  std::vector<phong::RangedLight> lights(count);
  // Ranges shrink as lights multiply, so the lights reaching a pixel stay about the same.
  const float range = 1.5f * std::sqrt(100.0f / static_cast<float>(count)) + 0.3f;
  for (phong::RangedLight& l : lights) l = {{across(rng), height(rng), across(rng)}, range};
  phong::ClusterView view;
  view.view =
      glm::lookAt(glm::vec3(0.0f, 6.0f, 22.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  view.fovY = 0.9f;
  view.aspect = 960.0f / 720.0f;
  view.farPlane = 80.0f;
  phong::LightClusters clusters;
  for (auto _ : state) {
    phong::assignLights(view, phong::ClusterGrid{}, lights, clusters);
    benchmark::DoNotOptimize(clusters.indices.data());
  }
  state.counters["pairs"] = static_cast<double>(clusters.indices.size());
}
BENCHMARK(BM_AssignLights)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
