// Renderer::setValues: new per-frame values on a renderer give the picture a renderer made from
// the edited scene gives, and a change a program was compiled for is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "gpu/renderer.h"
#include "probe.h"
#include "scene/scene.h"

namespace {

using namespace phong;

constexpr int kSize = 96;
constexpr double kTime = 1.5;  // the moving lights away from their start
const std::filesystem::path kDefaultScene =
    std::filesystem::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10" / "SM.txt";

class SetValues : public test::HeadlessScene {
 protected:
  SetValues() : HeadlessScene(kSize, "setValues") {}

  // The default scene with every SPECULAR_POWER made fractional, so that a power's change keeps
  // the programs' light signature (a whole one is compiled in).
  void SetUp() override {
    HeadlessScene::SetUp();
    ASSERT_TRUE(loadAndUpload(kDefaultScene));
    ASSERT_GE(scene_->lights.size(), 2u);
    for (Object& o : scene_->objects) o.specularPower += 0.5f;
    Diagnostics d;
    renderer_ = Renderer::create(*scene_, d);
    ASSERT_TRUE(renderer_) << format(d);
  }

  // What a renderer made from `scene` draws at kTime.
  Pixels freshRender(const Scene& scene) {
    Diagnostics d;
    std::optional<Renderer> fresh = Renderer::create(scene, d);
    EXPECT_TRUE(fresh) << format(d);
    if (!fresh) return {};
    fresh->draw(phong::View::of(scene.camera, kTime, kSize, kSize));
    return fresh->readPixels(kSize, kSize);
  }
};

TEST_F(SetValues, EditedValuesDrawAsAFreshRenderer) {
  const Pixels before = render(kTime);
  Scene edited = *scene_;
  edited.ambientColor = {0.9f, 0.5f, 0.3f};
  edited.ambientWeight = 0.35f;
  Light& moving = edited.lights[1];
  ASSERT_EQ(moving.specularColor, moving.color);  // stays so: the same signature
  moving.color = moving.specularColor = {1.0f, 0.2f, 0.1f};
  moving.radius *= 0.5f;
  for (Object& o : edited.objects) o.specularPower += 7.0f;
  ASSERT_TRUE(renderer_->setValues(edited));
  const Pixels after = render(kTime);
  EXPECT_NE(after.rgba, before.rgba) << "the edits change nothing on screen";
  const Pixels fresh = freshRender(edited);
  ASSERT_EQ(fresh.rgba.size(), after.rgba.size());
  EXPECT_TRUE(fresh.rgba == after.rgba) << "setValues draws another picture than create()";
}

TEST_F(SetValues, EachValueAloneMatchesAFreshRenderer) {
  auto check = [&](const char* what, auto edit) {
    Scene edited = *scene_;
    edit(edited);
    Diagnostics d;
    renderer_ = Renderer::create(*scene_, d);
    ASSERT_TRUE(renderer_) << format(d);
    ASSERT_TRUE(renderer_->setValues(edited)) << what;
    EXPECT_TRUE(render(kTime).rgba == freshRender(edited).rgba) << what;
  };
  check("ambient", [](Scene& s) { s.ambientWeight = 0.6f; });
  check("light colour", [](Scene& s) {
    s.lights[0].color = {0.2f, 0.9f, 0.9f};
    s.lights[0].specularColor = s.lights[0].color;
  });
  check("specular power", [](Scene& s) { s.objects[0].specularPower = 40.5f; });
}

TEST_F(SetValues, RefusesAChangedLightTypeAndKeepsItsValues) {
  const Pixels before = render(kTime);
  Scene edited = *scene_;
  edited.ambientWeight = 0.9f;  // would show, were it taken
  edited.lights[0].type =
      edited.lights[0].type == LightType::Point ? LightType::Directional : LightType::Point;
  EXPECT_FALSE(renderer_->setValues(edited));
  EXPECT_TRUE(render(kTime).rgba == before.rgba) << "a refused setValues changed the picture";
}

TEST_F(SetValues, RefusesAWholeSpecularPowerItsProgramIsCompiledFor) {
  Scene edited = *scene_;
  for (Object& o : edited.objects) o.specularPower = 16.0f;
  EXPECT_FALSE(renderer_->setValues(edited));
}

// The panel shows SPECULAR_POWER where the shader reads it, even when a variant has it compiled in.
TEST_F(SetValues, ReadValuesTellsWhichObjectsReadTheirSpecularPower) {
  ASSERT_TRUE(loadAndUpload(kDefaultScene));  // its whole powers, compiled into the variants
  int reading = 0;
  for (size_t i = 0; i < scene_->objects.size(); ++i)
    reading += renderer_->readValues(i).specularPower;
  EXPECT_GT(reading, 0);
  EXPECT_LT(reading, static_cast<int>(scene_->objects.size())) << "the sky reads no power";
  EXPECT_FALSE(renderer_->readValues(scene_->objects.size()).specularPower);
}

}  // namespace
