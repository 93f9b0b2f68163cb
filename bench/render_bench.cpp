// Frame time at 960x720 on the headless context: the default scene lit and unlit, and one
// object with 1, 3 and 10 lights against the same object unlit. Ratios: bench/render_ratios.sh.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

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
  for (auto _ : state) {
    r->draw(scene.camera, t, kWidth, kHeight);
    // Reading a pixel waits for the frame to finish.
    benchmark::DoNotOptimize(phong::readFramebuffer(1, 1));
    t += 1.0 / 60.0;
  }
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

}  // namespace

BENCHMARK(BM_DefaultSceneLit)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_DefaultSceneUnlit)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_SphereLights)->Arg(0)->Arg(1)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MinTime(2.0);

BENCHMARK_MAIN();
