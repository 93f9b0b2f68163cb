// The panel's edits of the scene `phong view` shows: undo, redo, and Save, which writes them
// into the SM.txt with the writer of `phong set` (formats/sm_edit.h).
#pragma once

#include <ostream>

#include "formats/diagnostics.h"
#include "scene/scene.h"
#include "scene/scene_edits.h"

namespace phong {

class SceneEditor {
 public:
  explicit SceneEditor(LoadOptions options) : options_(std::move(options)) {}

  // The scene as its files (and --set) give it: what Save compares with. Undo and redo are
  // forgotten unless it reads as what was shown (as after a Save).
  void loaded(const Scene& scene);

  // The panel changed `edited` this frame; `holding`: a widget is still held (a drag goes on,
  // and stays one step to undo).
  void changed(const Scene& edited, bool holding);

  // Steps `edited` back or forward; false when there is nothing to step to.
  bool undo(Scene& edited);
  bool redo(Scene& edited);

  // Writes every value that differs from the files (and the --set edits) into the SM.txt. On
  // failure the messages go to `out` and to failure(), and the file stays as it was.
  bool save(std::ostream& out);

  bool unsaved() const { return unsaved_; }
  const Diagnostics& failure() const { return failure_; }

 private:
  void showing(SceneValues values);

  LoadOptions options_;
  SceneValues saved_, shown_;
  bool degrees_ = false;
  bool holding_ = false;
  bool unsaved_ = false;
  EditHistory history_;
  Diagnostics failure_;
};

}  // namespace phong
