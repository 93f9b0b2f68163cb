// Post effects at 960x720 on the headless context: the default scene drawn straight, through
// each of the engine's effects, and through each effect of a course EM.txt (the corpus's, when
// PHONG_CORPUS_DIR or ../shared/corpus holds it); and each effect's passes drawn alone over the
// frame. Ratios: bench/effect_ratios.sh.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>

#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/post_effects.h"
#include "gpu/renderer.h"
#include "render_scenes.h"

namespace {

namespace fs = std::filesystem;
using phong_bench::kHeight;
using phong_bench::kSource;
using phong_bench::kWidth;

// The default scene with the course EM.txt's effects (when found), then the engine's.
struct Fixture {
  std::optional<phong::GlContext> context;
  phong::Scene scene;
  std::optional<phong::Renderer> renderer;
  std::optional<phong::PostEffects> effects;
  std::string error;

  static Fixture& get() {
    static Fixture f = make();
    return f;
  }
  static fs::path courseEm() {
    const char* env = std::getenv("PHONG_CORPUS_DIR");
    const fs::path corpus = env ? fs::path(env) : kSource / ".." / "shared" / "corpus";
    return corpus / "omyto__tbod" / "Resources" / "EM.txt";
  }
  static Fixture make() {
    Fixture f;
    f.context = phong::GlContext::createHeadless(kWidth, kHeight, f.error);
    if (!f.context) return f;
    phong::LoadOptions o;
    o.sm = kSource / "scenes" / "tarea10" / "SM.txt";
    o.engineShaders = kSource / "shaders";
    if (fs::exists(courseEm())) {
      o.em = courseEm();
      o.bases.push_back(courseEm().parent_path() / "Shaders" / "Effects");
    }
    phong::Diagnostics d;
    std::optional<phong::Scene> s = phong::loadScene(o, d);
    if (!s) {
      f.error = phong::format(d);
      return f;
    }
    f.scene = std::move(*s);
    f.renderer = phong::Renderer::create(f.scene, d);
    if (f.renderer) f.effects = phong::PostEffects::create(f.scene, d);
    if (!f.effects) f.error = phong::format(d);
    return f;
  }
};

enum class What { Frame, Passes };

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void draw(benchmark::State& state, const std::string& effect, What what) {
  Fixture& f = Fixture::get();
  if (!f.effects) return state.SkipWithError(f.error.c_str());
  const phong::PostEffect* chosen = nullptr;
  if (!effect.empty()) {
    const std::optional<size_t> i = phong::findEffect(f.scene.effects, effect);
    if (!i) return state.SkipWithError(("no effect " + effect).c_str());
    chosen = &f.scene.effects[*i];
  }
  f.context->target().bind();
  const GLuint screen = phong::boundFramebuffer();
  const phong::View view = phong::View::of(f.scene.camera, 0.0, kWidth, kHeight);
  std::string error;
  auto once = [&] {
    bool ok = true;
    if (what == What::Passes)
      ok = f.effects->drawPasses(*chosen, view, screen, error);
    else
      ok = phong::drawFrame(*f.renderer, {&*f.effects, chosen}, view, error);
    benchmark::DoNotOptimize(phong::readFramebuffer(1, 1));  // waits for the frame
    return ok;
  };
  // The first draws compile the shaders; the passes alone read the frame drawn there.
  for (int i = 0; i < 2; ++i)
    if (!phong::drawFrame(*f.renderer, {&*f.effects, chosen}, view, error) || !once())
      return state.SkipWithError(error.c_str());
  const double cpuBefore = processCpuSeconds();
  for (auto _ : state) once();
  // The whole process's CPU time per frame (llvmpipe's threads draw): moved far less than the
  // wall time by other work on the machine.
  state.counters["all_threads_cpu_ms"] = benchmark::Counter(
      1e3 * (processCpuSeconds() - cpuBefore) / static_cast<double>(state.iterations()));
}

void registerAll() {
  benchmark::RegisterBenchmark("BM_Frame/none", [](benchmark::State& s) {
    draw(s, "", What::Frame);
  })->Unit(benchmark::kMillisecond);
  Fixture& f = Fixture::get();
  if (!f.effects) {
    std::cerr << "effects_bench: " << f.error << "\n";
    return;
  }
  for (const phong::PostEffect& e : f.scene.effects) {
    const std::string name = (e.engine ? "engine:" : "course:") + e.name;
    const std::string key = e.engine ? std::string(phong::kEnginePrefix) + e.name : std::to_string(e.id);
    benchmark::RegisterBenchmark(("BM_Frame/" + name).c_str(), [key](benchmark::State& s) {
      draw(s, key, What::Frame);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Passes/" + name).c_str(), [key](benchmark::State& s) {
      draw(s, key, What::Passes);
    })->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
