// Lighting probes: tiny scenes rendered headless (EGL + OpenGL ES 3.0), their pixels compared
// with the CPU reference of the lighting model (shading/) at the same fragments, within 2/255.
// A plane y = 0 facing +Y fills most of each frame; each pixel's fragment is found by casting
// the camera ray through the pixel's centre onto the plane.
//
// No skipping: where no EGL context can be made the tests fail with the reason (CI has Mesa).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/mat4x4.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formats/writers.h"
#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/program.h"
#include "gpu/renderer.h"
#include "probe.h"
#include "scene/scene.h"
#include "shading/shading.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSize = 64;
constexpr float kTolerance = 2.0f;  // of 255

using namespace phong::test;

// ---- Probe scenes --------------------------------------------------------------------------

struct ProbeScene {
  // Each light's lines after its ID ("POS/DIR 0, -1, 0\nTYPE DIRECTIONAL\nCOLOR 1, 1, 1").
  std::vector<std::string> lights;
  std::optional<std::vector<int>> objectLights;  // default: every light
  glm::vec3 ambientColor{1.0f};
  float ambientWeight = 0.2f;
  float specularPower = 10.0f;
  glm::u8vec4 texel{255, 255, 255, 255};
  glm::vec3 camera{0.0f, 3.0f, 3.0f};
  glm::vec3 target{0.0f};
  float fovY = 0.9f;
  float half = 6.0f;  // the plane's half size
  std::string vs = "phong.vs", fs = "phong.fs";
  std::string states = "STATES 2\nSTATE CULLING\nSTATE DEPTH_TEST\n";

  glm::vec4 texelColour() const { return glm::vec4(texel) / 255.0f; }
};

// Writes plane.nfg, tex.tga, RM.txt and SM.txt into `dir`; returns the SM.txt.
fs::path writeProbe(const fs::path& dir, const ProbeScene& p) {
  writeFile(dir / "plane.nfg", phong::writeNfg(planeMesh(p.half)));
  writeImage(dir / "tex.tga", flatImage(p.texel));
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE plane.nfg\n"
            "#2D Textures: 1\nID 0\nFILE tex.tga\nTILING REPEAT\n"
            "#Shaders: 1\nID 0\nVS " +
                p.vs + "\nFS " + p.fs + "\n" + p.states);
  std::vector<int> lights = p.objectLights.value_or(std::vector<int>{});
  if (!p.objectLights)
    for (size_t i = 0; i < p.lights.size(); ++i) lights.push_back(static_cast<int>(i));
  std::ostringstream sm;
  sm << "#Objects: 1\nID 0\nMODEL 0\nNUM_TEXTURES 1\nTEXTURE 0\nNUM_CUBE_TEXTURES 0\nSHADER 0\n";
  sm << "NUM_LIGHTS " << lights.size() << "\n";
  for (int l : lights) sm << "LIGHT " << l << "\n";
  sm << "NUM_SPECIFIC_PARAMETER 1\nSPECULAR_POWER " << p.specularPower << "\n";
  sm << "POSITION 0.0, 0.0, 0.0\nROTATION 0.0, 0.0, 0.0\nSCALE 1.0, 1.0, 1.0\nTILING_FACTOR "
        "1.0\n\n";
  writeLightsBlock(sm, p.ambientColor, p.ambientWeight, p.lights);
  writeCameraBlock(sm, p.fovY, p.camera, p.target);
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

std::optional<phong::Scene> loadProbe(const fs::path& sm, std::string& messages) {
  phong::LoadOptions o;
  o.sm = sm;
  o.engineShaders = kEngineShaders;
  phong::Diagnostics d;
  std::optional<phong::Scene> scene = phong::loadScene(o, d);
  messages = phong::format(d);
  return scene;
}

// A context, a scene and its renderer: the fixture of every probe.
class Render : public HeadlessScene {
 protected:
  Render() : HeadlessScene(kSize, "lighting probe") {}

  // Loads and uploads the probe; a failure is a test failure with every message.
  ::testing::AssertionResult load(const ProbeScene& p) {
    ::testing::AssertionResult loaded = loadAndUpload(writeProbe(dir_.path(), p));
    if (loaded) probe_ = p;
    return loaded;
  }

