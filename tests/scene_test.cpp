// Scene loading: small scenes written to a temporary folder, then loadScene; light motion.
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"
#include "load_support.h"
#include "support.h"

namespace phong {
namespace {
namespace fs = std::filesystem;

using test::TempDir;
using test::writeBytes;
using test::writeFile;
using test::writeImage;

using test::Rgb;

// Meshes of n vertices (writeSmallMesh): the vertex count tells them apart.
using test::kPlainShader;
using test::solidImage;
using test::writeSmallMesh;

Rgb pixel(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return {p[0], p[1], p[2]};
}

// Every pixel of `img` is `c`.
::testing::AssertionResult allPixels(const Image& img, Rgb c) {
  if (img.empty()) return ::testing::AssertionFailure() << "empty image";
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pixel(img, x, y) != c) {
        Rgb got = pixel(img, x, y);
        return ::testing::AssertionFailure()
               << "pixel (" << x << ", " << y << ") is " << int(got[0]) << "," << int(got[1]) << ","
               << int(got[2]) << ", expected " << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
      }
  return ::testing::AssertionSuccess();
}

using Loaded = test::LoadResult;

Loaded load(LoadOptions o) {
  Loaded l;
  l.scene = loadScene(o, l.diags);
  return l;
}

LoadOptions options(const fs::path& sm, const fs::path& rm = {}) {
  LoadOptions o;
  o.sm = sm;
  o.rm = rm;
  return o;
}

// A minimal valid scene in `dir`: model 0, texture 0, shader 0, and the SM's objects.
void writeMinimal(const fs::path& dir, const std::string& smObjects,
                  const std::string& rmExtra = "") {
  writeSmallMesh(dir / "m.nfg", 3);
  writeImage(dir / "t.tga", solidImage(2, 2, {10, 20, 30}));
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE m.nfg\n#2D Textures: 1\nID 0\nFILE t.tga\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n" +
                rmExtra);
  writeFile(dir / "SM.txt", smObjects);
}

// ---- IDs ----

