// Frame time at 960x720 on the headless context: the default scene lit and unlit, one object
// with 1, 3 and 10 lights against the same object unlit, and the many lights scene's floor and
// objects under 4 unranged lights against 100, 1000 and 10000 ranged ones, with the CPU time of
// their assignment to clusters alone. Ratios: bench/render_ratios.sh.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "gpu/clustered_lights.h"
#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "render_scenes.h"

namespace {

using phong_bench::defaultScene;
using phong_bench::kHeight;
using phong_bench::kWidth;
using phong_bench::makeUnlit;
using phong_bench::sphereWithLights;

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void drawFrames(benchmark::State& state, const phong::Scene& scene) {
  std::string error;
  std::optional<phong::GlContext> ctx = phong::GlContext::createHeadless(kWidth, kHeight, error);
  if (!ctx) {
    state.SkipWithError(error.c_str());
    return;
  }
  phong::Diagnostics d;
  std::optional<phong::Renderer> r = phong::Renderer::create(scene, d);
  if (!r) {
    state.SkipWithError(phong::format(d).c_str());
    return;
  }
  double t = 0;
  // The first draws compile the shaders.
  for (int i = 0; i < 2; ++i) {
    r->draw(phong::View::of(scene.camera, t, kWidth, kHeight));
    (void)phong::readFramebuffer(1, 1);
  }
  const double cpuBefore = processCpuSeconds();
  for (auto _ : state) {
    r->draw(phong::View::of(scene.camera, t, kWidth, kHeight));
    // Reading a pixel waits for the frame to finish.
    benchmark::DoNotOptimize(phong::readFramebuffer(1, 1));
    t += 1.0 / 60.0;
  }
  // llvmpipe's threads do the drawing: the whole process's CPU time per frame, which other work
  // on the machine moves far less than the wall time.
  state.counters["all_threads_cpu_ms"] = benchmark::Counter(
      1e3 * (processCpuSeconds() - cpuBefore) / static_cast<double>(state.iterations()));
}

void BM_DefaultSceneLit(benchmark::State& state) { drawFrames(state, defaultScene()); }

void BM_DefaultSceneUnlit(benchmark::State& state) {
  phong::Scene s = defaultScene();
  makeUnlit(s);
  drawFrames(state, s);
}

void BM_SphereLights(benchmark::State& state) {
  drawFrames(state, sphereWithLights(static_cast<int>(state.range(0))));
}

void BM_Lanterns(benchmark::State& state) {
  const int lights = static_cast<int>(state.range(0));
  drawFrames(state, phong_bench::lanternsWith(lights, lights > 4));
}

// What each frame of BM_Lanterns/N spends assigning its lights to clusters (CPU only).
void BM_LanternAssignment(benchmark::State& state) {
  const phong::Scene s = phong_bench::lanternsWith(static_cast<int>(state.range(0)), true);
  const phong::ClusterView view =
      phong::clusterViewOf(phong::viewMatrix(s.camera), phong::projectionMatrix(s.camera, kWidth, kHeight));
  std::vector<phong::RangedLight> ranged;
  phong::LightClusters clusters;
  double t = 0;
  for (auto _ : state) {
    ranged.clear();
    for (const phong::Light& l : s.lights) ranged.push_back({phong::lightAt(l, t).position, l.range});
    phong::assignLights(view, phong::ClusteredLights::kGrid, ranged, clusters);
    benchmark::DoNotOptimize(clusters.indices.data());
    t += 1.0 / 60.0;
  }
}

}  // namespace

BENCHMARK(BM_Lanterns)->Arg(4)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_LanternAssignment)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultSceneLit)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_DefaultSceneUnlit)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_SphereLights)->Arg(0)->Arg(1)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MinTime(2.0);

BENCHMARK_MAIN();