  // Where the ray through pixel (x, y)'s centre (row 0 at the top) meets the plane, if it does.
  std::optional<glm::vec3> fragmentAt(int x, int y) const {
    return onPlane(pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f),
                   probe_.half);
  }

  // The reference colour (0..255, unrounded) of the plane at `p`.
  glm::vec4 expected(glm::vec3 p, double t) const {
    phong::Fragment f{p, {0.0f, 1.0f, 0.0f}, probe_.texelColour()};
    return phong::toPixel(phong::shade(f, surroundingsOf(0), lightsOf(0, t)));
  }

  // Compares every `step`-th pixel on the plane with the reference; returns how many were checked.
  int compareWithReference(const phong::Pixels& got, double t, int step = 3) {
    PixelTally tally{kTolerance};
    for (int y = 0; y < kSize; y += step)
      for (int x = 0; x < kSize; x += step)
        if (const std::optional<glm::vec3> p = fragmentAt(x, y))
          tally.add(x, y, got.at(x, y), expected(*p, t), *p);
    const int checked = tally.checked;
    std::ostringstream when;
    when << " at t = " << t;
    EXPECT_EQ(tally.bad, 0) << tally.summary(when.str());
    EXPECT_GT(checked, 100) << "too few pixels fall on the probe plane";
    return checked;
  }

  // The brightest pixel (by r + g + b).
  static glm::ivec2 brightest(const phong::Pixels& p) {
    glm::ivec2 best{0, 0};
    int bestSum = -1;
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) {
        const uint8_t* c = p.at(x, y);
        const int sum = c[0] + c[1] + c[2];
        if (sum > bestSum) {
          bestSum = sum;
          best = {x, y};
        }
      }
    return best;
  }

  ProbeScene probe_;
};

const char* kSun = "POS/DIR 0.0, -1.0, 0.0\nTYPE DIRECTIONAL\nCOLOR 1.0, 1.0, 1.0";

// ---- Probes --------------------------------------------------------------------------------

TEST_F(Render, ContextIsOpenGlEs3) {
  const std::string d = context_->description();
  EXPECT_NE(d.find("OpenGL ES 3"), std::string::npos) << d;
  EXPECT_EQ(context_->width(), kSize);
  EXPECT_EQ(context_->height(), kSize);
}

TEST_F(Render, DirectionalLightFromAbove) {
  ProbeScene p;
  p.lights = {kSun};
  p.specularPower = 8.0f;
  ASSERT_TRUE(load(p));
  compareWithReference(render(0.0), 0.0);
}

// The highlight of a directional light sits where the plane mirrors the light into the camera:
// with the camera aimed at that point it is at the centre of the frame, and it follows the camera.
TEST_F(Render, HighlightMovesWithTheCamera) {
  const glm::vec3 light(-0.5f, -2.0f, 2.5f);
  const glm::vec3 mirrored = glm::normalize(glm::vec3(light.x, -light.y, light.z));
  ProbeScene p;
  p.lights = {"POS/DIR " + vec(light) + "\nTYPE DIRECTIONAL\nCOLOR 0.5, 0.5, 0.5"};
  p.ambientWeight = 0.1f;
  p.specularPower = 30.0f;
  for (glm::vec3 spot : {glm::vec3(0.5f, 0.0f, 0.5f), glm::vec3(-1.0f, 0.0f, -0.5f)}) {
    p.target = spot;
    p.camera = spot + 3.0f * mirrored;
    ASSERT_TRUE(load(p));
    const phong::Pixels got = render(0.0);
    compareWithReference(got, 0.0);
    const glm::ivec2 b = brightest(got);
    EXPECT_LE(std::abs(b.x - kSize / 2), 1) << "highlight at " << b.x << ", " << b.y;
    EXPECT_LE(std::abs(b.y - kSize / 2), 1) << "highlight at " << b.x << ", " << b.y;
    // Ambient and diffuse alone are under 100/255 there: the rest is the highlight.
    EXPECT_GT(got.at(kSize / 2, kSize / 2)[0], 200);
  }
}

