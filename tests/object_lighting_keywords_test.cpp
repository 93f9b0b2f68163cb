// SPEC_POWER (= SPECULAR_POWER) and AMBIENT_WEIGHT in an object record (hungnguyenmanhGL's
// SM.txt): the object's own ambient weight replaces the scene's AMBIENTWEIGHT for its draws
// (docs/LIGHTING.md).
#include <gtest/gtest.h>

#include <string>

#include "formats/sm.h"
#include "load_support.h"

namespace phong {
namespace {
using test::expectClean;
using test::expectError;

struct Parsed {
  static constexpr const char* kFile = "SM.txt";
  SmFile sm;
  Diagnostics diags;
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.sm = parseSm(text, Parsed::kFile, p.diags);
  return p;
}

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

}  // namespace
}  // namespace phong
