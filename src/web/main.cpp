// The browser's phong: a bundled scene from the preloaded files, drawn by the native renderer on
// WebGL2 through Emscripten's GLFW. The page's address picks what to show:
//   ?scene=NAME&time=T&size=WxH&paused=1&panel=0   (panel=0: start with the panel closed)
// document.title becomes "phong: ready" once the first frame is drawn, "phong: error" when there
// is none to draw; diagnostics go to the page (index.html shows stderr).
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/fly_camera.h"
#include "app/panel_ui.h"
#include "app/window_input.h"
#include "gpu/markers.h"
#include "gpu/panel.h"
#include "gpu/renderer.h"
#include "gpu/window.h"
#include "scene/scene.h"

namespace phong {
namespace {

// Where --preload-file puts the bundled data.
const std::filesystem::path kScenes = "/scenes", kShaders = "/shaders";

struct PageOptions {
  std::string scene = "tarea10";
  double time = 0;
  int width = 960, height = 720;
  bool paused = false;
  bool panel = true;
};

// The value of `key` in a query string "?a=1&b=2"; empty when absent.
std::string queryValue(std::string_view query, std::string_view key) {
  if (!query.empty() && query[0] == '?') query.remove_prefix(1);
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const size_t eq = pair.find('=');
    if (pair.substr(0, eq) == key)
      return eq == std::string_view::npos ? "" : std::string(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return {};
}

// Nothing, with a message on stderr, when a value is malformed.
std::optional<PageOptions> readOptions(std::string_view query) {
  PageOptions o;
  if (std::string s = queryValue(query, "scene"); !s.empty()) o.scene = s;
  // A name, not a path: only the bundled scenes.
  if (o.scene.find_first_of("/\\") != std::string::npos || o.scene.starts_with(".")) {
    std::cerr << "phong: scene=" << o.scene << " is not the name of a bundled scene\n";
    return std::nullopt;
  }
  if (std::string s = queryValue(query, "time"); !s.empty()) {
    char* end = nullptr;
    o.time = std::strtod(s.c_str(), &end);
    if (*end != '\0') {
      std::cerr << "phong: time=" << s << " is not a number of seconds\n";
      return std::nullopt;
    }
  }
  if (std::string s = queryValue(query, "size"); !s.empty()) {
    int w = 0, h = 0;
    char rest = 0;
    if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w <= 0 || h <= 0 || w > 8192 ||
        h > 8192) {
      std::cerr << "phong: size=" << s << " is not WIDTHxHEIGHT (for example 960x720)\n";
      return std::nullopt;
    }
    o.width = w;
    o.height = h;
  }
  o.paused = queryValue(query, "paused") == "1";
  o.panel = queryValue(query, "panel") != "0";
  return o;
}

// Fills the page's scene picker: every folder under /scenes with an SM.txt.
void listScenes(const std::string& current) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes, ec)) {
    const std::string name = entry.path().filename().string();
    // Names go into a script: letters, digits, '_' and '-' only.
    const bool plain = name.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                       std::string::npos;
    if (plain && std::filesystem::exists(entry.path() / "SM.txt", ec)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  std::string script = "phongScenes([";
  for (const std::string& n : names) script += "'" + n + "',";
  const bool plainCurrent = std::find(names.begin(), names.end(), current) != names.end();
  script += "], '" + (plainCurrent ? current : std::string()) + "')";
  emscripten_run_script(script.c_str());
}

void setTitle(const char* title) {
  const std::string script = std::string("document.title = '") + title + "'";
  emscripten_run_script(script.c_str());
}

// Everything a frame needs; lives as long as the page.
struct Viewer {
  Viewer(const PageOptions& o, Window w, Scene s, Renderer r, MarkerPainter m)
      : options(o),
        window(std::move(w)),
        scene(std::move(s)),
        renderer(std::move(r)),
        markers(std::move(m)),
        camera(scene.camera),
        sceneTime(o.time),
        last(window.time()),
        paused(o.paused) {
    std::string error;
    panel = Panel::create(window, error);
    if (!panel) std::cerr << "phong: no panel: " << error << "\n";
    panelOpen = o.panel && panel;
  }

  PageOptions options;
  Window window;
  Scene scene;
  Renderer renderer;
  MarkerPainter markers;
  FlyCamera camera;
  double sceneTime = 0, last = 0;
  bool paused = false, showLights = false, drawn = false;
  std::optional<Panel> panel;
  bool panelOpen = false;

  void frame() {
    window.pollEvents();
    if (panel) panel->newFrame();
    const double now = window.time();
    const float dt = static_cast<float>(now - last);
    last = now;
    // While the panel takes the keyboard or the mouse, the viewer's controls do not see them.
    const bool keys = !(panelOpen && panel->wantsKeyboard());
    const bool mouse = !(panelOpen && panel->wantsMouse());
    if (panel && panelTogglePressed()) panelOpen = !panelOpen;
    if (window.wasPressed(Key::P) && keys) paused = !paused;
    if (window.wasPressed(Key::L) && keys) showLights = !showLights;
    // The panel edits the scene in place; the renderer takes its values, or is made anew.
    PanelActions actions;  // Save, Undo and Redo: nothing to write to in a page yet
    if (panelOpen && scenePanel(scene, renderer, sceneTime, false, actions) &&
        !renderer.setValues(scene)) {
      Diagnostics diags;
      if (std::optional<Renderer> r = Renderer::create(scene, diags)) renderer = std::move(*r);
      std::cerr << format(diags);
    }
    const FlyInput in = flyInput(window, keys, mouse);
    camera.update(in, dt);
    if (!paused) sceneTime += dt;

    window.bindFramebuffer();
    const Camera cam = camera.camera();
    const glm::mat4 view = camera.view();
    const glm::mat4 projection = projectionMatrix(cam, options.width, options.height);
    renderer.draw(view, projection, camera.position(), sceneTime, options.width, options.height);
    if (showLights) {
      const std::vector<Marker> m = lightMarkers(scene, sceneTime, camera.position());
      markers.draw(projection * view, m);
    }
    if (panel) panel->render();
    if (!drawn) {
      drawn = true;
      setTitle("phong: ready");
    }
  }
};

std::unique_ptr<Viewer> viewer;

void onFrame() { viewer->frame(); }

int run() {
  const char* query = emscripten_run_script_string("location.search");
  std::optional<PageOptions> options = readOptions(query ? query : "");
  listScenes(options ? options->scene : "");
  if (!options) return 1;

  LoadOptions load;
  load.sm = kScenes / options->scene / "SM.txt";
  load.engineShaders = kShaders;
  std::error_code ec;
  if (!std::filesystem::exists(load.sm, ec)) {
    std::cerr << "phong: no bundled scene '" << options->scene << "'\n";
    return 1;
  }
  Diagnostics diags;
  std::optional<Scene> scene = loadScene(load, diags);
  std::cerr << format(diags);
  if (!scene) return 1;

  std::string error;
  // One sample per pixel: the same pixels as `phong render`.
  std::optional<Window> window = Window::open(options->width, options->height, "phong", error, 0);
  if (!window) {
    std::cerr << "phong: " << error << "\n";
    return 1;
  }
  Diagnostics gpuDiags;
  std::optional<Renderer> renderer = Renderer::create(*scene, gpuDiags);
  std::cerr << format(gpuDiags);
  if (!renderer) return 1;
  std::optional<MarkerPainter> markers = MarkerPainter::create(error);
  if (!markers) {
    std::cerr << "phong: " << error << "\n";
    return 1;
  }
  viewer = std::make_unique<Viewer>(*options, std::move(*window), std::move(*scene),
                                    std::move(*renderer), std::move(*markers));
  std::cerr << "phong: W/S A/D Q/E move, arrows or mouse drag look, P pause, L lights, Tab panel\n";
  return 0;
}

}  // namespace
}  // namespace phong

int main() {
  if (phong::run() != 0) {
    phong::setTitle("phong: error");
    return 1;
  }
  // The browser calls a frame per display refresh; main returns and the page keeps running.
  emscripten_set_main_loop(phong::onFrame, 0, false);
  return 0;
}