TEST_F(Render, PointLight) {
  ProbeScene p;
  p.lights = {"POS/DIR 0.5, 1.0, -0.3\nTYPE POINT\nCOLOR 0.9, 0.8, 0.7"};
  p.specularPower = 16.0f;
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  compareWithReference(got, 0.0);
  // Brightest under the light, darker away from it.
  const glm::ivec2 under = pixelOf({0.5f, 0.0f, -0.3f}), away = pixelOf({-2.0f, 0.0f, 1.5f});
  EXPECT_GT(got.at(under.x, under.y)[1], got.at(away.x, away.y)[1] + 40);
}

TEST_F(Render, SpotLightInsideAndOutsideItsCone) {
  ProbeScene p;
  p.lights = {
      "POS/DIR 0.0, 2.0, 0.0\nTYPE SPOT\nCOLOR 1.0, 0.9, 0.8\nSPOT_DIRECTION 0.0, -1.0, "
      "0.0\nSPOT_ANGLE 15, 25"};
  p.camera = {0.0f, 4.0f, 4.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  compareWithReference(got, 0.0);
  // (0, 0, 0) is on the cone's axis, (2, 0, 0) at 45 degrees: outside, ambient only.
  const glm::ivec2 inside = pixelOf({0.0f, 0.0f, 0.0f}), outside = pixelOf({2.0f, 0.0f, 0.0f});
  const uint8_t* in = got.at(inside.x, inside.y);
  const uint8_t* out = got.at(outside.x, outside.y);
  EXPECT_GT(in[0], 200);
  EXPECT_NEAR(out[0], 0.2 * 255, 2.0);  // ambient 1 * 0.2, no diffuse, no specular
  EXPECT_NEAR(out[2], 0.2 * 255, 2.0);
  // Between the cones (20 degrees: 2 tan 20 = 0.73) the light fades.
  const glm::ivec2 edge = pixelOf({0.73f, 0.0f, 0.0f});
  const uint8_t* mid = got.at(edge.x, edge.y);
  EXPECT_LT(mid[0], in[0]);
  EXPECT_GT(mid[0], out[0]);
}

// MOVING CIRCLE: pos(t) = centre + RADIUS (cos a, 0, sin a), a = SPEED t degrees.
TEST_F(Render, MovingLightFollowsItsCircle) {
  ProbeScene p;
  p.lights = {
      "POS/DIR 0.0, 1.0, 0.0\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nMOVING CIRCLE\nRADIUS 1.5\nSPEED "
      "40.0"};
  p.camera = {0.0f, 5.0f, 3.0f};
  p.specularPower = 20.0f;
  ASSERT_TRUE(load(p));
  std::vector<glm::ivec2> peaks;
  for (double t : {0.0, 1.0, 2.5}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const phong::Pixels got = render(t);
    compareWithReference(got, t);
    // Straight under the light the plane is lit the most (diffuse 1, nearest).
    const glm::vec3 light = phong::lightAt(scene_->lights[0], t).position;
    const glm::ivec2 under = pixelOf({light.x, 0.0f, light.z});
    const glm::ivec2 far = pixelOf({-light.x, 0.0f, -light.z});
    EXPECT_GT(got.at(under.x, under.y)[1], got.at(far.x, far.y)[1] + 30);
    peaks.push_back(under);
  }
  EXPECT_NE(peaks[0], peaks[1]);
  EXPECT_NE(peaks[1], peaks[2]);
}

// Lights are per object: the scene has one, the object none, so only the ambient term is left.
TEST_F(Render, AmbientOnlyWithoutLights) {
  ProbeScene p;
  p.lights = {kSun};
  p.objectLights = std::vector<int>{};
  p.ambientColor = {0.6f, 0.5f, 0.4f};
  p.ambientWeight = 0.5f;
  p.texel = {255, 204, 102, 255};
  expectedWarning_ = "light 0 lights nothing: no object lists it";
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  compareWithReference(got, 0.0);
  const glm::ivec2 c = pixelOf({0.0f, 0.0f, 0.0f});
  EXPECT_NEAR(got.at(c.x, c.y)[0], 0.6 * 0.5 * 1.0 * 255, 1.0);
  EXPECT_NEAR(got.at(c.x, c.y)[1], 0.5 * 0.5 * 0.8 * 255, 1.0);
  EXPECT_NEAR(got.at(c.x, c.y)[2], 0.4 * 0.5 * 0.4 * 255, 1.0);
}

// The lesson: ambient and diffuse tint the texture, the specular does not.
TEST_F(Render, SpecularIsNotTintedByTheTexture) {
  const glm::vec3 light(-0.5f, -2.0f, 2.5f);
  const glm::vec3 spot(0.0f, 0.0f, 0.0f);
  ProbeScene p;
  p.lights = {"POS/DIR " + vec(light) + "\nTYPE DIRECTIONAL\nCOLOR 1.0, 1.0, 1.0"};
  p.texel = {204, 51, 26, 255};
  p.ambientWeight = 0.1f;
  p.specularPower = 30.0f;
  p.target = spot;
  p.camera = spot + 3.0f * glm::normalize(glm::vec3(light.x, -light.y, light.z));
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  compareWithReference(got, 0.0);
  // At the highlight, blue is mostly specular: white, where a tinted one would be 26/255 of it.
  const uint8_t* c = got.at(kSize / 2, kSize / 2);
  const float lambert = glm::dot(glm::vec3(0, 1, 0), -glm::normalize(light));
  const float T = 26.0f / 255.0f;
  const float tinted = ((0.1f + 0.9f * lambert) * T + T) * 255.0f;  // specular ~1 times T
  EXPECT_GT(c[2], 200) << "no white highlight";
  EXPECT_GT(c[2], tinted + 100.0f);
}

TEST_F(Render, TwoLightsAreSummed) {
  ProbeScene p;
  p.lights = {"POS/DIR 0.3, -1.0, 0.2\nTYPE DIRECTIONAL\nCOLOR 0.4, 0.2, 0.1",
              "POS/DIR -1.0, 1.5, 0.5\nTYPE POINT\nCOLOR 0.1, 0.3, 0.4"};
  p.ambientWeight = 0.15f;
  std::vector<phong::Pixels> frames;
  for (std::vector<int> lights :
       {std::vector<int>{0, 1}, std::vector<int>{0}, std::vector<int>{1}, std::vector<int>{}}) {
    p.objectLights = lights;
    expectedWarning_ = lights.size() == 2 ? "" : "lights nothing";  // a light the object lacks
    ASSERT_TRUE(load(p));
    frames.push_back(render(0.0));
    compareWithReference(frames.back(), 0.0);
  }
  // both = first + second - ambient (which each of them holds once), pixel by pixel.
  int worst = 0;
  for (size_t i = 0; i < frames[0].rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int sum = int(frames[1].rgba[i]) + int(frames[2].rgba[i]) - int(frames[3].rgba[i]);
    if (sum < 250) worst = std::max(worst, std::abs(int(frames[0].rgba[i]) - sum));
  }
  EXPECT_LE(worst, 3);
}

TEST_F(Render, TextureAlphaPassesThrough) {
  ProbeScene p;
  p.lights = {kSun};
  p.texel = {200, 180, 160, 128};
  p.half = 2.0f;  // the frame's corners show the background
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  compareWithReference(got, 0.0);
  const glm::ivec2 c = pixelOf({0.0f, 0.0f, 0.0f});
  EXPECT_EQ(got.at(c.x, c.y)[3], 128);
  EXPECT_EQ(got.at(0, 0)[3], 255) << "the background is opaque";
}

// Rows come back top first: looking level at the plane's far edge, the top of the frame is the
// clear colour and the bottom is the plane.
TEST_F(Render, TopRowIsTheTopOfThePicture) {
  ProbeScene p;
  p.lights = {kSun};
  p.camera = {0.0f, 1.0f, 5.0f};
  p.target = {0.0f, 1.0f, 0.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  const uint8_t* top = got.at(kSize / 2, 0);
  const uint8_t* bottom = got.at(kSize / 2, kSize - 1);
  EXPECT_NEAR(top[0], phong::kClearColour.r * 255, 1);
  EXPECT_NEAR(top[1], phong::kClearColour.g * 255, 1);
  EXPECT_NEAR(top[2], phong::kClearColour.b * 255, 1);
  EXPECT_GT(bottom[0], 200) << "the bottom row should be the lit white plane";
}

// ---- The shader interface ------------------------------------------------------------------

// A GLSL ES 1.00 shader written as the course does, with the alias names (u_MVP, u_camPos,
// u_texture, u_ambientColor, ...) and float light types: it reproduces the model too.
const char* kCourseVs = R"(attribute vec3 a_posL;
attribute vec3 a_norm;
attribute vec2 a_uv;
uniform mat4 u_MVP;
uniform mat4 u_W;
varying vec3 v_posW;
varying vec3 v_normW;
varying vec2 v_uv;
void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = (u_W * vec4(a_norm, 0.0)).xyz;
  v_uv = a_uv;
  gl_Position = u_MVP * vec4(a_posL, 1.0);
}
)";

