// Finding the files a scene names: search roots, Windows separators, letter case.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phong {

struct Resolved {
  std::filesystem::path path;
  bool caseMismatch = false;  // found only by ignoring letter case
};

// Tries `written` (quotes stripped, '\' read as '/') under each root in order, then again
// ignoring letter case. `tried` receives every candidate looked at, each
// once (two roots that lead to one place give one candidate).
std::optional<Resolved> resolvePath(const std::string& written,
                                    const std::vector<std::filesystem::path>& roots, bool wantFolder,
                                    std::vector<std::filesystem::path>& tried);

// The last component of `path`: "textures/wood.tga" is "wood.tga".
std::string fileName(const std::string& path);

// The largest text file (SM.txt, RM.txt, a shader) read.
constexpr size_t kMaxTextFile = size_t(64) << 20;

// Reads a whole file; nothing when it cannot be opened or is larger than `limit` bytes.
std::optional<std::string> readFile(const std::filesystem::path& p, size_t limit, std::string& why);

}  // namespace phong
