// TEXTURE n naming a cube texture (the course programs kept all textures in one list by ID):
// used as the object's cube texture, with a warning. An ID of both kinds is the 2D texture.
#include <gtest/gtest.h>

#include <string>

#include "load_support.h"

namespace phong {
namespace {
using test::loadDir;
using test::solidImage;
using test::TempDir;
using test::writeFile;
using test::writeImage;

// 2D textures `ids2d`, cube textures (cross images) `idsCube`, one object with `textureLines`.
test::LoadResult loadScene(const TempDir& dir, const std::vector<int>& ids2d,
                           const std::vector<int>& idsCube, const std::string& objectLines) {
  test::writeBasics(dir.path());
  writeImage(dir / "t.tga", solidImage(2, 2, {10, 20, 30}));
  writeImage(dir / "cross.tga", solidImage(8, 6, {200, 200, 200}));
  std::string rm =
      "#Models: 1\nID 0\nFILE m.nfg\n#2D Textures: " + std::to_string(ids2d.size()) + "\n";
  for (int id : ids2d) rm += "ID " + std::to_string(id) + "\nFILE t.tga\n";
  rm += "#Cube Textures: " + std::to_string(idsCube.size()) + "\n";
  for (int id : idsCube) rm += "ID " + std::to_string(id) + "\nFILE cross.tga\n";
  writeFile(dir / "RM.txt", rm + "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\n" + objectLines + "SHADER 0\n");
  return loadDir(dir.path());
}

TEST(CubeByTextureId, ATextureLineNamingOnlyACubeTextureUsesIt) {
  TempDir dir;
  test::LoadResult l = loadScene(dir, {0}, {3}, "TEXTURES 2\nTEXTURE 0\nTEXTURE 3\n");
  ASSERT_TRUE(l.scene) << l.text();
  const Object& o = l.scene->objects.at(0);
  ASSERT_EQ(o.textures.size(), 1u);
  EXPECT_EQ(l.scene->textures[size_t(o.textures[0])].head.id, 0);
  ASSERT_EQ(o.cubeTextures.size(), 1u);
  EXPECT_EQ(l.scene->cubeTextures[size_t(o.cubeTextures[0])].head.id, 3);
  EXPECT_EQ(l.count(Severity::Warning), 1u) << l.text();
  EXPECT_TRUE(
      l.has(Severity::Warning, {"SM.txt:6:9:", "TEXTURE 3 names no 2D texture", "cube texture 3",
                                "both kinds would be the 2D texture", "CUBETEX 3"}))
      << l.text();
}

TEST(CubeByTextureId, AnIdOfBothKindsIsThe2DTexture) {
  TempDir dir;
  test::LoadResult l = loadScene(dir, {0}, {0}, "TEXTURES 1\nTEXTURE 0\n");
  ASSERT_TRUE(l.scene) << l.text();
  const Object& o = l.scene->objects.at(0);
  EXPECT_EQ(o.textures.size(), 1u);
  EXPECT_TRUE(o.cubeTextures.empty());
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

TEST(CubeByTextureId, AnIdOfNeitherKindStaysAnError) {
  TempDir dir;
  test::LoadResult l = loadScene(dir, {0}, {3}, "TEXTURES 1\nTEXTURE 5\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"SM.txt:5:9:", "uses texture 5", "does not define"}))
      << l.text();
}

TEST(CubeByTextureId, ACubeCountWithoutCubetexTakesTheNamedCubeNotAGuess) {
  TempDir dir;
  // Two cube textures: CUBETEXTURES 1 alone would be ambiguous; TEXTURE 4 says which.
  test::LoadResult l = loadScene(dir, {0}, {3, 4}, "TEXTURES 1\nTEXTURE 4\nCUBETEXTURES 1\n");
  ASSERT_TRUE(l.scene) << l.text();
  const Object& o = l.scene->objects.at(0);
  EXPECT_TRUE(o.textures.empty());
  ASSERT_EQ(o.cubeTextures.size(), 1u);
  EXPECT_EQ(l.scene->cubeTextures[size_t(o.cubeTextures[0])].head.id, 4);
}

}  // namespace
}  // namespace phong
