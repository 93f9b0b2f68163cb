// The viewer's error box: a scene's errors drawn over the frame, as the terminal shows them,
// built with imgui.h inside a Panel frame.
#pragma once

#include <string>
#include <vector>

#include "formats/diagnostics.h"

namespace phong {

struct ErrorLine {
  enum class Kind { Error, Note, Source, Caret };  // what a line of format() is
  Kind kind = Kind::Error;
  std::string text;  // without its line end
};

// The errors of `diags` and the notes that follow them, line by line as format() writes them
// (the warnings are left to the terminal).
std::vector<ErrorLine> errorLines(const Diagnostics& diags);

// A box along the bottom of the window with errorLines(diags) in the default (monospace) font,
// under a line saying what is shown meanwhile: the scene as it was (`sceneShown`), or nothing;
// `next`: what brings the fix in.
void errorOverlay(const Diagnostics& diags, bool sceneShown,
                  const char* next = "the files are read again when one changes");

}  // namespace phong
