#include "app/render_cmd.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <system_error>
#include <vector>

#include "app/effect_choice.h"
#include "app/exit_status.h"
#include "app/frame_sink.h"
#include "app/progress.h"
#include "app/render_frames.h"
#include "app/summary.h"
#include "app/video_writer.h"

namespace phong {

namespace {

constexpr int kMaxSide = 16384;
constexpr int kMaxFrames = 100000;
constexpr double kMaxFps = 1000;
constexpr int kPngThreads = 2;  // PNG frames compressed at once

template <class T>
std::optional<T> number(std::string_view s) {
  T v{};
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

int usage(const std::string& message) {
  std::cerr << "phong render: " << message << "\n";
  return kUsage;
}

// Writes one frame as a PNG.
int writeFrame(Renderer& renderer, const EffectChoice& effect, const Scene& scene,
               const RenderArgs& args, Size size) {
  const Camera camera = cameraAt(scene, args.orbit, args.time);
  std::string error;
  if (!drawFrame(renderer, effect, View::of(camera, args.time, size.width, size.height), error)) {
    std::cerr << "phong render: " << error << "\n";
    return kGraphics;
  }
  Pixels pixels = renderer.readPixels(size.width, size.height);
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(args.output).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (!writeImage(args.output, pixels, error)) {
    std::cerr << "phong render: " << error << "\n";
    return kUsage;
  }
  bool warnEmpty = true;
  reportFrame(renderer, scene, camera, args.time, size, pixels, args.output, args.stats, warnEmpty);
  return kOk;
}

std::string formatTime(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", t);
  return text;
}

// What -o names: a PNG, PNG frames (a %d pattern) or a video; nothing after printing why not.
enum class OutputKind { Png, PngFrames, Video };
std::optional<OutputKind> outputKind(const RenderArgs& args) {
  const std::optional<VideoFormat> video = videoFormatOf(args.output);
  const bool pattern = frameName(args.output, 0).has_value();
  auto fail = [](const std::string& message) -> std::optional<OutputKind> {
    usage(message);
    return std::nullopt;
  };
  if (args.frames.empty()) {
    if (!video && !imageFormatOf(args.output))
      return fail("-o '" + args.output + "' names no format phong writes: a picture is .png or .jpg " +
                  "(.jpeg), and with --frames a video .mp4, .webm or .gif or PNG frames");
    if (video)
      return fail("-o '" + args.output + "' is a " + videoFormatName(*video) +
                  " video: give --frames A:B:STEP");
    if (args.fps) return fail("--fps needs --frames");
  }
  OutputKind kind = OutputKind::Png;
  if (!args.frames.empty()) {
    if (pattern && video)
      return fail("-o '" + args.output + "' is a pattern of PNG frames: name them .png, or " +
                  "give a video name without %d");
    if (!pattern && !video)
      return fail("with --frames, -o must be a video (.mp4, .webm or .gif) or a pattern of PNG "
                  "frames holding one frame-number conversion like %04d: '" +
                  args.output + "'");
    kind = video ? OutputKind::Video : OutputKind::PngFrames;
  }
  if (args.quality) {
    const std::optional<QualityRange> range = video ? qualityRange(*video) : std::nullopt;
    if (!range) return fail("--quality is for MP4 and WebM videos");
    if (!(*args.quality >= range->lowest && *args.quality <= range->highest)) {
      char text[160];
      std::snprintf(text, sizeof text, "bad --quality %g: %s takes %g (best) to %g, default %g",
                    *args.quality, videoFormatName(*video), range->lowest, range->highest,
                    range->standard);
      return fail(text);
    }
  }
  return kind;
}

// The video's frames per second as a fraction, from the step between frames.
struct Fraction {
  int num = 0, den = 1;
};
Fraction fpsOf(double step) {
  const double fps = 1.0 / step;
  // Whole or thousandths (29.97 = 30000/1001 is near enough at 1/1000).
  for (int den : {1, 1000, 1001})
    if (const double num = std::round(fps * den);
        std::abs(num / den - fps) < 1e-6 * fps && num >= 1)
      return {static_cast<int>(num), den};
  return {static_cast<int>(std::round(fps * 1000)), 1000};
}

}  // namespace

std::optional<Size> parseSize(const std::string& text) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return std::nullopt;
  auto w = number<int>(std::string_view(text).substr(0, x));
  auto h = number<int>(std::string_view(text).substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > kMaxSide || *h > kMaxSide) return std::nullopt;
  return Size{*w, *h};
}

int FrameRange::count() const {
  return static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
}

std::optional<FrameRange> parseFrames(const std::string& text, std::optional<double> fps) {
  std::vector<double> parts;
  size_t pos = 0;
  while (true) {
    const size_t colon = text.find(':', pos);
    auto v = number<double>(std::string_view(text).substr(
        pos, colon == std::string::npos ? std::string::npos : colon - pos));
    if (!v || !std::isfinite(*v)) return std::nullopt;
    parts.push_back(*v);
    if (colon == std::string::npos) break;
    pos = colon + 1;
  }
  if (fps && !(*fps > 0 && *fps <= kMaxFps)) return std::nullopt;
  if (fps && parts.size() == 2) parts.push_back(1.0 / *fps);
  if (parts.size() != 3) return std::nullopt;
  FrameRange r{parts[0], parts[1], parts[2]};
  if (fps && std::abs(r.step * *fps - 1.0) > 1e-6) return std::nullopt;
  if (!(r.step > 0) || r.to < r.from || (r.to - r.from) / r.step >= kMaxFrames) return std::nullopt;
  return r;
}

std::optional<std::string> frameName(const std::string& pattern, int n) {
  std::string out;
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    const bool zeros = j < pattern.size() && pattern[j] == '0';
    if (zeros) ++j;
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
      width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || width >= 100) return std::nullopt;
    std::string digits = std::to_string(n);
    if (static_cast<int>(digits.size()) < width)
      digits.insert(0, static_cast<size_t>(width) - digits.size(), zeros ? '0' : ' ');
    out += digits;
    ++conversions;
    i = j;
  }
  if (conversions != 1) return std::nullopt;
  return out;
}

void addRenderOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("-o,--output", a.output,
                  "the PNG to write; with --frames a pattern like out/frame_%04d.png, or a video: "
                  "out.mp4, out.webm, out.gif")
      ->required();
  addSizeOption(cmd, a.size);
  CLI::Option* time =
      cmd->add_option("--time", a.time, "seconds into the scene (moving lights), default 0");
  cmd->add_option("--frames", a.frames,
                  "A:B:STEP: a frame every STEP seconds from A to B (A:B with --fps)")
      ->excludes(time);
  cmd->add_option_function<double>(
      "--fps", [&a](const double& v) { a.fps = v; },
      "frames per second of --frames (STEP = 1 / fps; default 1 / STEP)");
  cmd->add_option_function<double>(
      "--quality", [&a](const double& v) { a.quality = v; },
      "the video's CRF, lower is better: MP4 0-51 (default 20), WebM 0-63 (default 31)");
  addOrbitOption(cmd, a.orbit);
  cmd->add_flag("--stats", a.stats,
                "after each frame, print per object the pixels it shows, and why none");
  cmd->add_flag("--quiet", a.quiet, "no progress: neither the bar nor a line per frame");
}

void addOrbitOption(CLI::App* cmd, std::optional<double>& orbit) {
  cmd->add_option_function<double>(
         "--orbit", [&orbit](const double& v) { orbit = v; },
         "SECONDS: turn the camera once around its TARGET in this time, at its distance and "
         "height")
      ->check([](const std::string& v) -> std::string {
        double seconds = 0;
        try {
          seconds = std::stod(v);
        } catch (const std::exception&) {
          return "expected seconds, found '" + v + "'";
        }
        if (std::isfinite(seconds) && seconds > 0) return "";
        return "expected seconds > 0, found '" + v + "'";
      });
}

void addSizeOption(CLI::App* cmd, std::string& size) {
  cmd->add_option("--size", size, "WxH pixels (default 960x720)");
}

std::optional<Size> sizeOrComplain(const std::string& size, const char* verb) {
  std::optional<Size> parsed = parseSize(size);
  if (!parsed)
    std::cerr << "phong " << verb << ": bad --size '" << size
              << "': expected WxH, two whole numbers from 1 to " << kMaxSide << ", like 960x720\n";
  return parsed;
}

