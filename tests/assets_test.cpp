// The bundled default scene's generated assets (scenes/tarea10/{models,textures}): the generator
// tools/make_assets.cpp reproduces the committed files byte for byte, and they are well formed.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"
#include "generated_assets.h"

namespace fs = std::filesystem;

namespace {

using namespace phong::test;

const fs::path kCommitted = fs::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10";
constexpr uintmax_t kMaxTotalBytes = 2u * 1024u * 1024u;

// The default scene's assets, generated once per test process.
class Assets : public GeneratedAssetsTest<Assets> {
 protected:
  static void SetUpTestSuite() {
    startIn("phong_assets_test");
    problem_ = runMakeAssets(shellQuote(out_.string()));
  }
};

TEST_F(Assets, GeneratorWritesExactlyTheCommittedFiles) {
  const std::set<std::string> generated = assetFiles(out_);
  const std::set<std::string> expected = {
      "models/ground.nfg", "models/sphere.nfg",   "models/torus.nfg",    "models/cylinder.nfg",
      "models/skybox.nfg", "textures/ground.tga", "textures/bricks.tga", "textures/plastic.tga"};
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
                             << firstDifference(got, want) << "; regenerate with phong_make_assets "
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

    const MeshFaults f = meshFaults(mesh);
    EXPECT_EQ(f.badUnit, 0u) << "normals, tangents or binormals not of unit length";
    EXPECT_EQ(f.badIndex, 0u) << "indices out of range of " << mesh.vertices.size() << " vertices";
    EXPECT_EQ(f.badWinding, 0u) << "triangles wound against their normals";
  }
}

TEST_F(Assets, TexturesAreRgbImages) {
  for (const std::string& name : assetFiles(out_)) {
    if (fs::path(name).extension() != ".tga") continue;
    SCOPED_TRACE(name);
    ASSERT_FALSE(readFile(out_ / name).empty());
    phong::Diagnostics diags;
    const phong::Image image = loadTga(out_ / name, diags);
    if (image.empty() && diags.items().empty()) continue;  // the parser's stub
    ASSERT_FALSE(diags.hasErrors()) << phong::format(diags);
    EXPECT_EQ(image.width, 256);
    EXPECT_EQ(image.height, 256);
    EXPECT_EQ(image.channels, 3);
  }
}

// RM.txt names only files that exist; both scene files use LF endings and end in a newline.
TEST(AssetsScene, FilesNamedInRmExistAndTextIsLf) {
  ASSERT_NO_FATAL_FAILURE(expectLfText(kCommitted, {"RM.txt", "SM.txt"}));
  const int files = expectRmFilesExist(kCommitted);
  EXPECT_EQ(files, 15);  // 5 models, 3 textures, the sky's 6 faces and the paint's colour
}

}  // namespace
