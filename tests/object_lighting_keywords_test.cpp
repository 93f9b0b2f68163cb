// SPEC_POWER (= SPECULAR_POWER) and AMBIENT_WEIGHT in an object record (hungnguyenmanhGL's
// SM.txt): the object's own ambient weight replaces the scene's AMBIENTWEIGHT for its draws
// (docs/LIGHTING.md).
#include <gtest/gtest.h>

#include <string>

#include "formats/sm.h"
#include "load_support.h"
#include "parsed.h"
#include "probe.h"

namespace phong {
namespace {
using test::expectClean;
using test::expectError;

using Parsed = test::ParsedSm;
Parsed parse(const std::string& text) { return test::parseSmText(text); }

const std::string kObject = "#Objects: 1\nID 7 //Lighting\nMODEL 6\nSHADER 5\n";

TEST(ObjectLightingKeywords, SpecPowerIsSpecularPower) {
  Parsed p = parse(kObject + "SPEC_POWER 25\n");
  expectClean(p);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(p.sm.objects[0].specularPower(), 25.0f);
}

TEST(ObjectLightingKeywords, SpecPowerAndSpecularPowerAreOneLine) {
  Parsed p = parse(kObject + "SPEC_POWER 25\nSPECULAR_POWER 30\n");
  expectError(p, 6, {"second SPECULAR_POWER line"});
}

TEST(ObjectLightingKeywords, SpecPowerMustBePositive) {
  Parsed p = parse(kObject + "SPEC_POWER 0\n");
  expectError(p, 5, {"SPECULAR_POWER 0 is out of range"});
}

TEST(ObjectLightingKeywords, AmbientWeightIsTheObjectsOwn) {
  Parsed p = parse(kObject + "AMBIENT_WEIGHT 0.3\nSPEC_POWER 10\n");
  expectClean(p);
  ASSERT_TRUE(p.sm.objects[0].ambientWeight);
  EXPECT_FLOAT_EQ(*p.sm.objects[0].ambientWeight, 0.3f);
}

TEST(ObjectLightingKeywords, AmbientWeightOutOfRange) {
  Parsed p = parse(kObject + "AMBIENT_WEIGHT 1.5\n");
  expectError(p, 5, {"AMBIENT_WEIGHT 1.5 is out of range", "0 to 1"});
}

TEST(ObjectLightingKeywords, AmbientWeightTwice) {
  Parsed p = parse(kObject + "AMBIENT_WEIGHT 0.3\nAMBIENT_WEIGHT 0.4\n");
  expectError(p, 6, {"second AMBIENT_WEIGHT line"});
}

TEST(ObjectLightingKeywords, TheLoadedObjectCarriesItsWeight) {
  test::TempDir dir;
  test::writeBasics(dir.path());
  test::writeFile(dir / "RM.txt",
                  "#Models: 1\nID 0\nFILE m.nfg\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  test::writeFile(dir / "SM.txt",
                  "#Objects: 2\nID 0\nMODEL 0\nSHADER 0\nAMBIENT_WEIGHT 0.75\nSPEC_POWER 4\n"
                  "ID 1\nMODEL 0\nSHADER 0\n#LIGHTS\nAmbientColor 1, 1, 1\nAmbientWeight 0.2\n");
  test::LoadResult l = test::loadDir(dir.path());
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.scene->ambientWeight, 0.2f);
  ASSERT_EQ(l.scene->objects.size(), 2u);
  EXPECT_EQ(l.scene->objects[0].ambientWeight, 0.75f);
  EXPECT_EQ(l.scene->objects[0].specularPower, 4.0f);
  EXPECT_FALSE(l.scene->objects[1].ambientWeight);
}

// Drawn: two grey squares, ambient colour white, no lights; the left one says AMBIENT_WEIGHT
// 0.75, the scene says 0.2. Each pixel is (A * w) * T: 0.75 * 200 and 0.2 * 200.
class ObjectAmbientWeight : public test::HeadlessScene {
 protected:
  ObjectAmbientWeight() : HeadlessScene(65, "ambient weight probe") {}
};

TEST_F(ObjectAmbientWeight, EachObjectIsLitByItsOwnWeight) {
  test::TempDir dir;
  NfgMesh square;
  for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
    NfgVertex v;
    v.pos = {c.x, c.y, 0.0f};
    v.norm = {0.0f, 0.0f, 1.0f};
    v.uv = c * 0.5f + 0.5f;
    square.vertices.push_back(v);
  }
  square.indices = {0, 1, 2, 0, 2, 3};
  test::writeFile(dir / "square.nfg", writeNfg(square));
  test::writeImage(dir / "grey.tga", test::solidImage(1, 1, {200, 200, 200}));
  test::writeFile(dir / "RM.txt",
                  "#Models: 1\nID 0\nFILE square.nfg\n#2D Textures: 1\nID 0\nFILE grey.tga\n"
                  "#Shaders: 1\nID 0\nVS phong.vs\nFS phong.fs\n");
  const std::string object = "MODEL 0\nTEXTURES 1\nTEXTURE 0\nSHADER 0\nLIGHTS 0\n";
  test::writeFile(dir / "SM.txt",
                  "#Objects: 2\nID 0\n" + object + "POSITION -1.2, 0, 0\nAMBIENT_WEIGHT 0.75\n" +
                      "ID 1\n" + object + "POSITION 1.2, 0, 0\n" +
                      "#LIGHTS\nAmbientColor 1, 1, 1\nAmbientWeight 0.2\n"
                      "#CAMERA\nNEAR 0.1\nFAR 50\nFOV 1.2\nPOSITION 0, 0, 5\nTARGET 0, 0, 0\n"
                      "UP 0, 1, 0\n");
  ASSERT_TRUE(loadAndUpload(dir / "SM.txt"));
  const Pixels got = render();
  const uint8_t* left = got.at(21, 32);
  const uint8_t* right = got.at(43, 32);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(left[i], 150, 2) << "channel " << i << " of the object with AMBIENT_WEIGHT 0.75";
    EXPECT_NEAR(right[i], 40, 2) << "channel " << i << " of the object with the scene's 0.2";
  }
}

}  // namespace
}  // namespace phong
