#include "app/view_cmd.h"

#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/exit_status.h"
#include "app/live_scene.h"
#include "app/render_cmd.h"
#include "app/viewer.h"
#include "gpu/markers.h"
#include "gpu/panel.h"
#include "gpu/pixels.h"
#include "gpu/window.h"
#include "scene/orbit.h"

namespace phong {
namespace {

constexpr int kWidth = 960, kHeight = 720;
constexpr double kWatchSeconds = 0.5;  // how often the scene's files are looked at
constexpr const char* kPrefix = "phong view: ";

// SIGINT and SIGTERM close the window as Esc does (--screenshot still saves the last frame); a
// second one ends the process at once.
volatile std::sig_atomic_t closeAsked = 0;
void onCloseSignal(int sig) {
  closeAsked = 1;
  std::signal(sig, SIG_DFL);
}

bool saveScreenshot(const std::string& path, int width, int height) {
  std::string error;
  if (!writePng(path, readFramebuffer(width, height), error)) {
    std::cerr << "phong view: cannot save the screenshot: " << error << "\n";
    return false;
  }
  std::cerr << "phong view: saved " << path << "\n";
  return true;
}

}  // namespace

void addViewOptions(CLI::App* cmd, ViewArgs& args) {
  cmd->add_option("--exit-after", args.exitAfter, "close after this many frames")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--screenshot", args.screenshot, "save the last frame as this PNG");
  cmd->add_flag("--show-lights", args.showLights, "start with markers at the lights (L toggles)");
  cmd->add_flag("--no-watch", args.noWatch,
                "do not reload the scene when one of its files changes (R still does)");
  cmd->add_flag("--panel", args.panel,
                "start with the panel that edits the lights and materials open (Tab toggles)");
  addOrbitOption(cmd, args.orbit);
}

int runView(const LoadOptions& options, const ViewArgs& args) {
  std::signal(SIGINT, onCloseSignal);
  std::signal(SIGTERM, onCloseSignal);
  Diagnostics diags;
  std::optional<Scene> scene = loadScene(options, diags);
  std::cerr << format(diags);
  if (scene && !options.effect.empty() && !findEffect(scene->effects, options.effect)) {
    std::cerr << kPrefix << "unknown --effect '" << options.effect << "': expected one of "
              << effectList(scene->effects) << "\n";
    return kUsage;
  }

  std::string error;
  std::optional<Window> window = Window::open(kWidth, kHeight, "phong", error);
  if (!window) {
    if (!scene) return kBadInput;  // its errors are printed, and there is nowhere to show them
    std::cerr << "phong view: " << error << "\n"
              << "phong view: without a display, draw to a file instead: phong render "
              << options.sm.string() << " -o frame.png\n";
    return kGraphics;
  }
  // A scene with errors (or whose shaders do not compile) waits, shown as its errors, for a fix.
  LiveScene live = LiveScene::start(options, std::move(scene), std::move(diags), std::cerr);
  if (!live.loaded()) std::cerr << kPrefix << kWaitingForAFix;
  std::optional<MarkerPainter> markers = MarkerPainter::create(error);
  if (!markers) {
    std::cerr << "phong view: " << error << "\n";
    return kGraphics;
  }

  // Without a panel the viewer still runs, only without Tab, and errors go to the terminal alone.
  std::optional<Panel> panel = Panel::create(*window, error);
  if (!panel) std::cerr << "phong view: no panel: " << error << "\n";

  double nextWatch = window->time();
  ViewerHooks hooks;
  hooks.bindFramebuffer = [&] { window->bindFramebuffer(); };
  hooks.clear = [&](float r, float g, float b) { window->clear(r, g, b); };
  hooks.filesChanged = [&](const LiveScene& shown, double now) {
    if (args.noWatch || now < nextWatch) return false;
    nextWatch = now + kWatchSeconds;
    const std::filesystem::path changed = shown.changedFile();
    if (changed.empty()) return false;
    std::cerr << "phong view: " << changed.string() << " changed\n";
    return true;
  };
  hooks.screenshot = [](int frame, int width, int height) {
    char name[64];
    std::snprintf(name, sizeof name, "phong_%04d.png", frame);
    saveScreenshot(name, width, height);
  };
  hooks.quit = [&] { window->requestClose(); };
  ViewerSettings settings{.prefix = kPrefix,
                          .showLights = args.showLights,
                          .panelOpen = args.panel,
                          .orbit = args.orbit,
                          .clockStart = window->time(),
                          .effect = options.effect};
  Viewer viewer(std::move(settings), std::move(hooks), panel ? &*panel : nullptr,
                std::move(*markers), std::cerr);
  viewer.show(options, std::move(live), 0.0);

  double fpsStart = window->time();
  int fpsFrames = 0;
  std::cerr << viewer.keyList();
  while (!window->shouldClose()) {
    window->pollEvents();
    if (closeAsked) window->requestClose();
    const ViewerInput in = readInput(*window);
    if (!viewer.frame(in)) continue;
    ++fpsFrames;
    const bool lastFrame =
        (args.exitAfter > 0 && viewer.framesDrawn() >= args.exitAfter) || window->shouldClose();
    if (lastFrame && !args.screenshot.empty() &&
        !saveScreenshot(args.screenshot, in.width, in.height))
      return kGraphics;
    window->swapBuffers();
    if (in.now - fpsStart >= 0.5) {
      char title[128];
      std::snprintf(title, sizeof title, "phong - %s%s%s - %.0f FPS, t = %.1f s%s",
                    (options.sm.parent_path().filename() / options.sm.filename()).string().c_str(),
                    viewer.unsaved() ? " (unsaved)" : "", viewer.hasErrors() ? " (errors)" : "",
                    fpsFrames / (in.now - fpsStart), viewer.sceneTime(),
                    viewer.paused() ? " (paused)" : "");
      window->setTitle(title);
      fpsStart = in.now;
      fpsFrames = 0;
    }
    if (lastFrame) break;
  }
  return kOk;
}

}  // namespace phong
