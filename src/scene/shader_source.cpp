#include "scene/shader_source.h"

#include <algorithm>

#include "scene/paths.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxExpanded = size_t(64) << 20;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Where `line` has a '#' as its first character outside comments (npos if it has none), and
// whether a /* comment is still open at its end.
size_t directiveStart(std::string_view line, bool& inComment) {
  size_t hash = std::string_view::npos;
  bool seenCode = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const bool pair = i + 1 < line.size();
    if (inComment) {
      if (line[i] == '*' && pair && line[i + 1] == '/') {
        inComment = false;
        ++i;
      }
      continue;
    }
    if (line[i] == '/' && pair && line[i + 1] == '/') break;
    if (line[i] == '/' && pair && line[i + 1] == '*') {
      inComment = true;
      ++i;
      continue;
    }
    if (isBlank(line[i]) || seenCode) continue;
    seenCode = true;
    if (line[i] == '#') hash = i;
  }
  return hash;
}

std::string shown(std::string_view rest) {
  if (rest.empty()) return "the end of the line";
  return "'" + std::string(rest.substr(0, std::min<size_t>(rest.size(), 20))) + "'";
}

class Expander {
 public:
  Expander(const fs::path& engineShaders, SourceMap& map, Diagnostics& out)
      : engineShaders_(engineShaders), map_(map), out_(out) {}

  bool expand(const fs::path& path, std::string text) {
    const int file = static_cast<int>(map_.files.size());
    map_.files.push_back({path.string(), std::move(text)});
    open_.push_back(key(path));
    // map_.files grows while this file's lines are walked: work on a copy of the text.
    const std::string own = map_.files[static_cast<size_t>(file)].text;
    bool inComment = false;
    int number = 0;
    for (size_t pos = 0; pos <= own.size();) {
      size_t end = own.find('\n', pos);
      if (end == std::string::npos) end = own.size();
      const std::string_view line(own.data() + pos, end - pos);
      if (end == own.size() && line.empty() && number > 0) break;  // after the final newline
      pos = end + 1;
      ++number;
      const size_t hash = directiveStart(line, inComment);
      if (hash != std::string_view::npos) {
        std::string name;
        int nameCol = 0;
        const Directive d = parseInclude(file, number, line, hash, name, nameCol);
        if (d == Directive::Malformed) return false;
        if (d == Directive::Include) {
          if (!include(file, number, nameCol, name, path)) return false;
          continue;
        }
      }
      if (expanded_.size() + line.size() + 1 > kMaxExpanded) {
        reporter(file).error(number, 1, 1,
                             "the shader with its included files is longer than " +
                                 std::to_string(kMaxExpanded >> 20) + " MiB");
        return false;
      }
      expanded_.append(line);
      expanded_ += '\n';
      map_.lines.push_back({file, number});
    }
    open_.pop_back();
    done_.push_back(key(path));
    return true;
  }

  std::string take() { return std::move(expanded_); }

 private:
  enum class Directive { Other, Include, Malformed };

