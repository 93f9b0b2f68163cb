// phong view's R: the scene read again from its files, or, on any error, kept as it was.
#include "app/live_scene.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>

#include "gpu/context.h"
#include "support.h"

namespace phong {
namespace {
namespace fs = std::filesystem;

using test::TempDir;

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class Reload : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = GlContext::createHeadless(16, 16, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context: " << error;
    // The spot gallery scene, with a copy of the engine's phong.fs beside it, found first.
    fs::copy(fs::path(PHONG_SOURCE_DIR) / "scenes" / "spot", dir_.path(),
             fs::copy_options::recursive);
    test::writeFile(dir_ / "phong.fs",
                    test::readFile(fs::path(PHONG_SOURCE_DIR) / "shaders" / "phong.fs"));
    sm_ = test::readFile(dir_ / "SM.txt");
    options_.sm = dir_ / "SM.txt";
    options_.engineShaders = fs::path(PHONG_SOURCE_DIR) / "shaders";
    Diagnostics d;
    std::optional<Scene> scene = loadScene(options_, d);
    ASSERT_TRUE(scene) << format(d);
    std::optional<Renderer> renderer = Renderer::create(*scene, d);
    ASSERT_TRUE(renderer) << format(d);
    live_.emplace(options_, std::move(*scene), std::move(*renderer));
  }
  void TearDown() override {
    live_.reset();  // before the context
    context_.reset();
  }

  glm::vec3 spotColour() const { return live_->scene().lights.at(0).color; }

  TempDir dir_;
  std::optional<GlContext> context_;
  LoadOptions options_;
  std::string sm_;
  std::optional<LiveScene> live_;
};

TEST_F(Reload, AChangedFileIsShown) {
  ASSERT_EQ(spotColour(), glm::vec3(1.0f, 0.9f, 0.72f));
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4, 0.6"));
  std::ostringstream out;
  EXPECT_TRUE(live_->reload(out)) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(0.2f, 0.4f, 0.6f));
  live_->renderer().draw(View::of(live_->scene().camera, 0.0, 16, 16));  // the new one draws
}

TEST_F(Reload, ABrokenSceneKeepsTheOldOne) {
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4"));
  std::ostringstream out;
  EXPECT_FALSE(live_->reload(out));
  EXPECT_NE(out.str().find("SM.txt:102:"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("error: expected 3"), std::string::npos) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(1.0f, 0.9f, 0.72f));
}

TEST_F(Reload, AShaderThatDoesNotCompileKeepsTheOldOne) {
  test::writeFile(dir_ / "phong.fs",
                  replaced(test::readFile(dir_ / "phong.fs"), "vec3 N = normalize(v_normW);",
                           "vec3 N = normalize(v_normW) +;"));
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4, 0.6"));
  std::ostringstream out;
  EXPECT_FALSE(live_->reload(out));
  EXPECT_NE(out.str().find("phong.fs:"), std::string::npos) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(1.0f, 0.9f, 0.72f));
  live_->renderer().draw(View::of(live_->scene().camera, 0.0, 16, 16));  // the old one still draws
}

// The panel's edits: values the renderer takes as they are, a changed light type (a new
// renderer), and a scene that does not build (the old one stays).
TEST_F(Reload, EditsAreAppliedOrRefused) {
  std::ostringstream out;
  Scene edited = live_->scene();
  edited.lights.at(0).color = {0.2f, 0.4f, 0.6f};
  edited.lights.at(0).specularColor = edited.lights.at(0).color;
  EXPECT_TRUE(live_->apply(edited, out)) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(0.2f, 0.4f, 0.6f));

  edited.lights.at(0).type = LightType::Point;
  EXPECT_TRUE(live_->apply(edited, out)) << out.str();
  EXPECT_EQ(live_->scene().lights.at(0).type, LightType::Point);
  live_->renderer().draw(phong::View::of(live_->scene().camera, 0.0, 16, 16));

  Scene broken = live_->scene();
  broken.shaders.at(0).fsSource = "#version 300 es\nvoid main() { +; }\n";
  broken.lights.at(0).color = {1.0f, 0.0f, 0.0f};
  EXPECT_FALSE(live_->apply(broken, out));
  EXPECT_NE(out.str().find("error"), std::string::npos) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(0.2f, 0.4f, 0.6f));
}

// A file's modification time moved on by a second, as an editor's save would (file systems
// with coarse times would otherwise see no change within a test).
void touch(const fs::path& p) {
  fs::last_write_time(p, fs::last_write_time(p) + std::chrono::seconds(1));
}

TEST_F(Reload, ChangedFilesAreNoticed) {
  EXPECT_EQ(live_->changedFile(), fs::path());
  for (const fs::path& file : {dir_ / "SM.txt", fs::path(live_->scene().textures.at(0).path)}) {
    touch(file);
    EXPECT_EQ(live_->changedFile(), file);
    std::ostringstream out;
    EXPECT_TRUE(live_->reload(out)) << out.str();
    EXPECT_EQ(live_->changedFile(), fs::path());
  }
}

