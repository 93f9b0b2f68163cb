// Editing SM.txt where it stands (`phong set`, `--set`, the panel's Save): only the bytes of the
// values that change are rewritten. Comments, blank lines, record order, keyword spelling,
// separators, the components a line gives, line endings and a missing final newline stay as
// they were; a field a record lacks is added to it in the file's own style.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "formats/diagnostics.h"
#include "formats/sm_keywords.h"

namespace phong {

// One KEY=VALUE: object.ID.FIELD, light.ID.FIELD, camera.FIELD, ambient.COLOR|WEIGHT or
// fog.COLOR|START|RANGE, FIELD any keyword of the record (any case), VALUE its numbers (commas
// or blanks between them) or word.
struct SmEdit {
  SmRecord record = SmRecord::Object;
  int id = 0;  // objects and lights
  std::string field;
  // Its values, as they are written; a component given as `*` keeps the one the line has.
  std::string value;
  std::string spelled;  // KEY=VALUE as given, for messages
  // What the program's own edits (the panel's Save) may also say: the object section it is in
  // (IDs may repeat across #Objects and #Skybox), to change the field only where the record
  // writes it, or to take its line away (a RANGE of 0: none).
  std::optional<Purpose> purpose;
  bool onlyWhereWritten = false;
  bool remove = false;
};

// Reads "light.1.COLOR=1,0.5,0"; nothing, with `error` saying what was expected, when it is not
// of that form (the record and the field are looked up by editSm).
std::optional<SmEdit> parseSmEdit(std::string_view text, std::string& error);

// The shortest text that reads back as `v`: how values the program makes are written.
std::string smNumber(float v);

// `text` (the SM.txt named `file`) with `edits` made, a later edit of a field replacing an
// earlier one. A value equal to the one written leaves its bytes as they are. Nothing, with the
// reasons on `out`, when an edit names a record or field the file does not have, gives the wrong
// count or kind of values, or leaves the file with errors it did not have.
std::optional<std::string> editSm(std::string_view text, std::string_view file,
                                  std::span<const SmEdit> edits, Diagnostics& out);

// Writes `contents` to a temporary file beside `path` and renames it over `path`, so that a
// failure leaves the old file whole; false with `error` saying why.
bool replaceFile(const std::filesystem::path& path, std::string_view contents, std::string& error);

}  // namespace phong
