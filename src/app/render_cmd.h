// phong render: draws a scene headless and writes PNGs.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "gpu/context.h"
#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

struct RenderArgs {
  std::string output;  // -o: a PNG; with --frames a pattern holding one %d / %04d, or a video
  std::string size = "960x720";
  double time = 0.0;             // --time, seconds
  std::string frames;            // --frames A:B:STEP (seconds), or A:B with --fps
  std::optional<double> fps;     // --fps: frames per second, STEP = 1 / fps
  std::optional<double> quality; // --quality: the video's CRF
  std::optional<double> orbit;   // --orbit: seconds for the camera's turn about its target
  bool stats = false;            // --stats: per object, the pixels it shows and why none
  bool quiet = false;            // --quiet: no progress
};

void addRenderOptions(CLI::App* cmd, RenderArgs& args);

// Exit status: 0 ok, 1 usage (bad --size, --frames, -o, or -o not writable), 2 bad scene,
// 3 graphics failure.
int runRender(const LoadOptions& scene, const RenderArgs& args);

// Parsers of the option values, exposed for tests.
struct Size {
  int width = 0, height = 0;
};
std::optional<Size> parseSize(const std::string& text);

// ---- Shared by the headless verbs (render, bench); `verb` prefixes their messages. ----------

// --size WxH into `size` (which holds the default).
void addSizeOption(CLI::App* cmd, std::string& size);
// `size` parsed, or nothing after printing "phong VERB: bad --size ...".
std::optional<Size> sizeOrComplain(const std::string& size, const char* verb);
// A headless context of `size`, or nothing after printing why.
std::optional<GlContext> headlessContext(Size size, const char* verb);
// The renderer of `scene` on `context` (current), its diagnostics printed; nothing on failure.
std::optional<Renderer> rendererOrComplain(const Scene& scene, const GlContext& context,
                                           const char* verb);
struct FrameRange {
  double from = 0.0, to = 0.0, step = 1.0;
  int count() const;  // frames at from, from + step, ... up to `to` (inclusive)
  double at(int i) const { return from + step * i; }
};
// A:B:STEP, or A:B when `fps` gives the step (with it, a STEP given must be 1 / fps).
std::optional<FrameRange> parseFrames(const std::string& text, std::optional<double> fps = {});
// --orbit SECONDS (> 0), shared by render and view.
void addOrbitOption(CLI::App* cmd, std::optional<double>& orbit);
// `pattern` with its one printf-style integer conversion (%d, %4d, %04d) replaced by `n`, and
// "%%" by "%"; nothing when it has no conversion or more than one, or any other '%'.
std::optional<std::string> frameName(const std::string& pattern, int n);

}  // namespace phong