  static std::string key(const fs::path& p) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(p, ec);
    return (ec ? p : canonical).lexically_normal().string();
  }

  SourceReporter reporter(int file) {
    const SourceMap::File& f = map_.files[static_cast<size_t>(file)];
    return SourceReporter(out_, f.path, f.text);
  }

  Directive parseInclude(int file, int number, std::string_view line, size_t hash,
                         std::string& name, int& nameCol) {
    size_t i = hash + 1;
    while (i < line.size() && isBlank(line[i])) ++i;
    constexpr std::string_view kWord = "include";
    if (line.substr(i, kWord.size()) != kWord) return Directive::Other;
    i += kWord.size();
    if (i < line.size() && !isBlank(line[i]) && line[i] != '"' && line[i] != '<')
      return Directive::Other;  // a longer word
    while (i < line.size() && isBlank(line[i])) ++i;
    const char close = i < line.size() && line[i] == '<' ? '>' : '"';
    const size_t stop = i < line.size() && (line[i] == '"' || line[i] == '<')
                            ? line.find(close, i + 1)
                            : std::string_view::npos;
    if (stop == std::string_view::npos || stop == i + 1) {
      reporter(file).error(
          number, static_cast<int>(i) + 1, 1,
          "expected a file name in quotes after #include, found " + shown(line.substr(i)));
      return Directive::Malformed;
    }
    name = std::string(line.substr(i + 1, stop - i - 1));
    nameCol = static_cast<int>(i) + 1;
    size_t j = stop + 1;
    while (j < line.size() && isBlank(line[j])) ++j;
    if (j < line.size() && line.substr(j, 2) != "//" && line.substr(j, 2) != "/*") {
      reporter(file).error(number, static_cast<int>(j) + 1, 1,
                           "expected the end of the line after #include \"" + name + "\", found " +
                               shown(line.substr(j)));
      return Directive::Malformed;
    }
    return Directive::Include;
  }

  bool include(int file, int number, int col, const std::string& name, const fs::path& from) {
    const int length = static_cast<int>(name.size()) + 2;
    std::vector<fs::path> roots{from.parent_path()};
    if (!engineShaders_.empty()) roots.push_back(engineShaders_);
    std::vector<fs::path> tried;
    std::optional<Resolved> found = resolvePath(name, roots, false, tried);
    if (!found) {
      std::string where;
      for (const fs::path& t : tried) where += (where.empty() ? "" : ", ") + t.string();
      SourceReporter report = reporter(file);
      report.error(number, col, length, "cannot find the included file \"" + name + "\"");
      report.note(number, 0, 0, "looked for " + where + " (and the same ignoring letter case)");
      return false;
    }
    if (found->caseMismatch)
      reporter(file).warning(number, col, length,
                             "\"" + name + "\" was found only by ignoring letter case, as '" +
                                 found->path.string() + "': rename it for case-sensitive systems");
    const std::string k = key(found->path);
    if (std::find(open_.begin(), open_.end(), k) != open_.end()) {
      reporter(file).error(number, col, length,
                           "\"" + name + "\" includes itself (through the files that include it)");
      return false;
    }
    if (std::find(done_.begin(), done_.end(), k) != done_.end()) return true;  // once per stage
    std::string why;
    std::optional<std::string> text = readFile(found->path, kMaxExpanded, why);
    if (!text) {
      reporter(file).error(number, col, length,
                           "cannot read '" + found->path.string() + "': " + why);
      return false;
    }
    if (text->find('\0') != std::string::npos) {
      reporter(file).error(number, col, length,
                           "the included file '" + found->path.string() +
                               "' holds binary data: expected GLSL source text");
      return false;
    }
    return expand(found->path, std::move(*text));
  }

  fs::path engineShaders_;
  SourceMap& map_;
  Diagnostics& out_;
  std::string expanded_;
  std::vector<std::string> open_, done_;
};

}  // namespace

SourcePlace placeOf(const std::string& path, std::string_view expanded, const SourceMap& map,
                    int line) {
  if (map.lines.empty() || line < 1 || line > static_cast<int>(map.lines.size()))
    return {path, expanded, line};
  const SourceMap::Line& at = map.lines[static_cast<size_t>(line - 1)];
  const SourceMap::File& f = map.files[static_cast<size_t>(at.file)];
  return {f.path, f.text, at.line};
}

std::optional<std::string> expandIncludes(const fs::path& path, const std::string& text,
                                          const fs::path& engineShaders, SourceMap& map,
                                          Diagnostics& out) {
  map = {};
  Expander expander(engineShaders, map, out);
  if (!expander.expand(path, text)) return std::nullopt;
  if (map.files.size() == 1) {  // nothing included: the text as it was
    map = {};
    return text;
  }
  return expander.take();
}

}  // namespace phong
