// phong view under a virtual display (Xvfb): opens, draws, saves a screenshot, exits.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gpu/pixels.h"
#include "support.h"

namespace fs = std::filesystem;

namespace {

fs::path tempPng(const char* name) {
  return fs::temp_directory_path() / (std::string("phong_view_") + std::to_string(getpid()) + name);
}

}  // namespace

TEST(View, OpensDrawsSavesAScreenshotAndExits) {
  const fs::path shot = tempPng("_shot.png");
  // The X11 GL driver is unloaded before exit, so LeakSanitizer cannot tell its allocations
  // from ours: leak checks stay on for every other test, off for this one process.
  phong::test::CommandResult r = phong::test::runCommand("ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
                 "xvfb-run -a -s '-screen 0 1280x1024x24' " + std::string(PHONG_BINARY) +
              " view --exit-after 5 --show-lights --screenshot " + shot.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string error;
  phong::Pixels px = phong::readPng(shot, error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(px.width, 960);
  EXPECT_EQ(px.height, 720);
  // A real frame: the objects and the ground differ from the clear colour at the top.
  const uint8_t* sky = px.at(px.width / 2, 2);
  const uint8_t* ground = px.at(px.width / 2, px.height - 2);
  EXPECT_NE(std::vector<uint8_t>(sky, sky + 3), std::vector<uint8_t>(ground, ground + 3));
  fs::remove(shot);
}

TEST(View, WithoutADisplayPointsToRender) {
  phong::test::CommandResult r = phong::test::runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(PHONG_BINARY) + " view --exit-after 1");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("phong render"), std::string::npos) << r.output;
}

// --panel opens the light and material panel over the top-left corner of the frame.
TEST(View, PanelDrawsOverTheTopLeftCorner) {
  auto shoot = [](const std::string& flags, const fs::path& shot) {
    phong::test::CommandResult r = phong::test::runCommand(
        "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
        "xvfb-run -a -s '-screen 0 1280x1024x24' " +
        std::string(PHONG_BINARY) + " view --exit-after 5 " + flags + " --screenshot " +
        shot.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("no panel"), std::string::npos) << r.output;
    std::string error;
    phong::Pixels px = phong::readPng(shot, error);
    EXPECT_TRUE(error.empty()) << error;
    fs::remove(shot);
    return px;
  };
  const phong::Pixels plain = shoot("", tempPng("_plain.png"));
  const phong::Pixels panel = shoot("--panel", tempPng("_panel.png"));
  ASSERT_EQ(plain.width, 960);
  ASSERT_EQ(panel.width, 960);
  ASSERT_EQ(plain.height, panel.height);
  // The corner shows only the sky without the panel, so nothing there moves between the runs.
  int differing = 0, total = 0;
  for (int y = 20; y < 120; ++y)
    for (int x = 20; x < 300; ++x, ++total) {
      const uint8_t* a = plain.at(x, y);
      const uint8_t* b = panel.at(x, y);
      int most = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = a[c] > b[c] ? a[c] - b[c] : b[c] - a[c];
        if (d > most) most = d;
      }
      differing += most > 24;
    }
  EXPECT_GT(differing, total / 2) << differing << " of " << total << " corner pixels differ";
  // The far corner shows the scene in both.
  const uint8_t* a = plain.at(plain.width - 4, 4);
  const uint8_t* b = panel.at(panel.width - 4, 4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 8) << "channel " << c;
}