const char* kCourseFs = R"(precision highp float;
varying vec3 v_posW;
varying vec3 v_normW;
varying vec2 v_uv;
uniform sampler2D u_texture;
uniform vec3 u_camPos;
uniform vec3 u_ambientColor;
uniform float u_ambientWeight;
uniform float u_specularPower;
uniform float u_numLights;
uniform float u_light_type[10];
uniform vec3 u_pos_dir[10];
uniform vec3 u_color[10];
void main() {
  vec3 N = normalize(v_normW);
  vec3 V = normalize(u_camPos - v_posW);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < 10; i++) {
    if (float(i) >= u_numLights) break;
    vec3 L = u_light_type[i] < 0.5 ? normalize(u_pos_dir[i]) : normalize(v_posW - u_pos_dir[i]);
    float lambert = dot(N, -L);
    if (lambert > 0.0) {
      diffuse += u_color[i] * lambert;
      specular += u_color[i] * pow(max(dot(reflect(L, N), V), 0.0), u_specularPower);
    }
  }
  vec4 T = texture2D(u_texture, v_uv);
  gl_FragColor = vec4((u_ambientColor * u_ambientWeight + diffuse * (1.0 - u_ambientWeight)) * T.rgb + specular, T.a);
}
)";

TEST_F(Render, CourseShaderWithAliasNames) {
  writeFile(dir_.path() / "course.vs", kCourseVs);
  writeFile(dir_.path() / "course.fs", kCourseFs);
  ProbeScene p;
  p.vs = "course.vs";
  p.fs = "course.fs";
  p.lights = {"POS/DIR 0.3, -1.0, 0.2\nTYPE DIRECTIONAL\nCOLOR 0.5, 0.4, 0.3",
              "POS/DIR -1.0, 1.5, 0.5\nTYPE POINT\nCOLOR 0.2, 0.3, 0.4"};
  p.texel = {230, 200, 150, 255};
  ASSERT_TRUE(load(p));
  compareWithReference(render(0.0), 0.0);
}

