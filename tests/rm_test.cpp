// RM.txt parser: one test per dialect feature of docs/FORMATS.md, parsed in memory.
#include "formats/rm.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "support.h"

namespace phong {
namespace {

struct Parsed {
  static constexpr const char* kFile = "RM.txt";
  RmFile rm;
  Diagnostics diags;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.rm = parseRm(text, Parsed::kFile, p.diags);
  return p;
}

using test::expectClean;
using test::expectError;
using test::expectOneWarning;

std::vector<std::string> modelPaths(const RmFile& rm) {
  std::vector<std::string> out;
  for (const ModelDesc& m : rm.models) out.push_back(m.file.path);
  return out;
}

std::vector<std::string> cubePaths(const CubeTextureDesc& c) {
  std::vector<std::string> out;
  for (const PathRef& p : c.files) out.push_back(p.path);
  return out;
}

const std::vector<std::string> kTwoModels = {"a.nfg", "b.nfg"};

// ---- Lexical rules ----

TEST(RmLexical, LfLineEndings) {
  Parsed p = parse("#Models: 2\nID 0\nFILE a.nfg\nID 1\nFILE b.nfg\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
  ASSERT_EQ(p.rm.models.size(), 2u);
  EXPECT_EQ(p.rm.models[1].head.place.line, 4);
  EXPECT_EQ(p.rm.models[1].file.place.line, 5);
  EXPECT_EQ(p.rm.models[1].file.place.col, 6);
}

TEST(RmLexical, CrlfLineEndings) {
  Parsed p = parse("#Models: 2\r\nID 0\r\nFILE a.nfg\r\nID 1\r\nFILE b.nfg\r\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
}

TEST(RmLexical, MixedLineEndings) {
  Parsed p = parse("#Models: 2\r\nID 0\nFILE a.nfg\r\n \r\nID 1\nFILE b.nfg\r\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
  ASSERT_EQ(p.rm.models.size(), 2u);
  EXPECT_EQ(p.rm.models[1].file.place.line, 6);
}

TEST(RmLexical, NoFinalNewline) {
  Parsed p = parse("#Models: 2\nID 0\nFILE a.nfg\nID 1\nFILE b.nfg");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
  Parsed crlf = parse("#Shaders: 1\r\nID 0\r\nVS a.vs\r\nFS a.fs\r\nSTATES 1\r\nGL_BLEND 1");
  expectClean(crlf);
  ASSERT_EQ(crlf.rm.shaders.size(), 1u);
  EXPECT_TRUE(crlf.rm.shaders[0].states.blend);
}

TEST(RmLexical, TrailingBlanks) {
  Parsed p = parse("#Models: 2  \nID 0 \t\nFILE a.nfg   \nID 1\nFILE b.nfg \t \r\n  \n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
}

TEST(RmLexical, TabsAreBlanks) {
  Parsed p = parse("#Models:\t2\n\tID\t0\nFILE\ta.nfg\nID 1\n\t FILE \t b.nfg\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
}

TEST(RmLexical, BlankLinesAnywhere) {
  Parsed p = parse("\n\n#Models: 2\n\n \t \nID 0\n\nFILE a.nfg\n\n\nID 1\n\r\nFILE b.nfg\n\n\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
}

TEST(RmLexical, Comments) {
  Parsed p = parse(
      "// the resources\n"
      "/==== Models ====/\n"
      "#Models: 2 // two of them\n"
      "  /==== x ====/\n"
      "ID 0\n"
      "FILE a.nfg // the first\n"
      "// ID 5\n"
      "/ FILE nothing.nfg\n"
      "ID 1\n"
      "FILE b.nfg//glued\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), kTwoModels);
}

TEST(RmLexical, KeywordsIgnoreCase) {
  Parsed p = parse(
      "#models: 1\nid 0\nfile a.nfg\n"
      "#2d textures 1\nId 0\nFile t.tga\ntiling clamp\nfilter nearest linear\n"
      "#cube textures: 1\niD 0\nfile sky.tga\nWrap Mirror\n"
      "#shaders: 1\nid 0\nvs a.vs\nfs a.fs\nstates 2\nstate culling\nState Blend\n"
      "#HEIGHT MAP: 1\nid 0\nfile h.raw\n");
  expectClean(p);
  ASSERT_EQ(p.rm.models.size(), 1u);
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Clamp);
  EXPECT_EQ(p.rm.textures[0].sampler.minFilter, Filter::Nearest);
  EXPECT_EQ(p.rm.textures[0].sampler.magFilter, Filter::Linear);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures[0].sampler.wrap, Wrap::Mirror);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_TRUE(p.rm.shaders[0].states.culling);
  EXPECT_TRUE(p.rm.shaders[0].states.blend);
  EXPECT_FALSE(p.rm.shaders[0].states.depthTest);
  ASSERT_EQ(p.rm.heightMaps.size(), 1u);
  EXPECT_EQ(p.rm.heightMaps[0].file.path, "h.raw");
}

// ---- Section headers ----

TEST(RmHeaders, EveryAlias) {
  const std::string model = "ID 0\nFILE a.nfg\n", tex = "ID 0\nFILE a.tga\n",
                    cube = "ID 0\nFILE sky.tga\n", shader = "ID 0\nVS a.vs\nFS a.fs\n",
                    height = "ID 0\nFILE h.raw\n";
  struct Alias {
    std::string header;
    std::string body;
    int list;  // 0 models, 1 textures, 2 cubes, 3 shaders, 4 height maps
  };
  const std::vector<Alias> aliases = {
      {"#Models", model, 0},      {"#Model", model, 0},       {"#2D Textures", tex, 1},
      {"#2D Texture", tex, 1},    {"#2DTextures", tex, 1},    {"#Cube Textures", cube, 2},
      {"#Cube Texture", cube, 2}, {"#CubeMap", cube, 2},      {"#Shaders", shader, 3},
      {"#Shader", shader, 3},     {"#Height Map", height, 4},
  };
  for (const Alias& a : aliases)
    for (const std::string& suffix : {std::string(""), std::string(":"), std::string(": 1"),
                                      std::string(" 1"), std::string(":1")}) {
      const std::string header = a.header + suffix;
      SCOPED_TRACE(header);
      Parsed p = parse(header + "\n" + a.body);
      expectClean(p);
      const size_t sizes[] = {p.rm.models.size(), p.rm.textures.size(), p.rm.cubeTextures.size(),
                              p.rm.shaders.size(), p.rm.heightMaps.size()};
      for (int k = 0; k < 5; ++k) EXPECT_EQ(sizes[k], k == a.list ? 1u : 0u) << "list " << k;
    }
}

TEST(RmHeaders, HeadersIgnoreCase) {
  Parsed p = parse(
      "#MODELS: 1\nID 0\nFILE a.nfg\n#2d textures: 1\nID 0\nFILE a.tga\n"
      "#cubemap\nID 0\nFILE s.tga\n#SHADER 1\nID 0\nVS a.vs\nFS a.fs\n"
      "#height map\nID 0\nFILE h.raw\n");
  expectClean(p);
  EXPECT_EQ(p.rm.models.size(), 1u);
  EXPECT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_EQ(p.rm.heightMaps.size(), 1u);
}

TEST(RmHeaders, CountWithoutColon) {
  Parsed p = parse("#Shaders 2\nID 0\nVS a.vs\nFS a.fs\nID 1\nVS b.vs\nFS b.fs\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 2u);
  EXPECT_EQ(p.rm.shaders[1].vs.path, "b.vs");
  EXPECT_EQ(p.rm.shaders[1].fs.path, "b.fs");
}

TEST(RmHeaders, CountMismatchIsAnErrorOnTheHeaderLine) {
  Parsed p = parse("\n#Models: 3\nID 0\nFILE a.nfg\nID 1\nFILE b.nfg\n#Shaders 0\n");
  ASSERT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
  expectError(p, 2, {"#Models", "3", "2 record"});
  EXPECT_EQ(p.diags.items()[0].col, 10);
}

TEST(RmHeaders, SectionsInAnyOrder) {
  Parsed p = parse(
      "#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\n#Cube Textures: 1\nID 0\nFILE s.tga\n"
      "#Models: 1\nID 0\nFILE a.nfg\n");
  expectClean(p);
  EXPECT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.models.size(), 1u);
}

TEST(RmHeaders, UnknownSectionIsNamed) {
  Parsed p = parse("#Sounds: 1\nID 0\nFILE a.wav\n");
  expectError(p, 1, {"unknown RM.txt section", "#Sounds"});
}

// ---- Records ----

TEST(RmRecords, LabelsAfterIds) {
  Parsed p = parse(
      "#Models: 3\nID 0 Woman1\nFILE a.nfg\nID 1 //Woman2\nFILE b.nfg\n"
      "ID 2 Big Tree // a comment\nFILE c.nfg\n");
  expectClean(p);
  ASSERT_EQ(p.rm.models.size(), 3u);
  EXPECT_EQ(p.rm.models[0].head.label, "Woman1");
  EXPECT_EQ(p.rm.models[1].head.label, "Woman2");
  EXPECT_EQ(p.rm.models[2].head.label, "Big Tree");
  EXPECT_EQ(p.rm.models[2].file.path, "c.nfg");
}

TEST(RmRecords, IdsMaySkipNumbers) {
  Parsed p = parse("#Models: 3\nID 3\nFILE a.nfg\nID 10\nFILE b.nfg\nID 7\nFILE c.nfg\n");
  expectClean(p);
  ASSERT_EQ(p.rm.models.size(), 3u);
  EXPECT_EQ(p.rm.models[0].head.id, 3);
  EXPECT_EQ(p.rm.models[1].head.id, 10);
  EXPECT_EQ(p.rm.models[2].head.id, 7);
  EXPECT_EQ(p.rm.models[2].file.path, "c.nfg");
}

TEST(RmRecords, DuplicateIdIsAnError) {
  Parsed p = parse("#Models: 2\nID 4\nFILE a.nfg\nID 4\nFILE b.nfg\n");
  expectError(p, 4, {"duplicate", "4"});
}

TEST(RmRecords, OneLineRecords) {
  Parsed p = parse(
      "#Models: 2\nID 0 FILE ../Resources/Models/Woman1.nfg\nID 1 FILE b.nfg\n"
      "#2DTextures: 1\nID 0 FILE a.tga GL_CLAMP_TO_EDGE\n"
      "#Shaders: 2\nID 0 VS a.vs FS a.fs\nID 1 VS ../S/b.vs FS ../S/b.fs\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm),
            (std::vector<std::string>{"../Resources/Models/Woman1.nfg", "b.nfg"}));
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].file.path, "a.tga");
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Clamp);
  ASSERT_EQ(p.rm.shaders.size(), 2u);
  EXPECT_EQ(p.rm.shaders[0].vs.path, "a.vs");
  EXPECT_EQ(p.rm.shaders[0].fs.path, "a.fs");
  EXPECT_EQ(p.rm.shaders[1].vs.path, "../S/b.vs");
  EXPECT_EQ(p.rm.shaders[1].fs.path, "../S/b.fs");
  EXPECT_EQ(p.rm.shaders[1].fs.place.line, 8);
  EXPECT_FALSE(p.rm.shaders[1].statesListed);
}

TEST(RmRecords, UnknownKeywordIsNamed) {
  Parsed p = parse("#Models: 1\nID 0\nFILE a.nfg\nSCALLE 2\n");
  expectError(p, 4, {"unknown keyword 'SCALLE'", "model", "FILE", "did you mean 'SCALE'?"});
}

// ---- 2D textures ----

TEST(RmTextures, TilingAndWrapModes) {
  Parsed p = parse(
      "#2D Textures: 6\n"
      "ID 0\nFILE a.tga\nTILING REPEAT\n"
      "ID 1\nFILE b.tga\nTILING CLAMP\n"
      "ID 2\nFILE c.tga\nTILING MIRROR\n"
      "ID 3\nFILE d.tga\nWRAP REPEAT\n"
      "ID 4\nFILE e.tga\nWRAP CLAMP\n"
      "ID 5\nFILE f.tga\nWRAP MIRROR\n");
  expectClean(p);
  ASSERT_EQ(p.rm.textures.size(), 6u);
  const Wrap want[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror,
                       Wrap::Repeat, Wrap::Clamp, Wrap::Mirror};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(p.rm.textures[i].sampler.wrap, want[i]) << i;
  EXPECT_EQ(p.rm.textures[5].file.path, "f.tga");
}

TEST(RmTextures, DefaultSampler) {
  Parsed p = parse("#2D Textures: 1\nID 0\nFILE a.tga\n");
  expectClean(p);
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Repeat);
  EXPECT_EQ(p.rm.textures[0].sampler.minFilter, Filter::LinearMipmapLinear);
  EXPECT_EQ(p.rm.textures[0].sampler.magFilter, Filter::Linear);
}

TEST(RmTextures, BareGlWrapNamesAfterThePath) {
  Parsed p = parse(
      "#FireTextures: 3\n"
      "ID 0 FILE ../Resources/Textures/fire3.tga GL_CLAMP_TO_EDGE\n"
      "ID 1 FILE ../Resources/Textures/fire_mask.tga GL_MIRRORED_REPEAT\n"
      "ID 2 FILE ../Resources/Textures/DisplacementMap.tga GL_REPEAT\n"
      "#2D Textures: 1\nID 0\nFILE a.tga GL_CLAMP_TO_EDGE\n");
  expectClean(p);
  ASSERT_EQ(p.rm.textures.size(), 4u);
  EXPECT_EQ(p.rm.textures[0].file.path, "../Resources/Textures/fire3.tga");
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Clamp);
  EXPECT_EQ(p.rm.textures[1].sampler.wrap, Wrap::Mirror);
  EXPECT_EQ(p.rm.textures[2].file.path, "../Resources/Textures/DisplacementMap.tga");
  EXPECT_EQ(p.rm.textures[2].sampler.wrap, Wrap::Repeat);
  EXPECT_EQ(p.rm.textures[3].file.path, "a.tga");
  EXPECT_EQ(p.rm.textures[3].sampler.wrap, Wrap::Clamp);
  EXPECT_EQ(p.rm.textures[3].head.purpose, Purpose::General);
}

TEST(RmTextures, FilterMinMag) {
  Parsed p = parse(
      "#2D Textures: 3\n"
      "ID 0\nFILE a.tga\nWRAP REPEAT\nFILTER LINEAR LINEAR\n"
      "ID 1\nFILE b.tga\nWRAP REPEAT\nFILTER NEAREST LINEAR\n"
      "ID 2\nFILE c.tga\nFILTER LINEAR_MIPMAP_NEAREST NEAREST\n");
  expectClean(p);
  ASSERT_EQ(p.rm.textures.size(), 3u);
  EXPECT_EQ(p.rm.textures[0].sampler.minFilter, Filter::Linear);
  EXPECT_EQ(p.rm.textures[0].sampler.magFilter, Filter::Linear);
  EXPECT_EQ(p.rm.textures[1].sampler.minFilter, Filter::Nearest);
  EXPECT_EQ(p.rm.textures[1].sampler.magFilter, Filter::Linear);
  EXPECT_EQ(p.rm.textures[2].sampler.minFilter, Filter::LinearMipmapNearest);
  EXPECT_EQ(p.rm.textures[2].sampler.magFilter, Filter::Nearest);
}

TEST(RmTextures, MinFilterAndMagFilter) {
  Parsed p = parse(
      "#2D Textures: 2\n"
      "ID 0\nFILE a.tga\nMINFILTER NEAREST_MIPMAP_LINEAR\nMAGFILTER NEAREST\n"
      "ID 1\nFILE b.tga\nMAGFILTER NEAREST\n");
  expectClean(p);
  ASSERT_EQ(p.rm.textures.size(), 2u);
  EXPECT_EQ(p.rm.textures[0].sampler.minFilter, Filter::NearestMipmapLinear);
  EXPECT_EQ(p.rm.textures[0].sampler.magFilter, Filter::Nearest);
  EXPECT_EQ(p.rm.textures[1].sampler.minFilter, Filter::LinearMipmapLinear);
  EXPECT_EQ(p.rm.textures[1].sampler.magFilter, Filter::Nearest);
}

TEST(RmTextures, MipmapMagFilterIsRefused) {
  Parsed p = parse("#2D Textures: 1\nID 0\nFILE a.tga\nMAGFILTER LINEAR_MIPMAP_LINEAR\n");
  expectError(p, 4, {"LINEAR_MIPMAP_LINEAR", "NEAREST or LINEAR"});
}

TEST(RmTextures, TilingLinearWarnsAndUsesRepeat) {
  Parsed p = parse(
      "#2D Texture: 2\nID 0\nFILE a.tga\nTILING CLAMP\nID 3\nFILE fire3.tga\nTILING LINEAR\n");
  expectOneWarning(p, 7, {"TILING LINEAR", "not a wrap mode", "REPEAT"});
  ASSERT_EQ(p.rm.textures.size(), 2u);
  EXPECT_EQ(p.rm.textures[1].head.id, 3);
  EXPECT_EQ(p.rm.textures[1].sampler.wrap, Wrap::Repeat);
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Clamp);
}

TEST(RmTextures, UnknownWrapIsAnError) {
  Parsed p = parse("#2D Textures: 1\nID 0\nFILE a.tga\nWRAP SIDEWAYS\n");
  expectError(p, 4, {"SIDEWAYS", "REPEAT, CLAMP or MIRROR"});
}

// ---- Cube textures ----

TEST(RmCube, OneFileCross) {
  Parsed p = parse("#Cube Textures: 1\nID 0\nFILE ../Textures/envMap.tga\nWRAP CLAMP\n");
  expectClean(p);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures[0].layout, CubeLayout::Single);
  EXPECT_EQ(cubePaths(p.rm.cubeTextures[0]), (std::vector<std::string>{"../Textures/envMap.tga"}));
  EXPECT_EQ(p.rm.cubeTextures[0].sampler.wrap, Wrap::Clamp);
}