TEST(Scene, IdsResolvedByIdNotPosition) {
  TempDir dir;
  writeSmallMesh(dir / "seven.nfg", 7);
  writeSmallMesh(dir / "three.nfg", 3);
  writeImage(dir / "seven.tga", solidImage(4, 4, {7, 7, 7}));
  writeImage(dir / "three.tga", solidImage(2, 2, {3, 3, 3}));
  writeFile(dir / "seven.vs", "// seven\n" + kPlainShader);
  writeFile(dir / "three.vs", "// three\n" + kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 2\nID 7\nFILE seven.nfg\nID 3\nFILE three.nfg\n"
            "#2D Textures: 2\nID 7\nFILE seven.tga\nID 3\nFILE three.tga\n"
            "#Shaders: 2\nID 7\nVS seven.vs\nFS s.fs\nID 3\nVS three.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt",
            "#Objects: 2\nID 0\nMODEL 3\nTEXTURE 3\nSHADER 3\n"
            "ID 1\nMODEL 7\nTEXTURE 7\nSHADER 7\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const Scene& s = *l.scene;
  ASSERT_EQ(s.objects.size(), 2u);
  const Object& a = s.objects[0];
  EXPECT_EQ(s.models[size_t(a.model)].head.id, 3);
  EXPECT_EQ(s.models[size_t(a.model)].mesh.vertices.size(), 3u);
  ASSERT_EQ(a.textures.size(), 1u);
  EXPECT_EQ(s.textures[size_t(a.textures[0])].image.width, 2);
  EXPECT_NE(s.shaders[size_t(a.shader)].vsSource.find("three"), std::string::npos);
  const Object& b = s.objects[1];
  EXPECT_EQ(s.models[size_t(b.model)].mesh.vertices.size(), 7u);
  EXPECT_EQ(s.textures[size_t(b.textures[0])].image.width, 4);
  EXPECT_NE(s.shaders[size_t(b.shader)].vsSource.find("seven"), std::string::npos);
}

TEST(Scene, UndefinedIdIsAnErrorListingTheDefinedOnes) {
  TempDir dir;
  writeMinimal(dir.path(), "#Objects: 1\nID 0\nMODEL 4\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"SM.txt:3:7", "object 0 uses model 4", "does not define"}))
      << l.text();
  EXPECT_TRUE(l.has(Severity::Note, {"model IDs defined: 0"})) << l.text();
}

TEST(Scene, RmBesideTheSmByDefault) {
  TempDir dir;
  writeMinimal(dir.path(), "#Objects: 1\nID 0\nMODEL 0\nTEXTURE 0\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.scene->rmPath, dir / "RM.txt");
  EXPECT_EQ(l.scene->objects.size(), 1u);
}

// ---- Paths ----

TEST(Scene, PathSearchOrder) {
  TempDir dir;
  const fs::path base = dir / "base", game = dir / "game", res = game / "res",
                 engine = dir / "engine";
  writeSmallMesh(base / "m.nfg", 5);
  writeSmallMesh(res / "m.nfg", 4);
  writeSmallMesh(game / "m.nfg", 3);
  writeSmallMesh(game / "p.nfg", 6);  // only in the RM folder's parent
  writeFile(res / "s.fs", "// rm folder\n" + kPlainShader);
  writeFile(engine / "s.fs", "// engine\n" + kPlainShader);
  writeFile(engine / "s.vs", "// engine\n" + kPlainShader);  // only in the engine's folder
  writeFile(res / "RM.txt",
            "#Models: 2\nID 0\nFILE m.nfg\nID 1\nFILE p.nfg\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(res / "SM.txt", "#Objects: 2\nID 0\nMODEL 0\nSHADER 0\nID 1\nMODEL 1\nSHADER 0\n");
  auto vertices = [](const Scene& s, size_t object) {
    return s.models[size_t(s.objects[object].model)].mesh.vertices.size();
  };

  LoadOptions o = options(res / "SM.txt");
  o.engineShaders = engine;
  o.bases = {base};
  Loaded withBase = load(o);
  ASSERT_TRUE(withBase.scene) << withBase.text();
  EXPECT_EQ(vertices(*withBase.scene, 0), 5u);  // --base first
  EXPECT_EQ(vertices(*withBase.scene, 1), 6u);  // the RM folder's parent
  const Shader& sh = withBase.scene->shaders[0];
  EXPECT_NE(sh.vsSource.find("engine"), std::string::npos);     // only there
  EXPECT_NE(sh.fsSource.find("rm folder"), std::string::npos);  // before the engine's

  o.bases.clear();
  Loaded noBase = load(o);
  ASSERT_TRUE(noBase.scene) << noBase.text();
  EXPECT_EQ(vertices(*noBase.scene, 0), 4u);  // the RM's folder

  fs::remove(res / "m.nfg");
  Loaded parent = load(o);
  ASSERT_TRUE(parent.scene) << parent.text();
  EXPECT_EQ(vertices(*parent.scene, 0), 3u);  // then its parent
}

TEST(Scene, EngineShadersAreForShaderFilesOnly) {
  TempDir dir;
  const fs::path res = dir / "res", engine = dir / "engine";
  writeSmallMesh(engine / "m.nfg", 3);
  writeFile(engine / "s.vs", kPlainShader);
  writeFile(engine / "s.fs", kPlainShader);
  writeFile(res / "RM.txt", "#Models: 1\nID 0\nFILE m.nfg\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(res / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  LoadOptions o = options(res / "SM.txt");
  o.engineShaders = engine;
  o.bases = {dir / "base"};
  Loaded l = load(o);
  EXPECT_FALSE(l.scene);
  ASSERT_EQ(l.diags.errorCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:3:6", "cannot find the model 'm.nfg'"})) << l.text();
  // The note names every place tried, in order, and not the engine's folder.
  bool noted = false;
  for (const Diagnostic& d : l.diags.items()) {
    if (d.severity != Severity::Note || d.message.find("looked for") == std::string::npos) continue;
    noted = true;
    const size_t b = d.message.find((dir / "base" / "m.nfg").string());
    const size_t r = d.message.find((res / "m.nfg").string());
    const size_t p = d.message.find((dir / "m.nfg").string());
    EXPECT_NE(b, std::string::npos) << d.message;
    EXPECT_NE(r, std::string::npos) << d.message;
    EXPECT_NE(p, std::string::npos) << d.message;
    EXPECT_LT(b, r);
    EXPECT_LT(r, p);
    EXPECT_EQ(d.message.find("engine"), std::string::npos) << d.message;
  }
  EXPECT_TRUE(noted) << l.text();
}

TEST(Scene, BackslashPaths) {
  TempDir dir;
  writeSmallMesh(dir / "Resources" / "Models" / "m.nfg", 4);
  writeFile(dir / "Resources" / "Shaders" / "s.vs", kPlainShader);
  writeFile(dir / "Resources" / "Shaders" / "s.fs", kPlainShader);
  writeFile(dir / "Resources" / "RM.txt",
            "#Models: 1\nID 0\nFILE ..\\Resources\\Models\\m.nfg\n"
            "#Shaders: 1\nID 0 VS Shaders\\s.vs FS \"Shaders\\s.fs\"\n");
  writeFile(dir / "Resources" / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  Loaded l = load(options(dir / "Resources" / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  EXPECT_EQ(l.scene->models[0].mesh.vertices.size(), 4u);
  EXPECT_EQ(fs::path(l.scene->models[0].path),
            (dir / "Resources" / "Models" / "m.nfg").lexically_normal());
}

TEST(Scene, CaseInsensitiveMatchWarns) {
  TempDir dir;
  writeSmallMesh(dir / "Models" / "Woman1.NFG", 4);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE models\\woman1.nfg\n#Shaders: 1\nID 0\nVS S.VS\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.warningCount(), 2u) << l.text();
  EXPECT_TRUE(
      l.has(Severity::Warning, {"RM.txt:3:6", "models\\woman1.nfg", "letter case", "Woman1.NFG"}))
      << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:6:4", "S.VS", "letter case"})) << l.text();
  EXPECT_EQ(l.scene->models[0].mesh.vertices.size(), 4u);
}

TEST(Scene, QuotedPathWithBlanks) {
  TempDir dir;
  writeSmallMesh(dir / "My Models" / "Big Woman.nfg", 5);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(
      dir / "RM.txt",
      "#Models: 1\nID 0\nFILE \"My Models/Big Woman.nfg\"\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.scene->models[0].mesh.vertices.size(), 5u);
}

// ---- Cube textures ----

constexpr int kCell = 2;

// The colour of cross cell (column, row), rows bottom-up; +Y (1, 0) brighter than -Y (1, 2).
Rgb cellColour(int column, int row) {
  return {static_cast<uint8_t>(20 + 60 * column), static_cast<uint8_t>(250 - 100 * row),
          static_cast<uint8_t>(40 * column + 10 * row)};
}

Image crossImage(bool flipRows = false) {
  Image img;
  img.width = 4 * kCell;
  img.height = 3 * kCell;
  img.channels = 3;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int row = flipRows ? 2 - y / kCell : y / kCell;
      Rgb c = cellColour(x / kCell, row);
      img.pixels.insert(img.pixels.end(), c.begin(), c.end());
    }
  return img;
}

const Rgb kFaceColours[6] = {{200, 10, 10},  {10, 200, 10},  {10, 10, 200},
                             {200, 200, 10}, {10, 200, 200}, {200, 10, 200}};

// A scene of one sky object using cube texture 0, described by `cubeRecord`.
Loaded loadCube(const TempDir& dir, const std::string& cubeRecord) {
  writeSmallMesh(dir / "sky.nfg", 8);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt", "#Models: 1\nID 0\nFILE sky.nfg\n#Cube Textures: 1\nID 0\n" +
                                cubeRecord + "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nCUBETEXTURES 1\nCUBETEX 0\nSHADER 0\n");
  return load(options(dir / "SM.txt"));
}

const CubeTexture& onlyCube(const Loaded& l) {
  static const CubeTexture kNone;
  if (!l.scene || l.scene->cubeTextures.size() != 1 || l.scene->objects.size() != 1) return kNone;
  return l.scene->cubeTextures[size_t(l.scene->objects[0].cubeTextures.at(0))];
}

TEST(Cube, CrossImageSplitIntoFaces) {
  TempDir dir;
  writeImage(dir / "cross.tga", crossImage());
  Loaded l = loadCube(dir, "FILE cross.tga\nWRAP CLAMP\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const CubeTexture& c = onlyCube(l);
  EXPECT_EQ(c.layout, CubeLayout::Single);
  EXPECT_FALSE(c.folder);
  EXPECT_EQ(c.sampler.wrap, Wrap::Clamp);
  // +X (2,1) -X (0,1) +Y (1,0) -Y (1,2) +Z (1,1) -Z (3,1).
  const int cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (size_t f = 0; f < 6; ++f) {
    SCOPED_TRACE(f);
    EXPECT_EQ(c.faces[f].width, kCell);
    EXPECT_EQ(c.faces[f].height, kCell);
    EXPECT_TRUE(allPixels(c.faces[f], cellColour(cells[f][0], cells[f][1])));
  }
}

TEST(Cube, CrossImageRleWithAlpha) {
  TempDir dir;
  Image cross = crossImage();
  Image rgba = cross;
  rgba.channels = 4;
  rgba.pixels.clear();
  for (size_t i = 0; i < cross.pixels.size(); i += 3)
    rgba.pixels.insert(rgba.pixels.end(),
                       {cross.pixels[i], cross.pixels[i + 1], cross.pixels[i + 2], 255});
  writeImage(dir / "cross.tga", rgba, true);
  Loaded l = loadCube(dir, "FILE cross.tga\n");
  ASSERT_TRUE(l.scene) << l.text();
  const CubeTexture& c = onlyCube(l);
  EXPECT_EQ(c.faces[4].channels, 4);
  EXPECT_EQ(pixel(c.faces[0], 1, 1), cellColour(2, 1));
  EXPECT_EQ(pixel(c.faces[5], 0, 0), cellColour(3, 1));
}

TEST(Cube, CrossWithADarkTopWarns) {
  TempDir dir;
  writeImage(dir / "cross.tga", crossImage(true));
  Loaded l = loadCube(dir, "FILE cross.tga\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.warningCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:6:6", "+Y", "darker", "-Y"})) << l.text();
  // The table still governs: the cell (1, 0) is +Y.
  EXPECT_TRUE(allPixels(onlyCube(l).faces[2], cellColour(1, 2)));
}

TEST(Cube, CrossOfTheWrongShapeIsAnError) {
  TempDir dir;
  writeImage(dir / "cross.tga", solidImage(8, 8, {1, 2, 3}));
  Loaded l = loadCube(dir, "FILE cross.tga\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:6:6", "cube texture 0", "8x8"})) << l.text();
}

TEST(Cube, SixFilesInOrder) {
  TempDir dir;
  std::string record;
  for (int f = 0; f < 6; ++f) {
    writeImage(dir / ("f" + std::to_string(f) + ".tga"), solidImage(2, 2, kFaceColours[f]));
    record += "FILE f" + std::to_string(f) + ".tga\n";
  }
  Loaded l = loadCube(dir, record + "TILING CLAMP\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const CubeTexture& c = onlyCube(l);
  EXPECT_EQ(c.layout, CubeLayout::SixFiles);
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(allPixels(c.faces[f], kFaceColours[f])) << f;
}

TEST(Cube, NamedFaces) {
  TempDir dir;
  const char* names[6] = {"right", "left", "top", "bottom", "front", "back"};
  for (int f = 0; f < 6; ++f)
    writeImage(dir / (std::string(names[f]) + ".tga"), solidImage(2, 2, kFaceColours[f]));
  Loaded l = loadCube(dir,
                      "BACK back.tga\nTOP top.tga\nFRONT front.tga\nLEFT left.tga\n"
                      "BOTTOM bottom.tga\nRIGHT right.tga\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const CubeTexture& c = onlyCube(l);
  EXPECT_EQ(c.layout, CubeLayout::NamedFaces);
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(allPixels(c.faces[f], kFaceColours[f])) << names[f];
}

TEST(Cube, FolderOfSixFaces) {
  TempDir dir;
  for (int f = 0; f < 6; ++f)
    writeImage(dir / "Textures" / "Skymapping" / (std::to_string(f) + ".tga"),
               solidImage(2, 2, kFaceColours[f]));
  Loaded l = loadCube(dir, "FILE Textures/Skymapping\nWRAP CLAMP\nFILTER LINEAR LINEAR\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const CubeTexture& c = onlyCube(l);
  EXPECT_TRUE(c.folder);
  ASSERT_EQ(c.paths.size(), 6u);
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(allPixels(c.faces[f], kFaceColours[f])) << f;
}

TEST(Cube, FolderFoundIgnoringCaseWarnsOnce) {
  TempDir dir;
  for (int f = 0; f < 6; ++f)
    writeImage(dir / "Textures" / "Skymapping" / (std::to_string(f) + ".tga"),
               solidImage(2, 2, kFaceColours[f]));
  Loaded l = loadCube(dir, "FILE textures\\skymapping\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.warningCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:6:6", "textures\\skymapping", "letter case"}))
      << l.text();
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(allPixels(onlyCube(l).faces[f], kFaceColours[f])) << f;
}

TEST(Cube, FolderMissingAFaceIsAnError) {
  TempDir dir;
  for (int f = 0; f < 5; ++f)
    writeImage(dir / "sky" / (std::to_string(f) + ".tga"), solidImage(2, 2, kFaceColours[f]));
  Loaded l = loadCube(dir, "FILE sky\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:6:6", "5.tga"})) << l.text();
}

TEST(Cube, FolderFacesNeverMixTwoRoots) {
  TempDir dir;
  // --base holds a same-named folder without face 5; the RM's folder has all six.
  for (int f = 0; f < 6; ++f) {
    if (f < 5)
      writeImage(dir / "base" / "sky" / (std::to_string(f) + ".tga"),
                 solidImage(2, 2, kFaceColours[f]));
    writeImage(dir / "sky" / (std::to_string(f) + ".tga"), solidImage(2, 2, {1, 2, 3}));
  }
  writeSmallMesh(dir / "sky.nfg", 8);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE sky.nfg\n#Cube Textures: 1\nID 0\nFILE sky\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nCUBETEX 0\nSHADER 0\n");
  LoadOptions o = options(dir / "SM.txt");
  o.bases = {dir / "base"};
  Loaded l = load(o);
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:6:6", "cube face", "5.tga"})) << l.text();
  EXPECT_TRUE(l.has(Severity::Note, {(dir / "base" / "sky" / "5.tga").string()})) << l.text();
}

TEST(Cube, ComponentFacesWinOverTheCross) {
  TempDir dir;
  writeImage(dir / "Textures" / "envMap.tga", crossImage());
  const char* names[6] = {"right", "left", "top", "bottom", "back", "front"};
  std::string record = "FILE Textures/envMap.tga\n";
  for (int f = 0; f < 6; ++f) {
    writeImage(dir / "SkyboxTextures" / (std::string(names[f]) + ".tga"),
               solidImage(2, 2, kFaceColours[f]));
    record += "COMPONENT  SkyboxTextures/" + std::string(names[f]) + ".tga\n";
  }
  Loaded l = loadCube(dir, record + "WRAP CLAMP\nFILTER LINEAR LINEAR\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const CubeTexture& c = onlyCube(l);
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(allPixels(c.faces[f], kFaceColours[f])) << names[f];
}

TEST(Cube, FacesOfDifferentSizesAreAnError) {
  TempDir dir;
  std::string record;
  for (int f = 0; f < 6; ++f) {
    writeImage(dir / ("f" + std::to_string(f) + ".tga"),
               solidImage(f == 3 ? 4 : 2, f == 3 ? 4 : 2, kFaceColours[f]));
    record += "FILE f" + std::to_string(f) + ".tga\n";
  }
  Loaded l = loadCube(dir, record);
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:9:6", "face -Y", "4x4"})) << l.text();
}

TEST(Cube, ImpliedCubeUsesTheOnlyOne) {
  TempDir dir;
  writeImage(dir / "cross.tga", crossImage());
  writeSmallMesh(dir / "sky.nfg", 8);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE sky.nfg\n#Cube Textures: 1\nID 4\nFILE cross.tga\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt",
            "#Objects: 1\nID 2 Sky\nMODEL 0\nTEXTURES 0\nCUBETEXTURES 1\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.warningCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"SM.txt:5", "names none", "cube texture 4"})) << l.text();
  ASSERT_EQ(l.scene->objects[0].cubeTextures.size(), 1u);
  EXPECT_EQ(l.scene->cubeTextures[size_t(l.scene->objects[0].cubeTextures[0])].head.id, 4);
}

TEST(Cube, ImpliedCubeWithTwoCandidatesIsAnError) {
  TempDir dir;
  writeImage(dir / "cross.tga", crossImage());
  writeSmallMesh(dir / "sky.nfg", 8);
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE sky.nfg\n#Cube Textures: 2\nID 0\nFILE cross.tga\n"
            "ID 1\nFILE cross.tga\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 2 Sky\nMODEL 0\nCUBETEXTURES 1\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"SM.txt:4", "expected CUBETEX"})) << l.text();
}

// ---- Angles ----

Loaded loadAngles(const TempDir& dir, const std::string& r0, const std::string& r1,
                  AngleUnit unit) {
  writeMinimal(dir.path(), "#Objects: 2\nID 0\nMODEL 0\nSHADER 0\nROTATION " + r0 +
                               "\nID 1\nMODEL 0\nSHADER 0\nROTATION " + r1 + "\n");
  LoadOptions o = options(dir / "SM.txt");
  o.angles = unit;
  return load(o);
}

void expectRotation(const Loaded& l, size_t object, glm::vec3 want) {
  ASSERT_TRUE(l.scene) << l.text();
  const glm::vec3 got = l.scene->objects.at(object).rotation;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], 1e-5f) << "object " << object << " axis " << k;
}

TEST(Scene, AnglesAutoDetectsDegrees) {
  TempDir dir;
  Loaded l = loadAngles(dir, "0 1 0", "0, -45, 90", AngleUnit::Auto);
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_TRUE(l.scene->anglesInDegrees);
  EXPECT_EQ(l.diags.warningCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning, {"SM.txt:9", "exceeds 2*pi", "degrees"})) << l.text();
  expectRotation(l, 0, {0.0f, glm::radians(1.0f), 0.0f});  // every ROTATION of the file
  expectRotation(l, 1, {0.0f, glm::radians(-45.0f), glm::radians(90.0f)});
}

TEST(Scene, AnglesAutoKeepsRadians) {
  TempDir dir;
  Loaded l = loadAngles(dir, "0 1.5 0", "-6.2 0 3.14159", AngleUnit::Auto);
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->anglesInDegrees);
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  expectRotation(l, 0, {0.0f, 1.5f, 0.0f});
  expectRotation(l, 1, {-6.2f, 0.0f, 3.14159f});
}

TEST(Scene, AnglesDegForced) {
  TempDir dir;
  Loaded l = loadAngles(dir, "0 1.5 0", "90 0 0", AngleUnit::Degrees);
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_TRUE(l.scene->anglesInDegrees);
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  expectRotation(l, 0, {0.0f, glm::radians(1.5f), 0.0f});
  expectRotation(l, 1, {glm::radians(90.0f), 0.0f, 0.0f});
}

TEST(Scene, AnglesRadForced) {
  TempDir dir;
  Loaded l = loadAngles(dir, "0 45 0", "0 0 0", AngleUnit::Radians);
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->anglesInDegrees);
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  expectRotation(l, 0, {0.0f, 45.0f, 0.0f});
}

