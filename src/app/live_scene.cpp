#include "app/live_scene.h"

namespace phong {

bool LiveScene::reload(std::ostream& out) {
  Diagnostics diags;
  std::optional<Scene> scene = loadScene(options_, diags);
  std::optional<Renderer> renderer;
  if (scene) renderer = Renderer::create(*scene, diags);
  out << format(diags);
  if (!renderer) return false;
  scene_ = std::move(*scene);
  renderer_ = std::move(*renderer);
  return true;
}

}  // namespace phong
