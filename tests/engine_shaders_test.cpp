// The engine's own shader files keep to what the renderer assumes of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "gpu/renderer_impl.h"
#include "support.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

// The renderer gives lights what GL_MAX_VARYING_VECTORS leaves after a stage's own varyings:
// a stage with more than it counts on would fail to link where varyings are few.
TEST(EngineShaders, LightPassingVertexStagesStayInsideTheVaryingBudget) {
  const std::regex output(R"(^\s*((smooth|flat|centroid)\s+)*out\s)");
  int stages = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(PHONG_SOURCE_DIR) / "shaders")) {
    if (e.path().extension() != ".vs") continue;
    const std::string text = test::readFile(e.path());
    if (text.find("#include \"lighting.vs.glsl\"") == std::string::npos) continue;
    ++stages;
    int outputs = 0;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) outputs += std::regex_search(line, output);
    EXPECT_LE(outputs, kLightPassingStageVaryings) << e.path();
  }
  EXPECT_GE(stages, 4);
}

}  // namespace
}  // namespace phong
