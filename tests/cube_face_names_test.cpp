// A cube texture FILE naming a folder of faces called by name, or a prefix the names are
// appended to: right left top bottom front back, posx negx ..., px nx ... (any letter case, .tga).
// Front is +Z and back -Z, as the course programs uploaded them (docs/DIALECTS.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "load_support.h"

namespace phong {
namespace {
namespace fs = std::filesystem;
using test::loadDir;
using test::Rgb;
using test::solidImage;
using test::TempDir;
using test::writeFile;
using test::writeImage;

// One colour per face, +X, -X, +Y, -Y, +Z, -Z.
constexpr Rgb kColours[6] = {{200, 0, 0},   {0, 200, 0},   {0, 0, 200},
                             {200, 200, 0}, {0, 200, 200}, {200, 0, 200}};

// Writes the six faces as `folder`/`prefix``names[f]`.tga.
void writeFaces(const fs::path& folder, const std::string& prefix,
                const std::vector<std::string>& names) {
  for (size_t f = 0; f < names.size(); ++f)
    writeImage(folder / (prefix + names[f] + ".tga"), solidImage(2, 2, kColours[f]));
}

test::LoadResult loadCube(const TempDir& dir, const std::string& file) {
  test::writeBasics(dir.path());
  writeFile(dir / "RM.txt", "#Models: 1\nID 0\nFILE m.nfg\n#Cube Textures: 1\nID 0\nFILE " + file +
                                "\nTILING CLAMP\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nCUBETEX 0\nSHADER 0\n");
  return loadDir(dir.path());
}

// The loaded cube's face f is all kColours[f].
void expectFacesInPlace(const test::LoadResult& l) {
  ASSERT_TRUE(l.scene) << l.text();
  ASSERT_EQ(l.scene->cubeTextures.size(), 1u);
  const CubeTexture& c = l.scene->cubeTextures[0];
  EXPECT_TRUE(c.folder);
  static const char* kAxes[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  for (size_t f = 0; f < 6; ++f) {
    const uint8_t* p = c.faces[f].at(0, 0);
    EXPECT_EQ((Rgb{p[0], p[1], p[2]}), kColours[f]) << "face " << kAxes[f];
  }
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

const std::vector<std::string> kWords = {"right", "left", "top", "bottom", "front", "back"};

TEST(CubeFaceNames, AFolderOfNamedFacesFrontIsPlusZ) {
  TempDir dir;
  writeFaces(dir / "Skydome2", "", kWords);
  expectFacesInPlace(loadCube(dir, "Skydome2"));
}

TEST(CubeFaceNames, AFolderWrittenWithATrailingSlash) {
  TempDir dir;
  writeFaces(dir / "Skydome2", "", kWords);
  expectFacesInPlace(loadCube(dir, "\"Skydome2/\""));
}

TEST(CubeFaceNames, PosxNegxAndPxNxNames) {
  {
    TempDir dir;
    writeFaces(dir / "sky", "", {"posx", "negx", "posy", "negy", "posz", "negz"});
    expectFacesInPlace(loadCube(dir, "sky"));
  }
  {
    TempDir dir;
    writeFaces(dir / "sky", "", {"px", "nx", "py", "ny", "pz", "nz"});
    expectFacesInPlace(loadCube(dir, "sky"));
  }
}

TEST(CubeFaceNames, AnyLetterCase) {
  TempDir dir;
  writeFaces(dir / "sky", "", {"Right", "LEFT", "top", "Bottom", "FRONT", "back"});
  expectFacesInPlace(loadCube(dir, "sky"));
}

TEST(CubeFaceNames, APrefixTheNamesAreAppendedTo) {
  TempDir dir;
  writeFaces(dir / "Skydome", "skybox_", kWords);
  expectFacesInPlace(loadCube(dir, "\"Skydome/skybox_\""));
}

TEST(CubeFaceNames, APrefixInTheRmFolderItself) {
  TempDir dir;
  writeFaces(dir.path(), "sky_", {"posx", "negx", "posy", "negy", "posz", "negz"});
  expectFacesInPlace(loadCube(dir, "sky_"));
}

TEST(CubeFaceNames, APrefixUnderABaseFolder) {
  TempDir dir;
  writeFaces(dir / "assets" / "Skydome", "skybox_", kWords);
  test::writeBasics(dir.path());
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE m.nfg\n#Cube Textures: 1\nID 0\nFILE Skydome/skybox_\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nCUBETEX 0\nSHADER 0\n");
  expectFacesInPlace(loadDir(dir.path(), {dir / "assets"}));
}

TEST(CubeFaceNames, AMissingFaceIsNamed) {
  TempDir dir;
  writeFaces(dir / "Skydome", "skybox_", {"right", "left", "top", "bottom", "front"});
  test::LoadResult l = loadCube(dir, "Skydome/skybox_");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:6:6:", "cannot find the cube face 'skybox_back.tga'",
                                      "5 of its six faces"}))
      << l.text();
}

TEST(CubeFaceNames, NoFacesAtAllListsEachNameTriedOnce) {
  TempDir dir;
  fs::create_directories(dir / "Skydome");
  test::LoadResult l = loadCube(dir, "Skydome/skybox_");
  EXPECT_FALSE(l.scene);
  ASSERT_EQ(l.count(Severity::Error), 1u) << l.text();
  const std::string message = l.diags.items().front().message;
  EXPECT_TRUE(l.has(Severity::Error,
                    {"RM.txt:6:6:", "cannot find the faces of cube texture 0", "'skybox_'"}))
      << l.text();
  for (const char* name : {"skybox_0.tga", "skybox_right.tga", "skybox_back.tga", "skybox_posx.tga",
                           "skybox_negz.tga", "skybox_px.tga", "skybox_nz.tga"}) {
    const size_t at = message.find(name);
    ASSERT_NE(at, std::string::npos) << name << " not in: " << message;
    EXPECT_EQ(message.find(name, at + 1), std::string::npos) << name << " twice in: " << message;
  }
}

TEST(CubeFaceNames, APrefixWhoseFolderIsMissingReportsWhereItLooked) {
  TempDir dir;
  test::LoadResult l = loadCube(dir, "Nowhere/sky_");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error,
                    {"RM.txt:6:6:", "cannot find the cube texture 'Nowhere/sky_'", "prefix"}))
      << l.text();
  EXPECT_TRUE(l.has(Severity::Note, {"looked for", "Nowhere/sky_"})) << l.text();
}

