// The scene `phong view` shows, with its renderer, and reading it again from its files (R, or
// when one of them changes).
#pragma once

#include <filesystem>
#include <ostream>
#include <utility>
#include <vector>

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

class LiveScene {
 public:
  // `scene` as loaded with `options`, and its renderer on the current context.
  LiveScene(LoadOptions options, Scene scene, Renderer renderer);

  // Reads every file again. On any error (a file, the scene, a shader that does not compile)
  // the messages go to `out` and the scene shown stays as it was; true when the new one
  // replaced it. Warnings go to `out` too.
  bool reload(std::ostream& out);

  // Shows `edited`, a copy of scene() with other values: the renderer takes them as they are
  // when only per-frame values changed, else it is made again. On failure the messages go to
  // `out` and the scene shown stays as it was; true when `edited` replaced it.
  bool apply(const Scene& edited, std::ostream& out);

  // The first file the scene was read from (SM.txt, RM.txt, meshes, images, shaders and the
  // files they include) that has changed or gone since the last load or reload; empty if none.
  std::filesystem::path changedFile() const;

  const Scene& scene() const { return scene_; }
  Renderer& renderer() { return renderer_; }

 private:
  void noteFileTimes();

  LoadOptions options_;
  Scene scene_;
  Renderer renderer_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> files_;
};

}  // namespace phong
