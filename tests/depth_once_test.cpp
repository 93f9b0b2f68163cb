// A scene whose every shader lists its states without DEPTH_TEST (all STATES 0, as in course
// scenes whose program turned depth testing on once at start): depth test on, with a warning.
#include <gtest/gtest.h>

#include <string>

#include "load_support.h"

namespace phong {
namespace {
using test::loadDir;
using test::TempDir;
using test::writeFile;

// Two shaders with the given record lines after VS / FS, and one object using shader 0.
test::LoadResult loadWithStates(const TempDir& dir, const std::string& states0,
                                const std::string& states1) {
  test::writeBasics(dir.path());
  writeFile(dir / "RM.txt", "#Models: 1\nID 0\nFILE m.nfg\n#Shaders: 2\nID 0\nVS s.vs\nFS s.fs\n" +
                                states0 + "ID 1\nVS s.vs\nFS s.fs\n" + states1);
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n");
  return loadDir(dir.path());
}

TEST(DepthOnceAtStart, EveryShaderStates0TurnsDepthTestOnWithAWarning) {
  TempDir dir;
  test::LoadResult l = loadWithStates(dir, "STATES 0\n", "STATES 0\n");
  ASSERT_TRUE(l.scene) << l.text();
  for (const Shader& s : l.scene->shaders) EXPECT_TRUE(s.states.depthTest);
  EXPECT_EQ(l.count(Severity::Warning), 1u) << l.text();
  // At the first shader's STATES line (line 8).
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:8:1:", "no shader turns on DEPTH_TEST",
                                        "depth testing on for every shader", "once at start"}))
      << l.text();
}

TEST(DepthOnceAtStart, StatesWithoutDepthTestCountAsAskingForNone) {
  TempDir dir;
  test::LoadResult l = loadWithStates(dir, "STATES 1\nSTATE CULLING\n", "STATES 0\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_TRUE(l.scene->shaders[0].states.depthTest);
  EXPECT_TRUE(l.scene->shaders[0].states.culling);
  EXPECT_TRUE(l.scene->shaders[1].states.depthTest);
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:8:1:", "no shader turns on DEPTH_TEST"}))
      << l.text();
}

TEST(DepthOnceAtStart, OneShaderAskingKeepsTheOthersAsListed) {
  TempDir dir;
  test::LoadResult l = loadWithStates(dir, "STATES 0\n", "STATES 1\nSTATE DEPTH_TEST\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->shaders[0].states.depthTest);
  EXPECT_TRUE(l.scene->shaders[1].states.depthTest);
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

TEST(DepthOnceAtStart, AShaderWithoutStatesAsksByDefault) {
  TempDir dir;
  test::LoadResult l = loadWithStates(dir, "STATES 0\n", "");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->shaders[0].states.depthTest);
  EXPECT_TRUE(l.scene->shaders[1].states.depthTest);
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

TEST(DepthOnceAtStart, AnExplicitGlDepthTest0StaysOff) {
  TempDir dir;
  test::LoadResult l =
      loadWithStates(dir, "STATES 1\nGL_DEPTH_TEST 0\n", "STATES 1\nGL_CULL_FACE 1\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->shaders[0].states.depthTest);
  EXPECT_FALSE(l.scene->shaders[1].states.depthTest);
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

}  // namespace
}  // namespace phong
