#include "app/render_cmd.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <system_error>
#include <vector>

#include "app/exit_status.h"
#include "app/summary.h"

namespace phong {

namespace {

constexpr int kMaxSide = 16384;
constexpr int kMaxFrames = 100000;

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

// Writes one frame; `warnEmpty` (cleared once used) says why when no object shows a pixel.
bool writeFrame(Renderer& renderer, const Scene& scene, double t, Size size,
                const std::string& path, bool stats, bool& warnEmpty) {
  const Camera& camera = scene.camera;
  renderer.draw(camera, t, size.width, size.height);
  Pixels pixels = renderer.readPixels(size.width, size.height);
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  std::string error;
  if (!writePng(path, pixels, error)) {
    std::cerr << "phong render: " << error << "\n";
    return false;
  }
  const bool empty = warnEmpty && !scene.objects.empty() && onlyBackground(pixels);
  if (!stats && !empty) return true;
  const std::string why =
      formatStats(scene, renderer, renderer.frameStats(camera, t, size.width, size.height),
                  size.width, size.height);
  if (stats) std::cout << why << std::flush;
  if (empty) {
    std::cerr << "phong render: warning: no object shows a single pixel at t = " << formatTime(t)
              << " (" << path << " is the background only); per object, why:\n"
              << why.substr(why.find('\n') + 1);
    warnEmpty = false;
  }
  return true;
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

std::optional<FrameRange> parseFrames(const std::string& text) {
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
  if (parts.size() != 3) return std::nullopt;
  FrameRange r{parts[0], parts[1], parts[2]};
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
                  "the PNG to write; with --frames a pattern like out/frame_%04d.png")
      ->required();
  addSizeOption(cmd, a.size);
  CLI::Option* time =
      cmd->add_option("--time", a.time, "seconds into the scene (moving lights), default 0");
  cmd->add_option("--frames", a.frames, "A:B:STEP: a frame every STEP seconds from A to B")
      ->excludes(time);
  cmd->add_flag("--stats", a.stats,
                "after each frame, print per object the pixels it shows, and why none");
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
  std::optional<FrameRange> frames;
  if (!args.frames.empty()) {
    frames = parseFrames(args.frames);
    if (!frames)
      return usage("bad --frames '" + args.frames +
                   "': expected A:B:STEP seconds with STEP > 0 and B >= A, like 0:10:0.5");
    if (!frameName(args.output, 0))
      return usage("with --frames, -o must hold one frame-number conversion like %04d: '" +
                   args.output + "'");
  }
  if (!std::isfinite(args.time)) return usage("bad --time: expected a number of seconds");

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

  bool warnEmpty = true;
  if (!frames)
    return writeFrame(*renderer, *scene, args.time, *size, args.output, args.stats, warnEmpty)
               ? kOk
               : kUsage;
  const int count = frames->count();
  for (int i = 0; i < count; ++i) {
    const double t = frames->at(i);
    const std::string path = *frameName(args.output, i);
    if (!writeFrame(*renderer, *scene, t, *size, path, args.stats, warnEmpty)) return kUsage;
    std::cout << "frame " << i << "/" << count << " t=" << formatTime(t) << " -> " << path << "\n"
              << std::flush;
  }
  return kOk;
}

}  // namespace phong
