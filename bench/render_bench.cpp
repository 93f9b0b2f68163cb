// Frame time at 960x720 on the headless context: the default scene lit and unlit, and one
// object with 1, 3 and 10 lights against the same object unlit. Ratios: bench/render_ratios.sh.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "scene/paths.h"
#include "scene/scene.h"

namespace {

constexpr int kWidth = 960, kHeight = 720;
const std::filesystem::path kSource = PHONG_SOURCE_DIR;

phong::Scene defaultScene() {
  phong::LoadOptions o;
  o.sm = kSource / "scenes/tarea10/SM.txt";
  o.engineShaders = kSource / "shaders";
  phong::Diagnostics d;
  std::optional<phong::Scene> s = phong::loadScene(o, d);
  if (!s) {
    std::cerr << phong::format(d);
    std::exit(1);
  }
  return std::move(*s);
}

// Every object drawn with the bare textured shader instead.
void makeUnlit(phong::Scene& s) {
  std::string why;
  auto vs = phong::readFile(kSource / "shaders/unlit.vs", 1 << 20, why);
  auto fs = phong::readFile(kSource / "shaders/unlit.fs", 1 << 20, why);
  for (phong::Shader& sh : s.shaders) {
    sh.vsSource = *vs;
    sh.fsSource = *fs;
  }
}

// The default scene's sphere alone, filling much of the frame, with `lights` point lights
// (0: unlit).
phong::Scene sphereWithLights(int lights) {
  phong::Scene s = defaultScene();
  phong::Object sphere = s.objects[1];
  sphere.position = {0, 0, 0};
  sphere.scale = glm::vec3(2.0f);
  sphere.lights.clear();
  s.objects = {sphere};
  s.camera.position = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.lights.clear();
  for (int i = 0; i < lights; ++i) {
    phong::Light l;
    l.id = i;
    l.type = phong::LightType::Point;
    l.posDir = {float(i % 5) - 2.0f, 3.0f, 4.0f};
    l.color = glm::vec3(0.3f);
    l.specularColor = l.color;
    s.lights.push_back(l);
    s.objects[0].lights.push_back(i);
  }
  if (lights == 0) makeUnlit(s);
  return s;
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
