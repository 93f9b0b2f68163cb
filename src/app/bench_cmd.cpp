#include "app/bench_cmd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include "app/effect_choice.h"
#include "app/exit_status.h"
#include "app/progress.h"
#include "app/render_cmd.h"
#include "gpu/pixels.h"
#include "gpu/shadow_maps.h"

namespace phong {

namespace {

constexpr int kMaxFrames = 100000;

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Three significant figures or so: 0.412, 8.13, 35.2, 410.
std::string ms(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v < 1 ? "%.3f" : v < 10 ? "%.2f" : v < 100 ? "%.1f" : "%.0f", v);
  return text;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string ratio(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// One frame, waited for: reading a pixel back finishes it.
double timeFrame(Renderer& renderer, const Camera& camera, double t, Size size,
                 const EffectChoice& effect = {}) {
  const Clock::time_point start = Clock::now();
  std::string error;
  drawFrame(renderer, effect, View::of(camera, t, size.width, size.height), error);
  (void)readFramebuffer(1, 1);
  return msSince(start);
}

struct Times {
  double median = 0, fastest = 0;
};

Times summarize(std::vector<double> frames) {
  std::sort(frames.begin(), frames.end());
  const size_t n = frames.size();
  const double median = n % 2 ? frames[n / 2] : (frames[n / 2 - 1] + frames[n / 2]) / 2;
  return {median, frames.front()};
}

}  // namespace

void addBenchOptions(CLI::App* cmd, BenchArgs& a) {
  addSizeOption(cmd, a.size);
  cmd->add_option("--frames", a.frames, "timed frames, lit and unlit each (default 60)");
  cmd->add_option("--time", a.time, "the moment of the scene drawn, seconds (default 0)");
  cmd->add_flag("--quiet", a.quiet, "no progress bar on a terminal");
}

int runBench(const LoadOptions& options, const BenchArgs& args) {
  const std::optional<Size> size = sizeOrComplain(args.size, "bench");
  if (!size) return kUsage;
  if (args.frames < 1 || args.frames > kMaxFrames) {
    std::cerr << "phong bench: bad --frames " << args.frames
              << ": expected a whole number from 1 to " << kMaxFrames << "\n";
    return kUsage;
  }
  if (!std::isfinite(args.time)) {
    std::cerr << "phong bench: bad --time: expected a number of seconds\n";
    return kUsage;
  }

  Diagnostics diags;
  Clock::time_point start = Clock::now();
  std::optional<Scene> scene = loadScene(options, diags);
  const double loadMs = msSince(start);
  std::cerr << format(diags);
  if (!scene) {
    std::cerr << "phong bench: the scene is not valid\n";
    return kBadInput;
  }

  std::optional<GlContext> context = headlessContext(*size, "bench");
  if (!context) return kGraphics;
  start = Clock::now();
  std::optional<Renderer> lit = rendererOrComplain(*scene, *context, "bench");
  const double rendererMs = msSince(start);
  if (!lit) return kGraphics;

  Scene unlitScene = *scene;
  if (std::string why; !drawUnlit(unlitScene, options.engineShaders, why)) {
    std::cerr << "phong bench: cannot read the unlit baseline's shaders: " << why << "\n";
    return kGraphics;
  }
  std::optional<Renderer> unlit = rendererOrComplain(unlitScene, *context, "bench");
  if (!unlit) return kGraphics;
  // With shadows, the same frame without them is the baseline they are measured against.
  std::optional<Renderer> unshadowed;
  if (lit->shadowMaps()) {
    Scene plain = *scene;
    for (Light& l : plain.lights) l.shadow = false;
    unshadowed = rendererOrComplain(plain, *context, "bench");
    if (!unshadowed) return kGraphics;
  }
  std::optional<Effects> effects = effectsOrComplain(*scene, options.effect, "bench");
  if (!effects) return findEffect(scene->effects, options.effect) ? kGraphics : kUsage;
  const EffectChoice effect = effects->choice();

  // The first frame of each is not counted: the driver compiles its own code at a shader's first
  // draw. Then the two alternate, so that both see the same load on the machine.
  const Camera& camera = scene->camera;
  const double firstMs = timeFrame(*lit, camera, args.time, *size);
  timeFrame(*unlit, camera, args.time, *size);
  if (effect.effect) timeFrame(*lit, camera, args.time, *size, effect);
  if (unshadowed) timeFrame(*unshadowed, camera, args.time, *size);
  std::vector<double> litMs, unlitMs, effectMs, unshadowedMs, redrawnMs;
  // On a terminal a bar; elsewhere the report alone, as before.
  ProgressStyle style = progressStyleFor(stdout, args.quiet);
  if (style == ProgressStyle::Lines) style = ProgressStyle::Quiet;
  const int variants = 2 + (effect.effect ? 1 : 0) + (unshadowed ? 2 : 0);
  Progress progress(style, variants * args.frames, stdout, "frames");
  for (int i = 0; i < args.frames; ++i) {
    int done = variants * i;
    litMs.push_back(timeFrame(*lit, camera, args.time, *size));
    progress.done(done++);
    unlitMs.push_back(timeFrame(*unlit, camera, args.time, *size));
    progress.done(done++);
    if (unshadowed) {
      unshadowedMs.push_back(timeFrame(*unshadowed, camera, args.time, *size));
      progress.done(done++);
      lit->redrawShadows();  // as when every light or the view moves
      redrawnMs.push_back(timeFrame(*lit, camera, args.time, *size));
      progress.done(done++);
    }
    if (!effect.effect) continue;
    effectMs.push_back(timeFrame(*lit, camera, args.time, *size, effect));
    progress.done(done++);
  }
  progress.finish(false);
  const Times l = summarize(litMs), u = summarize(unlitMs);

  std::cout << "scene " << options.sm.string() << ", " << size->width << "x" << size->height << ", "
            << args.frames << (args.frames == 1 ? " frame" : " frames")
            << " at t = " << number(args.time) << "\n"
            << "load: " << ms(loadMs) << " ms (files read, parsed, resolved)\n"
            << "renderer: " << ms(rendererMs) << " ms (uploads, shader compiles)\n"
            << "first frame: " << ms(firstMs) << " ms (the driver's compiles at first draw)\n"
            << "frame: median " << ms(l.median) << " ms (" << ms(1000.0 / l.median)
            << " fps), fastest " << ms(l.fastest) << " ms\n"
            << "unlit baseline: median " << ms(u.median) << " ms; lit / unlit "
            << ratio(l.median / u.median) << "x\n";
  if (unshadowed) {
    const Times plain = summarize(unshadowedMs), redrawn = summarize(redrawnMs);
    const ShadowMaps& maps = *lit->shadowMaps();
    std::cout << "shadows: " << maps.mapCount() << " maps ("
              << ms(static_cast<double>(maps.bytes()) / (1024.0 * 1024.0))
              << " MB); without them: median " << ms(plain.median)
              << " ms; maps kept: with / without " << ratio(l.median / plain.median)
              << "x; maps drawn every frame: median " << ms(redrawn.median) << " ms, "
              << ratio(redrawn.median / plain.median) << "x (their passes "
              << ms(redrawn.median - l.median) << " ms)\n";
  }
  if (effect.effect) {
    const Times e = summarize(effectMs);
    std::cout << "effect " << effect.effect->name << ": median " << ms(e.median)
              << " ms; with / without " << ratio(e.median / l.median) << "x\n";
  }
  return kOk;
}

}  // namespace phong
