#include "scene/paths.h"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "formats/text.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

bool isWanted(const fs::path& p, bool wantFolder) {
  std::error_code ec;
  return wantFolder ? fs::is_directory(p, ec) || fs::is_regular_file(p, ec)
                    : fs::is_regular_file(p, ec);
}

// Walks `rel` one component at a time, matching each name without regard to case.
std::optional<fs::path> caseInsensitive(const fs::path& root, const fs::path& rel, bool wantFolder) {
  fs::path at = root;
  for (const fs::path& part : rel) {
    std::string name = part.string();
    if (name == "." || name.empty()) continue;
    if (name == "..") {
      at /= "..";
      continue;
    }
    std::error_code ec;
    if (fs::exists(at / part, ec)) {
      at /= part;
      continue;
    }
    std::optional<fs::path> match;
    for (fs::directory_iterator it(at, ec), end; !ec && it != end; it.increment(ec))
      if (iequals(it->path().filename().string(), name)) {
        match = it->path();
        break;
      }
    if (!match) return std::nullopt;
    at = *match;
  }
  if (!isWanted(at, wantFolder)) return std::nullopt;
  return at;
}

}  // namespace

std::optional<Resolved> resolvePath(const std::string& written, const std::vector<fs::path>& roots,
                                    bool wantFolder, std::vector<fs::path>& tried) {
  std::string norm = written;
  for (char& c : norm)
    if (c == '\\') c = '/';
  fs::path rel(norm);
  std::vector<fs::path> candidates;
  if (rel.is_absolute())
    candidates.push_back(rel);
  else
    for (const fs::path& root : roots) candidates.push_back(root / rel);
  for (const fs::path& c : candidates) {
    // Two roots may lead to one place (--base X and X/../Resources): it is listed once.
    const fs::path normal = c.lexically_normal();
    if (std::find(tried.begin(), tried.end(), normal) == tried.end()) tried.push_back(normal);
    if (isWanted(c, wantFolder)) return Resolved{c.lexically_normal(), false};
  }
  for (const fs::path& root : rel.is_absolute() ? std::vector<fs::path>{"/"} : roots) {
    fs::path r = rel.is_absolute() ? rel.relative_path() : rel;
    if (auto m = caseInsensitive(root, r, wantFolder)) return Resolved{m->lexically_normal(), true};
  }
  return std::nullopt;
}

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

std::optional<std::string> readFile(const fs::path& p, size_t limit, std::string& why) {
  std::error_code ec;
  auto size = fs::file_size(p, ec);
  if (ec) {
    why = ec.message();
    return std::nullopt;
  }
  if (size > limit) {
    why = "the file is " + std::to_string(size) + " bytes, more than the limit of " +
          std::to_string(limit);
    return std::nullopt;
  }
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    why = "cannot open it for reading";
    return std::nullopt;
  }
  std::string data(static_cast<size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<size_t>(in.gcount()) != size) {
    why = "read " + std::to_string(in.gcount()) + " of " + std::to_string(size) + " bytes";
    return std::nullopt;
  }
  return data;
}

}  // namespace phong
