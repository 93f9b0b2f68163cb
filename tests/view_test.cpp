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
