// The golden image of the terrain gallery scene (scenes/terrain/, docs/gallery/terrain.png):
// rendered through `phong render` and compared with tests/golden/terrain.png as
// golden_test.cpp compares the default scene's. PHONG_UPDATE_GOLDEN=1 rewrites it (look at it
// before committing).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gpu/pixels.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSource(PHONG_SOURCE_DIR);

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

TEST(GoldenTerrain, GalleryScene) {
  const fs::path out =
      fs::temp_directory_path() / ("phong_golden_terrain_" + std::to_string(getpid()) + ".png");
  const std::string cmd = std::string(PHONG_BINARY) + " render '" +
                          (kSource / "scenes" / "terrain" / "SM.txt").string() + "' -o '" +
                          out.string() + "' > /dev/null 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
  std::string error;
  const phong::Pixels now = phong::readPng(out, error);
  ASSERT_TRUE(error.empty()) << error;
  fs::remove(out);
  ASSERT_EQ(now.width, 960);
  ASSERT_EQ(now.height, 720);
  const fs::path golden = kSource / "tests" / "golden" / "terrain.png";
  if (std::getenv("PHONG_UPDATE_GOLDEN")) {
    ASSERT_TRUE(phong::writePng(golden, now, error)) << error;
  }
  const phong::Pixels want = phong::readPng(golden, error);
  ASSERT_TRUE(error.empty()) << golden << ": " << error;
  ASSERT_EQ(want.width, now.width);
  ASSERT_EQ(want.height, now.height);
  // Rasterisers may differ in the last bit of an edge pixel, never in the picture.
  const Difference d = compare(now, want, 8);
  EXPECT_LT(d.mean, 0.5);
  EXPECT_LT(d.farShare, 0.002);
}

}  // namespace