TEST(Scene, WorldIsTranslateRyRxRzScale) {
  Object o;
  o.position = {1, 2, 3};
  o.rotation = {0.3f, 0.5f, 0.7f};
  o.scale = {2, 3, 4};
  glm::mat4 want = glm::translate(glm::mat4(1.0f), o.position) *
                   glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0, 1, 0)) *
                   glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(1, 0, 0)) *
                   glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1)) *
                   glm::scale(glm::mat4(1.0f), o.scale);
  const glm::mat4 got = o.world();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-5f) << c << "," << r;
}

// ---- Per-purpose ID spaces ----

TEST(Scene, PerPurposeIdSpaces) {
  TempDir dir;
  writeSmallMesh(dir / "Models" / "Woman1.nfg", 3);
  writeSmallMesh(dir / "Models" / "Terrain.nfg", 4);
  writeSmallMesh(dir / "Models" / "Cube.nfg", 8);
  writeSmallMesh(dir / "Models" / "fire.nfg", 5);
  writeImage(dir / "Textures" / "Woman1.tga", solidImage(2, 2, {1, 1, 1}));
  writeImage(dir / "Textures" / "Dirt.tga", solidImage(4, 4, {2, 2, 2}));
  writeImage(dir / "Textures" / "Rock.tga", solidImage(8, 8, {3, 3, 3}));
  writeImage(dir / "Textures" / "envMap.tga", crossImage());
  writeImage(dir / "Textures" / "fire3.tga", solidImage(16, 16, {4, 4, 4}));
  for (const char* s : {"Object", "Terrain", "Sky", "Fire"}) {
    writeFile(dir / "Shaders" / (std::string(s) + ".vs"),
              "// " + std::string(s) + "\n" + kPlainShader);
    writeFile(dir / "Shaders" / (std::string(s) + ".fs"), kPlainShader);
  }
  writeFile(dir / "Resources" / "RM.txt",
            "#Models: 1\r\nID 0 FILE ../Models/Woman1.nfg\r\n"
            "#2DTextures: 1\r\nID 0 FILE ../Textures/Woman1.tga\r\n"
            "#Shaders: 1\r\nID 0 VS ../Shaders/Object.vs FS ../Shaders/Object.fs\r\n"
            "#Terrain: 1\r\nID 0 FILE ../Models/Terrain.nfg\r\n"
            "#Terrain2DTextures: 2\r\nID 0 FILE ../Textures/Dirt.tga   \r\nID 1 FILE "
            "../Textures/Rock.tga\r\n"
            "#TerrainShaders: 1\r\nID 0 VS ../Shaders/Terrain.vs FS ../Shaders/Terrain.fs\r\n"
            "#Skybox: 1\r\nID 0 FILE ../Models/Cube.nfg\r\n"
            "#CubeMap: 1\r\nID 0 FILE ../Textures/envMap.tga\r\n"
            "#CubeMapShaders: 1\r\nID 0 VS ../Shaders/Sky.vs FS ../Shaders/Sky.fs\r\n"
            "#Fire: 1\r\nID 0 FILE ../Models/fire.nfg\r\n"
            "#FireTextures: 1\r\nID 0 FILE ../Textures/fire3.tga GL_CLAMP_TO_EDGE\r\n"
            "#FireShaders: 1\r\nID 0 VS ../Shaders/Fire.vs FS ../Shaders/Fire.fs\r\n");
  writeFile(dir / "Resources" / "SM.txt",
            "#Objects: 1\r\nID 0\r\nMODEL 0\r\nTEXTURE 0\r\nSHADER 0\r\n"
            "#Terrain: 1\r\nID 0\r\nMODEL 0\r\nTEXTURE 0\r\nTEXTURE 1\r\nSHADER 0\r\n"
            "#Skybox: 1\r\nID 0 \r\nMODEL 0\r\nTEXTURE 0\r\nSHADER 0\r\n"
            "#FIRE: 1\r\nID 0\r\nMODEL 0\r\nTEXTURE 0\r\nSHADER 0\r\nPOSITION 10.0, 0.0, 0.0 \r\n");
  Loaded l = load(options(dir / "Resources" / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const Scene& s = *l.scene;
  ASSERT_EQ(s.objects.size(), 4u);
  auto model = [&](size_t i) { return s.models[size_t(s.objects[i].model)].mesh.vertices.size(); };
  auto shader = [&](size_t i) {
    return s.shaders[size_t(s.objects[i].shader)].vsSource.substr(0, 8);
  };
  auto texWidth = [&](size_t i, size_t k) {
    return s.textures[size_t(s.objects[i].textures.at(k))].image.width;
  };

  EXPECT_EQ(s.objects[0].head.purpose, Purpose::General);
  EXPECT_EQ(model(0), 3u);
  EXPECT_EQ(texWidth(0, 0), 2);
  EXPECT_EQ(shader(0), "// Objec");

  EXPECT_EQ(s.objects[1].head.purpose, Purpose::Terrain);
  EXPECT_EQ(model(1), 4u);  // MODEL 0 is #Terrain ID 0
  EXPECT_EQ(texWidth(1, 0), 4);
  EXPECT_EQ(texWidth(1, 1), 8);
  EXPECT_EQ(shader(1), "// Terra");

  EXPECT_EQ(s.objects[2].head.purpose, Purpose::Skybox);
  EXPECT_EQ(model(2), 8u);
  EXPECT_TRUE(s.objects[2].textures.empty());
  ASSERT_EQ(s.objects[2].cubeTextures.size(), 1u);  // TEXTURE 0 of a sky box is #CubeMap ID 0
  EXPECT_EQ(s.cubeTextures[size_t(s.objects[2].cubeTextures[0])].faces[0].width, kCell);
  EXPECT_EQ(shader(2), "// Sky\nv");
  EXPECT_EQ(s.objects[2].scale, glm::vec3(1.0f));

  EXPECT_EQ(s.objects[3].head.purpose, Purpose::Fire);
  EXPECT_EQ(model(3), 5u);
  EXPECT_EQ(texWidth(3, 0), 16);
  EXPECT_EQ(s.textures[size_t(s.objects[3].textures[0])].sampler.wrap, Wrap::Clamp);
  EXPECT_EQ(shader(3), "// Fire\n");
}

TEST(Scene, PerPurposeIdMissingNamesTheList) {
  TempDir dir;
  writeMinimal(dir.path(), "#Terrain: 1\nID 0\nMODEL 1\nSHADER 0\n",
               "#Terrain: 1\nID 0 FILE m.nfg\n");
  Loaded l = load(options(dir / "SM.txt"));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"SM.txt:3", "model 1", "terrain list"})) << l.text();
}

