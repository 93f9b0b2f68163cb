// Probes of the effect shaders (shaders/fire.*, shaders/normalmap.*): small scenes of quads
// rendered headless, their pixels compared with src/shading (effects.h, shading.h) within 2/255.
// Each pixel's fragment is found by casting the camera ray through the pixel's centre onto the
// object's quad. Textures are made here and sampled NEAREST, so a texel is exact; pixels whose
// lookups fall within a hair of a texel edge are left out (either texel is right there).
//
// PHONG_EFFECTS_PICTURES=dir also writes the picture tests' frames there as PNGs.
#include "shading/effects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_precision.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formats/writers.h"
#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "probe.h"
#include "scene/scene.h"
#include "shading/shading.h"

namespace fs = std::filesystem;

namespace {

constexpr float kTolerance = 2.0f;  // of 255

using namespace phong::test;

// ---- Images and meshes --------------------------------------------------------------------

// An RGBA image, texel (x, y) from `at`; row 0 is v = 0 (rows bottom-up, as the TGA loader gives).
phong::Image makeImage(int w, int h, const std::function<glm::u8vec4(int x, int y)>& at) {
  phong::Image img{w, h, 4, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::u8vec4 c = at(x, y);
      img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b, c.a});
    }
  return img;
}

uint8_t byteOf(float unit) {  // 0..1 to 0..255
  return static_cast<uint8_t>(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f));
}

// A normal map texel for a tangent-space normal.
glm::u8vec4 encodeNormal(glm::vec3 n) {
  n = glm::normalize(n);
  return {byteOf(n.x * 0.5f + 0.5f), byteOf(n.y * 0.5f + 0.5f), byteOf(n.z * 0.5f + 0.5f), 255};
}

// The rotation by `lean` radians about (1, 0.6, 0): off every axis of the model.
glm::mat3 leanOf(float lean) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), lean, glm::vec3(1.0f, 0.6f, 0.0f)));
}

