// Frame statistics (Renderer::frameStats, `phong render --stats`): how many pixels each object
// shows, and for one with none, why. A camera at (0, 0, 5) looks at unit quads facing it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formats/writers.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "probe.h"
#include "scene/scene.h"
#include "support.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSize = 64;

using namespace phong::test;

// The square -1..1 in X and Y at z = 0, facing +Z; `clockwise` turns its winding around.
phong::NfgMesh quad(bool clockwise) {
  phong::NfgMesh m;
  const float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& c : xy) {
    phong::NfgVertex v;
    v.pos = {c[0], c[1], 0.0f};
    v.norm = {0.0f, 0.0f, 1.0f};
    v.uv = {c[0] > 0 ? 1.0f : 0.0f, c[1] > 0 ? 1.0f : 0.0f};
    m.vertices.push_back(v);
  }
  m.indices =
      clockwise ? std::vector<uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3};
  return m;
}

struct Placed {
  std::string label;
  float x = 0, y = 0, z = 0, scale = 1;
  int model = 0;    // 0: the quad, 1: the quad wound clockwise
  int texture = 0;  // 0: opaque, 1: alpha 0
  int shader = 0;   // 0: unlit, 1: unlit with blending
  bool visible = true;
};

// Writes the scene into `dir` and returns its SM.txt.
fs::path writeScene(const fs::path& dir, const std::vector<Placed>& objects) {
  writeFile(dir / "quad.nfg", phong::writeNfg(quad(false)));
  writeFile(dir / "quad_cw.nfg", phong::writeNfg(quad(true)));
  phong::Image opaque{2, 2, 4, std::vector<uint8_t>(16, 255)};
  phong::Image clear{2, 2, 4, {}};
  for (int i = 0; i < 4; ++i) clear.pixels.insert(clear.pixels.end(), {255, 255, 255, 0});
  writeImage(dir / "opaque.tga", opaque);
  writeImage(dir / "clear.tga", clear);
  writeFile(dir / "RM.txt",
            "#Models: 2\nID 0\nFILE quad.nfg\nID 1\nFILE quad_cw.nfg\n"
            "#2D Textures: 2\nID 0\nFILE opaque.tga\nTILING REPEAT\nID 1\nFILE clear.tga\n"
            "TILING REPEAT\n"
            "#Shaders: 2\nID 0\nVS unlit.vs\nFS unlit.fs\nSTATES 2\nSTATE CULLING\n"
            "STATE DEPTH_TEST\n"
            "ID 1\nVS unlit.vs\nFS unlit.fs\nSTATES 3\nSTATE CULLING\nSTATE DEPTH_TEST\n"
            "STATE BLEND\n");
  std::ostringstream sm;
  sm << "#Objects: " << objects.size() << "\n";
  for (size_t i = 0; i < objects.size(); ++i) {
    const Placed& o = objects[i];
    sm << "ID " << i << " " << o.label << "\nMODEL " << o.model << "\nTEXTURES 1\nTEXTURE "
       << o.texture << "\nCUBETEXTURES 0\nSHADER " << o.shader << "\nLIGHTS 0\nPOSITION " << o.x
       << ", " << o.y << ", " << o.z << "\nROTATION 0, 0, 0\nSCALE " << o.scale << ", " << o.scale
       << ", " << o.scale << "\n"
       << (o.visible ? "" : "VISIBLE 0\n") << "\n";
  }
  sm << "#CAMERA\nNEAR 0.1\nFAR 50\nFOV 0.9\nPOSITION 0, 0, 5\nTARGET 0, 0, 0\nUP 0, 1, 0\n";
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

class Stats : public HeadlessScene {
 protected:
  Stats() : HeadlessScene(kSize, "stats probe") {}

  // Loads the scene, draws a frame and returns its statistics (one per object).
  std::vector<phong::ObjectStats> statsOf(const std::vector<Placed>& objects) {
    phong::LoadOptions o;
    o.sm = writeScene(dir_.path(), objects);
    o.engineShaders = kEngineShaders;
    phong::Diagnostics d;
    scene_ = phong::loadScene(o, d);
    EXPECT_TRUE(scene_) << phong::format(d);
    if (!scene_) return {};
    renderer_ = phong::Renderer::create(*scene_, d);
    EXPECT_TRUE(renderer_) << phong::format(d);
    if (!renderer_) return {};
    renderer_->draw(phong::View::of(scene_->camera, 0.0, kSize, kSize));
    before_ = renderer_->readPixels(kSize, kSize);
    std::vector<phong::ObjectStats> stats =
        renderer_->frameStats(phong::View::of(scene_->camera, 0.0, kSize, kSize));
    EXPECT_EQ(stats.size(), objects.size());
    return stats;
  }

  phong::Pixels before_;
};

TEST_F(Stats, VisibleHiddenBehindAnotherAndOutsideTheView) {
  const auto stats = statsOf({{"front"}, {"behind", 0, 0, -3, 0.5f}, {"away", 40, 0, 0}});
  ASSERT_EQ(stats.size(), 3u);
  // The quad fills a known share of the frame: it spans 2 / (2 * 5 * tan(0.45)) of each side.
  const double side = 2.0 / (2.0 * 5.0 * std::tan(0.45)) * kSize;
  EXPECT_NEAR(static_cast<double>(stats[0].pixels), side * side, 4.0 * side);
  EXPECT_EQ(stats[0].hidden, phong::Hidden::No);
  EXPECT_TRUE(stats[0].anySamplePassed);
  // Drawn after "front", farther: the depth test rejects every sample.
  EXPECT_EQ(stats[1].pixels, 0);
  EXPECT_FALSE(stats[1].anySamplePassed);
  EXPECT_EQ(stats[1].hidden, phong::Hidden::Covered);
  ASSERT_EQ(stats[1].coveredBy.size(), 1u);
  EXPECT_EQ(stats[1].coveredBy[0].first, 0u);
  EXPECT_GT(stats[1].coveredBy[0].second, 0);
  EXPECT_EQ(stats[2].pixels, 0);
  EXPECT_EQ(stats[2].hidden, phong::Hidden::OutsideView);
}

TEST_F(Stats, CoveredByAnObjectDrawnLater) {
  // The small quad passes the depth test when drawn, then the nearer one covers it.
  const auto stats = statsOf({{"small", 0, 0, -3, 0.5f}, {"big", 0, 0, 0}});
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_TRUE(stats[0].anySamplePassed);
  EXPECT_EQ(stats[0].pixels, 0);
  EXPECT_EQ(stats[0].hidden, phong::Hidden::Covered);
  EXPECT_GT(stats[1].pixels, 0);
}

TEST_F(Stats, BehindTheCameraBeyondFarCulledNotVisibleTransparent) {
  const auto stats = statsOf({{"behind", 0, 0, 10},
                              {"far", 0, 0, -100},
                              {"culled", 0, 0, 0, 1, 1},
                              {"off", -1.5f, 0, 0, 0.5f, 0, 0, 0, false},
                              {"glass", 1.5f, 0, 0, 0.5f, 0, 1, 1}});
  ASSERT_EQ(stats.size(), 5u);
  EXPECT_EQ(stats[0].hidden, phong::Hidden::BehindCamera);
  EXPECT_EQ(stats[1].hidden, phong::Hidden::BeyondFar);
  EXPECT_EQ(stats[2].hidden, phong::Hidden::Culled);
  EXPECT_EQ(stats[3].hidden, phong::Hidden::NotVisible);
  EXPECT_GT(stats[4].pixels, 0);
  EXPECT_EQ(stats[4].visiblePixels, 0);
  EXPECT_EQ(stats[4].hidden, phong::Hidden::Transparent);
  for (const auto& s : stats)
    if (s.hidden != phong::Hidden::Transparent) {
      EXPECT_EQ(s.pixels, 0) << s.object;
    }
}

TEST_F(Stats, LeavesTheFrameAndItsFramebufferAlone) {
  const auto stats = statsOf({{"front"}});
  ASSERT_EQ(stats.size(), 1u);
  const phong::Pixels after = renderer_->readPixels(kSize, kSize);
  EXPECT_EQ(after.rgba, before_.rgba);
  // And the next frame draws as before (no stencil or depth state left behind).
  renderer_->draw(phong::View::of(scene_->camera, 0.0, kSize, kSize));
  EXPECT_EQ(renderer_->readPixels(kSize, kSize).rgba, before_.rgba);
}

// The id pass is built at the first call and kept: later calls, with frames drawn between them,
// count the same.
TEST_F(Stats, RepeatedCallsCountTheSame) {
  const auto first = statsOf({{"front"}, {"behind", 0, 0, -3, 0.5f}, {"right", 1.5f, 0, 0}});
  ASSERT_EQ(first.size(), 3u);
  ASSERT_GT(first[0].pixels, 0);
  for (int call = 0; call < 2; ++call) {
    SCOPED_TRACE("call " + std::to_string(call + 2));
    renderer_->draw(phong::View::of(scene_->camera, 0.0, kSize, kSize));
    const auto again = renderer_->frameStats(phong::View::of(scene_->camera, 0.0, kSize, kSize));
    ASSERT_EQ(again.size(), first.size());
    for (size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(again[i].pixels, first[i].pixels) << i;
      EXPECT_EQ(again[i].visiblePixels, first[i].visiblePixels) << i;
      EXPECT_EQ(again[i].hidden, first[i].hidden) << i;
      EXPECT_EQ(again[i].coveredBy, first[i].coveredBy) << i;
    }
  }
}

TEST_F(Stats, RenderCommandPrintsALinePerObject) {
  const fs::path sm =
      writeScene(dir_.path(), {{"front"}, {"behind", 0, 0, -3, 0.5f}, {"away", 40, 0, 0}});
  const CommandResult r =
      runCommand(shellQuote(PHONG_BINARY) + " render " + shellQuote(sm.string()) + " -o " +
                 shellQuote((dir_ / "out.png").string()) + " --size 64x64 --stats");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.lineHas(
      {"object 0 \"front\"", "model 0 quad.nfg", "shader 0 unlit.vs + unlit.fs", "pixels ("}))
      << r.output;
  EXPECT_TRUE(r.lineHas(
      {"object 1 \"behind\"", ": 0 pixels: covered by other objects", "object 0 \"front\" hides"}))
      << r.output;
  EXPECT_TRUE(r.lineHas({"object 2 \"away\"", ": 0 pixels: outside the view"})) << r.output;
}

}  // namespace