TEST(RmCube, OneFileFolder) {
  Parsed p = parse(
      "#Cube Textures: 1\nID 0\nFILE Textures/Skymapping\nWRAP CLAMP\nFILTER LINEAR LINEAR\n");
  expectClean(p);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures[0].layout, CubeLayout::Single);
  EXPECT_EQ(cubePaths(p.rm.cubeTextures[0]), (std::vector<std::string>{"Textures/Skymapping"}));
  EXPECT_EQ(p.rm.cubeTextures[0].sampler.minFilter, Filter::Linear);
}

TEST(RmCube, SixFilesInOrder) {
  Parsed p = parse(
      "#Cube Texture: 1\nID 0\nFILE px.tga\nFILE nx.tga\nFILE py.tga\nFILE ny.tga\n"
      "FILE pz.tga\nFILE nz.tga\nTILING CLAMP\n");
  expectClean(p);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures[0].layout, CubeLayout::SixFiles);
  EXPECT_EQ(cubePaths(p.rm.cubeTextures[0]),
            (std::vector<std::string>{"px.tga", "nx.tga", "py.tga", "ny.tga", "pz.tga", "nz.tga"}));
  EXPECT_EQ(p.rm.cubeTextures[0].sampler.wrap, Wrap::Clamp);
}

