// The terrain gallery scene's generated assets (scenes/terrain/{models,textures}): the generator
// (`phong_make_assets terrain OUTDIR`, tools/make_assets.cpp) reproduces the committed files byte
// for byte, they are small and well formed, and RM.txt names only files that exist.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <glm/vec3.hpp>
#include <set>
#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"
#include "generated_assets.h"

namespace fs = std::filesystem;

namespace {

using namespace phong::test;

const fs::path kCommitted = fs::path(PHONG_SOURCE_DIR) / "scenes" / "terrain";
constexpr uintmax_t kMaxTotalBytes = 1536u * 1024u;

class TerrainAssets : public GeneratedAssetsTest<TerrainAssets> {
 protected:
  static void SetUpTestSuite() {
    startIn("phong_terrain_assets");
    problem_ = runMakeAssets("terrain " + shellQuote(out_.string()));
  }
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
  const phong::NfgMesh grid =
      phong::parseNfg(readFile(out_ / "models/terrain.nfg"), "terrain.nfg", d);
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
    phong::Diagnostics td;
    const phong::Image img = loadTga(out_ / "textures" / name, td);
    ASSERT_FALSE(td.hasErrors()) << phong::format(td);
    EXPECT_EQ(img.channels, 3);
    EXPECT_EQ(img.height, 128);
  }
}

TEST(TerrainAssetsScene, FilesNamedInRmExistAndTextIsLf) {
  ASSERT_NO_FATAL_FAILURE(expectLfText(kCommitted, {"RM.txt", "SM.txt"}));
  const int files = expectRmFilesExist(kCommitted);
  EXPECT_EQ(files, 8);
}

}  // namespace
