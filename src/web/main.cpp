// The browser's phong: a scene from the preloaded files (or a folder the user opens, written into
// the page's memory file system by index.html), drawn by the native renderer on WebGL2 through
// Emscripten's GLFW. The page's address picks what to show first:
//   ?scene=NAME&time=T&size=WxH&paused=1&panel=0   (panel=0: start with the panel closed)
// or, in a page phong share wrote, its scene (with its settings, under the address's).
// document.title becomes "phong: ready" once a scene's first frame is drawn, "phong: error" when
// it cannot be shown; diagnostics go to the page (index.html shows stdout and stderr).
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "app/live_scene.h"
#include "app/viewer.h"
#include "gpu/markers.h"
#include "gpu/panel.h"
#include "gpu/post_effects.h"
#include "gpu/renderer.h"
#include "gpu/window.h"
#include "scene/scene.h"
#include "scene/scene_finder.h"
#include "scene/scene_package.h"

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

// Letters, digits, '_' and '-' only: safe inside a script's string and as a folder name.
bool plainName(const std::string& name) {
  return !name.empty() && name.find_first_not_of(
                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                              std::string::npos;
}

// Fills the page's scene picker: every folder under /scenes with an SM.txt.
std::vector<std::string> listScenes(const std::string& current) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes, ec)) {
    const std::string name = entry.path().filename().string();
    if (plainName(name) && std::filesystem::exists(entry.path() / "SM.txt", ec))
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  std::string script = "phongScenes([";
  for (const std::string& n : names) script += "'" + n + "',";
  const bool known = std::find(names.begin(), names.end(), current) != names.end();
  script += "], '" + (known ? current : std::string()) + "')";
  emscripten_run_script(script.c_str());
  return names;
}

void setTitle(const char* title) {
  const std::string script = std::string("document.title = '") + title + "'";
  emscripten_run_script(script.c_str());
}

// The file the page's Save wrote, offered as a download (index.html's phongDownload).
void offerDownload(const std::filesystem::path& file) {
  std::string path = file.string(), quoted;
  for (char c : path) {
    if (c == '\\' || c == '\'') quoted += '\\';
    if (c == '\n') continue;
    quoted += c;
  }
  emscripten_run_script(("phongDownload('" + quoted + "')").c_str());
}

std::string counts(const Diagnostics& d) {
  auto plural = [](size_t n, const char* w) {
    return std::to_string(n) + " " + w + (n == 1 ? "" : "s");
  };
  return plural(d.errorCount(), "error") + ", " + plural(d.warningCount(), "warning");
}

constexpr const char* kPrefix = "phong: ";

ViewerHooks pageHooks(Window& window) {
  ViewerHooks hooks;
  hooks.bindFramebuffer = [&window] { window.bindFramebuffer(); };
  hooks.clear = [&window](float r, float g, float b) { window.clear(r, g, b); };
  hooks.saved = offerDownload;  // Ctrl+S or Save: a download
  return hooks;
}

// The window, its panel and the scene shown; lives as long as the page.
struct Page {
  Page(const PageOptions& o, Window w, MarkerPainter m) : options(o), window(std::move(w)) {
    std::string error;
    panel = Panel::create(window, error);
    if (!panel) std::cerr << "phong: no panel: " << error << "\n";
    viewer.emplace(ViewerSettings{.prefix = kPrefix,
                                  .fixHint = "open the folder again once it is fixed",
                                  .paused = o.paused,
                                  .panelOpen = o.panel,
                                  .clockStart = window.time()},
                   pageHooks(window), panel ? &*panel : nullptr, std::move(m), std::cerr);
  }

  PageOptions options;
  Window window;
  std::optional<Panel> panel;
  std::optional<Viewer> viewer;
  bool announce = false;  // "phong: ready" once the next frame is drawn
  LoadOptions shown;      // what open() loaded last

