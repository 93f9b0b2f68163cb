// The viewer's key table, and its frame driven through its hooks on a headless context.
#include "app/viewer.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gpu/context.h"
#include "gpu/pixels.h"
#include "support.h"

namespace phong {
namespace {
namespace fs = std::filesystem;

TEST(ViewerKeys, EveryKeyHasAnActionAndHelpThatNamesIt) {
  ASSERT_FALSE(viewerKeys().empty());
  for (const ViewerKey& k : viewerKeys()) {
    EXPECT_LT(static_cast<int>(k.action), static_cast<int>(ViewerAction::Count)) << keyName(k);
    EXPECT_LT(static_cast<int>(k.key), static_cast<int>(Key::Count)) << keyName(k);
    ASSERT_NE(k.help, nullptr) << keyName(k);
    EXPECT_NE(std::string(k.help).find(keyName(k)), std::string::npos)
        << k.help << " does not name " << keyName(k);
  }
}

TEST(ViewerKeys, NoKeyIsBoundTwiceWithTheSameModifiers) {
  std::set<std::pair<Key, Mods>> seen;
  for (const ViewerKey& k : viewerKeys())
    EXPECT_TRUE(seen.insert({k.key, k.mods}).second) << keyName(k) << " is bound twice";
}

TEST(ViewerKeys, NamesAreWrittenAsTheHelpWritesThem) {
  EXPECT_EQ(keyName({Key::Z, Mods::CtrlShift, ViewerAction::Redo, "", false}), "Ctrl+Shift+Z");
  EXPECT_EQ(keyName({Key::S, Mods::Ctrl, ViewerAction::Save, "", true}), "Ctrl+S");
  EXPECT_EQ(keyName({Key::Up, Mods::Plain, ViewerAction::TiltUp, "", true}), "arrows");
  EXPECT_EQ(keyName({Key::Escape, Mods::Plain, ViewerAction::Quit, "", true}), "Esc");
}

// The default scene copied to a folder, shown by a Viewer whose hooks note what they are asked.
class ViewerFrame : public ::testing::Test {
 protected:
  static constexpr int kW = 64, kH = 48;

