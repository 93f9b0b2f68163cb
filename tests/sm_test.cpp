// SM.txt parser: the lesson's example and every dialect feature of docs/FORMATS.md, in memory.
#include "formats/sm.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "support.h"

namespace phong {
namespace {

struct Parsed {
  static constexpr const char* kFile = "SM.txt";
  SmFile sm;
  Diagnostics diags;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.sm = parseSm(text, Parsed::kFile, p.diags);
  return p;
}

using test::expectClean;
using test::expectError;
using test::expectOneWarning;

std::vector<int> ids(const std::vector<IdRef>& refs) {
  std::vector<int> out;
  for (const IdRef& r : refs) out.push_back(r.id);
  return out;
}

// One object record with its required lines, and `extra` lines after them.
std::string object(const std::string& extra, int id = 0) {
  return "ID " + std::to_string(id) + "\nMODEL 0\nSHADER 0\n" + extra;
}

// One #LIGHTS section holding one light with its required lines and `extra`.
std::string light(const std::string& extra) {
  return "#LIGHTS\nID 0\nPOS/DIR 1, 2, 3\nTYPE POINT\nCOLOR 1, 1, 1\n" + extra;
}

// ---- The lighting lesson's SM.txt example, without its "." ellipsis lines and markdown bold ----

const char* kLesson = R"(#Objects: 2
ID 0
MODEL 0
NUM_TEXTURES 1
TEXTURE 0
NUM_CUBE_TEXTURES 0
SHADER 5
NUM_LIGHTS 2
LIGHT 0
LIGHT 1
NUM_SPECIFIC_PARAMETER 0
POSITION 0.0, 0.0, 0.0
ROTATION 0.0, 0.0, 0.0
SCALE 1.0, 1.0, 1.0
TILING_FACTOR 0.0

ID 1
MODEL 2
NUM_TEXTURES 4
TEXTURE 2
TEXTURE 3
TEXTURE 4
TEXTURE 5
NUM_CUBE_TEXTURES 0
SHADER 1
NUM_LIGHTS 0
POSITION 0.0, 0.0, 0.0
ROTATION 0.0, 0.0, 0.0
SCALE 1.0, 1.0, 1.0
TILING_FACTOR 24.0

#LIGHTS: 3  
AMBIENTCOLOR 1.0, 1.0, 1.0  
AMBIENTWEIGHT 0.8

ID 0  
POS/DIR 4.0, -100.0, 0.0  
TYPE DIRECTIONAL  
COLOR 1.0, 0.0, 0.0

ID 1  
POS/DIR 0.0, 2.0, 0.0  
TYPE POINT  
COLOR 0.0, 0.0, 1.0  
MOVING CIRCLE  
RADIUS 100.0  
SPEED 25.0

ID 2  
POS/DIR 0.0, 2.0, 0.0  
TYPE POINT  
COLOR 0.0, 1.0, 0.0  
MOVING CIRCLE  
RADIUS 5.0  
SPEED 40.0
)";

TEST(SmLesson, ParsesToExactlyTheExpectedValues) {
  Parsed p = parse(kLesson);
  EXPECT_TRUE(p.diags.items().empty()) << format(p.diags);
  ASSERT_EQ(p.sm.objects.size(), 2u);
  const ObjectDesc& a = p.sm.objects[0];
  EXPECT_EQ(a.head.id, 0);
  EXPECT_EQ(a.head.purpose, Purpose::General);
  ASSERT_TRUE(a.model);
  EXPECT_EQ(a.model->id, 0);
  EXPECT_EQ(ids(a.textures), std::vector<int>{0});
  EXPECT_TRUE(a.cubeTextures.empty());
  EXPECT_FALSE(a.impliedCube);
  ASSERT_TRUE(a.shader);
  EXPECT_EQ(a.shader->id, 5);
  EXPECT_EQ(ids(a.lights), (std::vector<int>{0, 1}));
  EXPECT_TRUE(a.parameters.empty());
  EXPECT_FLOAT_EQ(a.specularPower(), 10.0f);
  EXPECT_EQ(a.position, glm::vec3(0.0f));
  EXPECT_EQ(a.rotation, glm::vec3(0.0f));
  EXPECT_EQ(a.scale, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(a.tiling, 0.0f);
  EXPECT_TRUE(a.visible);
  EXPECT_FALSE(a.fog);

  const ObjectDesc& b = p.sm.objects[1];
  EXPECT_EQ(b.head.id, 1);
  EXPECT_EQ(b.model->id, 2);
  EXPECT_EQ(ids(b.textures), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_TRUE(b.cubeTextures.empty());
  EXPECT_EQ(b.shader->id, 1);
  EXPECT_TRUE(b.lights.empty());
  EXPECT_FLOAT_EQ(b.tiling, 24.0f);
  EXPECT_EQ(b.scale, glm::vec3(1.0f));

  EXPECT_EQ(p.sm.ambientColor, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.8f);
  ASSERT_EQ(p.sm.lights.size(), 3u);
  const LightDesc& sun = p.sm.lights[0];
  EXPECT_EQ(sun.head.id, 0);
  EXPECT_EQ(sun.type, LightType::Directional);
  EXPECT_EQ(sun.posDir, glm::vec3(4.0f, -100.0f, 0.0f));
  EXPECT_EQ(sun.color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(sun.motion, Motion::None);
  EXPECT_FALSE(sun.specularColor);
  EXPECT_FALSE(sun.range);
  const LightDesc& blue = p.sm.lights[1];
  EXPECT_EQ(blue.head.id, 1);
  EXPECT_EQ(blue.type, LightType::Point);
  EXPECT_EQ(blue.posDir, glm::vec3(0.0f, 2.0f, 0.0f));
  EXPECT_EQ(blue.color, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
  EXPECT_EQ(blue.motion, Motion::Circle);
  EXPECT_FLOAT_EQ(blue.radius, 100.0f);
  EXPECT_FLOAT_EQ(blue.speed, 25.0f);
  const LightDesc& green = p.sm.lights[2];
  EXPECT_EQ(green.head.id, 2);
  EXPECT_EQ(green.type, LightType::Point);
  EXPECT_EQ(green.posDir, glm::vec3(0.0f, 2.0f, 0.0f));
  EXPECT_EQ(green.color, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
  EXPECT_EQ(green.motion, Motion::Circle);
  EXPECT_FLOAT_EQ(green.radius, 5.0f);
  EXPECT_FLOAT_EQ(green.speed, 40.0f);

  EXPECT_TRUE(p.sm.cameras.empty());
  EXPECT_FALSE(p.sm.fog);
}

TEST(SmLesson, CrlfAndNoFinalNewline) {
  std::string s = kLesson;
  for (size_t at = s.find('\n'); at != std::string::npos; at = s.find('\n', at + 2))
    s.insert(at, "\r");
  s.resize(s.size() - 2);
  Parsed p = parse(s);
  EXPECT_TRUE(p.diags.items().empty()) << format(p.diags);
  ASSERT_EQ(p.sm.lights.size(), 3u);
  EXPECT_FLOAT_EQ(p.sm.lights[2].speed, 40.0f);
}

// ---- Objects ----

TEST(SmObjects, CountKeywordsAndTheirAliases) {
  Parsed p = parse(
      "#Objects: 2\n"
      "ID 0\nMODEL 1\nNUM_TEXTURES 2\nTEXTURE 3\nTEXTURE 4\nNUM_CUBE_TEXTURES 1\n"
      "CUBETEX 7\nSHADER 2\nNUM_LIGHTS 1\nLIGHT 0\n"
      "ID 1\nMODEL 1\nTEXTURES 1\nTEXTURE 5\nCUBETEXTURES 1\nCUBE_TEXTURE 8\nSHADER 2\n"
      "LIGHTS 2\nLIGHT 0\nLIGHT 1\n"
      "#LIGHTS\nID 0\nPOS 0 1 0\nTYPE POINT\nCOLOR 1 1 1\nID 1\nPOS 0 1 0\nTYPE POINT\n"
      "COLOR 1 1 1\n");
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 2u);
  EXPECT_EQ(p.sm.objects[0].model->id, 1);
  EXPECT_EQ(ids(p.sm.objects[0].textures), (std::vector<int>{3, 4}));
  EXPECT_EQ(ids(p.sm.objects[0].cubeTextures), std::vector<int>{7});
  EXPECT_EQ(ids(p.sm.objects[0].lights), std::vector<int>{0});
  EXPECT_EQ(ids(p.sm.objects[1].textures), std::vector<int>{5});
  EXPECT_EQ(ids(p.sm.objects[1].cubeTextures), std::vector<int>{8});
  EXPECT_EQ(ids(p.sm.objects[1].lights), (std::vector<int>{0, 1}));
}

TEST(SmObjects, TexturesWithoutACount) {
  Parsed p = parse("#Objects: 1\n" + object("TEXTURE 0\nTEXTURE 1\nCUBETEXTURES 0\nLIGHT 2\n"));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(ids(p.sm.objects[0].textures), (std::vector<int>{0, 1}));
  EXPECT_EQ(ids(p.sm.objects[0].lights), std::vector<int>{2});
}

TEST(SmObjects, CountThatDisagreesIsAnError) {
  Parsed p = parse("#Objects: 1\n" + object("TEXTURES 2\nTEXTURE 0\n"));
  expectError(p, 5, {"TEXTURES 2 but 1 TEXTURE", "object 0"});
  Parsed q = parse("#Objects: 1\n" + object("LIGHTS 2\n"));
  expectError(q, 5, {"LIGHTS 2 but 0 LIGHT", "object 0"});
}

TEST(SmObjects, SpecularPowerAndItsDefault) {
  Parsed p = parse("#Objects: 3\n" + object("NUM_SPECIFIC_PARAMETER 1\nSPECULAR_POWER 20.0\n", 0) +
                   object("NUM_SPECIFIC_PARAMETER 0\n", 1) + object("", 2));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 3u);
  EXPECT_FLOAT_EQ(p.sm.objects[0].specularPower(), 20.0f);
  EXPECT_FLOAT_EQ(p.sm.objects[1].specularPower(), 10.0f);
  EXPECT_FLOAT_EQ(p.sm.objects[2].specularPower(), 10.0f);
}

TEST(SmObjects, ParameterCountMismatchIsAnError) {
  Parsed p = parse("#Objects: 1\n" +
                   object("NUM_SPECIFIC_PARAMETER 2\nSPECULAR_POWER 20.0\nPOSITION 0 0 0\n"));
  expectError(p, 5, {"NUM_SPECIFIC_PARAMETER 2 but 1 parameter"});
}

TEST(SmObjects, TransformDefaults) {
  Parsed p = parse("#Objects: 1\nID 0\nMODEL 0\nTEXTURE 0\nSHADER 0\nLIGHT 0\n");
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(p.sm.objects[0].position, glm::vec3(0.0f));
  EXPECT_EQ(p.sm.objects[0].rotation, glm::vec3(0.0f));
  EXPECT_EQ(p.sm.objects[0].scale, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(p.sm.objects[0].tiling, 1.0f);
  EXPECT_TRUE(p.sm.objects[0].visible);
  EXPECT_TRUE(p.sm.objects[0].type.empty());
}

TEST(SmObjects, TilingFactorAndTiling) {
  Parsed p = parse("#Objects: 2\n" + object("TILING_FACTOR 24.0\n", 0) + object("TILING 20\n", 1));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 2u);
  EXPECT_FLOAT_EQ(p.sm.objects[0].tiling, 24.0f);
  EXPECT_FLOAT_EQ(p.sm.objects[1].tiling, 20.0f);
}

TEST(SmObjects, TypeHeightMapVisible) {
  Parsed p = parse("#Object: 3\n" + object("TYPE TERRAINS\nHEIGHTMAP 0\nVISIBLE 1\n", 0) +
                   object("TYPE REFLECT BALL\nVISIBLE 0\n", 1) + object("type character\n", 2));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 3u);
  EXPECT_EQ(p.sm.objects[0].type, "TERRAINS");
  ASSERT_TRUE(p.sm.objects[0].heightMap);
  EXPECT_EQ(p.sm.objects[0].heightMap->id, 0);
  EXPECT_TRUE(p.sm.objects[0].visible);
  EXPECT_EQ(p.sm.objects[1].type, "REFLECT BALL");
  EXPECT_FALSE(p.sm.objects[1].visible);
  EXPECT_EQ(p.sm.objects[2].type, "character");
}

TEST(SmObjects, TypeWithoutAWordIsAnError) {
  Parsed p = parse("#Objects: 1\n" + object("TYPE\n"));
  expectError(p, 5, {"expected a label after TYPE"});
}

TEST(SmObjects, VisibleMustBeZeroOrOne) {
  Parsed p = parse("#Objects: 1\n" + object("VISIBLE 2\n"));
  expectError(p, 5, {"'2' after VISIBLE", "expected OFF or ON (or 0, 1)"});
}

TEST(SmObjects, PerObjectFog) {
  Parsed p = parse("#Objects: 1\n" +
                   object("TILING 20\nFOG_START 10.0\nFOG_LENGTH 12.5\nFOG_COLOR 0.8 0.7 0.6\n"));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  ASSERT_TRUE(p.sm.objects[0].fog);
  EXPECT_FLOAT_EQ(p.sm.objects[0].fog->start, 10.0f);
  EXPECT_FLOAT_EQ(p.sm.objects[0].fog->range, 12.5f);
  EXPECT_EQ(p.sm.objects[0].fog->color, glm::vec4(0.8f, 0.7f, 0.6f, 1.0f));
  EXPECT_FALSE(p.sm.fog);
}

TEST(SmObjects, LabelsAfterIds) {
  Parsed p = parse(
      "#Objects: 3\nID 0 Woman1\nMODEL 0\nSHADER 0\nID 1 //Woman2\nMODEL 0\nSHADER 0\n"
      "ID 7 Big Tree\nMODEL 0\nSHADER 0\n");
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 3u);
  EXPECT_EQ(p.sm.objects[0].head.label, "Woman1");
  EXPECT_EQ(p.sm.objects[1].head.label, "Woman2");
  EXPECT_EQ(p.sm.objects[2].head.label, "Big Tree");
  EXPECT_EQ(p.sm.objects[2].head.id, 7);
}

TEST(SmObjects, MissingModelIsAnError) {
  Parsed p = parse("#Objects: 1\nID 3\nSHADER 0\n");
  expectError(p, 2, {"object 3 has no MODEL"});
}

TEST(SmObjects, DuplicateIdIsAnError) {
  Parsed p = parse("#Objects: 2\n" + object("", 4) + object("", 4));
  expectError(p, 5, {"duplicate object ID 4"});
}

TEST(SmObjects, UnknownKeywordIsNamed) {
  Parsed p = parse("#Objects: 1\n" + object("COLOUR 1 1 1\n"));
  expectError(p, 5, {"unknown keyword 'COLOUR'", "MODEL"});
}

TEST(SmObjects, CubeIdGivenWithTextureWarns) {
  Parsed p = parse(
      "#Objects: 1\nID 2 //Sky\nMODEL 2\nTEXTURES 0\nCUBETEXTURES 1\nTEXTURE 0\nSHADER 1\n"
      "LIGHTS 0\n");
  expectOneWarning(p, 6, {"TEXTURE 0", "CUBETEXTURES 1", "cube texture 0"});
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_TRUE(p.sm.objects[0].textures.empty());
  EXPECT_EQ(ids(p.sm.objects[0].cubeTextures), std::vector<int>{0});
  EXPECT_FALSE(p.sm.objects[0].impliedCube);
}

TEST(SmObjects, CubeTexturesWithoutCubeTexIsImplied) {
  Parsed p =
      parse("#Objects: 1\nID 2 Sky\nMODEL 2\nTEXTURES 0\nCUBETEXTURES 1\nSHADER 1\nLIGHTS 0\n");
  expectClean(p);  // the loader decides (and warns) which cube is meant
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_TRUE(p.sm.objects[0].cubeTextures.empty());
  ASSERT_TRUE(p.sm.objects[0].impliedCube);
  EXPECT_EQ(p.sm.objects[0].impliedCube->line, 5);
}

// ---- Vectors and numbers ----

TEST(SmNumbers, VectorSpellings) {
  Parsed p = parse("#Objects: 3\n" + object("POSITION 1.0, 2.0, 3.0\n", 0) +
                   object("POSITION 1.0,2.0,3.0\n", 1) + object("POSITION 1 2 3\n", 2));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 3u);
  for (const ObjectDesc& o : p.sm.objects) EXPECT_EQ(o.position, glm::vec3(1.0f, 2.0f, 3.0f));
}

TEST(SmNumbers, NumberSpellings) {
  Parsed p = parse("#Objects: 1\n" +
                   object("POSITION .5, 1e-3, -1\nROTATION -.25 +2 0\nSCALE 2 2.5E1 1\n"));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(p.sm.objects[0].position, glm::vec3(0.5f, 0.001f, -1.0f));
  EXPECT_EQ(p.sm.objects[0].rotation, glm::vec3(-0.25f, 2.0f, 0.0f));
  EXPECT_EQ(p.sm.objects[0].scale, glm::vec3(2.0f, 25.0f, 1.0f));
}

TEST(SmNumbers, TooFewNumbersIsAnError) {
  Parsed p = parse("#Objects: 1\n" + object("POSITION 1.0, 2.0\n"));
  expectError(p, 5, {"expected 3 numbers", "POSITION", "found 2"});
}

TEST(SmNumbers, NanIsAnError) {
  Parsed p = parse("#Objects: 1\n" + object("SCALE 1 nan 1\n"));
  expectError(p, 5, {"nan", "SCALE"});
}

TEST(SmNumbers, ColoursWithAlpha) {
  Parsed p = parse(
      "#LIGHTS\nAMBIENTCOLOR 0.1, 0.2, 0.3, 1.0\nAMBIENTWEIGHT .25\n"
      "ID 0\nPOS/DIR 0 5 0\nTYPE POINT\nCOLOR 1.0, 0.5, 0.25, 0.5\n"
      "#FOG\nFOG_COLOR 0.5 0.5 0.5 0.75\n");
  expectClean(p);
  EXPECT_EQ(p.sm.ambientColor, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.25f);
  ASSERT_EQ(p.sm.lights.size(), 1u);
  EXPECT_EQ(p.sm.lights[0].color, glm::vec4(1.0f, 0.5f, 0.25f, 0.5f));
  ASSERT_TRUE(p.sm.fog);
  EXPECT_EQ(p.sm.fog->color, glm::vec4(0.5f, 0.5f, 0.5f, 0.75f));
}

// ---- Lights ----

TEST(SmLights, PositionKeywords) {
  Parsed p = parse(
      "#LIGHTS: 4\n"
      "ID 0\nPOS/DIR 1 0 0\nTYPE POINT\nCOLOR 1 1 1\n"
      "ID 1\nPOS_DIR 2 0 0\nTYPE POINT\nCOLOR 1 1 1\n"
      "ID 2\nPOSITION 3 0 0\nTYPE POINT\nCOLOR 1 1 1\n"
      "ID 3\nDIRECTION 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 1 1\n");
  expectClean(p);
  ASSERT_EQ(p.sm.lights.size(), 4u);
  EXPECT_EQ(p.sm.lights[0].posDir, glm::vec3(1, 0, 0));
  EXPECT_EQ(p.sm.lights[1].posDir, glm::vec3(2, 0, 0));
  EXPECT_EQ(p.sm.lights[2].posDir, glm::vec3(3, 0, 0));
  EXPECT_EQ(p.sm.lights[3].posDir, glm::vec3(0, -1, 0));
}

TEST(SmLights, TypeWordsAndNumbers) {
  const std::vector<std::pair<std::string, LightType>> cases = {
      {"DIRECTIONAL", LightType::Directional},
      {"DIRECTION", LightType::Directional},
      {"POINT", LightType::Point},
      {"SPOT", LightType::Spot},
      {"0", LightType::Directional},
      {"1", LightType::Point},
      {"2", LightType::Spot},
      {"directional", LightType::Directional},
  };
  for (const auto& [word, type] : cases) {
    SCOPED_TRACE(word);
    Parsed p = parse("#LIGHTS\nID 0\nPOS/DIR 0 -1 0\nTYPE " + word + "\nCOLOR 1 1 1\n");
    expectClean(p);
    ASSERT_EQ(p.sm.lights.size(), 1u);
    EXPECT_EQ(p.sm.lights[0].type, type);
  }
}

TEST(SmLights, UnknownTypeIsAnError) {
  Parsed p = parse("#LIGHTS\nID 0\nPOS/DIR 1, 2, 3\nTYPE AREA\nCOLOR 1, 1, 1\n");
  expectError(p, 4, {"unknown light type 'AREA'", "DIRECTIONAL, POINT or SPOT"});
}

TEST(SmLights, MovingWordsAndNumbers) {
  const std::vector<std::pair<std::string, Motion>> cases = {{"NONE", Motion::None},
                                                             {"CIRCLE", Motion::Circle},
                                                             {"0", Motion::None},
                                                             {"1", Motion::Circle}};
  for (const auto& [word, motion] : cases) {
    SCOPED_TRACE(word);
    Parsed p = parse(light("MOVING " + word + "\nRADIUS 2.5\nSPEED 30\n"));
    expectClean(p);
    ASSERT_EQ(p.sm.lights.size(), 1u);
    EXPECT_EQ(p.sm.lights[0].motion, motion);
    EXPECT_FLOAT_EQ(p.sm.lights[0].radius, 2.5f);
    EXPECT_FLOAT_EQ(p.sm.lights[0].speed, 30.0f);
  }
  Parsed none = parse(light(""));
  expectClean(none);
  ASSERT_EQ(none.sm.lights.size(), 1u);
  EXPECT_EQ(none.sm.lights[0].motion, Motion::None);
}

TEST(SmLights, ExtensionKeywords) {
  Parsed p = parse(
      "#LIGHTS\nID 4\nPOS/DIR 0 5 0\nTYPE SPOT\nCOLOR 1 1 0.5\nSPECULAR_COLOR 0.5, 0.5, 1\n"
      "SPOT_DIRECTION 0 -1 0.5\nSPOT_ANGLE 15, 25\nRANGE 12.5\nOBJECT 3\n");
  expectClean(p);
  ASSERT_EQ(p.sm.lights.size(), 1u);
  const LightDesc& l = p.sm.lights[0];
  EXPECT_EQ(l.head.id, 4);
  EXPECT_EQ(l.type, LightType::Spot);
  ASSERT_TRUE(l.specularColor);
  EXPECT_EQ(*l.specularColor, glm::vec3(0.5f, 0.5f, 1.0f));
  EXPECT_EQ(l.spotDirection, glm::vec3(0.0f, -1.0f, 0.5f));
  EXPECT_FLOAT_EQ(l.spotInner, 15.0f);
  EXPECT_FLOAT_EQ(l.spotOuter, 25.0f);
  ASSERT_TRUE(l.range);
  EXPECT_FLOAT_EQ(*l.range, 12.5f);
  ASSERT_TRUE(l.object);
  EXPECT_EQ(*l.object, 3);
}

// ---- Shadows: SHADOW, SHADOW_SIZE, SHADOW_SOFTNESS of a light; CAST_SHADOW, RECEIVE_SHADOW ----

// The one error of `p`: at line:col, holding every one of `words`.
void expectErrorAt(const Parsed& p, int line, int col, const std::vector<std::string>& words) {
  ASSERT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
  for (const Diagnostic& d : p.diags.items()) {
    if (d.severity != Severity::Error) continue;
    EXPECT_EQ(d.line, line) << format(d);
    EXPECT_EQ(d.col, col) << format(d);
    for (const std::string& w : words)
      EXPECT_NE(d.message.find(w), std::string::npos) << "'" << w << "' not in: " << d.message;
  }
}

TEST(SmShadows, DefaultsWhenNotGiven) {
  Parsed p = parse("#Objects: 1\n" + object("") + light(""));
  expectClean(p);
  ASSERT_EQ(p.sm.lights.size(), 1u);
  EXPECT_FALSE(p.sm.lights[0].shadow);
  EXPECT_EQ(p.sm.lights[0].shadowSize, 0);
  EXPECT_EQ(p.sm.lights[0].shadowSoftness, 1.0f);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_TRUE(p.sm.objects[0].castShadow);
  EXPECT_TRUE(p.sm.objects[0].receiveShadow);
}

TEST(SmShadows, ShadowTakesOnOffOneZeroInAnyCase) {
  for (const auto& [word, on] : std::vector<std::pair<std::string, bool>>{
           {"ON", true}, {"on", true}, {"On", true}, {"1", true},
           {"OFF", false}, {"off", false}, {"oFf", false}, {"0", false}}) {
    SCOPED_TRACE(word);
    Parsed p = parse(light("SHADOW " + word + "\n"));
    expectClean(p);
    ASSERT_EQ(p.sm.lights.size(), 1u);
    EXPECT_EQ(p.sm.lights[0].shadow, on);
  }
}

TEST(SmShadows, SizeAndSoftness) {
  Parsed p = parse(light("shadow on\nSHADOW_SIZE 2048\nshadow_softness 0\n"));
  expectClean(p);
  ASSERT_EQ(p.sm.lights.size(), 1u);
  EXPECT_TRUE(p.sm.lights[0].shadow);
  EXPECT_EQ(p.sm.lights[0].shadowSize, 2048);
  EXPECT_EQ(p.sm.lights[0].shadowSoftness, 0.0f);
  for (int size : {64, 128, 256, 512, 1024, 4096}) {
    Parsed q = parse(light("SHADOW_SIZE " + std::to_string(size) + "\nSHADOW_SOFTNESS 8\n"));
    expectClean(q);
    ASSERT_EQ(q.sm.lights.size(), 1u);
    EXPECT_EQ(q.sm.lights[0].shadowSize, size);
    EXPECT_EQ(q.sm.lights[0].shadowSoftness, 8.0f);
  }
}

TEST(SmShadows, AnUnknownShadowWordIsAnErrorAtTheWord) {
  Parsed p = parse(light("SHADOW  yes\n"));
  expectErrorAt(p, 6, 9, {"unknown on/off switch 'yes' after SHADOW: expected OFF or ON (or 0, 1)"});
  Parsed two = parse(light("SHADOW 2\n"));
  expectErrorAt(two, 6, 8, {"OFF or ON", "'2'"});
  Parsed none = parse(light("SHADOW\n"));
  expectErrorAt(none, 6, 7, {"OFF or ON", "end of line"});
  Parsed more = parse(light("SHADOW ON OFF\n"));
  ASSERT_GE(more.diags.errorCount(), 1u) << format(more.diags);
}

TEST(SmShadows, SizeMustBeAPowerOfTwoFrom64To4096) {
  for (const char* size : {"100", "32", "8192", "0", "-64", "1000", "63", "65"}) {
    SCOPED_TRACE(size);
    Parsed p = parse(light("SHADOW_SIZE " + std::string(size) + "\n"));
    expectErrorAt(p, 6, 13,
                  {"SHADOW_SIZE " + std::string(size) + " is ", "a power of two from 64 to 4096"});
    ASSERT_EQ(p.sm.lights.size(), 1u);
    EXPECT_EQ(p.sm.lights[0].shadowSize, 0);
  }
  Parsed word = parse(light("SHADOW_SIZE big\n"));
  expectErrorAt(word, 6, 13, {"expected a power of two from 64 to 4096 after SHADOW_SIZE"});
  Parsed fraction = parse(light("SHADOW_SIZE 512.5\n"));
  expectErrorAt(fraction, 6, 13, {"power of two", "'512.5'"});
}

TEST(SmShadows, SoftnessMustBeFrom0To8) {
  for (const char* r : {"-0.5", "8.5", "100"}) {
    SCOPED_TRACE(r);
    Parsed p = parse(light("SHADOW_SOFTNESS " + std::string(r) + "\n"));
    expectErrorAt(p, 6, 17,
                  {"SHADOW_SOFTNESS " + std::string(r) +
                   " is out of range: expected a radius in texels from 0 to 8"});
  }
  Parsed word = parse(light("SHADOW_SOFTNESS soft\n"));
  expectErrorAt(word, 6, 17, {"after SHADOW_SOFTNESS"});
}

TEST(SmShadows, ObjectsOptOutAnywhereAmongTheirFields) {
  Parsed p = parse("#Objects: 3\nID 0\nCAST_SHADOW 0\nMODEL 0\nreceive_shadow OFF\nSHADER 0\n" +
                   object("POSITION 1, 2, 3\nRECEIVE_SHADOW 0\nCAST_SHADOW on\n", 1) +
                   object("NUM_TEXTURES 0\nCast_Shadow off\nRECEIVE_SHADOW 1\nVISIBLE 1\n", 2));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 3u);
  EXPECT_FALSE(p.sm.objects[0].castShadow);
  EXPECT_FALSE(p.sm.objects[0].receiveShadow);
  EXPECT_TRUE(p.sm.objects[1].castShadow);
  EXPECT_FALSE(p.sm.objects[1].receiveShadow);
  EXPECT_FALSE(p.sm.objects[2].castShadow);
  EXPECT_TRUE(p.sm.objects[2].receiveShadow);
}

