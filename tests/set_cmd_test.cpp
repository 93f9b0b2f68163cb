// phong set, and --set on check, render and bench: the same edits, on the file or in memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support.h"

namespace fs = std::filesystem;
using phong::test::runCommand;
using phong::test::shellQuote;

namespace {

class SetCommand : public testing::Test {
 protected:
  SetCommand() { original_ = phong::test::copyDefaultScene(dir_.path()); }
  fs::path sm() const { return dir_ / "SM.txt"; }
  phong::test::CommandResult phong(const std::string& args) const {
    return runCommand(shellQuote(PHONG_BINARY) + " " + args);
  }
  std::string original_;
  phong::test::TempDir dir_;
};

}  // namespace

TEST_F(SetCommand, WritesTheValuesAndNothingElse) {
  const auto r =
      phong("set " + shellQuote(sm().string()) + " light.1.COLOR=1,0.5,0 object.2.position=0,1,0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string want = phong::test::replacedOnce(
      phong::test::replacedOnce(original_, "COLOR 0.2, 0.4, 1.0", "COLOR 1, 0.5, 0"),
      "POSITION -2.2, 0.65, 1.2", "POSITION 0, 1, 0");
  EXPECT_EQ(phong::test::readFile(sm()), want);
  const auto check = phong("check --no-compile " + shellQuote(sm().string()));
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_TRUE(check.lineHas({"light 1:", "colour (1, 0.5, 0)"})) << check.output;
}

TEST_F(SetCommand, BadEditsLeaveTheFileAsItWas) {
  const std::string file = shellQuote(sm().string());
  for (const char* bad :
       {"light.9.COLOR=1,1,1", "object.2.SHINE=3", "object.2.POSITION=0,1", "light.1.RANGE=far"}) {
    const auto r = phong("set " + file + " light.0.RADIUS=3 " + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << "\n" << r.output;
    EXPECT_TRUE(r.has("is unchanged")) << r.output;
    EXPECT_EQ(phong::test::readFile(sm()), original_) << bad;
  }
  for (const char* malformed : {"light.1.COLOR", "lamp.1.COLOR=1", "light.one.COLOR=1"}) {
    const auto r = phong("set " + file + " " + malformed);
    EXPECT_EQ(r.exitCode, 1) << malformed << "\n" << r.output;
    EXPECT_EQ(phong::test::readFile(sm()), original_) << malformed;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_.path()), fs::directory_iterator()),
            std::distance(fs::directory_iterator(fs::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10"),
                          fs::directory_iterator()));
}

TEST_F(SetCommand, RenderWithSetEqualsTheEditedFilesRender) {
  const std::string edits =
      " --set light.0.COLOR=0.2,1,0.3 --set object.1.SCALE=2,2,2"
      " --set ambient.WEIGHT=0.4";
  const fs::path inMemory = dir_ / "set.png", written = dir_ / "file.png";
  const auto a = phong("render " + shellQuote(sm().string()) + edits +
                       " --time 1.5 --size 320x240 -o " + shellQuote(inMemory.string()));
  ASSERT_EQ(a.exitCode, 0) << a.output;
  EXPECT_EQ(phong::test::readFile(sm()), original_);  // --set leaves the file alone
  const auto set = phong("set " + shellQuote(sm().string()) +
                         " light.0.COLOR=0.2,1,0.3 object.1.SCALE=2,2,2 ambient.WEIGHT=0.4");
  ASSERT_EQ(set.exitCode, 0) << set.output;
  const auto b = phong("render " + shellQuote(sm().string()) + " --time 1.5 --size 320x240 -o " +
                       shellQuote(written.string()));
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const std::string pa = phong::test::readFile(inMemory), pb = phong::test::readFile(written);
  EXPECT_GT(pa.size(), 1000u);
  EXPECT_EQ(pa, pb);
  // And the edits did change the picture.
  fs::path plain = dir_ / "plain.png";
  fs::copy_file(fs::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10" / "SM.txt", sm(),
                fs::copy_options::overwrite_existing);
  ASSERT_EQ(phong("render " + shellQuote(sm().string()) + " --time 1.5 --size 320x240 -o " +
                  shellQuote(plain.string()))
                .exitCode,
            0);
  EXPECT_NE(phong::test::readFile(plain), pa);
}