TEST(RmCube, NamedFacesInAnyOrder) {
  Parsed p = parse(
      "#CubeMap: 1\nID 0\nBACK b.tga\nTOP t.tga\nleft l.tga\nFRONT f.tga\n"
      "RIGHT r.tga\nBottom d.tga\nWRAP MIRROR\n");
  expectClean(p);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  const CubeTextureDesc& c = p.rm.cubeTextures[0];
  EXPECT_EQ(c.layout, CubeLayout::NamedFaces);
  // +X RIGHT, -X LEFT, +Y TOP, -Y BOTTOM, +Z FRONT, -Z BACK.
  EXPECT_EQ(cubePaths(c),
            (std::vector<std::string>{"r.tga", "l.tga", "t.tga", "d.tga", "f.tga", "b.tga"}));
  ASSERT_EQ(c.files.size(), 6u);
  EXPECT_EQ(c.files[5].place.line, 3);
  EXPECT_EQ(c.sampler.wrap, Wrap::Mirror);
}

TEST(RmCube, NamedFacesMissingOneIsAnError) {
  Parsed p =
      parse("#CubeMap: 1\nID 0\nBACK b.tga\nTOP t.tga\nLEFT l.tga\nFRONT f.tga\nRIGHT r.tga\n");
  expectError(p, 2, {"BOTTOM"});
}

