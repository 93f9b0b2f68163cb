// --orbit: the camera taken once around its target, at its height and distance.
#include "scene/orbit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "gpu/pixels.h"
#include "support.h"

namespace {

using phong::test::CommandResult;
using phong::test::runCommand;
using phong::test::shellQuote;
using phong::test::TempDir;

phong::Camera aCamera() {
  phong::Camera c;
  c.position = {1.0f, 3.0f, 6.0f};
  c.target = {1.0f, 1.1f, 0.0f};
  return c;
}

TEST(Orbit, AQuarterPeriodIsAQuarterTurnAboutTheTarget) {
  const phong::Camera c = aCamera();
  const phong::Camera q = phong::orbitCamera(c, 8.0, 2.0);
  // From +Z of the target to +X: counter-clockwise seen from above.
  EXPECT_NEAR(q.position.x, 1.0f + 6.0f, 1e-5f);
  EXPECT_NEAR(q.position.y, 3.0f, 1e-6f) << "the height stays";
  EXPECT_NEAR(q.position.z, 0.0f, 1e-5f);
  EXPECT_EQ(q.target, c.target);
  const glm::vec3 a = c.position - c.target, b = q.position - q.target;
  EXPECT_NEAR(a.x * b.x + a.z * b.z, 0.0f, 1e-4f) << "a right angle round the target";
  EXPECT_NEAR(std::hypot(b.x, b.z), std::hypot(a.x, a.z), 1e-5f) << "the distance stays";
  EXPECT_NEAR(q.up.y, 1.0f, 1e-6f);
}

TEST(Orbit, HalfAndWholePeriods) {
  const phong::Camera c = aCamera();
  const phong::Camera half = phong::orbitCamera(c, 8.0, 4.0);
  EXPECT_NEAR(half.position.x, 1.0f, 1e-5f);
  EXPECT_NEAR(half.position.z, -6.0f, 1e-5f);
  for (double t : {0.0, 8.0, 80.0, -16.0}) {
    const phong::Camera whole = phong::orbitCamera(c, 8.0, t);
    EXPECT_NEAR(whole.position.x, c.position.x, 1e-4f) << t;
    EXPECT_NEAR(whole.position.z, c.position.z, 1e-4f) << t;
  }
}

double meanDifference(const phong::Pixels& a, const phong::Pixels& b) {
  double sum = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return sum / double(a.rgba.size());
}

// The default scene's camera (0, 3, 6) looks at (0, 1.1, 0): a quarter of --orbit 8 at t = 2
// draws what the camera moved to (6, 3, 0) by --set draws.
TEST(Orbit, RenderAtAQuarterPeriodIsTheCameraMovedThere) {
  TempDir dir;
  auto render = [&](const std::string& name, const std::string& args) {
    const std::string png = (dir / name).string();
    const CommandResult r = runCommand(shellQuote(PHONG_BINARY) + " render --size 96x72 --time 2 " +
                                       args + " -o " + shellQuote(png));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::string error;
    return phong::readPng(png, error);
  };
  const phong::Pixels orbit = render("orbit.png", "--orbit 8");
  const phong::Pixels moved = render("moved.png", "--set camera.POSITION=6,3,0");
  const phong::Pixels still = render("still.png", "");
  ASSERT_EQ(orbit.rgba.size(), moved.rgba.size());
  ASSERT_EQ(orbit.rgba.size(), still.rgba.size());
  EXPECT_LT(meanDifference(orbit, moved), 0.5);
  EXPECT_GT(meanDifference(orbit, still), 5.0) << "the orbit moved the camera";
  const CommandResult bad = runCommand(shellQuote(PHONG_BINARY) + " render --orbit 0 -o " +
                                       shellQuote((dir / "x.png").string()));
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_TRUE(bad.has("--orbit")) << bad.output;
}

}  // namespace
