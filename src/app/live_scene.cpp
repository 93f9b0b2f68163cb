#include "app/live_scene.h"

#include <set>

#include "scene/scene_files.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

fs::file_time_type timeOf(const fs::path& p) {
  std::error_code ec;
  const fs::file_time_type t = fs::last_write_time(p, ec);
  return ec ? fs::file_time_type::min() : t;
}

}  // namespace

LiveScene::LiveScene(LoadOptions options, Scene scene, Renderer renderer,
                     std::optional<PostEffects> effects)
    : options_(std::move(options)),
      scene_(std::move(scene)),
      renderer_(std::move(renderer)),
      effects_(std::move(effects)) {
  Diagnostics ignored;
  if (!effects_) effects_ = PostEffects::create(*scene_, ignored);
  noteFileTimes(nullptr);
}

LiveScene LiveScene::start(LoadOptions options, std::optional<Scene> scene, Diagnostics diags,
                           std::ostream& out) {
  LiveScene live(std::move(options));
  Diagnostics gpuDiags;
  std::optional<Renderer> renderer;
  std::optional<PostEffects> effects;
  if (scene) renderer = Renderer::create(*scene, gpuDiags);
  if (renderer) effects = PostEffects::create(*scene, gpuDiags);
  out << format(gpuDiags);
  for (const Diagnostic& d : gpuDiags.items()) diags.add(d);
  live.take(std::move(scene), std::move(renderer), std::move(effects), std::move(diags));
  return live;
}

bool LiveScene::reload(std::ostream& out) {
  Diagnostics diags;
  std::optional<Scene> scene = loadScene(options_, diags);
  std::optional<Renderer> renderer;
  std::optional<PostEffects> effects;
  if (scene) renderer = Renderer::create(*scene, diags);
  if (renderer) effects = PostEffects::create(*scene, diags);
  out << format(diags);
  return take(std::move(scene), std::move(renderer), std::move(effects), std::move(diags));
}

bool LiveScene::take(std::optional<Scene> scene, std::optional<Renderer> renderer,
                     std::optional<PostEffects> effects, Diagnostics diags) {
  const bool ok = scene && renderer && effects && !diags.hasErrors();
  if (ok) {
    scene_ = std::move(scene);
    renderer_ = std::move(renderer);
    effects_ = std::move(effects);
    failure_ = Diagnostics();
  } else {
    failure_ = std::move(diags);
  }
  noteFileTimes(ok ? nullptr : scene ? &*scene : nullptr);  // not retried until a file changes
  return ok;
}

bool LiveScene::apply(const Scene& edited, std::ostream& out) {
  if (!loaded()) return false;
  if (renderer_->setValues(edited)) {
    // Only the values setValues takes can differ: the meshes and images need no copy.
    scene_->lights = edited.lights;
    scene_->objects = edited.objects;
    scene_->ambientColor = edited.ambientColor;
    scene_->ambientWeight = edited.ambientWeight;
    scene_->fog = edited.fog;
    scene_->camera = edited.camera;
    return true;
  }
  Diagnostics diags;
  std::optional<Renderer> renderer = Renderer::create(edited, diags);
  out << format(diags);
  if (!renderer) return false;
  scene_ = edited;
  renderer_ = std::move(*renderer);
  return true;
}

fs::path LiveScene::changedFile() const {
  for (const auto& [path, time] : files_)
    if (timeOf(path) != time) return path;
  return {};
}

void LiveScene::noteFileTimes(const Scene* attempted) {
  // What is shown, what a failed attempt read, and the files its messages name.
  std::vector<fs::path> files;
  if (scene_) files = sceneFiles(*scene_);
  if (attempted) {
    const std::vector<fs::path> more = sceneFiles(*attempted);
    files.insert(files.end(), more.begin(), more.end());
  }
  files.push_back(options_.sm);
  files.push_back(options_.rm.empty() ? options_.sm.parent_path() / "RM.txt" : options_.rm);
  for (const Diagnostic& d : failure_.items())
    if (!d.file.empty()) files.emplace_back(d.file);
  files_.clear();
  std::set<fs::path> seen;
  for (const fs::path& p : files)
    if (seen.insert(p).second) files_.emplace_back(p, timeOf(p));
}

}  // namespace phong