  // Loads `load` (its paths relative to the current folder) and shows it from `time`; false,
  // with its messages on the page, when it cannot be shown.
  bool open(const LoadOptions& load, double time) {
    shown = load;
    Diagnostics diags;
    std::optional<Scene> scene = loadScene(load, diags);
    std::optional<Renderer> renderer;
    std::optional<PostEffects> effects;
    if (scene) renderer = Renderer::create(*scene, diags);
    if (renderer) effects = PostEffects::create(*scene, diags);
    // As `phong check` prints them: the files' messages, then the shaders'.
    std::cerr << format(diags);
    if (!renderer) {
      std::cerr << "phong: " << load.sm.string() << " is not valid (" << counts(diags) << ")\n";
      std::ostringstream none;  // printed above
      viewer->show(load, LiveScene::start(load, std::nullopt, std::move(diags), none), time);
      announce = false;
      setTitle("phong: error");
      return false;
    }
    std::cout << "phong: " << load.sm.string() << ": " << scene->objects.size() << " objects, "
              << scene->lights.size() << " lights (" << counts(diags) << ")\n";
    viewer->show(load, LiveScene(load, std::move(*scene), std::move(*renderer), std::move(effects)),
                 time);
    announce = true;
    return true;
  }

  void frame() {
    window.pollEvents();
    ViewerInput in = readInput(window);
    in.width = options.width;
    in.height = options.height;
    viewer->frame(in);
    if (announce) {
      announce = false;
      setTitle("phong: ready");
    }
  }
};

std::unique_ptr<Page> page;

void onFrame() { page->frame(); }

int run() {
  // The address's parameters, over a shared scene's settings (index.html).
  const char* query = emscripten_run_script_string("phongQuery()");
  std::optional<PageOptions> options = readOptions(query ? query : "");
  const std::vector<std::string> names = listScenes(options ? options->scene : "");
  if (!options) return 1;

  std::string error;
  // One sample per pixel: the same pixels as `phong render`.
  std::optional<Window> window = Window::open(options->width, options->height, "phong", error, 0);
  if (!window) {
    std::cerr << "phong: " << error << "\n";
    return 1;
  }
  std::optional<MarkerPainter> markers = MarkerPainter::create(error);
  if (!markers) {
    std::cerr << "phong: " << error << "\n";
    return 1;
  }
  page = std::make_unique<Page>(*options, std::move(*window), std::move(*markers));
  std::cerr << page->viewer->keyList();
  // A scene phong share wrote into the page: opened as a folder, with its settings.
  if (emscripten_run_script_int("phongShared()")) {
    emscripten_run_script("phongOpenShared()");
    return 0;
  }
  // A name, not a path: only the bundled scenes.
  if (std::find(names.begin(), names.end(), options->scene) == names.end()) {
    std::cerr << "phong: no bundled scene '" << options->scene << "'\n";
    setTitle("phong: error");
    return 0;
  }
  LoadOptions load;
  load.sm = kScenes / options->scene / "SM.txt";
  load.engineShaders = kShaders;
  page->open(load, options->time);
  return 0;
}

// Lines of `text`, each one a path.
std::vector<std::filesystem::path> linesOf(std::string_view text) {
  std::vector<std::filesystem::path> out;
  while (!text.empty()) {
    const size_t end = std::min(text.find('\n'), text.size());
    if (end > 0) out.emplace_back(std::string(text.substr(0, end)));
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return out;
}

}  // namespace
}  // namespace phong

// Called by index.html once it has written an opened folder under `root`: loads `sm` with `rm`
// (empty: RM.txt beside it), `em` (empty: EM.txt beside the RM.txt, if any) and the --base
// folders `bases` (one a line), all relative to `root`, which becomes the current folder (as
// `phong check` run there), shown from `time` seconds. 1 when the scene is shown.
extern "C" EMSCRIPTEN_KEEPALIVE int phong_open(const char* root, const char* sm, const char* rm,
                                               const char* em, const char* bases, double time) {
  if (!phong::page) {
    std::cerr << "phong: there is no canvas to draw on (see above)\n";
    phong::setTitle("phong: error");
    return 0;
  }
  std::error_code ec;
  std::filesystem::current_path(root, ec);
  if (ec) {
    std::cerr << "phong: cannot open " << root << ": " << ec.message() << "\n";
    phong::setTitle("phong: error");
    return 0;
  }
  phong::LoadOptions load;
  load.sm = sm;
  load.rm = rm;
  load.em = em;
  load.bases = phong::linesOf(bases);
  load.engineShaders = phong::kShaders;
  return phong::page->open(load, time) ? 1 : 0;
}

