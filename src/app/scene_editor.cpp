#include "app/scene_editor.h"

#include "scene/paths.h"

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
  std::string why;
  std::optional<std::string> text = readFile(options_.sm, size_t(64) << 20, why);
  if (!text) {
    Diagnostic d;
    d.file = file;
    d.message = "cannot read the scene file to save into it: " + why;
    failure_.add(std::move(d));
  }
  std::optional<std::string> edited =
      text ? editSm(*text, file, edits, failure_) : std::optional<std::string>();
  if (edited && *edited != *text && !replaceFile(options_.sm, *edited, why)) {
    Diagnostic d;
    d.file = file;
    d.message = why;
    failure_.add(std::move(d));
    edited.reset();
  }
  out << format(failure_);
  if (!edited) {
    out << "phong view: not saved; " << file << " is as it was\n";
    return false;
  }
  out << (*edited == *text ? "phong view: nothing to save: " + file + " holds these values\n"
                           : "phong view: saved " + file + "\n");
  saved_ = shown_;
  unsaved_ = false;
  return true;
}

}  // namespace phong