TEST(SmShadows, CastShadowTwoIsAnErrorAtTheValue) {
  Parsed p = parse("#Objects: 1\n" + object("CAST_SHADOW 2\n"));
  expectErrorAt(p, 5, 13, {"unknown on/off switch '2' after CAST_SHADOW: expected OFF or ON (or 0, 1)"});
  Parsed r = parse("#Objects: 1\n" + object("RECEIVE_SHADOW maybe\n"));
  expectErrorAt(r, 5, 16, {"'maybe' after RECEIVE_SHADOW"});
}

TEST(SmShadows, ASecondLineIsAnError) {
  Parsed p = parse(light("SHADOW ON\nSHADOW OFF\n"));
  expectErrorAt(p, 7, 1, {"a second SHADOW line in light 0"});
  Parsed o = parse("#Objects: 1\n" + object("CAST_SHADOW 0\ncast_shadow 1\n"));
  expectErrorAt(o, 6, 1, {"a second CAST_SHADOW line in object 0"});
}

TEST(SmLights, SpotAngleOrderIsChecked) {
  Parsed p = parse(light("SPOT_ANGLE 30 20\n"));
  expectError(p, 6, {"SPOT_ANGLE", "inner <= outer"});
}

TEST(SmLights, LightsCountLine) {
  Parsed p = parse(
      "#LIGHTS\nAmbientColor 1.0, 1.0, 1.0\nAmbientWeight 0.3\nLightsCount: 2\n\n"
      "ID 0\nPOS/DIR 0 1 0\nTYPE POINT\nCOLOR 1 0 0\n"
      "ID 1\nPOS/DIR 0 2 0\nTYPE POINT\nCOLOR 0 1 0\n");
  expectClean(p);
  EXPECT_EQ(p.sm.lights.size(), 2u);
  EXPECT_EQ(p.sm.ambientColor, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.3f);
}

