// The corpus entries whose dialects docs/DIALECTS.md describes, run through `phong check` as
// corpus/README.md says: what is left are the real defects their SOURCE.md lists.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support.h"

namespace {
using phong::test::CommandResult;
using phong::test::runPhongInCorpus;

// Every "error:" line of the output holds one of `allowed` (each a list of words).
::testing::AssertionResult onlyErrors(const CommandResult& r,
                                      const std::vector<std::vector<std::string>>& allowed) {
  for (size_t from = 0; from < r.output.size();) {
    size_t end = r.output.find('\n', from);
    if (end == std::string::npos) end = r.output.size();
    const std::string line = r.output.substr(from, end - from);
    from = end + 1;
    if (line.find(": error: ") == std::string::npos) continue;
    bool known = false;
    for (const auto& words : allowed) {
      bool all = true;
      for (const std::string& w : words) all &= line.find(w) != std::string::npos;
      known |= all;
    }
    if (!known) return ::testing::AssertionFailure() << "unexpected error: " << line;
  }
  return ::testing::AssertionSuccess();
}

TEST(CorpusDialects, Xinbat007TrainingFramework) {
  REQUIRE_CORPUS("xinbat007__TrainingFramework");
  const CommandResult r =
      runPhongInCorpus("xinbat007__TrainingFramework",
                       "check Resources/SM.txt --rm Resources/RM.txt --base TrainingFramework");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  // The four blobs missing from the mirror.
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:53:6:", "error:", "teapotNormal.tga"})) << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:113:6:", "error:", "Train.tga"})) << r.output;
  EXPECT_TRUE(r.lineHas(
      {"Resources/RM.txt:215:6:", "error:", "cannot find the cube texture", "bonemap.tga"}))
      << r.output;
  EXPECT_TRUE(
      r.lineHas({"Resources/RM.txt:225:6:", "error:", "cannot find the cube texture", "map.tga"}))
      << r.output;
  // Nothing else, but the index records numbered from 2 (a matter for the NFG reader).
  EXPECT_TRUE(onlyErrors(r, {{"teapotNormal.tga"},
                             {"Train.tga"},
                             {"bonemap.tga"},
                             {"Sky_1Texture/map.tga"},
                             {"Marine.nfg:243:4:", "triangle record numbered 2"},
                             {"Teran_Command_Center.nfg:360:4:", "triangle record numbered 2"}}))
      << r.output;
  // The dialects: notes after the 14th model, fog lines after the cameras.
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:337:1:", "warning:",
                         "text after the last of the 14 "
                         "records of #Models",
                         "ignored"}))
      << r.output;
  EXPECT_TRUE(r.lineHas(
      {"Resources/SM.txt:208:1:", "warning:", "FOG_START in #Cameras", "scene's linear fog"}))
      << r.output;
  EXPECT_FALSE(r.has("unknown keyword")) << r.output;
  // The prefix and folder cube faces load. Their pictures are stored the other way up from
  // the course's (the program's TGA loader turned them): said, as for a cross.
  EXPECT_FALSE(r.lineHas({"Resources/RM.txt:205:", "error:"})) << r.output;
  EXPECT_FALSE(r.lineHas({"Resources/RM.txt:210:", "error:"})) << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:205:6:", "warning:", "cube texture 0", "side faces",
                         "flip each vertically"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:210:6:", "warning:", "cube texture 1", "side faces"}))
      << r.output;
  // The same as before: letter case, and the cross stored the other way up.
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:300:6:", "warning:", "ignoring letter case"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:168:6:", "warning:", "ignoring letter case"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:220:6:", "warning:", "+Y", "darker"})) << r.output;
  // Each place looked for is listed once.
  EXPECT_TRUE(
      r.lineHas({"Resources/RM.txt:53: note: looked for Resources/Textures/teapotNormal.tga, "
                 "../Resources/Textures/teapotNormal.tga (and"}))
      << r.output;
}

TEST(CorpusDialects, HungnguyenmanhGLTheScenePairTheProgramOpens) {
  REQUIRE_CORPUS("hungnguyenmanhGL__3DTrainingFramework");
  const CommandResult r =
      runPhongInCorpus("hungnguyenmanhGL__3DTrainingFramework",
                       "check Resources/SM1.txt --rm Resources/RM1.txt --base TrainingFramework");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  EXPECT_TRUE(
      r.lineHas({"Resources/RM1.txt:17:8:", "warning:", "'LINEAR_LINEAR'", "LINEAR_MIPMAP_LINEAR"}))
      << r.output;
}

TEST(CorpusDialects, HungnguyenmanhGLTheOtherPair) {
  REQUIRE_CORPUS("hungnguyenmanhGL__3DTrainingFramework");
  const CommandResult r = runPhongInCorpus("hungnguyenmanhGL__3DTrainingFramework",
                                           "check Resources/SM.txt --rm Resources/RM.txt");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  // What the repository never committed: the .obj model, two textures, the 14 shader files.
  EXPECT_TRUE(onlyErrors(r, {{"Resources/RM.txt:9:6:", "b_yasuo.obj"},
                             {"Resources/RM.txt:47:6:", "b_yasuo.tga"},
                             {"Resources/RM.txt:63:6:", "Orange.tga"},
                             {"cannot find the vertex shader 'Shaders/"},
                             {"cannot find the fragment shader 'Shaders/"}}))
      << r.output;
  EXPECT_TRUE(r.has("(17 errors,")) << r.output;
  // The dialects: a height map as model 4, LINEAR_LINEAR, SPEC_POWER and AMBIENT_WEIGHT.
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:11:6:", "warning:", "model 4 is a height map",
                         "128 x 128", "byte * 0.05 - 2"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"Resources/RM.txt:29:8:", "warning:", "LINEAR_LINEAR"})) << r.output;
  EXPECT_FALSE(r.has("unknown keyword")) << r.output;
  EXPECT_FALSE(r.has("NrVertices")) << r.output;
}

TEST(CorpusDialects, OmytoTbodReportsOnlyItsMissingFiles) {
  REQUIRE_CORPUS("omyto__tbod");
  const CommandResult game =
      runPhongInCorpus("omyto__tbod", "check Resources/_SM.txt --rm Resources/_RM.txt");
  EXPECT_EQ(game.exitCode, 2) << game.output;
  EXPECT_TRUE(game.has("(6 errors, 0 warnings)")) << game.output;
  EXPECT_TRUE(onlyErrors(game, {{"Resources/_RM.txt:19:6:", "AK_74M.obj"},
                                {"Resources/_RM.txt:21:6:", "bullet.obj"},
                                {"Resources/_RM.txt:23:6:", "box.obj"},
                                {"Resources/_RM.txt:25:6:", "Robot.obj"},
                                {"Resources/_RM.txt:71:6:", "AK_74M.tga"},
                                {"Resources/_RM.txt:77:6:", "health_box.tga"}}))
      << game.output;
  const CommandResult old =
      runPhongInCorpus("omyto__tbod", "check Resources/SM.txt --rm Resources/RM.txt");
  EXPECT_EQ(old.exitCode, 2) << old.output;
  EXPECT_TRUE(old.has("(2 errors, 0 warnings)")) << old.output;
  EXPECT_TRUE(onlyErrors(old, {{"Resources/RM.txt:3:6:", "AK74_Type1.obj"},
                               {"Resources/RM.txt:7:6:", "AK74_Type1_Diff.tga"}}))
      << old.output;
}

}  // namespace
