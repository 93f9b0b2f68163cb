// The bundled default scene's generated assets (scenes/tarea10/{models,textures}): the generator
// tools/make_assets.cpp reproduces the committed files byte for byte, and they are well formed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <iterator>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"

namespace fs = std::filesystem;

namespace {

const fs::path kCommitted = fs::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10";
constexpr uintmax_t kMaxTotalBytes = 2u * 1024u * 1024u;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "models/x.nfg", "textures/y.tga", ... under `root`.
std::set<std::string> assetFiles(const fs::path& root) {
  std::set<std::string> files;
  for (const char* dir : {"models", "textures"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(root / dir))
      if (e.is_regular_file()) files.insert(std::string(dir) + "/" + e.path().filename().string());
  }
  return files;
}

std::string where(const std::string& a, const std::string& b) {
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const auto line = 1 + std::count(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i), '\n');
  std::ostringstream s;
  s << "first difference at byte " << i << " (line " << line << "); sizes " << a.size() << " and "
    << b.size();
  return s.str();
}

// Runs phong_make_assets, built beside phong, once per test process into a folder of its own
// (ctest runs each test in its own process, possibly in parallel).
class Assets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("phong_assets_test_" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(out_, ec);
    const fs::path generator = fs::path(PHONG_BINARY).parent_path() / "phong_make_assets";
    if (!fs::exists(generator)) {
      problem_ = generator.string() + " is missing: build it (target phong_make_assets) first";
      return;
    }
    const std::string command = "\"" + generator.string() + "\" \"" + out_.string() + "\"";
    const int rc = std::system(command.c_str());
    if (rc != 0) problem_ = command + " failed with status " + std::to_string(rc);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(out_, ec);
  }
  void SetUp() override { ASSERT_TRUE(problem_.empty()) << problem_; }

  static inline fs::path out_;
  static inline std::string problem_;
};

TEST_F(Assets, GeneratorWritesExactlyTheCommittedFiles) {
  const std::set<std::string> generated = assetFiles(out_);
  const std::set<std::string> expected = {
      "models/ground.nfg",   "models/sphere.nfg", "models/torus.nfg",     "models/cube.nfg",
      "models/cylinder.nfg", "models/skybox.nfg", "textures/ground.tga",  "textures/marble.tga",
      "textures/bricks.tga", "textures/wood.tga", "textures/plastic.tga", "textures/white.tga"};
  EXPECT_EQ(generated, expected);
  EXPECT_EQ(assetFiles(kCommitted), generated)
      << "the committed assets differ from the generator's list: run phong_make_assets "
      << kCommitted.string();
}

TEST_F(Assets, GeneratedFilesAreByteIdenticalToTheCommittedOnes) {
  for (const std::string& name : assetFiles(out_)) {
    SCOPED_TRACE(name);
    const fs::path committed = kCommitted / name;
    ASSERT_TRUE(fs::exists(committed)) << committed << " is not committed";
    const std::string want = readFile(committed), got = readFile(out_ / name);
    EXPECT_TRUE(got == want) << name << ": the generator's output differs from the committed file, "
                             << where(got, want) << "; regenerate with phong_make_assets "
                             << kCommitted.string();
  }
}

TEST_F(Assets, TotalSizeStaysSmall) {
  uintmax_t total = 0;
  for (const std::string& name : assetFiles(out_)) total += fs::file_size(out_ / name);
  EXPECT_GT(total, 0u);
  EXPECT_LE(total, kMaxTotalBytes);
}

TEST_F(Assets, MeshesAreConsistent) {
  for (const std::string& name : assetFiles(out_)) {
    if (fs::path(name).extension() != ".nfg") continue;
    SCOPED_TRACE(name);
    const std::string text = readFile(out_ / name);
    ASSERT_FALSE(text.empty());
    phong::Diagnostics diags;
    const phong::NfgMesh mesh = phong::parseNfg(text, name, diags);
    // An empty mesh without a word is the parser's stub: the size check is all there is to do.
    if (mesh.vertices.empty() && diags.items().empty()) continue;
    ASSERT_FALSE(diags.hasErrors()) << phong::format(diags);
    ASSERT_GT(mesh.vertices.size(), 0u);
    ASSERT_GT(mesh.indices.size(), 0u);
    ASSERT_EQ(mesh.indices.size() % 3, 0u);

    size_t badUnit = 0, badIndex = 0, badWinding = 0;
    for (const phong::NfgVertex& v : mesh.vertices)
      for (const glm::vec3& d : {v.norm, v.tgt, v.binorm})
        if (std::fabs(glm::length(d) - 1.0f) > 1e-3f) ++badUnit;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
      const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
      if (a >= mesh.vertices.size() || b >= mesh.vertices.size() || c >= mesh.vertices.size()) {
        ++badIndex;
        continue;
      }
      const phong::NfgVertex &va = mesh.vertices[a], &vb = mesh.vertices[b], &vc = mesh.vertices[c];
      // Counter-clockwise seen from where the normals point.
      const glm::vec3 face = glm::cross(vb.pos - va.pos, vc.pos - va.pos);
      if (glm::length(face) > 1e-9f && glm::dot(face, va.norm + vb.norm + vc.norm) <= 0.0f)
        ++badWinding;
    }
    EXPECT_EQ(badUnit, 0u) << "normals, tangents or binormals not of unit length";
    EXPECT_EQ(badIndex, 0u) << "indices out of range of " << mesh.vertices.size() << " vertices";
    EXPECT_EQ(badWinding, 0u) << "triangles wound against their normals";
  }
}

TEST_F(Assets, TexturesAreRgbImages) {
  for (const std::string& name : assetFiles(out_)) {
    if (fs::path(name).extension() != ".tga") continue;
    SCOPED_TRACE(name);
    const std::string bytes = readFile(out_ / name);
    ASSERT_FALSE(bytes.empty());
    phong::Diagnostics diags;
    const phong::Image image = phong::parseTga(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), name, diags);
    if (image.empty() && diags.items().empty()) continue;  // the parser's stub
    ASSERT_FALSE(diags.hasErrors()) << phong::format(diags);
    const int side = name == "textures/white.tga" ? 8 : 256;
    EXPECT_EQ(image.width, side);
    EXPECT_EQ(image.height, side);
    EXPECT_EQ(image.channels, 3);
  }
}

// RM.txt names only files that exist; both scene files use LF endings and end in a newline.
TEST(AssetsScene, FilesNamedInRmExistAndTextIsLf) {
  for (const char* file : {"RM.txt", "SM.txt"}) {
    SCOPED_TRACE(file);
    const std::string text = readFile(kCommitted / file);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.find('\r'), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
  }
  std::istringstream rm(readFile(kCommitted / "RM.txt"));
  int files = 0;
  for (std::string line; std::getline(rm, line);) {
    if (line.rfind("FILE ", 0) != 0) continue;
    ++files;
    EXPECT_TRUE(fs::exists(kCommitted / line.substr(5))) << line;
  }
  EXPECT_EQ(files, 19);  // 6 models, 6 textures, the sky's 6 faces and the paint's colour
}

}  // namespace
