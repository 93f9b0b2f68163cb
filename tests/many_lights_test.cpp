// Objects with more lights than the lit shaders compile in: the clustered path (issue 9), per
// pixel against the CPU reference of shading/, within 2/255. Two floor halves side by side, one
// listing every light and one every third; the camera looks down on both.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "formats/writers.h"
#include "probe.h"
#include "shading/light_plan.h"
#include "shading/shading.h"

namespace fs = std::filesystem;

namespace {

using namespace phong::test;

constexpr int kSize = 128;
constexpr float kHalf = 2.5f;  // each floor half: x in [-5, 0] or [0, 5], z in [-2.5, 2.5]

struct ManyLights {
  std::vector<std::string> lights;  // each light's lines after its ID
  std::vector<int> left, right;     // the two halves' lights
  glm::vec3 camera{0.0f, 5.0f, 3.5f};
};

std::string lightList(const std::vector<int>& lights) {
  std::string out = "NUM_LIGHTS " + std::to_string(lights.size()) + "\n";
  for (int l : lights) out += "LIGHT " + std::to_string(l) + "\n";
  return out;
}

fs::path writeScene(const fs::path& dir, const ManyLights& m) {
  writeFile(dir / "plane.nfg", phong::writeNfg(planeMesh(kHalf)));
  writeImage(dir / "tex.tga", flatImage({230, 220, 200, 255}));
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE plane.nfg\n#2D Textures: 1\nID 0\nFILE tex.tga\n"
            "#Shaders: 1\nID 0\nVS phong.vs\nFS phong.fs\nSTATES 2\nSTATE CULLING\n"
            "STATE DEPTH_TEST\n");
  std::ostringstream sm;
  sm << "#Objects: 2\n";
  for (int side = 0; side < 2; ++side)
    sm << "ID " << side << "\nMODEL 0\nNUM_TEXTURES 1\nTEXTURE 0\nNUM_CUBE_TEXTURES 0\nSHADER 0\n"
       << lightList(side == 0 ? m.left : m.right)
       << "NUM_SPECIFIC_PARAMETER 1\nSPECULAR_POWER 12\nPOSITION " << (side == 0 ? -kHalf : kHalf)
       << ", 0, 0\nROTATION 0, 0, 0\nSCALE 1, 1, 1\nTILING_FACTOR 1\n\n";
  writeLightsBlock(sm, glm::vec3(1.0f), 0.15f, m.lights);
  writeCameraBlock(sm, 0.9f, m.camera, glm::vec3(0.0f));
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

// 300 small ranged lights of many colours over both halves, a few moving, some spots or with
// a specular colour of their own; among them lights exactly at their range above the floor
// (the point below them gets nothing), one behind the camera reaching into the view and one
// reaching the whole view; then a directional light and two unranged point lights.
ManyLights manyLights() {
  ManyLights m;
  std::mt19937 random(9);
  std::uniform_real_distribution<float> x(-5.0f, 5.0f), z(-2.5f, 2.5f), colour(0.05f, 0.35f),
      range(0.4f, 1.6f);
  auto c = [&] { return vec({colour(random), colour(random), colour(random)}); };
  for (int i = 0; i < 300; ++i) {
    const float r = range(random);
    // Every tenth exactly at its range above the floor, the others within it.
    const float y = i % 10 == 0 ? r : r * 0.5f;
    std::string light = "POS/DIR " + vec({x(random), y, z(random)}) +
                        "\nTYPE " + (i % 13 == 6 ? "SPOT" : "POINT") + "\nCOLOR " + c() +
                        "\nRANGE " + std::to_string(r);
    if (i % 7 == 0) light += "\nMOVING CIRCLE\nRADIUS 0.8\nSPEED 90";
    if (i % 11 == 5) light += "\nSPECULAR_COLOR " + c();
    if (i % 13 == 6)
      light += "\nSPOT_DIRECTION 0.2, -1.0, 0.1\nSPOT_ANGLE " + std::to_string(20 + i % 30) +
               ", " + std::to_string(40 + i % 30);
    m.lights.push_back(light);
  }
  m.lights[1] = "POS/DIR 0.0, 6.0, 6.0\nTYPE POINT\nCOLOR 0.3, 0.2, 0.1\nRANGE 9.0";  // behind
  m.lights[2] = "POS/DIR 1.0, 2.0, 0.0\nTYPE POINT\nCOLOR 0.05, 0.08, 0.1\nRANGE 60.0";  // all
  m.lights.push_back("POS/DIR 0.3, -1.0, -0.2\nTYPE DIRECTIONAL\nCOLOR 0.2, 0.2, 0.25");
  m.lights.push_back("POS/DIR -3.0, 1.0, 1.0\nTYPE POINT\nCOLOR 0.1, 0.05, 0.0");
  m.lights.push_back("POS/DIR 3.0, 1.0, -1.0\nTYPE POINT\nCOLOR 0.0, 0.05, 0.1");
  for (int i = 0; i < static_cast<int>(m.lights.size()); ++i) {
    m.left.push_back(i);
    if (i % 3 == 0) m.right.push_back(i);
  }
  return m;
}

class ManyLightsRender : public HeadlessScene {
 protected:
  ManyLightsRender() : HeadlessScene(kSize, "clustered lighting probe") {}

