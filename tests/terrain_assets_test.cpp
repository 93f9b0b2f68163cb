// The terrain gallery scene's generated assets (scenes/terrain/{models,textures}): the generator
// (`phong_make_assets terrain OUTDIR`, tools/make_assets.cpp) reproduces the committed files byte
// for byte, they are small and well formed, and RM.txt names only files that exist.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <iterator>
#include <set>
#include <span>
#include <sstream>
#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"

namespace fs = std::filesystem;

namespace {

const fs::path kCommitted = fs::path(PHONG_SOURCE_DIR) / "scenes" / "terrain";
constexpr uintmax_t kMaxTotalBytes = 1536u * 1024u;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<std::string> assetFiles(const fs::path& root) {
  std::set<std::string> files;
  for (const char* dir : {"models", "textures"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(root / dir))
      if (e.is_regular_file()) files.insert(std::string(dir) + "/" + e.path().filename().string());
  }
  return files;
}

class TerrainAssets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("phong_terrain_assets_" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(out_, ec);
    const fs::path generator = fs::path(PHONG_BINARY).parent_path() / "phong_make_assets";
    const std::string command = "\"" + generator.string() + "\" terrain \"" + out_.string() + "\"";
    if (const int rc = std::system(command.c_str()); rc != 0)
      problem_ = command + " failed with status " + std::to_string(rc);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(out_, ec);
  }
  void SetUp() override { ASSERT_TRUE(problem_.empty()) << problem_; }

  static inline fs::path out_;
  static inline std::string problem_;
};

TEST_F(TerrainAssets, GeneratorWritesExactlyTheCommittedFiles) {
  const std::set<std::string> expected = {
      "models/terrain.nfg", "models/sky.nfg",    "textures/hills.raw", "textures/blend.tga",
      "textures/grass.tga", "textures/rock.tga", "textures/dirt.tga",  "textures/sky.tga"};
  EXPECT_EQ(assetFiles(out_), expected);
  EXPECT_EQ(assetFiles(kCommitted), expected)
      << "regenerate with phong_make_assets terrain " << kCommitted.string();
  uintmax_t total = 0;
  for (const std::string& name : assetFiles(out_)) {
    SCOPED_TRACE(name);
    total += fs::file_size(out_ / name);
    EXPECT_TRUE(readFile(out_ / name) == readFile(kCommitted / name))
        << "the generator's output differs from the committed file; regenerate with "
           "phong_make_assets terrain "
        << kCommitted.string();
  }
  EXPECT_LE(total, kMaxTotalBytes);
}

TEST_F(TerrainAssets, WellFormed) {
  // The grid: 64 x 64 cells, flat, facing up, uv 0..1.
  phong::Diagnostics d;
  const phong::NfgMesh grid = phong::parseNfg(readFile(out_ / "models/terrain.nfg"), "terrain.nfg", d);
  ASSERT_FALSE(d.hasErrors()) << phong::format(d);
  EXPECT_EQ(grid.vertices.size(), 65u * 65u);
  EXPECT_EQ(grid.indices.size(), 64u * 64u * 6u);
  for (const phong::NfgVertex& v : grid.vertices) {
    EXPECT_EQ(v.pos.y, 0.0f);
    EXPECT_EQ(v.norm, glm::vec3(0.0f, 1.0f, 0.0f));
  }
  // The height map: 128 x 128 bytes, using most of 0..255, smooth (neighbours close).
  const std::string raw = readFile(out_ / "textures/hills.raw");
  ASSERT_EQ(raw.size(), 128u * 128u);
  int lo = 255, hi = 0, jump = 0;
  for (size_t i = 0; i < raw.size(); ++i) {
    const int h = uint8_t(raw[i]);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
    if (i % 128 != 0) jump = std::max(jump, std::abs(h - int(uint8_t(raw[i - 1]))));
  }
  EXPECT_LE(lo, 5);
  EXPECT_GE(hi, 250);
  EXPECT_LE(jump, 24) << "hills, not spikes";
  for (const char* name : {"blend.tga", "grass.tga", "rock.tga", "dirt.tga", "sky.tga"}) {
    SCOPED_TRACE(name);
    const std::string bytes = readFile(out_ / "textures" / name);
    phong::Diagnostics td;
    const phong::Image img = phong::parseTga(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), name, td);
    ASSERT_FALSE(td.hasErrors()) << phong::format(td);
    EXPECT_EQ(img.channels, 3);
    EXPECT_EQ(img.height, 128);
  }
}

TEST(TerrainAssetsScene, FilesNamedInRmExistAndTextIsLf) {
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
  EXPECT_EQ(files, 8);
}

}  // namespace