TEST(SmLights, LightsCountThatDisagreesNamesItsLine) {
  Parsed p = parse(
      "#LIGHTS\nAmbientColor 1.0, 1.0, 1.0\nAmbientWeight 0.3\nLightsCount: 2\n\n"
      "ID 0\nPOS/DIR 0 -1 0\nTYPE DIRECTION\nCOLOR 1 0 0\nMOVING NONE\n#CAMERA\nNEAR 0.1\n");
  ASSERT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
  expectError(p, 4, {"LightsCount", "2", "1 record", "ID"});
}

TEST(SmLights, HeaderCountThatDisagrees) {
  Parsed p = parse("#LIGHTS: 3\nID 0\nPOS/DIR 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 0 0\n");
  expectError(p, 1, {"3 but 1 record", "IDs 0"});
}

TEST(SmLights, AmbientKeywordsIgnoreCase) {
  Parsed p = parse("#Lights\nAmbientColor 0.5, 0.25, 1\nambientweight 0.2\n");
  expectClean(p);
  EXPECT_EQ(p.sm.ambientColor, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.2f);
  EXPECT_TRUE(p.sm.lights.empty());
}

TEST(SmLights, AmbientWeightOutOfRangeIsAnError) {
  Parsed p = parse("#LIGHTS\nAMBIENTWEIGHT 1.5\n");
  expectError(p, 2, {"AMBIENTWEIGHT 1.5", "0 to 1"});
}