// ---- Lights per object, camera ----

TEST(Scene, ObjectLightListsPerObject) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Objects: 3\n"
               "ID 0\nMODEL 0\nSHADER 0\nLIGHTS 2\nLIGHT 9\nLIGHT 5\n"
               "ID 1\nMODEL 0\nSHADER 0\nLIGHTS 0\n"
               "ID 2\nMODEL 0\nSHADER 0\nLIGHT 2\n"
               "#LIGHTS: 3\nAMBIENTCOLOR 0.2 0.2 0.2\nAMBIENTWEIGHT 0.25\n"
               "ID 5\nPOS/DIR 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 0 0\n"
               "ID 2 lamp\nPOS/DIR 0 2 0\nTYPE POINT\nCOLOR 0 1 0\nSPECULAR_COLOR 1 1 1\nRANGE 10\n"
               "ID 9\nPOS/DIR 1 2 0\nTYPE POINT\nCOLOR 0 0 1\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  const Scene& s = *l.scene;
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.lights.size(), 3u);
  auto lightIds = [&](size_t o) {
    std::vector<int> out;
    for (int i : s.objects[o].lights) out.push_back(s.lights[size_t(i)].id);
    return out;
  };
  EXPECT_EQ(lightIds(0), (std::vector<int>{9, 5}));
  EXPECT_TRUE(lightIds(1).empty());
  EXPECT_EQ(lightIds(2), std::vector<int>{2});
  const Light& lamp = s.lights[size_t(s.objects[2].lights[0])];
  EXPECT_EQ(lamp.label, "lamp");
  EXPECT_EQ(lamp.color, glm::vec3(0, 1, 0));
  EXPECT_EQ(lamp.specularColor, glm::vec3(1, 1, 1));
  EXPECT_FLOAT_EQ(lamp.range, 10.0f);
  EXPECT_EQ(s.lights[size_t(s.objects[0].lights[1])].specularColor, glm::vec3(1, 0, 0));  // = COLOR
  EXPECT_EQ(s.ambientColor, glm::vec3(0.2f));
  EXPECT_FLOAT_EQ(s.ambientWeight, 0.25f);
}

