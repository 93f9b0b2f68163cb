// `phong check`'s summary of the default scene: what a user reads to see how each object is drawn.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support.h"

namespace {

using phong::test::runCommand;
using phong::test::shellQuote;

TEST(CheckSummary, NamesEachObjectsShaderAndParameters) {
  const std::filesystem::path sm =
      std::filesystem::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10" / "SM.txt";
  const auto r = runCommand(shellQuote(PHONG_BINARY) + " check " + shellQuote(sm.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* line :
       {"shader 2: sky.vs + sky.fs", "shader 5: glass.vs + glass.fs",
        "lights: 0, 1, 2; specular power 10; REFLECTIVITY 0.35",
        "lights: none (ambient only); specular power 10; REFRACTION_INDEX 1.5",
        "lights: 0, 1, 2; specular power 48\n", "cube texture 0: six files, faces 256x256"})
    EXPECT_NE(r.output.find(line), std::string::npos) << "missing: " << line << "\n" << r.output;
}

}  // namespace
