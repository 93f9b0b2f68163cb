#include "app/scene_editor.h"

namespace phong {

void SceneEditor::loaded(const Scene& scene) {
  SceneValues values = valuesOf(scene);
  if (!editsBetween(values, shown_, scene.anglesInDegrees).empty()) history_ = EditHistory();
  degrees_ = scene.anglesInDegrees;
  failure_ = Diagnostics();
  saved_ = values;
  holding_ = false;
  showing(std::move(values));
}

void SceneEditor::changed(const Scene& edited, bool holding) {
  if (!holding_) history_.record(shown_);
  holding_ = holding;
  showing(valuesOf(edited));
}

bool SceneEditor::undo(Scene& edited) {
  if (!history_.undo(shown_)) return false;
  applyValues(edited, shown_);
  showing(shown_);
  return true;
}

bool SceneEditor::redo(Scene& edited) {
  if (!history_.redo(shown_)) return false;
  applyValues(edited, shown_);
  showing(shown_);
  return true;
}

void SceneEditor::showing(SceneValues values) {
  shown_ = std::move(values);
  unsaved_ = !editsBetween(saved_, shown_, degrees_).empty();
}

bool SceneEditor::save(std::ostream& out) {
  failure_ = Diagnostics();
  const std::string file = options_.sm.string();
  std::vector<SmEdit> edits = options_.edits;
  for (SmEdit& e : editsBetween(saved_, shown_, degrees_)) edits.push_back(std::move(e));
  const SmWrite written = writeSmEdits(options_.sm, edits, failure_);
  out << format(failure_);
  if (written == SmWrite::Failed) {
    out << "phong view: not saved; " << file << " is as it was\n";
    return false;
  }
  out << (written == SmWrite::Unchanged
              ? "phong view: nothing to save: " + file + " holds these values\n"
              : "phong view: saved " + file + "\n");
  saved_ = shown_;
  unsaved_ = false;
  return true;
}

}  // namespace phong