TEST(Scene, UndefinedLightIsAnError) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\nLIGHTS 1\nLIGHT 4\n"
               "#LIGHTS\nID 0\nPOS/DIR 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 1 1\n");
  Loaded l = load(options(dir / "SM.txt"));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"SM.txt:6:7", "object 0 uses light 4", "does not define"}))
      << l.text();
  EXPECT_TRUE(l.has(Severity::Note, {"light IDs defined: 0"})) << l.text();
}

// Lights belong to objects: a light no object lists is a warning at its ID line.
TEST(Scene, LightNoObjectListsWarns) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Objects: 2\nID 0\nMODEL 0\nSHADER 0\nLIGHT 7\nID 1\nMODEL 0\nSHADER 0\n"
               "#LIGHTS\nID 3 spare\nPOS/DIR 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 1 1\n"
               "ID 7\nPOS/DIR 0 2 0\nTYPE POINT\nCOLOR 1 1 1\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.warningCount(), 1u) << l.text();
  EXPECT_TRUE(l.has(Severity::Warning,
                    {"SM.txt:10:1", "light 3 lights nothing: no object lists it", "LIGHT 3"}))
      << l.text();
}

TEST(Scene, NoLightsNoCameraNoFog) {
  TempDir dir;
  writeMinimal(dir.path(), "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_TRUE(l.scene->lights.empty());
  EXPECT_EQ(l.scene->ambientColor, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(l.scene->ambientWeight, 0.0f);
  EXPECT_EQ(l.scene->camera.position, glm::vec3(0.0f, 1.0f, 5.0f));
  EXPECT_EQ(l.scene->camera.target, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_FALSE(l.scene->fog);
}

TEST(Scene, EmptySmLoadsAnEmptyScene) {
  TempDir dir;
  writeMinimal(dir.path(), "");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  EXPECT_TRUE(l.scene->objects.empty());
  EXPECT_TRUE(l.scene->lights.empty());
  EXPECT_EQ(l.scene->ambientColor, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(l.scene->ambientWeight, 0.0f);
  EXPECT_EQ(l.scene->models.size(), 1u);
}

TEST(Scene, FirstCameraIsActive) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Cameras: 2\nID 0\nPOSITION 0 2 8\nTARGET 0 1 -1\nFOVY 1.0\nMOVE_SPEED 10\n"
               "ID 1\nPOSITION 9 9 9\nTARGET 0 0 0\nFOVY 0.5\n"
               "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n#FOG\nCOLOR 0.5 0.5 0.5\nSTART 2\nRANGE 8\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.scene->camera.position, glm::vec3(0, 2, 8));
  EXPECT_EQ(l.scene->camera.target, glm::vec3(0, 1, -1));
  EXPECT_FLOAT_EQ(l.scene->camera.fovY, 1.0f);
  EXPECT_FLOAT_EQ(l.scene->camera.speed, 10.0f);
  ASSERT_TRUE(l.scene->fog);
  EXPECT_EQ(l.scene->fog->color, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(l.scene->fog->start, 2.0f);
  EXPECT_FLOAT_EQ(l.scene->fog->range, 8.0f);
}

TEST(Scene, HeightMapsRawAndTerrainFile) {
  TempDir dir;
  writeBytes(dir / "h.raw", std::vector<uint8_t>(16, 7));
  writeImage(dir / "hm.tga", solidImage(4, 4, {9, 9, 9}));
  writeSmallMesh(dir / "terrain.nfg", 4);
  writeMinimal(
      dir.path(), "#Objects: 2\nID 0\nMODEL 0\nSHADER 0\nHEIGHTMAP 0\nID 1\nMODEL 1\nSHADER 0\n",
      "#Height Map: 1\nID 0\nFILE h.raw\n#Model: 1\nID 1\nTERRAIN_FILE terrain.nfg\nhm.tga\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  const Scene& s = *l.scene;
  ASSERT_EQ(s.objects.size(), 2u);
  ASSERT_GE(s.objects[0].heightMap, 0);
  EXPECT_EQ(s.heightMaps[size_t(s.objects[0].heightMap)].size, 4);
  EXPECT_EQ(s.heightMaps[size_t(s.objects[0].heightMap)].heights[5], 7);
  const Model& t = s.models[size_t(s.objects[1].model)];
  ASSERT_TRUE(t.heightMap);
  EXPECT_EQ(t.heightMap->size, 4);
  EXPECT_EQ(t.heightMap->heights[0], 9);
}

// ---- Light motion ----

Light pointLight(glm::vec3 centre, float radius, float speed) {
  Light l;
  l.type = LightType::Point;
  l.posDir = centre;
  l.motion = Motion::Circle;
  l.radius = radius;
  l.speed = speed;
  return l;
}

void expectNear(glm::vec3 got, glm::vec3 want) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-4f) << "axis " << k;
}

TEST(Motion, CircleAtTimeZero) {
  expectNear(lightAt(pointLight({1, 2, 3}, 4, 30), 0.0).position, {5, 2, 3});
}

TEST(Motion, CircleAfterAQuarterTurn) {
  expectNear(lightAt(pointLight({1, 2, 3}, 4, 30), 90.0 / 30.0).position, {1, 2, 7});
  expectNear(lightAt(pointLight({0, 2, 0}, 100, 25), 90.0 / 25.0).position, {0, 2, 100});
  expectNear(lightAt(pointLight({0, 2, 0}, 5, 40), 180.0 / 40.0).position, {-5, 2, 0});
}

TEST(Motion, NegativeTime) {
  expectNear(lightAt(pointLight({1, 2, 3}, 4, 30), -90.0 / 30.0).position, {1, 2, -1});
}

TEST(Motion, SpeedZeroStands) {
  for (double t : {0.0, 1.0, 100.0, -5.0})
    expectNear(lightAt(pointLight({1, 2, 3}, 4, 0), t).position, {5, 2, 3});
}

TEST(Motion, NoneStandsAtItsPosition) {
  Light l = pointLight({1, 2, 3}, 4, 30);
  l.motion = Motion::None;
  for (double t : {0.0, 1.5, -2.0}) expectNear(lightAt(l, t).position, {1, 2, 3});
}

TEST(Motion, DirectionalIsNormalisedAndStill) {
  Light l;
  l.type = LightType::Directional;
  l.posDir = {4.0f, -100.0f, 0.0f};
  l.color = {1, 0, 0};
  l.specularColor = {0.5f, 0.5f, 0.5f};
  l.motion = Motion::Circle;  // the parser drops it; lightAt ignores it too
  l.radius = 10;
  l.speed = 45;
  for (double t : {0.0, 2.0}) {
    LightState s = lightAt(l, t);
    EXPECT_EQ(s.type, LightType::Directional);
    expectNear(s.direction, glm::normalize(glm::vec3(4.0f, -100.0f, 0.0f)));
    EXPECT_NEAR(glm::length(s.direction), 1.0f, 1e-6f);
    expectNear(s.color, {1, 0, 0});
    expectNear(s.specularColor, {0.5f, 0.5f, 0.5f});
  }
}

TEST(Motion, SpotCosines) {
  Light l;
  l.type = LightType::Spot;
  l.posDir = {0, 5, 0};
  l.spotDirection = {0, -2, 0};
  l.spotInner = 20;
  l.spotOuter = 30;
  l.range = 12;
  LightState s = lightAt(l, 3.0);
  EXPECT_EQ(s.type, LightType::Spot);
  expectNear(s.position, {0, 5, 0});
  expectNear(s.spotDirection, {0, -1, 0});
  EXPECT_NEAR(s.cosInner, std::cos(20.0 * 3.14159265358979 / 180.0), 1e-6);
  EXPECT_NEAR(s.cosOuter, std::cos(30.0 * 3.14159265358979 / 180.0), 1e-6);
  EXPECT_GT(s.cosInner, s.cosOuter);
  EXPECT_FLOAT_EQ(s.range, 12.0f);
}

TEST(Motion, LoadedLightsMove) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\nLIGHTS 1\nLIGHT 1\n"
               "#LIGHTS: 1\nID 1\nPOS/DIR 0.0, 2.0, 0.0\nTYPE POINT\nCOLOR 0.0, 0.0, 1.0\n"
               "MOVING CIRCLE\nRADIUS 100.0\nSPEED 25.0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  ASSERT_EQ(l.scene->lights.size(), 1u);
  expectNear(lightAt(l.scene->lights[0], 0.0).position, {100, 2, 0});
  expectNear(lightAt(l.scene->lights[0], 90.0 / 25.0).position, {0, 2, 100});
}

TEST(Scene, PositionWithoutTargetWarnsWhereTheCameraLooks) {
  TempDir dir;
  writeMinimal(dir.path(), "#CAMERA\nPOS 0.0 0.7 0.7\n#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.scene->camera.target, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_TRUE(l.has(Severity::Warning,
                    {"SM.txt:2:1", "POSITION without a TARGET", "default target (0, 1, 0)"}))
      << l.text();
}

// REFLECTIVITY, REFRACTION_INDEX and FIRE_DMAX land in Object's fields at load: the value an
// object gives, else the default (docs/SHADERS.md), each independently of the others.
TEST(Scene, MaterialParametersResolvedAtLoad) {
  TempDir dir;
  writeMinimal(dir.path(),
               "#Objects: 4\n"
               "ID 0\nMODEL 0\nSHADER 0\n"
               "ID 1\nMODEL 0\nSHADER 0\nNUM_SPECIFIC_PARAMETER 1\nREFLECTIVITY 0.25\n"
               "ID 2\nMODEL 0\nSHADER 0\nNUM_SPECIFIC_PARAMETER 1\nREFRACTION_INDEX 1.5\n"
               "ID 3\nMODEL 0\nSHADER 0\nNUM_SPECIFIC_PARAMETER 2\nFIRE_DMAX 0.3\n"
               "SPECULAR_POWER 20\n");
  Loaded l = load(options(dir / "SM.txt"));
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const std::vector<Object>& o = l.scene->objects;
  ASSERT_EQ(o.size(), 4u);
  struct Want {
    float reflectivity, refractionIndex, fireDmax, specularPower;
  };
  const Want want[] = {{0.5f, 1.33f, 0.1f, 10.0f},
                       {0.25f, 1.33f, 0.1f, 10.0f},
                       {0.5f, 1.5f, 0.1f, 10.0f},
                       {0.5f, 1.33f, 0.3f, 20.0f}};
  for (size_t i = 0; i < o.size(); ++i) {
    SCOPED_TRACE("object " + std::to_string(i));
    EXPECT_FLOAT_EQ(o[i].reflectivity, want[i].reflectivity);
    EXPECT_FLOAT_EQ(o[i].refractionIndex, want[i].refractionIndex);
    EXPECT_FLOAT_EQ(o[i].fireDmax, want[i].fireDmax);
    EXPECT_FLOAT_EQ(o[i].specularPower, want[i].specularPower);
  }
}

}  // namespace
}  // namespace phong