TEST_F(Render, Glsl100ShaderWithTwelveLightsGetsTheFirstTenAndAWarning) {
  writeFile(dir_.path() / "course.vs", kCourseVs);
  writeFile(dir_.path() / "course.fs", kCourseFs);
  ProbeScene p;
  p.vs = "course.vs";
  p.fs = "course.fs";
  p.specularPower = 8.0f;
  // Ten dim lights from above, then two bright red ones a dropped light would show.
  for (int i = 0; i < 10; ++i)
    p.lights.push_back("POS/DIR 0.0, -1.0, 0.0\nTYPE DIRECTIONAL\nCOLOR 0.05, 0.05, 0.05");
  for (int i = 0; i < 2; ++i)
    p.lights.push_back("POS/DIR 0.0, -1.0, 0.0\nTYPE DIRECTIONAL\nCOLOR 1.0, 0.0, 0.0");
  expectedWarning_ = "object 0 lists 12 lights, but its shader (course.vs + course.fs, GLSL ES "
                     "1.00) takes at most 10: it is lit by the first 10";
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render(0.0);
  std::vector<phong::LightState> firstTen = lightsOf(0, 0.0);
  firstTen.resize(10);
  PixelTally tally{kTolerance};
  for (int y = 0; y < kSize; y += 3)
    for (int x = 0; x < kSize; x += 3)
      if (const std::optional<glm::vec3> at = fragmentAt(x, y)) {
        const phong::Fragment f{*at, {0.0f, 1.0f, 0.0f}, p.texelColour()};
        tally.add(x, y, got.at(x, y), phong::toPixel(phong::shade(f, surroundingsOf(0), firstTen)),
                  *at);
      }
  EXPECT_EQ(tally.bad, 0) << tally.summary();
  EXPECT_GT(tally.checked, 100);
}

