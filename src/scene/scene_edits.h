// The values `phong view`'s panel edits, apart from the scene's resources: what undo and redo
// step through, and the SM.txt edits that Save writes for them (formats/sm_edit.h).
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "formats/sm_edit.h"
#include "scene/scene.h"

namespace phong {

struct SceneValues {
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  std::vector<Light> lights;
  std::vector<Object> objects;
};

SceneValues valuesOf(const Scene& scene);
// `scene` with `values` (taken from it or a scene with the same lights and objects).
void applyValues(Scene& scene, const SceneValues& values);

// The edits that turn the SM.txt that reads as `saved` into one that reads as `now`: only the
// fields that differ, a vector's unchanged components as written, ROTATION in the file's unit
// (Scene::anglesInDegrees).
std::vector<SmEdit> editsBetween(const SceneValues& saved, const SceneValues& now,
                                 bool anglesInDegrees);

// Makes `edits` in the SM.txt at `path` and replaces the file when that changes it
// (replaceFile); Failed, with the reasons on `out` and the file as it was, when the file cannot
// be read or written or an edit does not fit it (editSm).
enum class SmWrite { Failed, Unchanged, Written };
SmWrite writeSmEdits(const std::filesystem::path& path, std::span<const SmEdit> edits,
                     Diagnostics& out);

// Undo and redo over whole edits (a drag of a slider is one).
class EditHistory {
 public:
  // Before an edit: `before` is what undo goes back to; redo is forgotten.
  void record(SceneValues before);
  // Steps `current` back (or forward), keeping it for the other way; false when there is
  // nothing to step to.
  bool undo(SceneValues& current);
  bool redo(SceneValues& current);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }

 private:
  static constexpr size_t kMaxSteps = 200;
  std::vector<SceneValues> undo_, redo_;
};

}  // namespace phong