// The quad z = 0 from -half to +half in X and Y, facing +Z: u along +X, v along +Y, so the
// tangent (d pos / du) is +X and the binormal (d pos / dv) +Y, as tools/make_assets.cpp has them;
// then the whole mesh turned by `lean` (leanOf) (so that its frame is off the model's axes).
phong::NfgMesh quadMesh(float half, float lean) {
  const glm::mat3 r = leanOf(lean);
  phong::NfgMesh m;
  const float xy[4][2] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (const auto& c : xy) {
    phong::NfgVertex v;
    v.pos = r * glm::vec3(c[0], c[1], 0.0f);
    v.norm = r * glm::vec3(0.0f, 0.0f, 1.0f);
    v.tgt = r * glm::vec3(1.0f, 0.0f, 0.0f);
    v.binorm = r * glm::vec3(0.0f, 1.0f, 0.0f);
    v.uv = {c[0] > 0 ? 1.0f : 0.0f, c[1] > 0 ? 1.0f : 0.0f};
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// ---- Scenes --------------------------------------------------------------------------------

struct TextureDesc {
  phong::Image image;
  phong::Wrap wrap = phong::Wrap::Repeat;
  std::string filter = "NEAREST NEAREST";
};

struct QuadObject {
  float half = 1.0f;
  float lean = 0.0f;          // the mesh's own turn (leanOf, quadMesh)
  std::vector<int> textures;  // into EffectScene::textures, in unit order
  std::string vs, fs;
  std::string states = "STATES 2\nSTATE CULLING\nSTATE DEPTH_TEST\n";
  std::vector<int> lights;
  std::vector<std::string> parameters;  // specific parameter lines, "FIRE_DMAX 0.2"
  glm::vec3 position{0.0f}, rotation{0.0f}, scale{1.0f};
  float specularPower = 10.0f;
};

QuadObject fireQuad(std::vector<int> textures, float dMax) {
  QuadObject o;
  o.textures = std::move(textures);
  o.vs = "fire.vs";
  o.fs = "fire.fs";
  o.states = "STATES 2\nSTATE DEPTH_TEST\nSTATE BLEND\n";
  std::ostringstream p;
  p << "FIRE_DMAX " << dMax;
  o.parameters = {p.str()};
  return o;
}

QuadObject normalMapQuad(std::vector<int> textures, std::vector<int> lights) {
  QuadObject o;
  o.textures = std::move(textures);
  o.vs = "normalmap.vs";
  o.fs = "normalmap.fs";
  o.lights = std::move(lights);
  return o;
}

struct EffectScene {
  std::vector<TextureDesc> textures;
  std::vector<QuadObject> objects;  // drawn in this order
  std::vector<std::string> lights;  // each light's lines after its ID
  glm::vec3 ambientColor{1.0f};
  float ambientWeight = 0.2f;
  glm::vec3 camera{0.0f, 0.0f, 2.5f}, target{0.0f};
  float fovY = 0.9f;
  std::optional<phong::Fog> fog;
};

// Writes the scene's meshes, textures, RM.txt and SM.txt into `dir`; returns the SM.txt.
fs::path writeScene(const fs::path& dir, const EffectScene& s) {
  std::ostringstream rm, sm;
  rm << "#Models: " << s.objects.size() << "\n";
  for (size_t i = 0; i < s.objects.size(); ++i) {
    writeFile(dir / ("quad" + std::to_string(i) + ".nfg"),
              phong::writeNfg(quadMesh(s.objects[i].half, s.objects[i].lean)));
    rm << "ID " << i << "\nFILE quad" << i << ".nfg\n";
  }
  rm << "#2D Textures: " << s.textures.size() << "\n";
  for (size_t i = 0; i < s.textures.size(); ++i) {
    writeImage(dir / ("tex" + std::to_string(i) + ".tga"), s.textures[i].image);
    const phong::Wrap w = s.textures[i].wrap;
    rm << "ID " << i << "\nFILE tex" << i << ".tga\nWRAP "
       << (w == phong::Wrap::Repeat  ? "REPEAT"
           : w == phong::Wrap::Clamp ? "CLAMP"
                                     : "MIRROR")
       << "\nFILTER " << s.textures[i].filter << "\n";
  }
  rm << "#Shaders: " << s.objects.size() << "\n";
  for (size_t i = 0; i < s.objects.size(); ++i)
    rm << "ID " << i << "\nVS " << s.objects[i].vs << "\nFS " << s.objects[i].fs << "\n"
       << s.objects[i].states;
  writeFile(dir / "RM.txt", rm.str());

  sm << "#Objects: " << s.objects.size() << "\n";
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const QuadObject& o = s.objects[i];
    sm << "ID " << i << "\nMODEL " << i << "\nNUM_TEXTURES " << o.textures.size() << "\n";
    for (int t : o.textures) sm << "TEXTURE " << t << "\n";
    sm << "NUM_CUBE_TEXTURES 0\nSHADER " << i << "\nNUM_LIGHTS " << o.lights.size() << "\n";
    for (int l : o.lights) sm << "LIGHT " << l << "\n";
    sm << "NUM_SPECIFIC_PARAMETER " << o.parameters.size() + 1 << "\nSPECULAR_POWER "
       << o.specularPower << "\n";
    for (const std::string& p : o.parameters) sm << p << "\n";
    sm << "POSITION " << vec(o.position) << "\nROTATION " << vec(o.rotation) << "\nSCALE "
       << vec(o.scale) << "\nTILING_FACTOR 1.0\n\n";
  }
  writeLightsBlock(sm, s.ambientColor, s.ambientWeight, s.lights);
  writeCameraBlock(sm, s.fovY, s.camera, s.target);
  if (s.fog) writeFogBlock(sm, *s.fog);
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

// Where a camera ray meets one of the quads.
struct Hit {
  glm::vec3 world{0.0f};
  glm::vec2 uv{0.0f};
  float distance = 0.0f;  // from the camera
};

// True when `uv` lies within a hair of an edge between texels of `image`.
bool nearTexelEdge(glm::vec2 uv, const phong::Image& image) {
  constexpr float kHair = 0.03f;  // of a texel
  for (float c : {uv.x * static_cast<float>(image.width), uv.y * static_cast<float>(image.height)})
    if (std::abs(c - std::round(c)) < kHair) return true;
  return false;
}

// ---- The fixture ---------------------------------------------------------------------------

class Effects : public HeadlessScene {
 protected:
  Effects() : HeadlessScene(64, "effect probe") {}

  // Loads and uploads the scene; a failure, or any warning, is a test failure with the messages.
  ::testing::AssertionResult load(const EffectScene& s) {
    ::testing::AssertionResult loaded = loadAndUpload(writeScene(dir_.path(), s));
    if (loaded) desc_ = s;
    return loaded;
  }

  // Where the ray through pixel (x, y)'s centre (row 0 at the top) meets object `index`'s quad,
  // clear of its edges.
  std::optional<Hit> hit(size_t index, int x, int y) const {
    const PixelRay ray = pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    const glm::vec3 from = ray.from, dir = ray.to - ray.from;
    const glm::mat4 world = scene_->objects.at(index).world();
    const glm::vec3 origin(world[3]);
    const glm::mat3 lean = leanOf(desc_.objects.at(index).lean);
    const glm::vec3 normal =
        glm::inverseTranspose(glm::mat3(world)) * (lean * glm::vec3(0.0f, 0.0f, 1.0f));
    const float along = glm::dot(dir, normal);
    if (std::abs(along) < 1e-6f) return std::nullopt;
    const float s = glm::dot(origin - from, normal) / along;
    if (s <= 0.0f) return std::nullopt;
    Hit h;
    h.world = from + s * dir;
    const glm::vec3 local =
        glm::transpose(lean) * glm::vec3(glm::inverse(world) * glm::vec4(h.world, 1.0f));
    const float half = desc_.objects.at(index).half;
    const float margin = half * 0.98f;  // a pixel on the edge is part quad, part background
    if (std::abs(local.x) > margin || std::abs(local.y) > margin) return std::nullopt;
    h.uv = (glm::vec2(local) / half + 1.0f) * 0.5f;
    h.distance = glm::distance(scene_->camera.position, h.world);
    return h;
  }

  // The pixel of object `index`'s quad at uv.
  glm::ivec2 pixelOfUv(size_t index, glm::vec2 uv) const {
    const QuadObject& q = desc_.objects.at(index);
    const glm::vec3 local = leanOf(q.lean) * glm::vec3((uv * 2.0f - 1.0f) * q.half, 0.0f);
    return pixelOf(glm::vec3(scene_->objects.at(index).world() * glm::vec4(local, 1.0f)));
  }

  // Object `index`'s tangent frame in world space.
  phong::TangentFrame frameOf(size_t index) const {
    const glm::mat3 lean = leanOf(desc_.objects.at(index).lean);
    const phong::TangentFrame local{lean[0], lean[1], lean[2]};
    return phong::worldFrame(scene_->objects.at(index).world(), local);
  }

  const phong::Image& image(int texture) const {
    return desc_.textures.at(static_cast<size_t>(texture)).image;
  }
  phong::Sample2D sampler(int texture) const {
    const TextureDesc& t = desc_.textures.at(static_cast<size_t>(texture));
    return [&t](glm::vec2 uv) { return phong::sampleNearest(t.image, uv, t.wrap); };
  }
  // The scene's fog; without one, fog that starts far beyond anything drawn, as the renderer has.
  phong::Fog fog() const {
    return scene_->fog.value_or(phong::Fog{phong::kClearColour, 100000.0f, 1.0f});
  }

  // The fire's colour at `h` (0..1, before blending), or nothing where a lookup is on a texel
  // edge. Object `index` is drawn with fire.fs.
  std::optional<glm::vec4> fireColour(size_t index, const Hit& h, double t) const {
    const phong::Object& o = scene_->objects.at(index);
    const int colour = o.textures.at(0), disp = o.textures.at(1), mask = o.textures.at(2);
    const auto it = o.parameters.find("FIRE_DMAX");
    const float dMax = it == o.parameters.end() ? 0.1f : it->second;
    const float time = static_cast<float>(t);
    const glm::vec2 at = phong::fireDisplacementUv(h.uv, time);
    if (nearTexelEdge(at, image(disp)) || nearTexelEdge(h.uv, image(mask))) return std::nullopt;
    const glm::vec2 offset = phong::fireOffset(glm::vec2(sampler(disp)(at)), dMax);
    if (nearTexelEdge(h.uv + offset, image(colour))) return std::nullopt;
    const glm::vec4 texel =
        phong::fireTexel(h.uv, time, dMax, sampler(colour), sampler(disp), sampler(mask));
    return glm::clamp(phong::fogged(texel, fog(), h.distance), 0.0f, 1.0f);
  }

  // The lit colour (0..1) of object `index`, drawn with normalmap.fs, at `h`; with `flat`, lit
  // with the mesh's own normal instead of the map's (as phong.fs lights it).
  std::optional<glm::vec4> normalMapped(size_t index, const Hit& h, double t,
                                        bool flat = false) const {
    const phong::Object& o = scene_->objects.at(index);
    const int colour = o.textures.at(0), normals = o.textures.at(1);
    if (nearTexelEdge(h.uv, image(colour)) || nearTexelEdge(h.uv, image(normals)))
      return std::nullopt;
    const phong::TangentFrame frame = frameOf(index);
    phong::Fragment f{
        h.world,
        flat ? frame.normal : phong::normalMapNormal(frame, glm::vec3(sampler(normals)(h.uv))),
        sampler(colour)(h.uv)};
    return glm::clamp(phong::fogged(phong::shade(f, surroundingsOf(index), lightsOf(index, t)),
                                    fog(), h.distance),
                      0.0f, 1.0f);
  }

  // Compares every `step`-th pixel with `expected` (0..1; nothing: not checked); returns how many
  // were checked.
  using Expected = std::function<std::optional<glm::vec4>(int x, int y)>;
  int compare(const phong::Pixels& got, const Expected& expected, const std::string& what,
              int step = 1) {
    PixelTally tally{kTolerance};
    for (int y = 0; y < size_; y += step)
      for (int x = 0; x < size_; x += step)
        if (const std::optional<glm::vec4> want = expected(x, y))
          tally.add(x, y, got.at(x, y), *want * 255.0f);
    const int checked = tally.checked;
    EXPECT_EQ(tally.bad, 0) << what << ": " << tally.summary();
    EXPECT_GT(checked, size_ * size_ / 4) << what << ": too few pixels checked";
    return checked;
  }

  // Object `fire` drawn with fire.fs over the clear colour or over object `background` (unlit,
  // one flat texture), blended as GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
  Expected fireOver(size_t fire, std::optional<size_t> background, double t) const {
    return [this, fire, background, t](int x, int y) -> std::optional<glm::vec4> {
      const std::optional<Hit> h = hit(fire, x, y);
      if (!h) return std::nullopt;
      glm::vec4 under(phong::kClearColour, 1.0f);
      if (background) {
        if (!hit(*background, x, y)) return std::nullopt;
        const int t0 = scene_->objects.at(*background).textures.at(0);
        under = sampler(t0)(glm::vec2(0.5f));
      }
      const std::optional<glm::vec4> src = fireColour(fire, *h, t);
      if (!src) return std::nullopt;
      const float a = src->a;
      return glm::vec4(glm::vec3(*src) * a + glm::vec3(under) * (1.0f - a),
                       a * a + under.a * (1.0f - a));
    };
  }

  Expected normalMapOf(size_t index, double t) const {
    return [this, index, t](int x, int y) -> std::optional<glm::vec4> {
      const std::optional<Hit> h = hit(index, x, y);
      if (!h) return std::nullopt;
      return normalMapped(index, *h, t);
    };
  }

  // Writes `p` as PHONG_EFFECTS_PICTURES/name.png when that is set.
  static void keepPicture(const phong::Pixels& p, const std::string& name) {
    const char* dir = std::getenv("PHONG_EFFECTS_PICTURES");
    if (!dir) return;
    std::string error;
    fs::create_directories(dir);
    EXPECT_TRUE(phong::writePng(fs::path(dir) / (name + ".png"), p, error)) << error;
  }

  EffectScene desc_;
};

// An 8 x 8 fire colour with a texel of its own everywhere: r = 16 + 32 i, g = 16 + 32 j.
phong::Image colourGrid() {
  return makeImage(8, 8,
                   [](int i, int j) { return glm::u8vec4(16 + 32 * i, 16 + 32 * j, 60, 255); });
}

// ---- Fire ----------------------------------------------------------------------------------

// The displacement map's rows, from v = 0: each moves the colour lookup one texel of the 8 x 8
// grid (FIRE_DMAX 0.125) right, up, left, down. With u_time the map scrolls one row per 0.25 s.
TEST_F(Effects, FireDisplacementScrollsWithTime) {
  EffectScene s;
  s.textures = {{colourGrid()},
                {makeImage(4, 4,
                           [](int, int j) {
                             const glm::u8vec2 rg[4] = {{255, 128}, {128, 255}, {0, 128}, {128, 0}};
                             return glm::u8vec4(rg[j].x, rg[j].y, 0, 255);
                           })},
                {flatImage({255, 255, 255, 255})}};
  s.objects = {fireQuad({0, 1, 2}, 0.125f)};
  ASSERT_TRUE(load(s));
  std::vector<phong::Pixels> frames;
  for (double t : {0.0, 0.25, 0.1, 1.0}) {
    frames.push_back(render(t));
    compare(frames.back(), fireOver(0, std::nullopt, t), "t = " + std::to_string(t));
  }
  // The texel (2, 0) at t = 0 reads the first row (one right): texel (3, 0).
  const glm::ivec2 p = pixelOfUv(0, {2.5f / 8.0f, 0.5f / 8.0f});
  EXPECT_NEAR(frames[0].at(p.x, p.y)[0], 16 + 32 * 3, 1);
  EXPECT_NEAR(frames[0].at(p.x, p.y)[1], 16, 1);
  // At t = 0.25 the same place reads the second row (one up): texel (2, 1).
  EXPECT_NEAR(frames[1].at(p.x, p.y)[0], 16 + 32 * 2, 1);
  EXPECT_NEAR(frames[1].at(p.x, p.y)[1], 16 + 32, 1);
  // The map scrolls: the frames differ at most pixels; one second later it has come round.
  int differ = 0, same = 0, quad = 0;
  for (int y = 0; y < size_; ++y)
    for (int x = 0; x < size_; ++x) {
      if (!hit(0, x, y)) continue;
      ++quad;
      if (std::abs(frames[0].at(x, y)[0] - frames[1].at(x, y)[0]) +
              std::abs(frames[0].at(x, y)[1] - frames[1].at(x, y)[1]) >
          20)
        ++differ;
      if (std::abs(frames[0].at(x, y)[0] - frames[3].at(x, y)[0]) <= 1) ++same;
    }
  EXPECT_GT(differ, quad * 3 / 4) << "of " << quad;
  EXPECT_GT(same, quad * 9 / 10) << "of " << quad;
}

// A displacement map of (255, 0) everywhere moves the lookup by (+FIRE_DMAX, -FIRE_DMAX).
TEST_F(Effects, FireDmaxScalesTheOffset) {
  EffectScene s;
  s.textures = {{colourGrid()}, {flatImage({255, 0, 0, 255})}, {flatImage({255, 255, 255, 255})}};
  const glm::vec2 uv(3.5f / 8.0f, 4.5f / 8.0f);  // texel (3, 4)
  struct Case {
    std::optional<float> dMax;
    int i, j;  // the texel read at uv
  };
  // No FIRE_DMAX: the default 0.1, right and down 0.8 of a texel, to texel (4, 3).
  for (const Case& c : {Case{0.0f, 3, 4}, Case{0.25f, 5, 2}, Case{std::nullopt, 4, 3}}) {
    SCOPED_TRACE(c.dMax ? "FIRE_DMAX " + std::to_string(*c.dMax) : "no FIRE_DMAX");
    s.objects = {fireQuad({0, 1, 2}, c.dMax.value_or(0.0f))};
    if (!c.dMax) s.objects[0].parameters.clear();
    ASSERT_TRUE(load(s));
    const phong::Pixels got = render(0.5);
    compare(got, fireOver(0, std::nullopt, 0.5), "the fire");
    const glm::ivec2 p = pixelOfUv(0, uv);
    EXPECT_NEAR(got.at(p.x, p.y)[0], 16 + 32 * c.i, 1);
    EXPECT_NEAR(got.at(p.x, p.y)[1], 16 + 32 * c.j, 1);
  }
}

// The mask (read where the fragment is, not displaced) times the colour's alpha blends the fire
// over an unlit backdrop: where the mask is 0 the backdrop shows unchanged.
TEST_F(Effects, FireAlphaMaskBlendsOverTheBackground) {
  EffectScene s;
  s.textures = {
      // A checker of alpha 255 and 153 in the colour, displaced one texel right.
      {makeImage(8, 8,
                 [](int i, int j) {
                   return glm::u8vec4(16 + 32 * i, 16 + 32 * j, 60, (i + j) % 2 ? 255 : 153);
                 }),
       phong::Wrap::Clamp},
      {flatImage({255, 128, 0, 255})},
      // The mask: 0 at the left, 255 at the right, in 8 columns.
      {makeImage(8, 1, [](int i, int) { return glm::u8vec4(byteOf(float(i) / 7.0f), 0, 0, 0); })},
      {flatImage({40, 160, 90, 255})}};
  QuadObject backdrop;
  backdrop.half = 3.0f;
  backdrop.position = {0.0f, 0.0f, -0.5f};
  backdrop.textures = {3};
  backdrop.vs = "unlit.vs";
  backdrop.fs = "unlit.fs";
  s.objects = {backdrop, fireQuad({0, 1, 2}, 0.125f)};  // the backdrop is drawn first
  ASSERT_TRUE(load(s));
  const phong::Pixels got = render(0.0);
  compare(got, fireOver(1, 0, 0.0), "the fire over the backdrop");
  // Mask column 0: the backdrop as it is; column 7 over a texel of alpha 255: the fire alone.
  const glm::ivec2 clear = pixelOfUv(1, {0.5f / 8.0f, 0.5f});
  EXPECT_NEAR(got.at(clear.x, clear.y)[0], 40, 1);
  EXPECT_NEAR(got.at(clear.x, clear.y)[1], 160, 1);
  EXPECT_NEAR(got.at(clear.x, clear.y)[2], 90, 1);
  // uv (7.5/8, 4.5/8) reads texel (7, 4) (the colour clamps at u = 1): alpha 255.
  const glm::ivec2 solid = pixelOfUv(1, {7.5f / 8.0f, 4.5f / 8.0f});
  EXPECT_NEAR(got.at(solid.x, solid.y)[0], 16 + 32 * 7, 1);
  EXPECT_NEAR(got.at(solid.x, solid.y)[1], 16 + 32 * 4, 1);
}

// Fog as terrain.fs has it, on a quad turned away so that the distance varies across it.
TEST_F(Effects, FireTakesTheFog) {
  EffectScene s;
  s.textures = {{colourGrid()}, {flatImage({200, 60, 0, 255})}, {flatImage({255, 0, 0, 0})}};
  s.objects = {fireQuad({0, 1, 2}, 0.1f)};
  s.objects[0].rotation = {0.0f, 0.9f, 0.0f};
  s.fog = phong::Fog{{0.7f, 0.75f, 0.8f}, 2.0f, 1.2f};
  ASSERT_TRUE(load(s));
  const phong::Pixels got = render(0.3);
  compare(got, fireOver(0, std::nullopt, 0.3), "the fogged fire", 1);
  // Turned by 0.9 about Y, the quad's +u edge is the far one: more fog, bluer.
  const glm::mat4 world = scene_->objects[0].world();
  const glm::ivec2 nearSide = pixelOf(glm::vec3(world * glm::vec4(-0.9f, 0.0f, 0.0f, 1.0f))),
                   farSide = pixelOf(glm::vec3(world * glm::vec4(0.9f, 0.0f, 0.0f, 1.0f)));
  EXPECT_GT(got.at(farSide.x, farSide.y)[2], got.at(nearSide.x, nearSide.y)[2] + 30);
}

// ---- Normal map ----------------------------------------------------------------------------

const char* kKeyLight = "POS/DIR -0.4, -0.5, -1.0\nTYPE DIRECTIONAL\nCOLOR 0.7, 0.6, 0.5";
const char* kLamp = "POS/DIR 0.8, 0.6, 1.2\nTYPE POINT\nCOLOR 0.3, 0.4, 0.5";

// A flat normal map (128, 128, 255) gives phong's picture.
TEST_F(Effects, FlatNormalMapIsPhong) {
  EffectScene s;
  s.textures = {{flatImage({230, 200, 150, 255})}, {flatImage({128, 128, 255, 255})}};
  s.lights = {kKeyLight, kLamp};
  s.camera = {0.6f, 0.4f, 2.5f};
  s.objects = {normalMapQuad({0, 1}, {0, 1})};
  ASSERT_TRUE(load(s));
  const phong::Pixels mapped = render(0.0);
  compare(mapped, normalMapOf(0, 0.0), "normalmap.fs");
  s.objects[0].vs = "phong.vs";
  s.objects[0].fs = "phong.fs";
  ASSERT_TRUE(load(s));
  const phong::Pixels phong = render(0.0);
  // phong.fs against the same reference with the mesh's normal.
  const auto flatReference = [&](int x, int y) -> std::optional<glm::vec4> {
    const std::optional<Hit> h = hit(0, x, y);
    if (!h) return std::nullopt;
    return normalMapped(0, *h, 0.0, true);
  };
  compare(phong, flatReference, "phong.fs");
  // Pixel by pixel the two pictures agree within 2/255, but for what the map's normal, tilted by
  // 1/255 from the flat one (2 * 128/255 - 1), changes in the reference (near the lamp's
  // highlight).
  int beyond = 0, within = 0, lit = 0;
  for (int y = 0; y < size_; ++y)
    for (int x = 0; x < size_; ++x) {
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(phong.at(x, y)[c] - mapped.at(x, y)[c]));
      if (d <= 2) ++within;
      if (phong.at(x, y)[0] > 120) ++lit;
      const std::optional<Hit> h = hit(0, x, y);
      if (!h || d <= 2) continue;
      const std::optional<glm::vec4> tilted = normalMapped(0, *h, 0.0),
                                     flat = normalMapped(0, *h, 0.0, true);
      if (!tilted || !flat) continue;
      const float explained = glm::length(glm::vec3(*tilted - *flat)) * 255.0f;
      if (static_cast<float>(d) > 2.0f + explained) ++beyond;
    }
  EXPECT_EQ(beyond, 0) << "pixels where phong.fs and normalmap.fs differ beyond the map's tilt";
  EXPECT_GT(within, size_ * size_ * 9 / 10);
  EXPECT_GT(lit, size_ * size_ / 4) << "the picture is too dark to prove anything";
}

// A tilted normal on a turned, unevenly scaled quad: white, no ambient, no specular, so each
// pixel is 255 * max(dot(N, -L), 0) with N the mapped normal in world space.
TEST_F(Effects, TiltedNormalMapGivesTheLambertTerm) {
  const glm::vec3 tilt(0.6f, -0.3f, 0.74f);
  EffectScene s;
  s.objects = {normalMapQuad({0, 1}, {0})};
  s.objects[0].lean = 0.5f;
  s.objects[0].rotation = {0.0f, 0.5f, 0.0f};
  s.objects[0].scale = {1.0f, 1.8f, 1.0f};
  // A light from in front, a little along u and along v.
  phong::Object placed;
  placed.rotation = s.objects[0].rotation;
  placed.scale = s.objects[0].scale;
  const glm::mat3 lean = leanOf(0.5f), world(placed.world());
  const phong::TangentFrame frame = phong::worldFrame(placed.world(), {lean[0], lean[1], lean[2]});
  const glm::vec3 light =
      -glm::normalize(0.3f * glm::normalize(frame.tangent) + 0.5f * glm::normalize(frame.binormal) +
                      glm::normalize(frame.normal));
  s.textures = {{flatImage({255, 255, 255, 255})}, {flatImage(encodeNormal(tilt))}};
  s.lights = {"POS/DIR " + vec(light) +
              "\nTYPE DIRECTIONAL\nCOLOR 1.0, 1.0, 1.0\nSPECULAR_COLOR 0.0, 0.0, 0.0"};
  s.ambientWeight = 0.0f;
  ASSERT_TRUE(load(s));
  const phong::Pixels got = render(0.0);
  ASSERT_EQ(placed.world(), scene_->objects[0].world());
  const glm::vec3 rgb = glm::vec3(encodeNormal(tilt)) / 255.0f;
  auto lambertOf = [&](const phong::TangentFrame& f) {
    return std::max(glm::dot(phong::normalMapNormal(f, rgb), -light), 0.0f);
  };
  const float lambert = lambertOf(frame);
  ASSERT_GT(lambert, 0.3f);
  // The picture tells the right frame from the flat normal, from a binormal the wrong way round,
  // and from a normal turned with the world matrix itself (the quad's frame is off its axes and
  // scaled unevenly, so that is not the normal matrix).
  ASSERT_GT(std::abs(lambert - std::max(glm::dot(glm::normalize(frame.normal), -light), 0.0f)),
            0.15f);
  ASSERT_GT(std::abs(lambert - lambertOf({frame.tangent, -frame.binormal, frame.normal})), 0.1f);
  ASSERT_GT(std::abs(lambert - lambertOf({frame.tangent, frame.binormal, world * lean[2]})), 0.05f);
  compare(
      got,
      [&](int x, int y) -> std::optional<glm::vec4> {
        if (!hit(0, x, y)) return std::nullopt;
        return glm::vec4(glm::vec3(lambert), 1.0f);
      },
      "the lambert term");
  compare(got, normalMapOf(0, 0.0), "the reference");
}

// Ridges: columns of the normal map lean alternately left (-u) and right (+u). A point light on
// the right lights the right-leaning sides, one on the left the left-leaning ones.
TEST_F(Effects, BumpsAreLitOnTheLightsSide) {
  EffectScene s;
  s.textures = {{flatImage({200, 200, 200, 255})}, {makeImage(8, 8, [](int i, int) {
                  return encodeNormal({i % 2 ? 0.6f : -0.6f, 0.0f, 0.8f});
                })}};
  s.ambientWeight = 0.1f;
  for (float side : {1.0f, -1.0f}) {
    SCOPED_TRACE(side > 0 ? "light on the right" : "light on the left");
    s.lights = {"POS/DIR " + vec({2.0f * side, 0.0f, 0.6f}) +
                "\nTYPE POINT\nCOLOR 1.0, 1.0, 1.0\nSPECULAR_COLOR 0.3, 0.3, 0.3"};
    s.objects = {normalMapQuad({0, 1}, {0})};
    ASSERT_TRUE(load(s));
    const phong::Pixels got = render(0.0);
    compare(got, normalMapOf(0, 0.0), "the ridges");
    // The mean green of the texels leaning each way.
    double sum[2] = {0, 0};
    int count[2] = {0, 0};
    for (int y = 0; y < size_; ++y)
      for (int x = 0; x < size_; ++x) {
        const std::optional<Hit> h = hit(0, x, y);
        if (!h || nearTexelEdge(h->uv, image(1))) continue;
        const int right = static_cast<int>(std::floor(h->uv.x * 8.0f)) % 2;
        sum[right] += got.at(x, y)[1];
        ++count[right];
      }
    ASSERT_GT(count[0], 100);
    ASSERT_GT(count[1], 100);
    const double left = sum[0] / count[0], right = sum[1] / count[1];
    if (side > 0)
      EXPECT_GT(right, left + 50) << "right " << right << ", left " << left;
    else
      EXPECT_GT(left, right + 50) << "right " << right << ", left " << left;
  }
}

TEST_F(Effects, NormalMapTakesTheFog) {
  EffectScene s;
  s.textures = {{colourGrid()}, {flatImage(encodeNormal({-0.3f, 0.4f, 0.87f}))}};
  s.lights = {kKeyLight, kLamp};
  s.objects = {normalMapQuad({0, 1}, {0, 1})};
  s.objects[0].rotation = {0.0f, -0.9f, 0.0f};
  s.fog = phong::Fog{{0.7f, 0.75f, 0.8f}, 2.0f, 1.2f};
  ASSERT_TRUE(load(s));
  compare(render(0.0), normalMapOf(0, 0.0), "the fogged quad");
}

// ---- Pictures ------------------------------------------------------------------------------

class EffectPictures : public Effects {
 protected:
  void SetUp() override {
    size_ = 256;
    Effects::SetUp();
  }
};

// Bricks: raised, with bevelled edges; 4 x 8 bricks over the map, every other row shifted.
// The tangent-space normal of texel (x, y) of a 128 x 128 map, and whether it is mortar.
glm::vec3 brickNormal(int x, int y, bool* mortar = nullptr) {
  constexpr int kBrickW = 32, kBrickH = 16, kBevel = 3, kJoint = 2;
  const int row = y / kBrickH;
  const int bx = (x + (row % 2) * kBrickW / 2) % kBrickW, by = y % kBrickH;
  const bool joint = bx < kJoint || by < kJoint;
  if (mortar) *mortar = joint;
  if (joint) return {0.0f, 0.0f, 1.0f};
  glm::vec3 n(0.0f, 0.0f, 1.0f);
  if (bx < kJoint + kBevel) n.x = -0.8f;
  if (bx >= kBrickW - kBevel) n.x = 0.8f;
  if (by < kJoint + kBevel) n.y = -0.8f;
  if (by >= kBrickH - kBevel) n.y = 0.8f;
  return glm::normalize(n);
}

EffectScene brickWall() {
  EffectScene s;
  s.textures = {{makeImage(128, 128,
                           [](int x, int y) {
                             bool mortar = false;
                             brickNormal(x, y, &mortar);
                             const int shade = ((x / 32) * 7 + (y / 16) * 13) % 5 * 6;
                             return mortar ? glm::u8vec4(170, 165, 155, 255)
                                           : glm::u8vec4(150 + shade, 70 + shade / 2, 50, 255);
                           }),
                 phong::Wrap::Repeat, "LINEAR LINEAR"},
                {makeImage(128, 128, [](int x, int y) { return encodeNormal(brickNormal(x, y)); }),
                 phong::Wrap::Repeat, "NEAREST NEAREST"}};
  // A point light circling in front of the wall: at (1.2, 0, 0.5) at t = 0, (-1.2, 0, 0.5) at 2.
  s.lights = {
      "POS/DIR 0.0, 0.0, 0.5\nTYPE POINT\nCOLOR 1.0, 0.95, 0.85\nSPECULAR_COLOR 0.4, 0.4, "
      "0.4\nMOVING CIRCLE\nRADIUS 1.2\nSPEED 90.0"};
  s.ambientWeight = 0.15f;
  s.objects = {normalMapQuad({0, 1}, {0})};
  s.objects[0].half = 1.2f;
  s.objects[0].specularPower = 20.0f;
  return s;
}

// The mean green of the pixels on bevels facing +u and those facing -u.
std::pair<double, double> bevelBrightness(const phong::Pixels& p,
                                          const std::function<std::optional<Hit>(int, int)>& at) {
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const std::optional<Hit> h = at(x, y);
      if (!h) continue;
      const glm::vec3 n = brickNormal(std::clamp(int(h->uv.x * 128.0f), 0, 127),
                                      std::clamp(int(h->uv.y * 128.0f), 0, 127));
      if (std::abs(n.x) < 0.3f || std::abs(n.y) > 0.1f) continue;
      const int i = n.x > 0 ? 0 : 1;
      sum[i] += p.at(x, y)[1];
      ++count[i];
    }
  return {count[0] ? sum[0] / count[0] : 0.0, count[1] ? sum[1] / count[1] : 0.0};
}