TEST(SmLights, DirectionalThatMovesWarnsAndStays) {
  Parsed p = parse(
      "#LIGHTS\nLightsCount: 1\nID 0\nPOS/DIR 0.0, 0.1, -0.1\nTYPE DIRECTION\n"
      "COLOR 1.0, 0.0, 0.0\nMOVING CIRCLE\nRADIUS 0.1\nSPEED 100.0\n");
  expectOneWarning(p, 7, {"directional light 0", "MOVING CIRCLE", "fixed"});
  ASSERT_EQ(p.sm.lights.size(), 1u);
  EXPECT_EQ(p.sm.lights[0].motion, Motion::None);
  EXPECT_EQ(p.sm.lights[0].type, LightType::Directional);
}

TEST(SmLights, MissingColorIsAnError) {
  Parsed p = parse("#LIGHTS\nID 2\nPOS/DIR 0 1 0\nTYPE POINT\n");
  expectError(p, 2, {"light 2 has no COLOR"});
}

TEST(SmLights, ZeroDirectionIsAnError) {
  Parsed p = parse("#LIGHTS\nID 0\nPOS/DIR 0 0 0\nTYPE DIRECTIONAL\nCOLOR 1 1 1\n");
  expectError(p, 3, {"direction 0, 0, 0"});
}

