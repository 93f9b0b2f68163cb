// The conformance corpus: each real scene run through `phong check` exactly as corpus/README.md
// says.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support.h"

namespace {
using phong::test::CommandResult;
using phong::test::runPhongInCorpus;

TEST(Corpus, Nhan1989SimpleOpenGLESFramework) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  CommandResult r = runPhongInCorpus("Nhan1989__SimpleOpenGLESFramework",
                                     "check Resources/SM.txt --rm Resources/RM.txt");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("objects (7):")) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  EXPECT_TRUE(
      r.lineHas({"Resources/RM.txt:29:", "warning:", "TILING LINEAR", "not a wrap mode", "REPEAT"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:121:", "warning:", "STATES", "ignored"})) << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:123:", "warning:", "FOV 45", "degrees"})) << r.output;
  EXPECT_TRUE(
      r.lineHas({"Resources/SM.txt:108:", "warning:", "directional light 0", "MOVING CIRCLE"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:125:", "warning:", "POSITION without a TARGET"}))
      << r.output;
}

TEST(Corpus, HyperdiXxOPenGLReportsItsRealDefects) {
  REQUIRE_CORPUS("HyperdiXx__OPenGL");
  CommandResult r =
      runPhongInCorpus("HyperdiXx__OPenGL", "check Resources/SM.txt --rm Resources/RM.txt");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  // The sky box mesh has no index section.
  EXPECT_TRUE(r.lineHas({"Resources/Models/Cube.nfg:33:", "error:", "NrIndices"})) << r.output;
  // LightsCount: 2 with one light.
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:47:", "error:", "LightsCount: 2", "1 record"}))
      << r.output;
  // Objects with LIGHTS 2 and no LIGHT lines.
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:8:", "error:", "LIGHTS 2 but 0 LIGHT"})) << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:18:", "error:", "LIGHTS 2 but 0 LIGHT"})) << r.output;
  // Its cross image keeps the sky in the last row block.
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:29:", "warning:", "+Y", "darker"})) << r.output;
  EXPECT_TRUE(r.has("the scene is not valid")) << r.output;
  // Nothing else is wrong: the per-purpose sections, one-line records and bare wrap names load.
  EXPECT_TRUE(r.has("(4 errors, 1 warning)")) << r.output;
}

TEST(Corpus, Precision19GameGL) {
  REQUIRE_CORPUS("precision19__Game-GL");
  CommandResult r = runPhongInCorpus(
      "precision19__Game-GL",
      "check TrainingFramework/Managers/SM.txt --rm TrainingFramework/Managers/RM.txt");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("objects (5):")) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  EXPECT_TRUE(r.lineHas({"TrainingFramework/Managers/SM.txt:47:", "warning:", "TEXTURE 0",
                         "CUBETEXTURES 1", "cube texture 0"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"TrainingFramework/Managers/SM.txt:41:", "warning:", "degrees"}))
      << r.output;
  // Its two lights are listed by no object.
  EXPECT_TRUE(
      r.lineHas({"TrainingFramework/Managers/SM.txt:13:", "warning:", "light 0 lights nothing"}))
      << r.output;
  EXPECT_TRUE(
      r.lineHas({"TrainingFramework/Managers/SM.txt:17:", "warning:", "light 1 lights nothing"}))
      << r.output;
}

TEST(Corpus, Precision19Kien3DTraining) {
  REQUIRE_CORPUS("precision19__Kien_3D_Training");
  CommandResult r =
      runPhongInCorpus("precision19__Kien_3D_Training",
                       "check Resources/SM.txt --rm Resources/RM.txt --base ResourcesPacket");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("objects (4):")) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  EXPECT_TRUE(r.lineHas(
      {"Resources/SM.txt:38:", "warning:", "1 cube texture but names none", "cube texture 0"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/SM.txt:21:", "warning:", "degrees"})) << r.output;
  EXPECT_TRUE(r.has("fog: colour (0.8, 0.8, 0.8), start 10, range 10")) << r.output;
}

}  // namespace