std::optional<GlContext> headlessContext(Size size, const char* verb) {
  std::string error;
  std::optional<GlContext> context = GlContext::createHeadless(size.width, size.height, error);
  if (!context) std::cerr << "phong " << verb << ": " << error << "\n";
  return context;
}

std::optional<Renderer> rendererOrComplain(const Scene& scene, const GlContext& context,
                                           const char* verb) {
  Diagnostics diags;
  std::optional<Renderer> renderer = Renderer::create(scene, diags);
  std::cerr << format(diags);
  if (!renderer)
    std::cerr << "phong " << verb << ": cannot draw the scene with " << context.description()
              << "\n";
  return renderer;
}

int runRender(const LoadOptions& options, const RenderArgs& args) {
  const std::optional<Size> size = sizeOrComplain(args.size, "render");
  if (!size) return kUsage;
  if (!std::isfinite(args.time)) return usage("bad --time: expected a number of seconds");
  const std::optional<OutputKind> kind = outputKind(args);
  if (!kind) return kUsage;
  std::optional<FrameRange> frames;
  if (!args.frames.empty()) {
    frames = parseFrames(args.frames, args.fps);
    if (!frames && args.fps) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "with --fps %g: expected --frames A:B seconds with B >= A (or A:B:STEP with "
                    "STEP = 1 / fps), and fps above 0, at most %g",
                    *args.fps, kMaxFps);
      return usage("bad --frames '" + args.frames + "' " + text);
    }
    if (!frames)
      return usage("bad --frames '" + args.frames +
                   "': expected A:B:STEP seconds with STEP > 0 and B >= A, like 0:10:0.5");
  }

  // The video is opened first: a path it cannot write is told before any drawing.
  std::unique_ptr<VideoWriter> video;
  if (frames) catchInterrupts();  // a video half made is removed, not left
  if (kind == OutputKind::Video) {
    VideoSettings settings;
    settings.format = *videoFormatOf(args.output);
    settings.width = size->width;
    settings.height = size->height;
    const Fraction fps = fpsOf(frames->step);
    if (fps.num < 1) return usage("a video needs at least 0.001 frames per second");
    settings.fpsNum = fps.num;
    settings.fpsDen = fps.den;
    const std::optional<QualityRange> range = qualityRange(settings.format);
    settings.quality = args.quality;
    if (!args.quality && range) settings.quality = range->standard;
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(args.output).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    std::string error;
    video = VideoWriter::open(args.output, settings, error);
    if (!video) return usage(error);
  }

  Diagnostics diags;
  std::optional<Scene> scene = loadScene(options, diags);
  std::cerr << format(diags);
  if (!scene) {
    std::cerr << "phong render: the scene is not valid\n";
    return kBadInput;
  }

  std::optional<GlContext> context = headlessContext(*size, "render");
  if (!context) return kGraphics;
  std::optional<Renderer> renderer = rendererOrComplain(*scene, *context, "render");
  if (!renderer) return kGraphics;

  std::optional<Effects> effects = effectsOrComplain(*scene, options.effect, "render");
  if (!effects) return options.effect.empty() || findEffect(scene->effects, options.effect)
                           ? kGraphics
                           : kUsage;
  if (!frames) return writeFrame(*renderer, effects->choice(), *scene, args, *size);

  const int count = frames->count();
  // --stats prints between the frames, so its report goes with plain lines, not a bar.
  ProgressStyle style = progressStyleFor(stdout, args.quiet);
  if (args.stats && style == ProgressStyle::Bar) style = ProgressStyle::Lines;
  Progress progress(style, count, stdout, "frames", [&](int i) {
    const std::string path = kind == OutputKind::Video ? args.output : *frameName(args.output, i);
    return "frame " + std::to_string(i) + "/" + std::to_string(count) +
           " t=" + formatTime(frames->at(i)) + " -> " + path;
  });
  auto written = [&progress](int i) { progress.done(i); };
  std::unique_ptr<FrameSink> sink = video ? videoSink(std::move(video), written)
                                          : pngSequence(args.output, kPngThreads, written);
  FrameSequence sequence{*frames, *size, args.orbit, args.stats, args.output, effects->choice()};
  const int status = drawFrames(*renderer, *scene, sequence, *sink);
  sink.reset();
  progress.finish(status == kOk);
  return status;
}

}  // namespace phong