  // Every pixel whose ray meets a floor half, clear of its edges, against the reference with
  // that half's lights at time t; returns how many were checked.
  int compareWithReference(double t) {
    const phong::Pixels got = render(t);
    PixelTally tally{2.0f};
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const PixelRay ray = pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const std::optional<glm::vec3> p = onPlane(ray, 2.0f * kHalf);
        if (!p || std::abs(p->x) < 0.05f || std::abs(p->z) > kHalf - 0.05f) continue;
        const size_t side = p->x < 0.0f ? 0 : 1;
        const phong::Fragment f{*p, {0.0f, 1.0f, 0.0f}, glm::vec4(230, 220, 200, 255) / 255.0f};
        tally.add(x, y, got.at(x, y),
                  phong::toPixel(phong::shade(f, surroundingsOf(side), lightsOf(side, t))), *p);
      }
    std::ostringstream when;
    when << " at t = " << t;
    EXPECT_EQ(tally.bad, 0) << tally.summary(when.str());
    return tally.checked;
  }
};

TEST_F(ManyLightsRender, ClusteredLightsMatchTheReferencePerObject) {
  ASSERT_TRUE(loadAndUpload(writeScene(dir_.path(), manyLights())));
  for (size_t side = 0; side < 2; ++side) {
    const phong::LightPlan* plan = renderer_->lightPlan(side);
    ASSERT_NE(plan, nullptr);
    EXPECT_EQ(plan->path, phong::LightPath::Clustered) << "object " << side;
    EXPECT_EQ(plan->uniformLights.size(), side == 0 ? 3u : 1u) << "the unranged ones";
  }
  EXPECT_GT(compareWithReference(0.0), kSize * kSize / 2);
}

TEST_F(ManyLightsRender, MovingLightsAreExactAcrossClusterBorders) {
  ASSERT_TRUE(loadAndUpload(writeScene(dir_.path(), manyLights())));
  // A seventh of the lights move 0.8 along a circle at 90 deg/s: by t = 1.3 each has crossed
  // tiles and slices of the clusters.
  compareWithReference(0.0);
  compareWithReference(1.3);
}

// The viewer's panel changes values through setValues: clustered lights follow without a rebuild.
TEST_F(ManyLightsRender, NewLightValuesNeedNoNewRenderer) {
  ASSERT_TRUE(loadAndUpload(writeScene(dir_.path(), manyLights())));
  for (size_t i = 3; i < 300; i += 2) {
    scene_->lights[i].color = scene_->lights[i].specularColor = glm::vec3(0.3f, 0.0f, 0.2f);
    scene_->lights[i].range *= 1.5f;
  }
  // A specular colour of its own moves a point light to another of the lists both objects
  // look at.
  scene_->lights[3].specularColor = glm::vec3(0.5f, 0.4f, 0.0f);
  ASSERT_TRUE(renderer_->setValues(*scene_));
  EXPECT_GT(compareWithReference(0.0), kSize * kSize / 2);
  // A RANGE taken away moves a light to the compiled-in ones: that needs a new renderer.
  scene_->lights[5].range = 0.0f;
  EXPECT_FALSE(renderer_->setValues(*scene_));
}

