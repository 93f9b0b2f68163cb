// Checks of generated scene assets: phong_make_assets' output against the committed files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/geometric.hpp>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"
#include "support.h"

namespace phong::test {

// "models/x.nfg", "textures/y.tga", ... under `root` (or the files of `root/subdir`).
inline std::set<std::string> assetFiles(const std::filesystem::path& root,
                                        const std::string& subdir = "") {
  std::set<std::string> files;
  const std::vector<std::string> dirs =
      subdir.empty() ? std::vector<std::string>{"models", "textures"} : std::vector{subdir};
  for (const std::string& dir : dirs) {
    if (!std::filesystem::is_directory(root / dir)) continue;
    for (const std::filesystem::directory_entry& e :
         std::filesystem::directory_iterator(root / dir))
      if (e.is_regular_file()) files.insert(dir + "/" + e.path().filename().string());
  }
  return files;
}

// Runs phong_make_assets (built beside phong) with `args`; returns what went wrong, or "".
inline std::string runMakeAssets(const std::string& args) {
  const std::filesystem::path generator =
      std::filesystem::path(PHONG_BINARY).parent_path() / "phong_make_assets";
  if (!std::filesystem::exists(generator))
    return generator.string() + " is missing: build it (target phong_make_assets) first";
  const std::string command = shellQuote(generator.string()) + " " + args;
  const CommandResult r = runCommand(command);
  if (r.exitCode != 0)
    return command + " failed with status " + std::to_string(r.exitCode) + ": " + r.output + "\n";
  return "";
}

// A suite whose tests read what the generator wrote, run once per test process into a folder
// of its own (ctest runs each test in its own process, possibly in parallel). `Suite` is the
// fixture itself, so that each suite has its own folder and problem.
template <class Suite>
class GeneratedAssetsTest : public ::testing::Test {
 protected:
  // Empties the folder `name`_PID under the temporary folder, for the generator's output.
  static void startIn(const std::string& name) {
    out_ = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    std::error_code ec;
    std::filesystem::remove_all(out_, ec);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    std::filesystem::remove_all(out_, ec);
  }
  void SetUp() override { ASSERT_TRUE(problem_.empty()) << problem_; }

  static inline std::filesystem::path out_;
  static inline std::string problem_;  // what went wrong running the generator
};

// Where two byte strings first differ, and their sizes.
inline std::string firstDifference(const std::string& a, const std::string& b) {
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const auto line = 1 + std::count(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i), '\n');
  std::ostringstream s;
  s << "first difference at byte " << i << " (line " << line << "); sizes " << a.size() << " and "
    << b.size();
  return s.str();
}

inline Image loadTga(const std::filesystem::path& path, Diagnostics& d) {
  const std::string bytes = readFile(path);
  return parseTga(std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
                  path.filename().string(), d);
}

// What is wrong with a mesh's vertices and triangles, counted.
struct MeshFaults {
  size_t badUnit = 0;     // normals, tangents or binormals not of unit length
  size_t badFrame = 0;    // cross(tgt, binorm) opposing the normal (what a normal map assumes)
  size_t badIndex = 0;    // indices out of range
  size_t badWinding = 0;  // triangles not counter-clockwise seen from where the normals point
};

inline MeshFaults meshFaults(const NfgMesh& mesh) {
  MeshFaults f;
  for (const NfgVertex& v : mesh.vertices) {
    for (const glm::vec3& u : {v.norm, v.tgt, v.binorm})
      if (std::fabs(glm::length(u) - 1.0f) > 1e-3f) ++f.badUnit;
    if (glm::dot(glm::cross(v.tgt, v.binorm), v.norm) <= 0.0f) ++f.badFrame;
  }
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (a >= mesh.vertices.size() || b >= mesh.vertices.size() || c >= mesh.vertices.size()) {
      ++f.badIndex;
      continue;
    }
    const NfgVertex &va = mesh.vertices[a], &vb = mesh.vertices[b], &vc = mesh.vertices[c];
    const glm::vec3 face = glm::cross(vb.pos - va.pos, vc.pos - va.pos);
    if (glm::length(face) > 1e-9f && glm::dot(face, va.norm + vb.norm + vc.norm) <= 0.0f)
      ++f.badWinding;
  }
  return f;
}

// Each of `files` in `dir` uses LF endings and ends in a newline.
inline void expectLfText(const std::filesystem::path& dir, const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const std::string text = readFile(dir / file);
    ASSERT_FALSE(text.empty()) << file;
    EXPECT_EQ(text.find('\r'), std::string::npos) << file;
    EXPECT_EQ(text.back(), '\n') << file;
  }
}

// Expects every FILE line of `dir/rm` to name a file that exists; returns how many there are.
inline int expectRmFilesExist(const std::filesystem::path& dir, const std::string& rm = "RM.txt") {
  std::istringstream text(readFile(dir / rm));
  int files = 0;
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("FILE ", 0) != 0) continue;
    ++files;
    EXPECT_TRUE(std::filesystem::exists(dir / line.substr(5))) << line;
  }
  return files;
}

}  // namespace phong::test
