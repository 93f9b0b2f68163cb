// Golden images of the default scene: rendered through `phong render` and compared with the
// committed pictures. PHONG_UPDATE_GOLDEN=1 rewrites them (look at them before committing).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gpu/pixels.h"

namespace fs = std::filesystem;

namespace {

const fs::path kGolden = fs::path(PHONG_SOURCE_DIR) / "tests" / "golden";

struct Difference {
  double mean = 0;       // mean absolute difference per channel, 0..255
  double farShare = 0;   // share of pixels where some channel differs by more than `far`
};

Difference compare(const phong::Pixels& a, const phong::Pixels& b, int far) {
  Difference d;
  size_t farPixels = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      d.mean += diff;
      worst = std::max(worst, diff);
    }
    farPixels += worst > far ? 1 : 0;
  }
  d.mean /= double(a.rgba.size() / 4 * 3);
  d.farShare = double(farPixels) / double(a.rgba.size() / 4);
  return d;
}

phong::Pixels render(double seconds) {
  const fs::path out = fs::temp_directory_path() /
                       ("phong_golden_" + std::to_string(getpid()) + "_" + std::to_string(seconds) + ".png");
  const std::string cmd = std::string(PHONG_BINARY) + " render --time " + std::to_string(seconds) +
                          " -o " + out.string() + " > /dev/null 2>&1";
  int raw = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
  std::string error;
  phong::Pixels px = phong::readPng(out, error);
  EXPECT_TRUE(error.empty()) << error;
  fs::remove(out);
  return px;
}

void checkAgainstGolden(double seconds, const std::string& name) {
  phong::Pixels now = render(seconds);
  ASSERT_EQ(now.width, 960);
  ASSERT_EQ(now.height, 720);
  const fs::path golden = kGolden / name;
  if (std::getenv("PHONG_UPDATE_GOLDEN")) {
    std::string error;
    ASSERT_TRUE(phong::writePng(golden, now, error)) << error;
  }
  std::string error;
  phong::Pixels want = phong::readPng(golden, error);
  ASSERT_TRUE(error.empty()) << golden << ": " << error;
  ASSERT_EQ(want.width, now.width);
  ASSERT_EQ(want.height, now.height);
  // Rasterisers may differ in the last bit of an edge pixel, never in the picture.
  Difference d = compare(now, want, 8);
  EXPECT_LT(d.mean, 0.5) << name;
  EXPECT_LT(d.farShare, 0.002) << name;
}

}  // namespace

TEST(Golden, DefaultSceneAtStart) { checkAgainstGolden(0.0, "tarea10_t0.png"); }

TEST(Golden, DefaultSceneAfterTwoAndAHalfSeconds) { checkAgainstGolden(2.5, "tarea10_t2.5.png"); }

TEST(Golden, MovingLightsChangeThePicture) {
  std::string error;
  phong::Pixels a = phong::readPng(kGolden / "tarea10_t0.png", error);
  phong::Pixels b = phong::readPng(kGolden / "tarea10_t2.5.png", error);
  ASSERT_TRUE(error.empty()) << error;
  // The two moving lights travel 62.5 and 100 degrees: their pools of light move visibly.
  EXPECT_GT(compare(a, b, 16).farShare, 0.03);
}
