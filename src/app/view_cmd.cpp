#include "app/view_cmd.h"

#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/error_overlay.h"
#include "app/exit_status.h"
#include "app/fly_camera.h"
#include "app/live_scene.h"
#include "app/panel_ui.h"
#include "app/render_cmd.h"
#include "app/scene_editor.h"
#include "app/window_input.h"
#include "gpu/markers.h"
#include "gpu/panel.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "gpu/window.h"
#include "scene/orbit.h"

namespace phong {
namespace {

constexpr int kWidth = 960, kHeight = 720;
constexpr double kWatchSeconds = 0.5;  // how often the scene's files are looked at
constexpr const char* kWaiting = "phong view: the scene has errors; waiting for a file to change\n";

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
  if (!live.loaded()) std::cerr << kWaiting;
  std::optional<MarkerPainter> markers = MarkerPainter::create(error);
  if (!markers) {
    std::cerr << "phong view: " << error << "\n";
    return kGraphics;
  }

  // Without a panel the viewer still runs, only without Tab, and errors go to the terminal alone.
  std::optional<Panel> panel = Panel::create(*window, error);
  if (!panel) std::cerr << "phong view: no panel: " << error << "\n";
  // What the panel changes; applied each frame it changes.
  Scene edited = live.loaded() ? live.scene() : Scene{};
  SceneEditor editor(options);
  if (live.loaded()) editor.loaded(live.scene());
  auto show = [&] {
    if (!live.apply(edited, std::cerr))
      std::cerr << "phong view: the edited scene does not build; still showing it as it was\n";
  };

  FlyCamera camera(live.loaded() ? live.scene().camera : Camera{});
  bool orbiting = args.orbit.has_value();  // until the camera is moved by hand
  bool paused = false, showLights = args.showLights, panelOpen = args.panel && panel;
  double sceneTime = 0.0, last = window->time(), fpsStart = last, nextWatch = last;
  int frames = 0, fpsFrames = 0;
  std::cerr
      << "phong view: W/S A/D Q/E move, arrows or mouse drag look, P pause, L lights, "
         "R reload the files, Tab panel, Ctrl+S save, Ctrl+Z undo, F12 screenshot, Esc quit\n";
  while (!window->shouldClose()) {
    window->pollEvents();
    if (panel) panel->newFrame();
    const double now = window->time();
    const float dt = static_cast<float>(now - last);
    last = now;
    // While the panel takes the keyboard or the mouse, the viewer's controls do not see them.
    const bool keys = !(panelOpen && panel->wantsKeyboard());
    const bool mouse = !(panelOpen && panel->wantsMouse());
    if (panel && panelTogglePressed()) panelOpen = !panelOpen;
    if (window->wasPressed(Key::Escape) || closeAsked) window->requestClose();
    if (window->wasPressed(Key::P) && keys) paused = !paused;
    if (window->wasPressed(Key::L) && keys) showLights = !showLights;
    bool reload = window->wasPressed(Key::R) && keys;
    if (!args.noWatch && now >= nextWatch) {
      nextWatch = now + kWatchSeconds;
      const std::filesystem::path changed = live.changedFile();
      if (!changed.empty()) {
        std::cerr << "phong view: " << changed.string() << " changed\n";
        reload = true;
      }
    }
    if (reload) {
      // The camera stays where the user took it, and time goes on.
      std::cerr << "phong view: reloading " << options.sm.string() << "\n";
      const bool wasLoaded = live.loaded(), hadErrors = live.failure().hasErrors();
      if (live.reload(std::cerr)) {
        if (!wasLoaded) {  // the first scene: its camera and time start as at a start
          camera = FlyCamera(live.scene().camera);
          sceneTime = 0.0;
        }
        if (hadErrors) std::cerr << "phong view: no errors now\n";
        edited = live.scene();  // the panel's edits give way to the files
        editor.loaded(edited);
      } else {
        std::cerr << (wasLoaded ? "phong view: the files have errors; still showing the scene as "
                                  "it was\n"
                                : kWaiting);
      }
    }
    PanelActions actions;
    if (panelOpen && live.loaded() &&
        scenePanel(edited, live.renderer(), sceneTime, editor.unsaved(), actions)) {
      editor.changed(edited, panelHolding());
      show();
    }
    // Ctrl+S saves, Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes (not while typing in a field).
    const KeyPress s = window->takePress(Key::S), z = window->takePress(Key::Z),
                   y = window->takePress(Key::Y);
    if (live.loaded() && keys) {
      actions.undo |= z.control && !z.shift;
      actions.redo |= (z.control && z.shift) || y.control;
      actions.save |= s.control;
    }
    if (live.loaded()) {
      if (actions.undo && editor.undo(edited)) show();
      if (actions.redo && editor.redo(edited)) show();
      if (actions.save) editor.save(std::cerr);
    }

    // Ctrl+S is no step back.
    const FlyInput in = flyInput(*window, keys && !window->controlDown(), mouse);
    if (orbiting && (in.forward != 0 || in.right != 0 || in.up != 0 || in.turn != 0 ||
                     in.tilt != 0 || in.mouseDx != 0 || in.mouseDy != 0)) {
      orbiting = false;
      std::cerr << "phong view: the camera was moved: the orbit stops\n";
    }
    camera.update(in, dt);
    if (!paused) sceneTime += dt;
    // The turntable follows the scene's time, so P pauses it too.
    if (orbiting && live.loaded())
      camera = FlyCamera(orbitCamera(live.scene().camera, *args.orbit, sceneTime));

    int width = 0, height = 0;
    window->framebufferSize(width, height);
    if (width <= 0 || height <= 0) {  // minimised
      if (panel) panel->render();     // every ImGui frame begun is ended
      continue;
    }
    window->bindFramebuffer();
    if (live.loaded()) {
      const Camera cam = camera.camera();
      const glm::mat4 view = camera.view(), projection = projectionMatrix(cam, width, height);
      live.renderer().draw(View{view, projection, camera.position(), sceneTime, width, height,
                                 cam.nearPlane, cam.farPlane});
      if (showLights) {
        markers->draw(projection * view, lightMarkers(live.scene(), sceneTime, camera.position()));
      }
    } else {
      window->clear(kClearColour.r, kClearColour.g, kClearColour.b);
    }
    const Diagnostics& errors = live.failure().hasErrors() ? live.failure() : editor.failure();
    if (panel && errors.hasErrors()) errorOverlay(errors, live.loaded());
    if (panel) panel->render();
    ++frames;
    ++fpsFrames;
    const bool lastFrame =
        (args.exitAfter > 0 && frames >= args.exitAfter) || window->shouldClose();
    if (window->wasPressed(Key::F12)) {
      char name[64];
      std::snprintf(name, sizeof name, "phong_%04d.png", frames);
      saveScreenshot(name, width, height);
    }
    if (lastFrame && !args.screenshot.empty() && !saveScreenshot(args.screenshot, width, height))
      return kGraphics;
    window->swapBuffers();
    if (now - fpsStart >= 0.5) {
      char title[128];
      std::snprintf(title, sizeof title, "phong - %s%s%s - %.0f FPS, t = %.1f s%s",
                    (options.sm.parent_path().filename() / options.sm.filename()).string().c_str(),
                    editor.unsaved() ? " (unsaved)" : "",
                    live.failure().hasErrors() ? " (errors)" : "", fpsFrames / (now - fpsStart),
                    sceneTime, paused ? " (paused)" : "");
      window->setTitle(title);
      fpsStart = now;
      fpsFrames = 0;
    }
    if (lastFrame) break;
  }
  return kOk;
}

}  // namespace phong