TEST_F(EffectPictures, BrickWallUnderAMovingLight) {
  ASSERT_TRUE(load(brickWall()));
  const auto at = [this](int x, int y) { return hit(0, x, y); };
  const phong::Pixels right = render(0.0), left = render(2.0);
  keepPicture(right, "bricks_light_right");
  keepPicture(left, "bricks_light_left");
  keepPicture(render(1.0), "bricks_light_front");
  const auto [rightFacingA, leftFacingA] = bevelBrightness(right, at);
  const auto [rightFacingB, leftFacingB] = bevelBrightness(left, at);
  EXPECT_GT(rightFacingA, leftFacingA + 40) << "light on the right";
  EXPECT_GT(leftFacingB, rightFacingB + 40) << "light on the left";
}

TEST_F(EffectPictures, FireInFrontOfTheWall) {
  EffectScene s = brickWall();
  s.objects[0].position.z = -0.6f;
  const int colour = static_cast<int>(s.textures.size());
  // The flame: yellow at the bottom to red at the top, fading out upwards.
  s.textures.push_back({makeImage(64, 64,
                                  [](int, int y) {
                                    const float v = float(y) / 63.0f;
                                    return glm::u8vec4(255, byteOf(0.9f - 0.75f * v),
                                                       byteOf(0.35f - 0.35f * v),
                                                       byteOf(1.0f - v * v));
                                  }),
                        phong::Wrap::Clamp, "LINEAR LINEAR"});
  // The displacement: smooth waves in r and g, tiling.
  s.textures.push_back(
      {makeImage(64, 64,
                 [](int x, int y) {
                   const float a = 6.2831853f * float(x) / 64.0f, b = 6.2831853f * float(y) / 64.0f;
                   return glm::u8vec4(
                       byteOf(0.5f + 0.25f * std::sin(2 * b + a) + 0.2f * std::sin(3 * a - b)),
                       byteOf(0.5f + 0.3f * std::sin(b + 2 * a) + 0.15f * std::cos(4 * b)), 0, 255);
                 }),
       phong::Wrap::Repeat, "LINEAR LINEAR"});
  // The mask: a teardrop, wide at the bottom, pointed at the top, soft edged.
  s.textures.push_back(
      {makeImage(64, 64,
                 [](int x, int y) {
                   const float u = (float(x) + 0.5f) / 64.0f - 0.5f, v = (float(y) + 0.5f) / 64.0f;
                   const float width =
                       0.42f * std::sqrt(std::max(0.0f, 1.0f - v)) * std::min(1.0f, v * 4.0f);
                   const float m = 1.0f - std::abs(u) / std::max(width, 1e-3f);
                   return glm::u8vec4(byteOf(m * 2.0f), 0, 0, 255);
                 }),
       phong::Wrap::Clamp, "LINEAR LINEAR"});
  QuadObject fire = fireQuad({colour, colour + 1, colour + 2}, 0.06f);
  fire.half = 0.7f;
  s.objects.push_back(fire);
  ASSERT_TRUE(load(s));
  const phong::Pixels a = render(0.0), b = render(0.35);
  keepPicture(a, "fire_t0");
  keepPicture(b, "fire_t035");
  // The wall alone, for the places the mask leaves clear.
  EffectScene wallOnly = s;
  wallOnly.objects.pop_back();
  ASSERT_TRUE(load(wallOnly));
  const phong::Pixels wall = render(0.0);
  // Back to the fire scene for its geometry.
  ASSERT_TRUE(load(s));
  int clear = 0, clearSame = 0, flame = 0, flameMoved = 0;
  const phong::Image& mask = desc_.textures.at(static_cast<size_t>(colour + 2)).image;
  for (int y = 0; y < size_; ++y)
    for (int x = 0; x < size_; ++x) {
      const std::optional<Hit> h = hit(1, x, y);
      if (!h) continue;
      // The mask at uv and a texel around it (the wall's filter is linear).
      float m = 0.0f;
      for (float du : {-1.0f, 0.0f, 1.0f})
        for (float dv : {-1.0f, 0.0f, 1.0f})
          m = std::max(
              m,
              phong::sampleNearest(mask, h->uv + glm::vec2(du, dv) / 64.0f, phong::Wrap::Clamp).r);
      auto diff = [&](const phong::Pixels& p, const phong::Pixels& q) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(p.at(x, y)[c] - q.at(x, y)[c]));
        return d;
      };
      if (m == 0.0f) {
        ++clear;
        if (diff(a, wall) <= 2) ++clearSame;
      } else if (phong::sampleNearest(mask, h->uv, phong::Wrap::Clamp).r > 0.9f && h->uv.y < 0.5f) {
        ++flame;
        if (diff(a, b) > 6) ++flameMoved;
      }
    }
  ASSERT_GT(clear, 1000);
  ASSERT_GT(flame, 1000);
  EXPECT_GT(clearSame, clear * 99 / 100) << "outside the mask the wall shows unchanged";
  EXPECT_GT(flameMoved, flame / 4) << "the flame flickers";
}

}  // namespace