TEST_F(Render, EngineShaderTakesMoreThanSixteenLights) {
  ProbeScene p;
  for (int i = 0; i < 16; ++i)
    p.lights.push_back("POS/DIR 0.0, -1.0, 0.0\nTYPE DIRECTIONAL\nCOLOR 0.05, 0.05, 0.05");
  p.specularPower = 8.0f;
  ASSERT_TRUE(load(p));
  EXPECT_EQ(renderer_->lightPlan(0)->path, phong::LightPath::Specialised);
  compareWithReference(render(0.0), 0.0);
  p.lights.push_back("POS/DIR 0.5, 0.8, 0.2\nTYPE POINT\nCOLOR 0.6, 0.3, 0.1");
  ASSERT_TRUE(load(p));
  EXPECT_EQ(renderer_->lightPlan(0)->path, phong::LightPath::Clustered);
  compareWithReference(render(0.0), 0.0);
}

TEST_F(Render, UnknownUniformIsAWarningNamingIt) {
  std::string fs = readFile(kEngineShaders / "phong.fs");
  const std::string anchor = "out vec4 o_color;";
  ASSERT_NE(fs.find(anchor), std::string::npos);
  fs.replace(fs.find(anchor), anchor.size(), anchor + "\nuniform float u_glow;");
  fs.replace(fs.find("T.a);"), 5, "T.a * u_glow);");
  writeFile(dir_.path() / "glow.fs", fs);
  const int line =
      1 + static_cast<int>(std::count(
              fs.begin(), fs.begin() + static_cast<long>(fs.find("uniform float u_glow")), '\n'));
  ProbeScene p;
  p.fs = "glow.fs";
  p.lights = {kSun};
  std::string messages;
  scene_ = loadProbe(writeProbe(dir_.path(), p), messages);
  ASSERT_TRUE(scene_) << messages;
  phong::Diagnostics d;
  EXPECT_TRUE(phong::Renderer::create(*scene_, d)) << phong::format(d);
  EXPECT_EQ(d.errorCount(), 0u);
  ASSERT_EQ(d.warningCount(), 1u) << phong::format(d);
  const std::string text = phong::format(d);
  EXPECT_NE(text.find("glow.fs:" + std::to_string(line) + ":15: warning: uniform 'u_glow'"),
            std::string::npos)
      << text;
}

TEST(RenderShaderLog, MesaInfoLogMapsToTheShaderFile) {
  phong::Diagnostics d;
  phong::reportInfoLog("0:3(7): error: `foo' undeclared\n0:1(1): warning: unused\n", "dir/phong.fs",
                       "void main() {\n  float x;\n  x = foo;\n}\n", true, d);
  ASSERT_EQ(d.items().size(), 2u);
  EXPECT_EQ(phong::format(d.items()[0]).substr(0, 42),
            "dir/phong.fs:3:7: error: `foo' undeclared\n");
  EXPECT_EQ(d.items()[0].excerpt, "  x = foo;");
  EXPECT_EQ(d.items()[1].severity, phong::Severity::Warning);
  phong::Diagnostics other;
  phong::reportInfoLog("ERROR: 0:2: 'x' : redefinition\n", "a.vs", "a\nb\n", true, other);
  ASSERT_EQ(other.items().size(), 1u);
  EXPECT_EQ(other.items()[0].line, 2);
  EXPECT_EQ(other.items()[0].message, "'x' : redefinition");
}