TEST(RmCube, CrossPlusSixComponents) {
  Parsed p = parse(
      "#Cube Textures: 1\nID 0\nFILE ../ResourcesPacket/Textures/envMap.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/right.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/left.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/top.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/bottom.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/back.tga\n"
      "COMPONENT  ../ResourcesPacket/SkyboxTextures/front.tga\n"
      "WRAP CLAMP\nFILTER LINEAR LINEAR\n");
  expectClean(p);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  const CubeTextureDesc& c = p.rm.cubeTextures[0];
  EXPECT_EQ(c.layout, CubeLayout::SixFiles);
  ASSERT_EQ(c.files.size(), 6u);
  EXPECT_EQ(c.files[0].path, "../ResourcesPacket/SkyboxTextures/right.tga");
  EXPECT_EQ(c.files[5].path, "../ResourcesPacket/SkyboxTextures/front.tga");
  EXPECT_EQ(c.sampler.wrap, Wrap::Clamp);
}

TEST(RmCube, WrongNumberOfFilesIsAnError) {
  Parsed p = parse("#Cube Textures: 1\nID 0\nFILE a.tga\nFILE b.tga\n");
  expectError(p, 2, {"found 2", "expected 1", "or 6"});
}

// ---- Shaders and render states ----

TEST(RmShaders, StatesEnableExactlyThoseListed) {
  Parsed p = parse(
      "#Shaders: 5\n"
      "ID 0\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE CULLING\n"
      "ID 1\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE DEPTH_TEST\n"
      "ID 2\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE BLEND\n"
      "ID 3\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE ALPHA\n"
      "ID 4\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE ALPHA_TEST\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 5u);
  struct Want {
    bool culling, depth, blend, alphaTest;
  };
  const Want want[] = {{true, false, false, false},
                       {false, true, false, false},
                       {false, false, true, false},
                       {false, false, true, false},
                       {false, false, false, true}};
  for (size_t i = 0; i < 5; ++i) {
    SCOPED_TRACE(i);
    const RenderStates& s = p.rm.shaders[i].states;
    EXPECT_TRUE(p.rm.shaders[i].statesListed);
    EXPECT_EQ(s.culling, want[i].culling);
    EXPECT_EQ(s.depthTest, want[i].depth);
    EXPECT_EQ(s.blend, want[i].blend);
    EXPECT_EQ(s.alphaTest, want[i].alphaTest);
  }
}

TEST(RmShaders, StateSpeltForStates) {
  Parsed p = parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATE 2\nSTATE DEPTH_TEST\nSTATE BLEND\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_TRUE(p.rm.shaders[0].states.depthTest);
  EXPECT_TRUE(p.rm.shaders[0].states.blend);
  EXPECT_FALSE(p.rm.shaders[0].states.culling);
}

TEST(RmShaders, StatesCountMismatchIsAnError) {
  Parsed p = parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 2\nSTATE DEPTH_TEST\n");
  expectError(p, 5, {"STATES 2", "1 state line"});
}

TEST(RmShaders, GlStyleStates) {
  Parsed p = parse(
      "#Shaders: 3\n"
      "ID 0\nVS a.vs\nFS a.fs\nSTATES 2\nGL_DEPTH_TEST 1\nGL_CULL_FACE 1\n"
      "ID 1\nVS b.vs\nFS b.fs\nSTATES 2\nGL_DEPTH_TEST 1\nGL_CULL_FACE 0\n"
      "ID 2\nVS c.vs\nFS c.fs\nSTATES 3\nGL_DEPTH_TEST 0\nGL_CULL_FACE 0\nGL_BLEND 1\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 3u);
  EXPECT_TRUE(p.rm.shaders[0].states.depthTest);
  EXPECT_TRUE(p.rm.shaders[0].states.culling);
  EXPECT_FALSE(p.rm.shaders[0].states.blend);
  EXPECT_TRUE(p.rm.shaders[1].states.depthTest);
  EXPECT_FALSE(p.rm.shaders[1].states.culling);
  EXPECT_FALSE(p.rm.shaders[2].states.depthTest);
  EXPECT_FALSE(p.rm.shaders[2].states.culling);
  EXPECT_TRUE(p.rm.shaders[2].states.blend);
}

TEST(RmShaders, GlStateValueMustBeZeroOrOne) {
  Parsed p = parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 1\nGL_CULL_FACE 2\n");
  expectError(p, 6, {"'2' after GL_CULL_FACE", "expected OFF or ON (or 0, 1)"});
}

TEST(RmShaders, GlBlendWithFactors) {
  Parsed p = parse(
      "#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 2\nGL_DEPTH_TEST 1\n"
      "GL_BLEND 1 GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_TRUE(p.rm.shaders[0].states.blend);
  EXPECT_TRUE(p.rm.shaders[0].states.depthTest);
  EXPECT_FALSE(p.rm.shaders[0].states.culling);
}

TEST(RmShaders, GlBlendFactorsOnTheirOwnLine) {
  Parsed p = parse(
      "#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 1\nGL_BLEND 1\n"
      "GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_TRUE(p.rm.shaders[0].states.blend);
}

TEST(RmShaders, OtherBlendFactorsAreRefused) {
  Parsed p =
      parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 1\nGL_BLEND 1 GL_SRC_ALPHA GL_ONE\n");
  expectError(p, 6, {"GL_ONE_MINUS_SRC_ALPHA"});
}

TEST(RmShaders, NoStatesMeansDepthOnly) {
  Parsed p = parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_FALSE(p.rm.shaders[0].statesListed);
  EXPECT_TRUE(p.rm.shaders[0].states.depthTest);
  EXPECT_FALSE(p.rm.shaders[0].states.culling);
  EXPECT_FALSE(p.rm.shaders[0].states.blend);
  EXPECT_FALSE(p.rm.shaders[0].states.alphaTest);
}

TEST(RmShaders, OrphanStatesAfterTheLastShaderWarns) {
  Parsed p = parse(
      "#Shaders: 2\n"
      "ID 0\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE CULLING\n\n"
      "ID 1\nVS b.vs\nFS b.fs\nSTATES 1\nSTATE DEPTH_TEST\n\n"
      "STATES 1\nSTATE BLEND\n\n"  // lines 14-15
      "#Height Map: 1\nID 0\nFILE h.raw\n");
  expectOneWarning(p, 14, {"STATES", "ignored"});
  ASSERT_EQ(p.rm.shaders.size(), 2u);
  // The orphan block changes nothing.
  EXPECT_TRUE(p.rm.shaders[1].states.depthTest);
  EXPECT_FALSE(p.rm.shaders[1].states.blend);
  EXPECT_FALSE(p.rm.shaders[1].states.culling);
  EXPECT_EQ(p.rm.heightMaps.size(), 1u);
}

TEST(RmShaders, UniformAndAttributeLinesNameAMeaning) {
  Parsed p = parse(
      "#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nUNIFORM u_matT WORLD_VIEW_PROJECTION\n"
      "uniform  sDetail  TEXTURE 2\nATTRIBUTE inQ NORMAL\nSTATES 1\nSTATE DEPTH_TEST\n");
  expectClean(p);
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  const std::vector<BindingLine>& b = p.rm.shaders[0].bindings;
  ASSERT_EQ(b.size(), 3u);
  EXPECT_FALSE(b[0].attribute);
  EXPECT_EQ(b[0].name, "u_matT");
  EXPECT_EQ(b[0].meaning, "WORLD_VIEW_PROJECTION");
  EXPECT_EQ(b[0].namePlace.line, 5);
  EXPECT_EQ(b[0].namePlace.col, 9);
  EXPECT_EQ(b[1].meaning, "TEXTURE 2");
  EXPECT_EQ(b[1].meaningPlace.col, 19);
  EXPECT_EQ(b[1].meaningPlace.length, 9);
  EXPECT_TRUE(b[2].attribute);
  EXPECT_EQ(b[2].meaning, "NORMAL");
}

TEST(RmShaders, UniformLineWithoutAMeaningIsAnError) {
  expectError(parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nUNIFORM u_x\n"), 5,
              {"expected a meaning"});
  expectError(parse("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nATTRIBUTE\n"), 5,
              {"expected an attribute name"});
}

TEST(RmShaders, MissingFsIsAnError) {
  Parsed p = parse("#Shaders: 1\nID 0\nVS a.vs\n");
  expectError(p, 2, {"shader 0", "FS"});
}

// ---- Height maps and terrain files ----

TEST(RmHeightMaps, HeightMapSection) {
  Parsed p = parse("#Height Map: 1\nID 0\nFILE ../Resources/Textures/heightmap.raw");
  expectClean(p);
  ASSERT_EQ(p.rm.heightMaps.size(), 1u);
  EXPECT_EQ(p.rm.heightMaps[0].head.id, 0);
  EXPECT_EQ(p.rm.heightMaps[0].file.path, "../Resources/Textures/heightmap.raw");
}

TEST(RmHeightMaps, TerrainFileWithBareHeightMapLine) {
  Parsed p = parse(
      "#Models: 3\nID 2\nFILE Models/SkyBox.nfg\nID 3\nTERRAIN_FILE Models/Terrain.nfg \n"
      "Textures/heightmap.tga\nID 4\nFILE Models/Bila.nfg\n");
  expectClean(p);
  ASSERT_EQ(p.rm.models.size(), 3u);
  EXPECT_FALSE(p.rm.models[0].heightMap);
  const ModelDesc& t = p.rm.models[1];
  EXPECT_EQ(t.head.id, 3);
  EXPECT_EQ(t.file.path, "Models/Terrain.nfg");
  ASSERT_TRUE(t.heightMap);
  EXPECT_EQ(t.heightMap->path, "Textures/heightmap.tga");
  EXPECT_EQ(t.heightMap->place.line, 6);
  EXPECT_EQ(p.rm.models[2].head.id, 4);
  EXPECT_EQ(p.rm.models[2].file.path, "Models/Bila.nfg");
}

// ---- Per-purpose sections ----

TEST(RmPurpose, PerPurposeSectionsKeepTheirOwnIds) {
  Parsed p = parse(
      "#Models: 1\r\nID 0 FILE ../Resources/Models/Woman1.nfg\r\n"
      "#2DTextures: 1\r\nID 0 FILE ../Resources/Textures/Woman1.tga\r\n"
      "#Shaders: 1\r\nID 0 VS a.vs FS a.fs\r\n"
      "#Terrain: 1\r\nID 0 FILE ../Resources/Models/Terrain.nfg\r\n"
      "#Terrain2DTextures: 2\r\nID 0 FILE Dirt.tga   \r\nID 1 FILE Rock.tga\r\n"
      "#TerrainShaders: 1\r\nID 0 VS t.vs FS t.fs\r\n"
      "#Skybox: 1\r\nID 0 FILE ../Resources/Models/Cube.nfg\r\n"
      "#CubeMap: 1\r\nID 0 FILE ../Resources/Textures/envMap.tga\r\n"
      "#CubeMapShaders: 1\r\nID 0 VS s.vs FS s.fs\r\n"
      "#Fire: 1\r\nID 0 FILE ../Resources/Models/fire.nfg\r\n"
      "#FireTextures: 1\r\nID 0 FILE fire3.tga GL_CLAMP_TO_EDGE\r\n"
      "#FireShaders: 1\r\nID 0 VS f.vs FS f.fs\r\n");
  expectClean(p);
  ASSERT_EQ(p.rm.models.size(), 4u);
  EXPECT_EQ(p.rm.models[0].head.purpose, Purpose::General);
  EXPECT_EQ(p.rm.models[1].head.purpose, Purpose::Terrain);
  EXPECT_EQ(p.rm.models[1].file.path, "../Resources/Models/Terrain.nfg");
  EXPECT_EQ(p.rm.models[2].head.purpose, Purpose::Skybox);
  EXPECT_EQ(p.rm.models[3].head.purpose, Purpose::Fire);
  for (const ModelDesc& m : p.rm.models) EXPECT_EQ(m.head.id, 0);
  ASSERT_EQ(p.rm.textures.size(), 4u);
  EXPECT_EQ(p.rm.textures[0].head.purpose, Purpose::General);
  EXPECT_EQ(p.rm.textures[1].head.purpose, Purpose::Terrain);
  EXPECT_EQ(p.rm.textures[1].file.path, "Dirt.tga");
  EXPECT_EQ(p.rm.textures[2].head.purpose, Purpose::Terrain);
  EXPECT_EQ(p.rm.textures[3].head.purpose, Purpose::Fire);
  EXPECT_EQ(p.rm.textures[3].sampler.wrap, Wrap::Clamp);
  ASSERT_EQ(p.rm.shaders.size(), 4u);
  EXPECT_EQ(p.rm.shaders[0].head.purpose, Purpose::General);
  EXPECT_EQ(p.rm.shaders[1].head.purpose, Purpose::Terrain);
  EXPECT_EQ(p.rm.shaders[1].vs.path, "t.vs");
  EXPECT_EQ(p.rm.shaders[2].head.purpose, Purpose::Skybox);
  EXPECT_EQ(p.rm.shaders[3].head.purpose, Purpose::Fire);
  ASSERT_EQ(p.rm.cubeTextures.size(), 1u);
  EXPECT_EQ(p.rm.cubeTextures[0].layout, CubeLayout::Single);
}

TEST(RmPurpose, DuplicateIdsOnlyWithinOneList) {
  Parsed p = parse("#Terrain: 2\nID 0 FILE a.nfg\nID 0 FILE b.nfg\n");
  expectError(p, 3, {"duplicate", "ID 0", "#Terrain"});
}

// ---- Paths ----

TEST(RmPaths, QuotedPathsWithBlanks) {
  Parsed p = parse(
      "#Models: 2\nID 0\nFILE \"My Models/Big Woman.nfg\"\nID 1 FILE \"C:\\Game Files\\b.nfg\"\n"
      "#Shaders: 1\nID 0 VS \"my shaders/a.vs\" FS \"my shaders/a.fs\"\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm),
            (std::vector<std::string>{"My Models/Big Woman.nfg", "C:\\Game Files\\b.nfg"}));
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_EQ(p.rm.shaders[0].vs.path, "my shaders/a.vs");
  EXPECT_EQ(p.rm.shaders[0].fs.path, "my shaders/a.fs");
}

TEST(RmPaths, UnquotedPathsWithBlanks) {
  Parsed p = parse(
      "#Models: 1\nID 0\nFILE My Models/Big Woman.nfg  \n"
      "#Shaders: 1\nID 0 VS my shaders/a.vs FS my shaders/a.fs\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), (std::vector<std::string>{"My Models/Big Woman.nfg"}));
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_EQ(p.rm.shaders[0].vs.path, "my shaders/a.vs");
  EXPECT_EQ(p.rm.shaders[0].fs.path, "my shaders/a.fs");
}

TEST(RmPaths, BackslashPaths) {
  Parsed p = parse(
      "#Models: 1\nID 0\nFILE ..\\Resources\\Models\\Woman1.nfg\n"
      "#2D Textures: 1\nID 0\nFILE Textures\\Woman1.tga\nTILING REPEAT\n");
  expectClean(p);
  EXPECT_EQ(modelPaths(p.rm), (std::vector<std::string>{"..\\Resources\\Models\\Woman1.nfg"}));
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].file.path, "Textures\\Woman1.tga");
}

TEST(RmPaths, UnterminatedQuoteIsAnError) {
  Parsed p = parse("#Models: 1\nID 0\nFILE \"a.nfg\n");
  expectError(p, 3, {"unterminated"});
}

TEST(RmPaths, MissingPathIsAnError) {
  Parsed p = parse("#Models: 1\nID 0\nFILE\n");
  expectError(p, 3, {"expected a file path after FILE", "end of line"});
}

}  // namespace
}  // namespace phong