// Shadow fields by key, written in the record's style and read back; off again, the same words.
TEST_F(SetCommand, ShadowFieldsRoundTrip) {
  const std::string file = shellQuote(sm().string());
  const auto on = phong("set " + file +
                        " light.1.SHADOW=ON light.1.SHADOW_SIZE=1024 light.1.shadow_softness=2.5"
                        " object.3.CAST_SHADOW=0 object.3.RECEIVE_SHADOW=off");
  ASSERT_EQ(on.exitCode, 0) << on.output;
  const std::string want = phong::test::replacedOnce(
      phong::test::replacedOnce(original_, "SPEED 25.0\nRANGE 5.0\n",
                                "SPEED 25.0\nRANGE 5.0\nSHADOW ON\nSHADOW_SIZE 1024\n"
                                "SHADOW_SOFTNESS 2.5\n"),
      "SCALE 0.8, 0.8, 0.8\nTILING_FACTOR 1.0\n",
      "SCALE 0.8, 0.8, 0.8\nTILING_FACTOR 1.0\nCAST_SHADOW 0\nRECEIVE_SHADOW off\n");
  EXPECT_EQ(phong::test::readFile(sm()), want);
  const auto check = phong("check --no-compile " + file);
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_TRUE(check.lineHas({"light 1:", ", shadow (size 1024, softness 2.5)"})) << check.output;
  EXPECT_TRUE(check.lineHas({"position (2.2, 0.6, 1.2)", ", casts no shadow, receives no shadow"}))
      << check.output;
  // The same meaning in other words leaves the bytes.
  const auto same = phong("set " + file + " light.1.SHADOW=1 object.3.RECEIVE_SHADOW=0");
  ASSERT_EQ(same.exitCode, 0) << same.output;
  EXPECT_TRUE(same.has("unchanged")) << same.output;
  EXPECT_EQ(phong::test::readFile(sm()), want);
  const auto off = phong("set " + file + " light.1.SHADOW=off object.3.CAST_SHADOW=1");
  ASSERT_EQ(off.exitCode, 0) << off.output;
  const auto after = phong("check --no-compile " + file);
  EXPECT_FALSE(after.has("shadow (size")) << after.output;
  EXPECT_FALSE(after.has("casts no shadow")) << after.output;
  EXPECT_TRUE(after.has("receives no shadow")) << after.output;
  for (const char* bad : {"light.1.SHADOW=maybe", "light.1.SHADOW_SIZE=100",
                          "light.1.SHADOW_SIZE=8192", "light.1.SHADOW_SOFTNESS=9",
                          "object.3.CAST_SHADOW=2"}) {
    const std::string before = phong::test::readFile(sm());
    const auto r = phong("set " + file + " " + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << "\n" << r.output;
    EXPECT_EQ(phong::test::readFile(sm()), before) << bad;
  }
}

// --set turns a light's shadow on in memory: check says so, the file stays as it was.
TEST_F(SetCommand, CheckTakesShadowSettings) {
  const auto check = phong("check --no-compile " + shellQuote(sm().string()) +
                           " --set light.0.SHADOW=on --set object.2.CAST_SHADOW=0");
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_TRUE(check.lineHas({"light 0:", ", shadow (size default, softness 1)"})) << check.output;
  EXPECT_TRUE(check.has(", casts no shadow\n")) << check.output;
  EXPECT_EQ(phong::test::readFile(sm()), original_);
  const auto bad = phong("check --no-compile " + shellQuote(sm().string()) +
                         " --set light.0.SHADOW_SIZE=300");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_TRUE(bad.has("SHADOW_SIZE 300 is not a power of two from 64 to 4096")) << bad.output;
}

TEST_F(SetCommand, CheckAndBenchTakeSetToo) {
  const auto check =
      phong("check --no-compile " + shellQuote(sm().string()) + " --set light.2.COLOR=0.5,0.25,1");
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_TRUE(check.lineHas({"light 2:", "colour (0.5, 0.25, 1)"})) << check.output;
  const auto bad =
      phong("check --no-compile " + shellQuote(sm().string()) + " --set light.2.COLOR=0.5");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_TRUE(bad.has("light COLOR takes 3 to 4 values")) << bad.output;
  const auto malformed = phong("render " + shellQuote(sm().string()) + " --set light.2.COLOR");
  EXPECT_EQ(malformed.exitCode, 1) << malformed.output;
  const auto bench =
      phong("bench " + shellQuote(sm().string()) + " --frames 2 --set camera.POSITION=0,3,9");
  EXPECT_EQ(bench.exitCode, 0) << bench.output;
}
