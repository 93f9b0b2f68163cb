#include "scene/resource_files.h"

#include <algorithm>

#include "scene/paths.h"
#include "scene/shader_binding.h"
#include "scene/shader_source.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The text of one stage, or an error at `ref` when it is binary or empty.
bool isShaderText(const std::string& text, const PathRef& ref, SourceReporter& report) {
  const bool binary = text.find('\0') != std::string::npos;
  if (!binary && text.find_first_not_of(" \t\r\n") != std::string::npos) return true;
  report.error(ref.place.line, ref.place.col, ref.place.length,
               "shader file " + quoted(ref.path) + (binary ? " holds binary data" : " is empty") +
                   ": expected GLSL source text");
  return false;
}

}  // namespace

std::string joinPaths(const std::vector<fs::path>& paths) {
  std::vector<fs::path> seen;
  std::string out;
  for (const fs::path& p : paths) {
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
    seen.push_back(p);
    out += (out.empty() ? "" : ", ") + p.string();
  }
  return out;
}

std::optional<fs::path> findFile(const PathRef& ref, const char* what,
                                 const std::vector<fs::path>& roots, SourceReporter& report,
                                 bool folderOk) {
  std::vector<fs::path> tried;
  std::optional<Resolved> r = resolvePath(ref.path, roots, folderOk, tried);
  if (!r) {
    report.error(ref.place.line, ref.place.col, ref.place.length,
                 std::string("cannot find the ") + what + " " + quoted(ref.path));
    report.note(ref.place.line, 0, 0,
                "looked for " + joinPaths(tried) + " (and the same ignoring letter case)");
    return std::nullopt;
  }
  if (r->caseMismatch)
    report.warning(ref.place.line, ref.place.col, ref.place.length,
                   quoted(ref.path) + " was found only by ignoring letter case, as " +
                       quoted(r->path.string()) + ": rename it for case-sensitive systems");
  return r->path;
}

std::optional<std::string> readResource(const fs::path& p, const PathRef& ref, size_t limit,
                                        SourceReporter& report) {
  std::string why;
  std::optional<std::string> data = readFile(p, limit, why);
  if (!data)
    report.error(ref.place.line, ref.place.col, ref.place.length,
                 "cannot read " + quoted(p.string()) + ": " + why);
  return data;
}

std::optional<Shader> readShader(const ShaderRecord& s, const std::vector<fs::path>& roots,
                                 const fs::path& engineShaders, SourceReporter& report,
                                 std::string_view recordText, Diagnostics& out) {
  std::optional<fs::path> vs = findFile(s.vs, "vertex shader", roots, report);
  std::optional<fs::path> fs = findFile(s.fs, "fragment shader", roots, report);
  if (!vs || !fs) return std::nullopt;
  std::optional<std::string> vsText = readResource(*vs, s.vs, kMaxTextFile, report);
  std::optional<std::string> fsText = readResource(*fs, s.fs, kMaxTextFile, report);
  if (!vsText || !fsText) return std::nullopt;
  const bool vsOk = isShaderText(*vsText, s.vs, report);
  if (!isShaderText(*fsText, s.fs, report) || !vsOk) return std::nullopt;
  Shader shader{s.head, vs->string(), fs->string(), {}, {}, {}, {}, s.states, {}, {}, {}};
  bool ok = true;
  shader.kind = s.kind;
  for (const BindingLine& b : s.bindings) {
    const std::optional<ParsedMeaning> m = parseMeaning(b.meaning, b.attribute);
    if (!m || !takesMeaning(s.kind, m->uniform)) {
      report.error(b.meaningPlace.line, b.meaningPlace.col, b.meaningPlace.length,
                   std::string(m ? "" : "unknown ") + (b.attribute ? "attribute" : "uniform") +
                       " meaning '" + b.meaning + "' for '" + b.name + "'" +
                       (m ? (s.kind == ShaderKind::Effect ? ": an effect pass has no object"
                                                          : ": an effect pass's, not an object's")
                          : std::string()) +
                       ": expected " + meaningList(b.attribute, s.kind));
      ok = false;
      continue;
    }
    shader.bindings.push_back({b.attribute, b.name, b.meaning, b.namePlace.line, b.namePlace.col,
                               b.namePlace.length});
  }
  if (!ok) return std::nullopt;
  if (!shader.bindings.empty()) {
    shader.rmPath = report.file();
    shader.rmText = std::string(recordText);
  }
  auto expand = [&](const fs::path& file, const std::string& text, const PathRef& ref,
                    const char* stage, SourceMap& map) {
    std::optional<std::string> code = expandIncludes(file, text, engineShaders, map, out);
    if (!code)
      report.note(ref.place.line, ref.place.col, ref.place.length,
                  "shader " + std::to_string(s.head.id) + "'s " + stage +
                      " shader is read from here");
    return code;
  };
  std::optional<std::string> vsCode = expand(*vs, *vsText, s.vs, "vertex", shader.vsMap);
  std::optional<std::string> fsCode = expand(*fs, *fsText, s.fs, "fragment", shader.fsMap);
  if (!vsCode || !fsCode) return std::nullopt;
  shader.vsSource = std::move(*vsCode);
  shader.fsSource = std::move(*fsCode);
  return shader;
}

}  // namespace phong
