#include "app/render_frames.h"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/exit_status.h"
#include "app/summary.h"
#include "gpu/frame_readback.h"
#include "gpu/shadow_maps.h"
#include "scene/orbit.h"

namespace phong {

namespace {

std::string formatTime(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", t);
  return text;
}

// Whether every pixel is the clear colour: no object shows anything.
bool onlyBackground(const Pixels& pixels) {
  const glm::vec3 c = kClearColour * 255.0f;
  for (size_t i = 0; i + 3 < pixels.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k)
      if (std::abs(static_cast<float>(pixels.rgba[i + static_cast<size_t>(k)]) - c[k]) > 1.0f)
        return false;
  return true;
}

// Ctrl-C or SIGTERM stops the sequence between frames, so that no partial video is left.
volatile std::sig_atomic_t interrupted = 0;
void onInterrupt(int) { interrupted = 1; }

}  // namespace

void catchInterrupts() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

Camera cameraAt(const Scene& scene, std::optional<double> orbit, double t) {
  return orbit ? orbitCamera(scene.camera, *orbit, t) : scene.camera;
}

void reportFrame(Renderer& renderer, const Scene& scene, const Camera& camera, double t, Size size,
                 const Pixels& pixels, const std::string& name, bool stats, bool& warnEmpty) {
  const bool empty = warnEmpty && !scene.objects.empty() && onlyBackground(pixels);
  if (!stats && !empty) return;
  const View view = View::of(camera, t, size.width, size.height);
  const std::string why =
      formatStats(scene, renderer, renderer.frameStats(view), size.width, size.height);
  if (stats) {
    std::cout << why;
    if (const ShadowMaps* maps = renderer.shadowMaps())
      std::cout << formatShadowStats(*maps, renderer.timeShadows(view));
    std::cout << std::flush;
  }
  if (empty) {
    std::cerr << "phong render: warning: no object shows a single pixel at t = " << formatTime(t)
              << " (" << name << " is the background only); per object, why:\n"
              << why.substr(why.find('\n') + 1);
    warnEmpty = false;
  }
}

int drawFrames(Renderer& renderer, const Scene& scene, const FrameSequence& seq, FrameSink& sink) {
  const int count = seq.frames.count();
  const Size size = seq.size;
  bool warnEmpty = true, writing = true;
  int taken = 0;  // frames come back in the order they were drawn
  auto take = [&](Pixels pixels) {
    const double t = seq.frames.at(taken);
    reportFrame(renderer, scene, cameraAt(scene, seq.orbit, t), t, size, pixels, seq.name,
                seq.stats, warnEmpty);
    writing = writing && sink.add(taken, std::move(pixels));
    ++taken;
  };
  FrameReadback readback(size.width, size.height);
  for (int i = 0; i < count && writing && !interrupted; ++i) {
    const double t = seq.frames.at(i);
    std::string error;
    if (!drawFrame(renderer, seq.effect,
                   View::of(cameraAt(scene, seq.orbit, t), t, size.width, size.height), error)) {
      std::cerr << "phong render: " << error << "\n";
      return kGraphics;
    }
    if (std::optional<Pixels> p = readback.start()) take(std::move(*p));
  }
  if (interrupted) {
    std::cerr << "\nphong render: interrupted after " << taken << " of " << count << " frames\n";
    return kInterrupted;
  }
  while (writing && readback.pending() > 0)
    if (std::optional<Pixels> p = readback.next()) take(std::move(*p));
  std::string error;
  if (!sink.finish(error)) {
    std::cerr << "phong render: " << error << "\n";
    return kUsage;
  }
  return kOk;
}

}  // namespace phong
