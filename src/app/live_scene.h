// The scene `phong view` shows, with its renderer, and reading it again from its files (R).
#pragma once

#include <ostream>

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

class LiveScene {
 public:
  // `scene` as loaded with `options`, and its renderer on the current context.
  LiveScene(LoadOptions options, Scene scene, Renderer renderer)
      : options_(std::move(options)), scene_(std::move(scene)), renderer_(std::move(renderer)) {}

  // Reads every file again. On any error (a file, the scene, a shader that does not compile)
  // the messages go to `out` and the scene shown stays as it was; true when the new one
  // replaced it. Warnings go to `out` too.
  bool reload(std::ostream& out);

  const Scene& scene() const { return scene_; }
  Renderer& renderer() { return renderer_; }

 private:
  LoadOptions options_;
  Scene scene_;
  Renderer renderer_;
};

}  // namespace phong
