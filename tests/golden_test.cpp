// Golden images of the bundled scenes, rendered through `phong render` and compared with the
// committed pictures: the default scene's in tests/golden/, the gallery's in docs/gallery/
// (the pictures the docs show). PHONG_UPDATE_GOLDEN=1 rewrites them (look at them before
// committing).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>

#include "gpu/pixels.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSource(PHONG_SOURCE_DIR);
const fs::path kGolden = kSource / "tests" / "golden";

struct Difference {
  double mean = 0;      // mean absolute difference per channel, 0..255
  double farShare = 0;  // share of pixels where some channel differs by more than `far`
};

Difference compare(const phong::Pixels& a, const phong::Pixels& b, int far) {
  Difference d;
  size_t farPixels = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      d.mean += diff;
      worst = std::max(worst, diff);
    }
    farPixels += worst > far ? 1 : 0;
  }
  d.mean /= double(a.rgba.size() / 4 * 3);
  d.farShare = double(farPixels) / double(a.rgba.size() / 4);
  return d;
}

struct Picture {
  const char* test;   // the test's name
  const char* scene;  // folder under scenes/
  double seconds;
  const char* golden;  // relative to the source folder
};

constexpr Picture kPictures[] = {
    {"DefaultSceneAtStart", "tarea10", 0.0, "tests/golden/tarea10_t0.png"},
    {"DefaultSceneAfterTwoAndAHalfSeconds", "tarea10", 2.5, "tests/golden/tarea10_t2.5.png"},
    {"Terrain", "terrain", 0.0, "docs/gallery/terrain.png"},
    {"Spot", "spot", 0.0, "docs/gallery/spot.png"},
    {"Fog", "fog", 0.0, "docs/gallery/fog.png"},
    {"Sky", "sky", 0.0, "docs/gallery/sky.png"},
    {"Glass", "glass", 0.0, "docs/gallery/glass.png"},
    {"Fire", "fire", 1.0, "docs/gallery/fire.png"},
    {"NormalMap", "normalmap", 0.0, "docs/gallery/normalmap.png"},
    {"ManyLights", "lights", 2.0, "docs/gallery/lights.png"},
    {"Shadows", "shadows", 0.0, "docs/gallery/shadows.png"},
};

void PrintTo(const Picture& p, std::ostream* os) { *os << p.scene << " at t=" << p.seconds; }

phong::Pixels render(const Picture& p) {
  const fs::path out = fs::temp_directory_path() /
                       ("phong_golden_" + std::to_string(getpid()) + "_" + p.test + ".png");
  const std::string cmd = std::string(PHONG_BINARY) + " render '" +
                          (kSource / "scenes" / p.scene / "SM.txt").string() + "' --time " +
                          std::to_string(p.seconds) + " -o '" + out.string() + "' > /dev/null 2>&1";
  const int raw = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
  std::string error;
  phong::Pixels px = phong::readPng(out, error);
  EXPECT_TRUE(error.empty()) << error;
  fs::remove(out);
  return px;
}

class Golden : public testing::TestWithParam<Picture> {};

TEST_P(Golden, MatchesTheCommittedPicture) {
  const Picture& p = GetParam();
  const phong::Pixels now = render(p);
  ASSERT_EQ(now.width, 960);
  ASSERT_EQ(now.height, 720);
  const fs::path golden = kSource / p.golden;
  std::string error;
  if (std::getenv("PHONG_UPDATE_GOLDEN")) {
    ASSERT_TRUE(phong::writePng(golden, now, error)) << error;
  }
  const phong::Pixels want = phong::readPng(golden, error);
  ASSERT_TRUE(error.empty()) << golden << ": " << error;
  ASSERT_EQ(want.width, now.width);
  ASSERT_EQ(want.height, now.height);
  // Rasterisers may differ in the last bit of an edge pixel, never in the picture.
  const Difference d = compare(now, want, 8);
  EXPECT_LT(d.mean, 0.5) << golden;
  EXPECT_LT(d.farShare, 0.002) << golden;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, testing::ValuesIn(kPictures),
                         [](const testing::TestParamInfo<Picture>& picture) {
                           return std::string(picture.param.test);
                         });

TEST(GoldenDefaultScene, MovingLightsChangeThePicture) {
  std::string error;
  const phong::Pixels a = phong::readPng(kGolden / "tarea10_t0.png", error);
  const phong::Pixels b = phong::readPng(kGolden / "tarea10_t2.5.png", error);
  ASSERT_TRUE(error.empty()) << error;
  // The two moving lights travel 62.5 and 100 degrees: their pools of light move visibly.
  EXPECT_GT(compare(a, b, 16).farShare, 0.03);
}

}  // namespace
