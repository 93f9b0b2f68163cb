// The scene `phong view` shows, with its renderer, and reading it again from its files (R, or
// when one of them changes). Until a first load succeeds it shows nothing and says why.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <utility>
#include <vector>

#include "formats/diagnostics.h"
#include "gpu/post_effects.h"
#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

class LiveScene {
 public:
  // `scene` as loaded with `options`, its renderer and effects on the current context (made here
  // when not given, their messages dropped).
  LiveScene(LoadOptions options, Scene scene, Renderer renderer,
            std::optional<PostEffects> effects = std::nullopt);

  // The first load with `options`: `scene` (none when it failed), with `diags` its messages,
  // gets a renderer on the current context (its messages go to `out`). When there is no scene
  // or no renderer, nothing is shown and failure() says why until a reload succeeds.
  static LiveScene start(LoadOptions options, std::optional<Scene> scene, Diagnostics diags,
                         std::ostream& out);

  // Reads every file again. On any error (a file, the scene, a shader that does not compile)
  // the messages go to `out` and to failure(), and the scene shown stays as it was; true when
  // the new one replaced it (failure() is then empty). Warnings go to `out` too.
  bool reload(std::ostream& out);

  // Shows `edited`, a copy of scene() with other values: the renderer takes them as they are
  // when only per-frame values changed, else it is made again. On failure the messages go to
  // `out` and the scene shown stays as it was; true when `edited` replaced it.
  bool apply(const Scene& edited, std::ostream& out);

  // The first file the scene was read from (SM.txt, RM.txt, meshes, images, shaders and the
  // files they include) that has changed or gone since the last load or reload; empty if none.
  // After a failed one, the files it read and those its messages name are watched too.
  std::filesystem::path changedFile() const;

  // Whether a scene is shown: false until a load succeeds. scene() and renderer() need one.
  bool loaded() const { return renderer_.has_value(); }
  // The messages of the last load or reload when it failed; empty when it succeeded.
  const Diagnostics& failure() const { return failure_; }

  const Scene& scene() const { return *scene_; }
  Renderer& renderer() { return *renderer_; }
  // The programs and targets of the scene's post effects.
  PostEffects& effects() { return *effects_; }

 private:
  explicit LiveScene(LoadOptions options) : options_(std::move(options)) {}
  // Takes `scene` and `renderer` when both are there, else keeps `diags` as the failure.
  bool take(std::optional<Scene> scene, std::optional<Renderer> renderer,
            std::optional<PostEffects> effects, Diagnostics diags);
  void noteFileTimes(const Scene* attempted);

  LoadOptions options_;
  std::optional<Scene> scene_;
  std::optional<Renderer> renderer_;  // there exactly when scene_ is
  std::optional<PostEffects> effects_;
  Diagnostics failure_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> files_;
};

}  // namespace phong
