// Finding and reading the files a resource list names (RM.txt, EM.txt): where each was looked
// for when it is missing, letter-case warnings, size limits, and shader records' two stages.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/rm.h"
#include "scene/scene.h"

namespace phong {

// "a, b, c", each place once.
std::string joinPaths(const std::vector<std::filesystem::path>& paths);

// The file `ref` names under `roots` (scene/paths resolvePath); when it is missing, an error at
// `ref` ("cannot find the <what> '...'") and a note of every place looked at.
std::optional<std::filesystem::path> findFile(const PathRef& ref, const char* what,
                                              const std::vector<std::filesystem::path>& roots,
                                              SourceReporter& report, bool folderOk = false);

// The file at `p`, or an error at `ref` saying why it cannot be read.
std::optional<std::string> readResource(const std::filesystem::path& p, const PathRef& ref,
                                        size_t limit, SourceReporter& report);

// A shader record: its two files and its UNIFORM / ATTRIBUTE lines.
struct ShaderRecord {
  const RecordHead& head;
  const PathRef& vs;
  const PathRef& fs;
  std::span<const BindingLine> bindings;
  RenderStates states;
  ShaderKind kind = ShaderKind::Scene;
};

// The record's shader: both stages found under `roots`, read, checked to be text and their
// #include lines expanded (engine includes from `engineShaders`); its binding lines checked.
// Errors at the record's lines in `report` (whose text the bindings' messages point into).
std::optional<Shader> readShader(const ShaderRecord& record,
                                 const std::vector<std::filesystem::path>& roots,
                                 const std::filesystem::path& engineShaders,
                                 SourceReporter& report, std::string_view recordText,
                                 Diagnostics& out);

}  // namespace phong