// The page's finder of the scene in an opened folder is phong's own (scene/scene_finder.h): the
// kind of a file by its name ("SM", "RM", "EM" or ""), and the scenes under `root`, the
// likeliest first, a line each: the SM file, the RM file ("" for RM.txt beside it) and the
// --base folder ("" for none), tab-separated and relative to `root`.
extern "C" EMSCRIPTEN_KEEPALIVE const char* phong_file_kind(const char* path) {
  for (const char* kind : {"SM", "RM", "EM"})
    if (phong::isSceneFile(std::filesystem::path(path).filename(), kind)) return kind;
  return "";
}
extern "C" EMSCRIPTEN_KEEPALIVE const char* phong_find_scenes(const char* root) {
  static std::string out;
  out.clear();
  const auto rel = [&](const std::filesystem::path& p) {
    return p.empty() ? std::string() : p.lexically_relative(root).generic_string();
  };
  for (const phong::FoundScene& f : phong::findScenes(root))
    out += rel(f.sm) + "\t" + rel(f.rm) + "\t" + (f.bases.empty() ? "" : rel(f.bases[0])) + "\n";
  return out.c_str();
}

// Save as page (index.html): the scene shown, its panel's edits written into its SM file first,
// as a package: the settings a page opens it with (JSON), the folder holding its files, then each
// file's path, a line each; "" when no scene is shown or the edits could not be written.
extern "C" EMSCRIPTEN_KEEPALIVE const char* phong_page_scene() {
  static std::string out;
  out.clear();
  if (!phong::page || !phong::page->viewer || !phong::page->viewer->scene()) return "";
  phong::Viewer& viewer = *phong::page->viewer;
  if (viewer.unsaved() && !viewer.saveEdits()) return "";
  const phong::Scene& scene = *viewer.scene();
  const phong::ScenePackage package = phong::scenePackage(scene, phong::kShaders);
  const phong::PageOptions& o = phong::page->options;
  out = phong::pageSettingsJson(package, scene,
                                {phong::page->shown.bases, viewer.effect(), viewer.sceneTime(),
                                 viewer.paused(), o.width, o.height});
  out += "\n" + package.root.string();
  for (const std::filesystem::path& f : package.files) out += "\n" + f.string();
  return out.c_str();
}

// The shown scene's post effects, one name a line, and which is shown (-1: none), for the page's
// picker; phong_effect shows one, as F1, F2... do.
extern "C" EMSCRIPTEN_KEEPALIVE const char* phong_effects() {
  static std::string names;
  names.clear();
  if (phong::page && phong::page->viewer)
    if (const phong::Scene* scene = phong::page->viewer->scene())
      for (const phong::PostEffect& e : scene->effects)
        names += (e.engine ? e.name + " (the engine's)" : e.name) + "\n";
  return names.c_str();
}
extern "C" EMSCRIPTEN_KEEPALIVE int phong_shown_effect() {
  return phong::page && phong::page->viewer ? phong::page->viewer->effect() : -1;
}
extern "C" EMSCRIPTEN_KEEPALIVE void phong_effect(int index) {
  if (phong::page && phong::page->viewer) phong::page->viewer->chooseEffect(index);
}

int main() {
  if (phong::run() != 0) {
    phong::setTitle("phong: error");
    return 1;
  }
  // The browser calls a frame per display refresh; main returns and the page keeps running.
  emscripten_set_main_loop(phong::onFrame, 0, false);
  return 0;
}
