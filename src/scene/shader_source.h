#pragma once
// Shader files may #include others: the text a stage is compiled from, and where each of its
// lines was written, so that compiler messages point into the right file.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"

namespace phong {

struct SourceMap {
  struct File {
    std::string path, text;
  };
  struct Line {
    int file = 0, line = 0;  // an index into files; 1-based
  };
  std::vector<File> files;  // the stage's own file first, then every file it includes
  std::vector<Line> lines;  // one per line of the expanded text; empty when nothing was included
};

// Where line `line` of a stage's expanded text was written.
struct SourcePlace {
  std::string path;
  std::string_view text;  // the whole of that file
  int line;
};
SourcePlace placeOf(const std::string& path, std::string_view expanded, const SourceMap& map,
                    int line);

// Replaces every `#include "name"` line of `text` (the file at `path`) with the text of the file
// it names, found beside the including file or else in `engineShaders`. A file is included at
// most once per stage; one that includes itself, through others or not, is an error. Errors
// point at the #include line. Returns the expanded text, or nullopt after an error.
std::optional<std::string> expandIncludes(const std::filesystem::path& path,
                                          const std::string& text,
                                          const std::filesystem::path& engineShaders,
                                          SourceMap& map, Diagnostics& out);

}  // namespace phong