// ---- Camera ----

TEST(SmCamera, EveryKeyword) {
  Parsed p = parse(
      "#CAMERA\nNEAR 0.5\nFAR 250\nFOV 1.2\nSPEED 7\nSPEED_ROT 0.5\nPOSITION 1, 2, 3\n"
      "TARGET 0 1 0\nUP 0 0 1\nASPECT 1.5\n");
  expectClean(p);
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  const CameraDesc& c = p.sm.cameras[0];
  EXPECT_FLOAT_EQ(c.nearPlane, 0.5f);
  EXPECT_FLOAT_EQ(c.farPlane, 250.0f);
  EXPECT_FLOAT_EQ(c.fovY, 1.2f);
  EXPECT_FLOAT_EQ(c.speed, 7.0f);
  EXPECT_FLOAT_EQ(c.rotationSpeed, 0.5f);
  EXPECT_EQ(c.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(c.target, glm::vec3(0, 1, 0));
  EXPECT_EQ(c.up, glm::vec3(0, 0, 1));
  ASSERT_TRUE(c.aspect);
  EXPECT_FLOAT_EQ(*c.aspect, 1.5f);
}

TEST(SmCamera, Aliases) {
  const std::vector<std::string> moves = {"MOVE_SPEED 10", "MOVING SPEED 10", "SPEED 10"};
  const std::vector<std::string> turns = {"ROTATE_SPEED 0.5", "ROTATING SPEED 0.5",
                                          "SPEED_ROT 0.5"};
  for (size_t i = 0; i < moves.size(); ++i) {
    SCOPED_TRACE(moves[i] + " / " + turns[i]);
    Parsed p = parse("#Camera\nPOS 0.0 0.7 0.7\nFOVY 1.0\n" + moves[i] + "\n" + turns[i] + "\n");
    expectClean(p);
    ASSERT_EQ(p.sm.cameras.size(), 1u);
    EXPECT_EQ(p.sm.cameras[0].position, glm::vec3(0.0f, 0.7f, 0.7f));
    EXPECT_FLOAT_EQ(p.sm.cameras[0].fovY, 1.0f);
    EXPECT_FLOAT_EQ(p.sm.cameras[0].speed, 10.0f);
    EXPECT_FLOAT_EQ(p.sm.cameras[0].rotationSpeed, 0.5f);
  }
}

TEST(SmCamera, DefaultPose) {
  Parsed p = parse("#CAMERA\nNEAR 0.1\nFAR 500\n");
  expectClean(p);
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  EXPECT_EQ(p.sm.cameras[0].position, glm::vec3(0.0f, 1.0f, 5.0f));
  EXPECT_EQ(p.sm.cameras[0].target, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(p.sm.cameras[0].up, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_FALSE(p.sm.cameras[0].aspect);
}

TEST(SmCamera, FovInDegreesWarns) {
  Parsed p = parse("#CAMERA\nNEAR 0.1\nFAR 500\nFOV 45.0\nSPEED 0.3\n");
  expectOneWarning(p, 4, {"FOV 45.0", "above pi", "degrees", "0.7854"});
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  EXPECT_NEAR(p.sm.cameras[0].fovY, 0.785398f, 1e-5f);
}

TEST(SmCamera, FovOutOfRangeIsAnError) {
  Parsed p = parse("#CAMERA\nFOV 200\n");
  expectError(p, 2, {"FOV", "out of range"});
}

TEST(SmCamera, SingleCameraWithACount) {
  Parsed p = parse("#CAMERA: 1\nNEAR 0.1\nFAR 100\n");
  expectClean(p);
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  EXPECT_FLOAT_EQ(p.sm.cameras[0].farPlane, 100.0f);
  Parsed q = parse("#Camera: 1\nID 0\nNEAR 0.1\n");
  expectClean(q);
  EXPECT_EQ(q.sm.cameras.size(), 1u);
  Parsed wrong = parse("#CAMERA: 2\nNEAR 0.1\n");
  expectError(wrong, 1, {"2 but 1 record"});
}

TEST(SmCamera, SeveralCamerasFirstIsFirst) {
  Parsed p = parse(
      "#Cameras: 2\nID 0\nPOSITION 0 1 5\nTARGET 0 1 0\nFOVY 1.0\n"
      "ID 1\nPOSITION 9 9 9\nTARGET 0 0 0\nFOVY 0.5\n");
  expectClean(p);
  ASSERT_EQ(p.sm.cameras.size(), 2u);
  EXPECT_EQ(p.sm.cameras[0].position, glm::vec3(0, 1, 5));
  EXPECT_FLOAT_EQ(p.sm.cameras[0].fovY, 1.0f);
  EXPECT_EQ(p.sm.cameras[1].position, glm::vec3(9, 9, 9));
  EXPECT_FLOAT_EQ(p.sm.cameras[1].fovY, 0.5f);
}

TEST(SmCamera, CamerasCountThatDisagrees) {
  Parsed p = parse("#Cameras: 2\nID 0\nPOSITION 0 1 5\n");
  expectError(p, 1, {"2 but 1 record"});
}

// ---- Fog ----

TEST(SmFog, KeywordsAndAliases) {
  Parsed a = parse("#FOG\nFOG_COLOR 0.5, 0.6, 0.7\nFOG_START 10\nFOG_RANGE 20\n");
  Parsed b = parse("#FOG\nCOLOR 0.5 0.6 0.7\nSTART 10\nRANGE 20\n");
  Parsed c = parse("#Fog\nfog_color 0.5,0.6,0.7\nfog_start 10\nFOG_LENGTH 20\n");
  for (const Parsed* p : {&a, &b, &c}) {
    expectClean(*p);
    ASSERT_TRUE(p->sm.fog);
    EXPECT_EQ(p->sm.fog->color, glm::vec4(0.5f, 0.6f, 0.7f, 1.0f));
    EXPECT_FLOAT_EQ(p->sm.fog->start, 10.0f);
    EXPECT_FLOAT_EQ(p->sm.fog->range, 20.0f);
  }
}

TEST(SmFog, RangeMustBePositive) {
  Parsed p = parse("#FOG\nFOG_RANGE 0\n");
  expectError(p, 2, {"greater than 0"});
}

// ---- Sections ----

TEST(SmSections, EmptyFileHasNothing) {
  for (const char* text : {"", "\n\n", "// nothing here\r\n", "  \t \n"}) {
    Parsed p = parse(text);
    expectClean(p);
    EXPECT_TRUE(p.sm.objects.empty());
    EXPECT_TRUE(p.sm.lights.empty());
    EXPECT_EQ(p.sm.ambientColor, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.0f);
    EXPECT_TRUE(p.sm.cameras.empty());
    EXPECT_FALSE(p.sm.fog);
  }
}

TEST(SmSections, OnlyObjects) {
  Parsed p = parse("#Objects: 1\n" + object(""));
  expectClean(p);
  EXPECT_EQ(p.sm.objects.size(), 1u);
  EXPECT_TRUE(p.sm.lights.empty());
  EXPECT_EQ(p.sm.ambientColor, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(p.sm.ambientWeight, 0.0f);
  EXPECT_TRUE(p.sm.cameras.empty());
  EXPECT_FALSE(p.sm.fog);
}

TEST(SmSections, AnyOrder) {
  Parsed p = parse(
      "#FOG\nFOG_START 5\n#Cameras: 1\nID 0\nPOSITION 0 1 5\n#Lights: 1\nID 0\n"
      "TYPE POINT\nPOS_DIR -20 2 20\nCOLOR 1 0 0\n#Objects: 1\n" +
      object("LIGHTS 1\nLIGHT 0\n"));
  expectClean(p);
  EXPECT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(p.sm.lights.size(), 1u);
  EXPECT_EQ(p.sm.cameras.size(), 1u);
  ASSERT_TRUE(p.sm.fog);
  EXPECT_FLOAT_EQ(p.sm.fog->start, 5.0f);
}

TEST(SmSections, PerPurposeObjectSections) {
  Parsed p = parse("#Objects: 1\n" + object("", 0) + "#Terrain: 1\n" + object("TEXTURE 0\n", 0) +
                   "#Skybox: 1\nID 0 \nMODEL 0\nTEXTURE 0\nSHADER 0\nLIGHT 0\n" + "#FIRE: 1\n" +
                   object("POSITION 10.0, 0.0, 0.0 \n", 0));
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 4u);
  EXPECT_EQ(p.sm.objects[0].head.purpose, Purpose::General);
  EXPECT_EQ(p.sm.objects[1].head.purpose, Purpose::Terrain);
  EXPECT_EQ(p.sm.objects[2].head.purpose, Purpose::Skybox);
  EXPECT_EQ(p.sm.objects[2].scale, glm::vec3(1.0f));
  EXPECT_EQ(p.sm.objects[3].head.purpose, Purpose::Fire);
  EXPECT_EQ(p.sm.objects[3].position, glm::vec3(10.0f, 0.0f, 0.0f));
}

TEST(SmSections, UnknownSectionIsNamed) {
  Parsed p = parse("#Sounds: 1\nID 0\n");
  expectError(p, 1, {"unknown SM.txt section '#Sounds'"});
}

TEST(SmSections, LineBeforeAnyHeaderIsAnError) {
  Parsed p = parse("ID 0\nMODEL 0\n#Objects: 0\n");
  expectError(p, 1, {"expected a section header", "'ID'"});
}

}  // namespace
}  // namespace phong