TEST_F(ManyLightsRender, TheCameraInsideALightsSphere) {
  ManyLights m = manyLights();
  m.camera = {0.0f, 1.2f, 1.8f};  // inside the reach of light 2 and near several small ones
  ASSERT_TRUE(loadAndUpload(writeScene(dir_.path(), m)));
  EXPECT_GT(compareWithReference(0.0), 100);
}

TEST_F(ManyLightsRender, UnrangedLightsPastSixteenAreLookedUpToo) {
  ManyLights m;
  for (int i = 0; i < 20; ++i) {
    m.lights.push_back("POS/DIR " + vec({-4.0f + 0.4f * static_cast<float>(i), 1.0f, 0.0f}) +
                       "\nTYPE POINT\nCOLOR 0.04, 0.03, 0.02");
    m.left.push_back(i);
    if (i % 2) m.right.push_back(i);
  }
  ASSERT_TRUE(loadAndUpload(writeScene(dir_.path(), m)));
  const phong::LightPlan* plan = renderer_->lightPlan(0);
  ASSERT_NE(plan, nullptr);
  EXPECT_EQ(plan->path, phong::LightPath::Clustered);
  EXPECT_EQ(plan->uniformLights.size(), 16u);
  EXPECT_EQ(plan->clusteredLights.size(), 4u);
  EXPECT_EQ(renderer_->lightPlan(1)->path, phong::LightPath::Specialised);
  EXPECT_GT(compareWithReference(0.0), kSize * kSize / 2);
  // Its program looks at one list only: a light moved to another needs a new renderer.
  scene_->lights[18].specularColor = glm::vec3(0.1f);
  EXPECT_FALSE(renderer_->setValues(*scene_));
}

// ---- The plan, without a context ----------------------------------------------------------

phong::Light light(bool ranged) {
  phong::Light l;
  l.type = phong::LightType::Point;
  l.range = ranged ? 2.0f : 0.0f;
  return l;
}

TEST(LightPlan, SixteenLightsAreCompiledInAndMoreAreClustered) {
  std::vector<phong::Light> lights;
  for (int i = 0; i < 30; ++i) lights.push_back(light(i % 3 != 0));
  phong::Object o;
  for (int i = 0; i < 16; ++i) o.lights.push_back(i);
  phong::LightPlan plan = phong::planLights(o, lights, true);
  EXPECT_EQ(plan.path, phong::LightPath::Specialised);
  EXPECT_EQ(plan.uniformLights, o.lights);
  EXPECT_TRUE(plan.clusteredLights.empty());

  o.lights = {29, 0, 40, -1, 3, 1};  // out-of-range indices are skipped
  for (int i = 4; i < 20; ++i) o.lights.push_back(i);
  o.lights.push_back(1);  // listed twice: clustered once
  plan = phong::planLights(o, lights, true);
  EXPECT_EQ(plan.path, phong::LightPath::Clustered);
  EXPECT_EQ(plan.uniformLights, (std::vector<int>{0, 3, 6, 9, 12, 15, 18}));
  EXPECT_EQ(plan.clusteredLights,
            (std::vector<int>{1, 4, 5, 7, 8, 10, 11, 13, 14, 16, 17, 19, 29}));
  EXPECT_EQ(phong::describe(plan), "clustered: 13 looked up per pixel, 7 compiled in");
  // A shader that cannot look lights up gets them all in its uniforms, in the object's order.
  plan = phong::planLights(o, lights, false);
  EXPECT_EQ(plan.path, phong::LightPath::Specialised);
  EXPECT_EQ(plan.uniformLights.size(), 21u);
  EXPECT_TRUE(plan.clusteredLights.empty());
}

}  // namespace