  void SetUp() override {
    std::string error;
    context_ = GlContext::createHeadless(kW, kH, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context: " << error;
    test::copyDefaultScene(dir_.path());
    options_.sm = dir_ / "SM.txt";
    options_.engineShaders = fs::path(PHONG_SOURCE_DIR) / "shaders";
  }
  void TearDown() override {
    viewer_.reset();  // before the context
    context_.reset();
  }

  // Every hook set (as `phong view` has them), or only the page's.
  void start(bool allHooks) {
    std::string error;
    std::optional<MarkerPainter> markers = MarkerPainter::create(error);
    ASSERT_TRUE(markers) << error;
    ViewerHooks hooks;
    hooks.bindFramebuffer = [this] {
      ++binds_;
      context_->makeCurrent();
    };
    hooks.clear = [this](float, float, float) { ++clears_; };
    hooks.saved = [this](const fs::path& sm) { saved_.push_back(sm); };
    if (allHooks) {
      hooks.filesChanged = [this](const LiveScene&, double) {
        return std::exchange(changed_, false);
      };
      hooks.screenshot = [this](int frame, int w, int h) { shots_.push_back({frame, w, h}); };
      hooks.quit = [this] { ++quits_; };
    }
    ViewerSettings settings;
    settings.prefix = "phong view: ";
    viewer_.emplace(std::move(settings), std::move(hooks), nullptr, std::move(*markers), out_);
  }

  void show() {
    Diagnostics diags;
    std::optional<Scene> scene = loadScene(options_, diags);
    ASSERT_TRUE(scene) << format(diags);
    viewer_->show(options_, LiveScene::start(options_, std::move(scene), std::move(diags), out_),
                  0.0);
  }

  // A frame `dt` seconds after the last one.
  bool frame(double dt, ViewerInput in = {}) {
    now_ += dt;
    in.now = now_;
    if (in.width == 0 && in.height == 0 && !minimised_) {
      in.width = kW;
      in.height = kH;
    }
    return viewer_->frame(in);
  }
  static ViewerInput press(Key k, bool control = false, bool shift = false) {
    ViewerInput in;
    in.presses[static_cast<size_t>(k)] = {true, control, shift};
    return in;
  }
  static ViewerInput hold(Key k, bool control = false) {
    ViewerInput in;
    in.down[static_cast<size_t>(k)] = true;
    in.control = control;
    return in;
  }

  test::TempDir dir_;
  std::optional<GlContext> context_;
  LoadOptions options_;
  std::ostringstream out_;
  std::optional<Viewer> viewer_;
  double now_ = 0;
  bool minimised_ = false, changed_ = false;
  int binds_ = 0, clears_ = 0, quits_ = 0;
  std::vector<fs::path> saved_;
  std::vector<std::array<int, 3>> shots_;
};

TEST_F(ViewerFrame, TheKeyListIsThePlatformsKeys) {
  start(true);
  EXPECT_EQ(viewer_->keyList(),
            "phong view: W/S A/D Q/E move, arrows or mouse drag look, P pause, L lights, R reload "
            "the files, Tab panel, Ctrl+S save, Ctrl+Z undo, F1 no effect, F2.. the effects, F12 "
            "screenshot, Esc quit\n");
  for (const ViewerKey& k : viewerKeys()) {
    if (!k.listed) continue;
    EXPECT_NE(viewer_->keyList().find(k.help), std::string::npos) << k.help;
  }
  start(false);  // no files to read again, no screenshot, no quit: the page
  EXPECT_EQ(viewer_->keyList(),
            "phong view: W/S A/D Q/E move, arrows or mouse drag look, P pause, L lights, "
            "Tab panel, Ctrl+S save, Ctrl+Z undo, F1 no effect, F2.. the effects\n");
}

TEST_F(ViewerFrame, DrawsTheSceneIntoTheHooksFramebuffer) {
  start(true);
  show();
  ASSERT_TRUE(frame(0.0)) << out_.str();
  EXPECT_EQ(binds_, 1);
  EXPECT_EQ(clears_, 0);
  EXPECT_EQ(viewer_->framesDrawn(), 1);
  const Pixels px = readFramebuffer(kW, kH);
  const uint8_t* top = px.at(kW / 2, 1);
  const uint8_t* bottom = px.at(kW / 2, kH - 2);
  EXPECT_NE(std::vector<uint8_t>(top, top + 3), std::vector<uint8_t>(bottom, bottom + 3));
  // Minimised: nothing drawn, nothing counted.
  minimised_ = true;
  EXPECT_FALSE(frame(0.1));
  EXPECT_EQ(viewer_->framesDrawn(), 1);
  EXPECT_EQ(binds_, 1);
}

TEST_F(ViewerFrame, WithoutASceneItClears) {
  start(true);
  EXPECT_TRUE(frame(0.1));
  EXPECT_EQ(clears_, 1);
  EXPECT_FALSE(viewer_->hasErrors());
}

TEST_F(ViewerFrame, TimeRunsUntilPPausesIt) {
  start(true);
  show();
  frame(0.25);
  EXPECT_NEAR(viewer_->sceneTime(), 0.25, 1e-6);
  frame(0.25, press(Key::P, true));  // Ctrl+P pauses too
  EXPECT_TRUE(viewer_->paused());
  frame(1.0);
  EXPECT_NEAR(viewer_->sceneTime(), 0.25, 1e-6);
}

TEST_F(ViewerFrame, HeldKeysMoveTheCameraUnlessCtrlIsDown) {
  start(true);
  show();
  frame(0.0);
  const glm::vec3 at = viewer_->camera().position();
  frame(0.5, hold(Key::W, true));
  EXPECT_EQ(viewer_->camera().position(), at);
  frame(0.5, hold(Key::W));
  const glm::vec3 moved = viewer_->camera().position() - at;
  EXPECT_GT(glm::dot(moved, viewer_->camera().forward()), 0.0f);
  const glm::vec3 turned = viewer_->camera().forward();
  frame(0.5, hold(Key::Left));
  EXPECT_NE(viewer_->camera().forward(), turned);
}

// A press that comes with the cursor somewhere else turns nothing; moving with the button held
// turns the camera.
TEST_F(ViewerFrame, ADragTurnsByWhatTheCursorMovedWhileTheButtonWasDown) {
  start(true);
  show();
  frame(0.0);
  const glm::vec3 ahead = viewer_->camera().forward();
  ViewerInput drag;
  drag.dragging = true;
  drag.mouseDx = 240;
  drag.mouseDy = 180;
  frame(0.02, drag);
  EXPECT_EQ(viewer_->camera().forward(), ahead) << "the jump that came with the press";
  drag.mouseDx = 12;
  drag.mouseDy = 4;
  frame(0.02, drag);
  EXPECT_NE(viewer_->camera().forward(), ahead);
}

TEST_F(ViewerFrame, PressesReachTheirHooks) {
  start(true);
  show();
  frame(0.1, press(Key::S));  // S alone saves nothing
  EXPECT_TRUE(saved_.empty());
  frame(0.1, press(Key::S, true, true));  // Ctrl+Shift+S saves, as Ctrl+S
  ASSERT_EQ(saved_.size(), 1u) << out_.str();
  EXPECT_EQ(saved_[0], options_.sm);
  frame(0.1, press(Key::F12));
  ASSERT_EQ(shots_.size(), 1u);
  EXPECT_EQ(shots_[0], (std::array<int, 3>{viewer_->framesDrawn(), kW, kH}));
  frame(0.1, press(Key::Escape));
  EXPECT_EQ(quits_, 1);
  frame(0.1, press(Key::R));
  EXPECT_NE(out_.str().find("phong view: reloading " + options_.sm.string() + "\n"),
            std::string::npos)
      << out_.str();
}

TEST_F(ViewerFrame, AChangedFileIsReadAgain) {
  start(true);
  show();
  frame(0.1);
  EXPECT_EQ(out_.str().find("reloading"), std::string::npos) << out_.str();
  test::writeFile(dir_ / "SM.txt",
                  test::replacedOnce(test::readFile(dir_ / "SM.txt"), "SCALE 10.0", "SCALLE 10.0"));
  changed_ = true;
  frame(0.1);
  EXPECT_NE(out_.str().find("still showing the scene as it was"), std::string::npos) << out_.str();
  EXPECT_TRUE(viewer_->hasErrors());
  EXPECT_EQ(clears_, 0);  // the scene as it was is drawn
}

TEST_F(ViewerFrame, FKeysChooseTheEffectsInOrderAndF1NoEffect) {
  start(true);
  show();
  ASSERT_TRUE(frame(0.1, press(Key::P))) << out_.str();  // paused: the same frame each time
  const Pixels plain = readFramebuffer(kW, kH);
  EXPECT_EQ(viewer_->effect(), -1);
  frame(0.1, press(Key::F2));  // the first effect: the engine's bw (the scene has no EM.txt)
  EXPECT_EQ(viewer_->effect(), 0);
  EXPECT_NE(out_.str().find("phong view: effect bw (the engine's), 1 pass\n"), std::string::npos)
      << out_.str();
  const Pixels grey = readFramebuffer(kW, kH);
  bool changed = false;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = grey.at(x, y);
      EXPECT_LE(std::abs(p[0] - p[1]) + std::abs(p[1] - p[2]), 2) << x << "," << y;
      if (std::abs(p[0] - p[1]) + std::abs(p[1] - p[2]) > 2) return;
      changed |= std::vector<uint8_t>(p, p + 3) != std::vector<uint8_t>(plain.at(x, y),
                                                                        plain.at(x, y) + 3);
    }
  EXPECT_TRUE(changed);
  frame(0.1, press(Key::F4));
  EXPECT_EQ(viewer_->effect(), 2);
  frame(0.1, press(Key::F11));  // no tenth effect: the effect stays
  EXPECT_EQ(viewer_->effect(), 2);
  EXPECT_NE(out_.str().find("phong view: no effect on F11: the scene has 4"), std::string::npos)
      << out_.str();
  frame(0.1, press(Key::F1));
  EXPECT_EQ(viewer_->effect(), -1);
  const Pixels again = readFramebuffer(kW, kH);
  EXPECT_EQ(again.rgba, plain.rgba);
}

TEST_F(ViewerFrame, ThePageHasNoReloadScreenshotOrQuit) {
  start(false);
  show();
  frame(0.1, press(Key::F12));
  frame(0.1, press(Key::Escape));
  frame(0.1, press(Key::R));
  EXPECT_TRUE(shots_.empty());
  EXPECT_EQ(quits_, 0);
  EXPECT_EQ(out_.str().find("reloading"), std::string::npos) << out_.str();
  frame(0.1, press(Key::S, true));
  EXPECT_EQ(saved_.size(), 1u) << out_.str();
}

}  // namespace
}  // namespace phong