TEST_F(Reload, AnIncludedFileIsWatched) {
  // From now on phong.fs includes a copy of lighting.fs.glsl beside it (found first).
  const fs::path included = dir_ / "lighting.fs.glsl";
  test::writeFile(included, test::readFile(options_.engineShaders / "lighting.fs.glsl"));
  std::ostringstream out;
  ASSERT_TRUE(live_->reload(out)) << out.str();
  touch(included);
  EXPECT_EQ(live_->changedFile(), included);
}

TEST_F(Reload, AFailedReloadWaitsForTheNextChange) {
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4"));
  touch(dir_ / "SM.txt");
  EXPECT_EQ(live_->changedFile(), dir_ / "SM.txt");
  std::ostringstream out;
  EXPECT_FALSE(live_->reload(out));
  EXPECT_EQ(live_->changedFile(), fs::path()) << "not retried until the file changes again";
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4, 0.6"));
  touch(dir_ / "SM.txt");
  EXPECT_EQ(live_->changedFile(), dir_ / "SM.txt");
  EXPECT_TRUE(live_->reload(out)) << out.str();
  EXPECT_EQ(spotColour(), glm::vec3(0.2f, 0.4f, 0.6f));
}

// A scene that does not load at start: nothing shown, its errors kept, its SM.txt watched; the
// fix shows it.
TEST_F(Reload, AStartWithErrorsWaitsForAFix) {
  live_.reset();
  test::writeFile(dir_ / "SM.txt", replaced(sm_, "COLOR 1.0, 0.9, 0.72", "COLOR 0.2, 0.4"));
  Diagnostics d;
  std::optional<Scene> scene = loadScene(options_, d);
  ASSERT_FALSE(scene);
  std::ostringstream out;
  LiveScene live = LiveScene::start(options_, std::move(scene), std::move(d), out);
  EXPECT_FALSE(live.loaded());
  EXPECT_TRUE(live.failure().hasErrors());
  EXPECT_NE(format(live.failure()).find("SM.txt:102:"), std::string::npos)
      << format(live.failure());
  EXPECT_EQ(live.changedFile(), fs::path());
  test::writeFile(dir_ / "SM.txt", sm_);
  touch(dir_ / "SM.txt");
  EXPECT_EQ(live.changedFile(), dir_ / "SM.txt");
  EXPECT_TRUE(live.reload(out)) << out.str();
  EXPECT_TRUE(live.loaded());
  EXPECT_FALSE(live.failure().hasErrors());
  EXPECT_EQ(live.scene().lights.at(0).color, glm::vec3(1.0f, 0.9f, 0.72f));
  live.renderer().draw(phong::View::of(live.scene().camera, 0.0, 16, 16));
}

// A shader that does not compile at start: its file is watched, as are the files its load read.
TEST_F(Reload, AStartWhoseShaderDoesNotCompileWatchesIt) {
  live_.reset();
  const std::string fs = test::readFile(dir_ / "phong.fs");
  test::writeFile(dir_ / "phong.fs",
                  replaced(fs, "vec3 N = normalize(v_normW);", "vec3 N = normalize(v_normW) +;"));
  Diagnostics d;
  std::optional<Scene> scene = loadScene(options_, d);
  ASSERT_TRUE(scene) << format(d);
  std::ostringstream out;
  LiveScene live = LiveScene::start(options_, std::move(scene), std::move(d), out);
  EXPECT_FALSE(live.loaded());
  EXPECT_NE(format(live.failure()).find("phong.fs:"), std::string::npos) << out.str();
  EXPECT_EQ(out.str(), format(live.failure()));  // the terminal has the renderer's messages
  test::writeFile(dir_ / "phong.fs", fs);
  touch(dir_ / "phong.fs");
  EXPECT_EQ(live.changedFile(), dir_ / "phong.fs");
  EXPECT_TRUE(live.reload(out)) << out.str();
  EXPECT_TRUE(live.loaded());
}

// After a failed reload, a file only the failed attempt read is watched too.
TEST_F(Reload, AFailedReloadWatchesTheFilesItRead) {
  const fs::path mesh = dir_ / "extra.nfg";
  test::writeFile(mesh, "NrVertices: 1\n");
  test::writeFile(dir_ / "RM.txt", replaced(test::readFile(dir_ / "RM.txt"),
                                            "FILE models/cylinder.nfg", "FILE extra.nfg"));
  std::ostringstream out;
  EXPECT_FALSE(live_->reload(out)) << out.str();
  EXPECT_NE(out.str().find("extra.nfg"), std::string::npos) << out.str();
  touch(mesh);
  EXPECT_EQ(live_->changedFile(), mesh) << out.str();
}

}  // namespace
}  // namespace phong