TEST(RenderShaderLog, VersionDirective) {
  EXPECT_FALSE(
      phong::isGlsl100("// comment\n/* block\n comment */\n#version 300 es\nvoid main(){}"));
  EXPECT_TRUE(phong::isGlsl100("precision mediump float;\nvoid main(){}"));
  EXPECT_TRUE(phong::isGlsl100("#version 100\nvoid main(){}"));
}

// ---- The phong binary ----------------------------------------------------------------------

CommandResult runPhong(const std::string& args) {
  return runCommand(shellQuote(PHONG_BINARY) + " " + args);
}

class RenderCommand : public ::testing::Test {
 protected:
  TempDir dir_;
};

TEST_F(RenderCommand, WritesAPngTopRowFirst) {
  ProbeScene p;
  p.lights = {kSun};
  p.camera = {0.0f, 1.0f, 5.0f};
  p.target = {0.0f, 1.0f, 0.0f};
  const fs::path sm = writeProbe(dir_.path(), p);
  const fs::path png = dir_.path() / "out" / "frame.png";
  const CommandResult r =
      runPhong("render '" + sm.string() + "' -o '" + png.string() + "' --size 40x30");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string error;
  const phong::Pixels got = phong::readPng(png, error);
  ASSERT_EQ(got.width, 40) << error;
  ASSERT_EQ(got.height, 30);
  EXPECT_NEAR(got.at(20, 0)[2], phong::kClearColour.b * 255, 1);
  EXPECT_GT(got.at(20, 29)[0], 200);
}