TEST(CubeFaceNames, AMissingCrossImageIsStillReportedAsOne) {
  TempDir dir;
  test::LoadResult l = loadCube(dir, "Sky_1Texture/bonemap.tga");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error,
                    {"RM.txt:6:6:", "cannot find the cube texture 'Sky_1Texture/bonemap.tga'"}))
      << l.text();
}

// Side faces whose first stored rows are dark and last bright (ground drawn at the top, as
// pictures stored for a loader that turns them): a warning, as for a cross stored so.
TEST(CubeFaceNames, SideFacesStoredTheOtherWayUpAreSaid) {
  TempDir dir;
  for (size_t f = 0; f < 6; ++f) {
    Image face = solidImage(2, 2, {200, 200, 255});
    if (f != 2 && f != 3) std::fill(face.pixels.begin(), face.pixels.begin() + 6, uint8_t(20));
    writeImage(dir / "sky" / (kWords[f] + ".tga"), face);
  }
  test::LoadResult l = loadCube(dir, "sky");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:6:6:",
                                        "side faces are darker in their first "
                                        "stored rows",
                                        "flip each vertically"}))
      << l.text();
}

TEST(CubeFaceNames, NumberedFacesStillWork) {
  TempDir dir;
  writeFaces(dir / "sky", "", {"0", "1", "2", "3", "4", "5"});
  expectFacesInPlace(loadCube(dir, "sky"));
}

}  // namespace
}  // namespace phong