TEST_F(RenderCommand, FramesWriteASequence) {
  ProbeScene p;
  p.lights = {
      "POS/DIR 0.0, 1.0, 0.0\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nMOVING CIRCLE\nRADIUS 1.5\nSPEED "
      "40.0"};
  const fs::path sm = writeProbe(dir_.path(), p);
  const CommandResult r =
      runPhong("render '" + sm.string() + "' --size 16x16 --frames 0:1:0.5 -o '" +
               (dir_.path() / "seq" / "f_%04d.png").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(fs::exists(dir_.path() / "seq" / ("f_000" + std::to_string(i) + ".png")));
  EXPECT_NE(r.output.find("frame 1/3 t=0.50 -> "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_.path() / "seq" / "f_0003.png"));
}

// `text` with `statement` turned into a syntax error, and the line it stands on.
std::pair<std::string, int> breakStatement(std::string text, const std::string& statement) {
  const size_t at = text.find(statement);
  if (at == std::string::npos) return {text, 0};
  text.replace(at, statement.size(), statement.substr(0, statement.size() - 1) + " +;");
  return {text, 1 + static_cast<int>(std::count(text.begin(), text.begin() + long(at), '\n'))};
}

TEST_F(RenderCommand, ShaderSyntaxErrorNamesFileAndLine) {
  const auto [fs, line] =
      breakStatement(readFile(kEngineShaders / "phong.fs"), "vec3 N = normalize(v_normW);");
  ASSERT_GT(line, 0);
  writeFile(dir_.path() / "broken.fs", fs);
  ProbeScene p;
  p.fs = "broken.fs";
  p.lights = {kSun};
  const fs::path sm = writeProbe(dir_.path(), p);
  const CommandResult r =
      runPhong("render '" + sm.string() + "' -o '" + (dir_.path() / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_TRUE(r.lineHas({"broken.fs:" + std::to_string(line) + ":", "error"})) << r.output;
  EXPECT_FALSE(fs::exists(dir_.path() / "x.png"));
}

// phong.fs includes lighting.fs.glsl: a copy beside it is found first, and the compiler's
// message names that file and its own line.
TEST_F(RenderCommand, ErrorInAnIncludedFileNamesThatFile) {
  const auto [glsl, line] =
      breakStatement(readFile(kEngineShaders / "lighting.fs.glsl"), "float scale = 1.0;");
  ASSERT_GT(line, 0);
  writeFile(dir_.path() / "lighting.fs.glsl", glsl);
  writeFile(dir_.path() / "mine.fs", readFile(kEngineShaders / "phong.fs"));
  ProbeScene p;
  p.fs = "mine.fs";
  p.lights = {kSun};
  const fs::path sm = writeProbe(dir_.path(), p);
  const CommandResult r =
      runPhong("render '" + sm.string() + "' -o '" + (dir_.path() / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  const std::string place =
      (dir_.path() / "lighting.fs.glsl").string() + ":" + std::to_string(line) + ":";
  EXPECT_TRUE(r.lineHas({place, "error"})) << r.output;
  EXPECT_TRUE(r.has("float scale = 1.0 +;")) << "the excerpt is the included file's line\n"
                                             << r.output;
}

TEST_F(RenderCommand, ExitCodes) {
  ProbeScene p;
  p.lights = {kSun};
  const fs::path sm = writeProbe(dir_.path(), p);
  const std::string out = " -o '" + (dir_.path() / "x.png").string() + "'";
  EXPECT_EQ(runPhong("render '" + sm.string() + "'" + out + " --size 0x10").exitCode, 1);
  EXPECT_EQ(runPhong("render '" + sm.string() + "'" + out + " --size wide").exitCode, 1);
  EXPECT_EQ(runPhong("render '" + sm.string() + "'").exitCode, 1) << "-o is required";
  EXPECT_EQ(runPhong("render '" + sm.string() + "'" + out + " --frames 0:1").exitCode, 1);
  EXPECT_EQ(runPhong("render '" + sm.string() + "' --frames 0:1:0.5 -o '" +
                     (dir_.path() / "no_number.png").string() + "'")
                .exitCode,
            1);
  EXPECT_EQ(
      runPhong("render '" + (dir_.path() / "missing" / "SM.txt").string() + "'" + out).exitCode, 2);
  EXPECT_FALSE(fs::exists(dir_.path() / "x.png"));
}

TEST_F(RenderCommand, DefaultScene) {
  const fs::path png = dir_.path() / "default.png";
  const CommandResult r = runPhong("render --size 96x72 -o '" + png.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  std::string error;
  const phong::Pixels got = phong::readPng(png, error);
  ASSERT_EQ(got.width, 96) << error;
  EXPECT_GT(got.at(48, 0)[2], got.at(48, 0)[0] + 30) << "the sky box's blue is at the top";
  EXPECT_GT(got.at(48, 71)[0] + got.at(48, 71)[1], 100) << "the lit ground is at the bottom";
}

// The renderer compiles one program per light signature of a marked shader's objects. A whole
// SPECULAR_POWER is part of the signature only where the program reads the power (phong raises
// it by multiplications); paint has no specular term, so two paint objects that differ only in
// SPECULAR_POWER share one program.
TEST_F(Render, SpecularPowerSplitsProgramsOnlyWhereTheShaderUsesIt) {
  for (const auto& [shader, programs] : {std::pair{"phong", 2u}, std::pair{"paint", 1u}}) {
    SCOPED_TRACE(shader);
    ProbeScene p;
    p.lights = {kSun};
    p.vs = std::string(shader) + ".vs";
    p.fs = std::string(shader) + ".fs";
    p.specularPower = 8.0f;
    std::string messages;
    scene_ = loadProbe(writeProbe(dir_.path(), p), messages);
    ASSERT_TRUE(scene_) << messages;
    ASSERT_EQ(scene_->objects.size(), 1u);
    phong::Object twin = scene_->objects[0];
    twin.head.id = 1;
    twin.specularPower = 20.0f;
    scene_->objects.push_back(twin);
    phong::Diagnostics d;
    std::optional<phong::Renderer> r = phong::Renderer::create(*scene_, d);
    ASSERT_TRUE(r) << phong::format(d);
    EXPECT_EQ(d.warningCount(), 0u) << phong::format(d);
    EXPECT_EQ(r->variantCount(), programs);
  }
}

}  // namespace
