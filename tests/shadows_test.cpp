// Shadows drawn by the renderer against the CPU reference (shading/shadow_ray.h): a floor with
// occluders under each type of light, pixel by pixel away from a band around the shadow's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <utility>
#include <vector>

#include "formats/writers.h"
#include "gpu/shadow_maps.h"
#include "probe.h"
#include "shading/shadow_frustum.h"
#include "shading/shadow_layout.h"
#include "shading/shadow_ray.h"

namespace phong::test {
namespace {

constexpr int kSize = 256;
constexpr float kFloorHalf = 6.0f;

// A box from -1 to 1, four vertices a face with the face's normal, counter-clockwise outside.
NfgMesh boxMesh() {
  NfgMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      glm::vec3 n(0.0f);
      n[axis] = sign;
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);
      const auto base = static_cast<uint32_t>(m.vertices.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
        m.vertices.push_back(meshVertex(n + c.x * u + c.y * v, n, c * 0.5f + 0.5f));
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return m;
}

struct Occluder {
  Occluder(std::string m, glm::vec3 p, glm::vec3 s, glm::vec3 r = glm::vec3(0.0f),
           std::string f = "")
      : model(std::move(m)), position(p), scale(s), rotation(r), fields(std::move(f)) {}
  std::string model;  // box, sphere or quad
  glm::vec3 position, scale;
  glm::vec3 rotation;  // radians
  std::string fields;  // more lines of its record
};

// The direction of a directional light `elevation` degrees above the horizon, travelling toward
// `azimuth` degrees around +Y from +X.
glm::vec3 sunDirection(float elevation, float azimuth) {
  const float e = glm::radians(elevation), a = glm::radians(azimuth);
  return {std::cos(e) * std::cos(a), -std::sin(e), std::cos(e) * std::sin(a)};
}

// Such a light's record, of colour 0.8, with `fields` after it.
std::string sun(float elevation, float azimuth, const std::string& fields = "SHADOW ON") {
  return "POS/DIR " + vec(sunDirection(elevation, azimuth)) +
         "\nTYPE DIRECTIONAL\nCOLOR 0.8, 0.8, 0.8\n" + fields;
}

class Shadows : public HeadlessScene {
 protected:
  Shadows() : HeadlessScene(kSize, "shadow test") {}

  // The floor (object 0), the occluders after it, every object lit by `lights`.
  void write(const std::vector<std::string>& lights, const std::vector<Occluder>& occluders,
             glm::vec3 camera = {0.0f, 9.0f, 7.0f}, const std::string& floorExtra = "",
             glm::vec3 target = glm::vec3(0.0f)) {
    writeFile(dir_.path() / "floor.nfg", writeNfg(planeMesh(floorHalf_)));
    writeFile(dir_.path() / "box.nfg", writeNfg(boxMesh()));
    writeFile(dir_.path() / "sphere.nfg", writeNfg(sphereMesh(48, 24)));
    writeFile(dir_.path() / "quad.nfg", writeNfg(planeMesh(1.0f)));
    writeImage(dir_.path() / "white.tga", flatImage({255, 255, 255, 255}));
    writeFile(dir_.path() / "RM.txt",
              "#Models: 4\nID 0\nFILE floor.nfg\nID 1\nFILE box.nfg\nID 2\nFILE sphere.nfg\n"
              "ID 3\nFILE quad.nfg\n#2D Textures: 1\nID 0\nFILE white.tga\nTILING REPEAT\n"
              "#Cube Textures: 0\n#Shaders: 1\nID 0\n" + shaderFiles_ + "\nSTATES 2\n"
              "STATE CULLING\nSTATE DEPTH_TEST\n");
    std::ofstream sm(dir_.path() / "SM.txt");
    sm << "#Objects: " << occluders.size() + 1 << "\n";
    auto object = [&](size_t id, int model, glm::vec3 p, glm::vec3 r, glm::vec3 s,
                      const std::string& extra) {
      sm << "\nID " << id << "\nMODEL " << model << "\nNUM_TEXTURES 1\nTEXTURE 0\n"
         << "NUM_CUBE_TEXTURES 0\nSHADER 0\nNUM_LIGHTS " << lights.size() << "\n";
      for (size_t l = 0; l < lights.size(); ++l) sm << "LIGHT " << l << "\n";
      sm << "POSITION " << vec(p) << "\nROTATION " << vec(r) << "\nSCALE " << vec(s) << "\n"
         << extra << (extra.empty() ? "" : "\n");
    };
    object(0, 0, glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f), floorExtra);
    for (size_t i = 0; i < occluders.size(); ++i) {
      const Occluder& o = occluders[i];
      const int model = o.model == "box" ? 1 : o.model == "sphere" ? 2 : 3;
      object(i + 1, model, o.position, o.rotation, o.scale, o.fields);
    }
    writeLightsBlock(sm, glm::vec3(1.0f), 0.2f, lights);
    writeCameraBlock(sm, 0.9f, camera, target);
    sm.close();
    occluders_ = occluders;
  }

  // The occluders' triangles in world space, an object a group.
  TriangleGroups occluderTriangles() const {
    TriangleGroups out;
    for (size_t i = 1; i < scene_->objects.size(); ++i) {
      const Object& o = scene_->objects[i];
      out.add(scene_->models[static_cast<size_t>(o.model)].mesh, o.world());
    }
    return out;
  }

  // The band left out around the edge of light `light`'s shadow at floor point p: the filter's
  // radius and 1.5 texels of the map the shader reads there, as a texel falls on the floor.
  float bandAt(size_t light, const LightState& l, glm::vec3 p) const {
    const ShadowMaps* maps = renderer_->shadowMaps();
    const ShadowLayout::Range range = maps->mapsOf(static_cast<int>(light));
    const float texels = scene_->lights[light].shadowSoftness + 1.5f;
    if (l.type != LightType::Directional) {
      const glm::vec3 d = p - l.position;
      const int face = l.type == LightType::Point ? pointFace(d) : 0;
      const float cosine = std::max(std::abs(d.y) / glm::length(d), 0.2f);
      return texels * maps->frustum(range.first + face).texelWorld * glm::length(d) / cosine;
    }
    const float cosine = std::max(std::abs(glm::normalize(l.direction).y), 0.2f);
    for (int k = 0; k < maps->mapsUsed(static_cast<int>(light)); ++k) {
      const ShadowFrustum& f = maps->frustum(range.first + k);
      const glm::vec4 c = f.viewProjection() * glm::vec4(p, 1.0f);
      if (std::abs(c.x) < 0.99f && std::abs(c.y) < 0.99f) return texels * f.texelWorld / cosine;
    }
    return 0.0f;  // outside every cascade: lit, no edge
  }

  // Compares every floor pixel that the camera sees and that lies outside the band around the
  // edge of each shadow with the lighting model, its lights dropped where blocked.
  PixelTally compareFloor(const Pixels& frame, double t = 0.0) {
    const TriangleGroups tris = occluderTriangles();
    const std::vector<LightState> lights = lightsOf(0, t);
    const Surroundings around = surroundingsOf(0);
    LightState eye;
    eye.type = LightType::Point;
    eye.position = scene_->camera.position;
    PixelTally tally(4.0f);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const auto p = onPlane(pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f),
                               floorHalf_);
        if (!p || occluded(*p, eye, tris)) continue;  // off the floor, or hidden by an occluder
        std::vector<LightState> reaching;
        bool nearEdge = false;
        for (size_t l = 0; l < lights.size(); ++l) {
          const auto index = static_cast<size_t>(scene_->objects[0].lights[l]);
          const bool shadowed = scene_->lights[index].shadow;
          if (shadowed &&
              nearShadowEdge(*p, {0, 1, 0}, lights[l], tris, bandAt(index, lights[l], *p)))
            nearEdge = true;
          if (!shadowed || !occluded(*p, lights[l], tris)) reaching.push_back(lights[l]);
        }
        if (nearEdge) continue;
        checkedInShadow_ += reaching.size() < lights.size();
        const glm::vec4 want =
            glm::clamp(shade({*p, {0, 1, 0}, glm::vec4(1.0f)}, around, reaching), 0.0f, 1.0f) *
            255.0f;
        tally.add(x, y, &frame.rgba[(static_cast<size_t>(y) * kSize + x) * 4], want, *p);
      }
    return tally;
  }

  // The whole floor, its shadows among it, against the shadow rays.
  void expectFloorMatchesTheShadowRays() {
    const PixelTally tally = compareFloor(render());
    EXPECT_GT(tally.checked, 20000);
    EXPECT_GT(checkedInShadow_, 800) << "the shadows themselves should be checked";
    EXPECT_EQ(tally.bad, 0) << tally.summary();
  }

  // How many floor pixels the model puts in some light's shadow.
  int shadowedFloorPixels(double t = 0.0) {
    const TriangleGroups tris = occluderTriangles();
    const std::vector<LightState> lights = lightsOf(0, t);
    int n = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const auto p = onPlane(pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f),
                               floorHalf_);
        if (!p) continue;
        for (const LightState& l : lights)
          if (occluded(*p, l, tris)) {
            ++n;
            break;
          }
      }
    return n;
  }

  // The floor pixels the camera sees (not hidden by an occluder), with their points.
  struct FloorPixel {
    int x, y;
    glm::vec3 p;
  };
  std::vector<FloorPixel> floorPixels() const {
    const TriangleGroups tris = occluderTriangles();
    LightState eye;
    eye.type = LightType::Point;
    eye.position = scene_->camera.position;
    std::vector<FloorPixel> out;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const auto p = onPlane(pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f),
                               floorHalf_);
        if (p && !occluded(*p, eye, tris)) out.push_back({x, y, *p});
      }
    return out;
  }

  // The lighting model's floor colour at p (0..255) lit by `lights`.
  glm::vec4 floorModel(glm::vec3 p, const std::vector<LightState>& lights) const {
    return glm::clamp(shade({p, {0, 1, 0}, glm::vec4(1.0f)}, surroundingsOf(0), lights), 0.0f,
                      1.0f) *
           255.0f;
  }

  // How far shadows.fs.glsl moves floor point p up before it looks p up in map `map` of light
  // `l` (world units).
  float normalOffsetAt(int map, const LightState& l, glm::vec3 p) const {
    const glm::vec3 toward = l.type == LightType::Directional ? -l.direction : l.position - p;
    const float cosine = std::clamp(glm::normalize(toward).y, 0.0f, 1.0f);
    const float perDistance = l.type == LightType::Directional ? 1.0f : glm::length(toward);
    return renderer_->shadowMaps()->info(map)[1] * perDistance * std::sqrt(1.0f - cosine * cosine);
  }

  // The map of directional light `light` that the shader reads at floor point p (as
  // shadows.fs.glsl picks it), or -1 when p is outside every map.
  int cascadeAt(size_t light, glm::vec3 p) const {
    const ShadowMaps* maps = renderer_->shadowMaps();
    const ShadowLayout::Range range = maps->mapsOf(static_cast<int>(light));
    const int taps = filterTaps(scene_->lights[light].shadowSoftness);
    const LightState l = lightAt(scene_->lights[light], 0.0);
    for (int k = 0; k < maps->mapsUsed(static_cast<int>(light)); ++k) {
      const int map = range.first + k;
      const std::span<const float> m = maps->matrix(map);
      const std::array<float, 4> r = maps->rect(map);
      const glm::vec3 q = p + glm::vec3(0.0f, normalOffsetAt(map, l, p), 0.0f);
      const glm::vec4 c = glm::make_mat4(m.data()) * glm::vec4(q, 1.0f);
      const float margin = maps->info(map)[2] * static_cast<float>(taps - 1) * 0.5f;
      if (c.x >= r[0] + margin && c.y >= r[1] + margin && c.x <= r[2] - margin &&
          c.y <= r[3] - margin && c.z <= 1.0f)
        return map;
    }
    return -1;
  }

  float floorHalf_ = kFloorHalf;
  std::string shaderFiles_ = "VS phong.vs\nFS phong.fs";  // RM.txt's lines for shader 0
  std::vector<Occluder> occluders_;
  int checkedInShadow_ = 0;  // pixels compareFloor checked in some light's shadow
};

const std::vector<Occluder> kOccluders = {
    {"box", {0.0f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.5f}},
    {"sphere", {-2.5f, 1.2f, 1.5f}, {0.6f, 0.6f, 0.6f}},
    {"quad", {2.5f, 1.3f, -1.0f}, {0.7f, 1.0f, 0.7f}},  // one-sided, facing up
};

TEST_F(Shadows, DirectionalLightMatchesTheShadowRays) {
  write({"POS/DIR 0.35, -1.0, -0.25\nTYPE DIRECTIONAL\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON",
         "POS/DIR -0.3, -1.0, 0.5\nTYPE DIRECTIONAL\nCOLOR 0.2, 0.1, 0.3"},
        kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000) << "the scene's shadows should be in view";
  expectFloorMatchesTheShadowRays();
}

TEST_F(Shadows, SpotLightMatchesTheShadowRays) {
  write({"POS/DIR 0.6, 5.0, 0.4\nTYPE SPOT\nSPOT_DIRECTION 0.0, -1.0, 0.0\n"
         "SPOT_ANGLE 55, 60\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"},
        kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  expectFloorMatchesTheShadowRays();
}

TEST_F(Shadows, PointLightMatchesTheShadowRays) {
  write({"POS/DIR 0.3, 2.6, 0.2\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"}, kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  expectFloorMatchesTheShadowRays();
}

// ---- Acne: the floor alone, casting onto itself --------------------------------------------

TEST_F(Shadows, ABareFloorUnderADirectionalLightIsLitAtEveryElevation) {
  write({sun(45, 30)}, {});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  for (float elevation : {5.0f, 10.0f, 20.0f, 45.0f, 90.0f})
    for (float azimuth : {30.0f, 200.0f}) {
      scene_->lights[0].posDir = sunDirection(elevation, azimuth);
      ASSERT_TRUE(renderer_->setValues(*scene_));
      const PixelTally tally = compareFloor(render());
      EXPECT_GT(tally.checked, 20000);
      EXPECT_EQ(tally.bad, 0) << "at elevation " << elevation << ", azimuth " << azimuth << ": "
                              << tally.summary();
    }
}

TEST_F(Shadows, ABareFloorUnderAGrazingSpotLightIsLit) {
  write({"POS/DIR -5.5, 0.8, 0.3\nTYPE SPOT\nSPOT_DIRECTION 1.0, -0.12, 0.0\n"
         "SPOT_ANGLE 50, 55\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"},
        {});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  for (float height : {0.8f, 0.3f}) {
    scene_->lights[0].posDir.y = height;
    ASSERT_TRUE(renderer_->setValues(*scene_));
    const PixelTally tally = compareFloor(render());
    EXPECT_GT(tally.checked, 20000);
    EXPECT_EQ(tally.bad, 0) << "at height " << height << ": " << tally.summary();
  }
}

TEST_F(Shadows, ABareFloorUnderAGrazingPointLightIsLit) {
  write({"POS/DIR 0.4, 0.5, -0.3\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"}, {});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  for (float height : {0.5f, 0.15f, 2.0f}) {
    scene_->lights[0].posDir.y = height;
    ASSERT_TRUE(renderer_->setValues(*scene_));
    const PixelTally tally = compareFloor(render());
    EXPECT_GT(tally.checked, 20000);
    EXPECT_EQ(tally.bad, 0) << "at height " << height << ": " << tally.summary();
  }
}

// ---- Contact: no gap between a box's foot and its shadow -----------------------------------

TEST_F(Shadows, ABoxOnTheFloorIsShadowedRightFromItsFoot) {
  // The light travels along +X, 35 degrees down: the box's shadow runs from its face x = 0.5 to
  // x = 0.5 + 1 / tan 35 degrees, |z| < 0.5; the camera looks at that face's foot from close by.
  write({sun(35, 0)}, {{"box", {0.0f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.5f}}}, {1.2f, 0.7f, 0.7f}, "",
        {0.55f, 0.0f, 0.0f});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  const Pixels frame = render();
  const LightState sunlight = lightsOf(0, 0.0)[0];
  const float shadowEnd = 0.5f + 1.0f / std::tan(glm::radians(35.0f));
  const ShadowMaps* maps = renderer_->shadowMaps();
  int nearFoot = 0, checked = 0;
  float gap = 0.0f;  // texels from the face to the farthest lit pixel in the shadow
  std::string worst;
  for (const FloorPixel& f : floorPixels()) {
    const float band = bandAt(0, sunlight, f.p);
    if (f.p.x <= 0.5f || f.p.x > shadowEnd - band || std::abs(f.p.z) > 0.5f - band) continue;
    const int map = cascadeAt(0, f.p);
    ASSERT_GE(map, 0) << "a floor point in view outside every map: " << vec(f.p);
    const float texels = (f.p.x - 0.5f) / maps->frustum(map).texelWorld;
    const glm::vec4 dark = floorModel(f.p, {});
    const uint8_t* px = frame.at(f.x, f.y);
    float diff = 0.0f;
    for (int c = 0; c < 4; ++c) diff = std::max(diff, std::abs(float(px[c]) - dark[c]));
    ++checked;
    nearFoot += texels < 3.0f;
    if (diff > 4.0f && texels > gap) {
      gap = texels;
      worst = "pixel (" + std::to_string(f.x) + ", " + std::to_string(f.y) + ") at " + vec(f.p) +
              ", " + std::to_string(diff) + "/255 from the shadow";
    }
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(nearFoot, 100) << "the camera should see the floor within 3 texels of the foot";
  EXPECT_LE(gap, 1.0f) << "lit " << gap << " texels from the box's face: " << worst;
}

// ---- Thin occluders -------------------------------------------------------------------------

// A one-sided quad, and boxes thinner than the normal offset, high and low over the floor.
const std::vector<Occluder> kThin = {
    {"quad", {2.5f, 1.3f, -1.0f}, {0.7f, 1.0f, 0.7f}},
    {"box", {-1.5f, 0.8f, -1.2f}, {0.7f, 0.0005f, 0.6f}},
    {"box", {0.5f, 0.25f, 1.8f}, {0.8f, 0.0005f, 0.5f}, {0.0f, 0.6f, 0.0f}},
};

TEST_F(Shadows, ThinOccludersLetNoLightThrough) {
  const std::vector<std::string> lights = {
      sun(50, 20),
      "POS/DIR 0.6, 5.0, 0.4\nTYPE SPOT\nSPOT_DIRECTION 0.0, -1.0, 0.0\nSPOT_ANGLE 55, 60\n"
      "COLOR 0.8, 0.8, 0.8\nSHADOW ON",
      "POS/DIR 0.3, 2.6, 0.2\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"};
  for (const std::string& light : lights) {
    write({light}, kThin);
    ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
    ASSERT_GT(shadowedFloorPixels(), 1000);
    checkedInShadow_ = 0;
    const PixelTally tally = compareFloor(render());
    // The boxes are thinner than the normal offset under them.
    const LightState l = lightsOf(0, 0.0)[0];
    for (size_t i = 1; i < kThin.size(); ++i) {
      const glm::vec3 below(kThin[i].position.x, 0.0f, kThin[i].position.z);
      const int face = l.type == LightType::Point ? pointFace(below - l.position) : 0;
      const int map = l.type == LightType::Directional
                          ? cascadeAt(0, below)
                          : renderer_->shadowMaps()->mapsOf(0).first + face;
      ASSERT_GE(map, 0);
      EXPECT_LT(2.0f * kThin[i].scale.y, normalOffsetAt(map, l, below)) << light;
    }
    EXPECT_GT(tally.checked, 20000);
    EXPECT_GT(checkedInShadow_, 500) << light;
    EXPECT_EQ(tally.bad, 0) << light << ": " << tally.summary();
  }
}

// ---- Stability: maps kept while nothing that matters moves ---------------------------------

TEST_F(Shadows, TheMapsStayPutWhileTheCameraMovesByLessThanATexel) {
  floorHalf_ = 300.0f;
  write({sun(40, 60)},
        {{"box", {1.0f, 0.5f, -3.0f}, {0.5f, 0.5f, 0.5f}},
         {"sphere", {-2.0f, 1.0f, -8.0f}, {0.8f, 0.8f, 0.8f}},
         {"box", {3.0f, 1.0f, -60.0f}, {1.0f, 1.0f, 1.0f}}},
        {0.0f, 3.0f, 4.0f}, "", {0.0f, 0.0f, -10.0f});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  const ShadowMaps* maps = renderer_->shadowMaps();
  render();
  const int cascades = maps->mapsUsed(0);
  ASSERT_GE(cascades, 2) << "a deep view should take cascades";
  EXPECT_EQ(maps->passesDrawn(), cascades);
  auto matrices = [&] {
    std::vector<float> m;
    for (int k = 0; k < cascades; ++k) {
      const auto s = maps->matrix(k);
      m.insert(m.end(), s.begin(), s.end());
    }
    return m;
  };
  std::vector<float> before = matrices();
  render();
  EXPECT_EQ(maps->passesDrawn(), 0) << "nothing moved";
  EXPECT_EQ(matrices(), before);

  // Along the light's x by a tenth of the finest texel at a time: a map moves only when its
  // square's centre crosses into the next texel, by exactly one texel, and only then is drawn.
  const glm::mat4 lightView = maps->frustum(0).view;
  const glm::vec3 right(lightView[0][0], lightView[1][0], lightView[2][0]);
  const glm::vec3 step = right * (0.1f * maps->frustum(0).texelWorld);
  int kept = 0, redrawn = 0;
  for (int i = 0; i < 9; ++i) {
    std::vector<ShadowFrustum> was;
    for (int k = 0; k < cascades; ++k) was.push_back(maps->frustum(k));
    scene_->camera.position += step;
    scene_->camera.target += step;
    render();
    ASSERT_EQ(maps->mapsUsed(0), cascades);
    const std::vector<float> now = matrices();
    int moved = 0;
    for (int k = 0; k < cascades; ++k) {
      const ShadowFrustum& f = maps->frustum(k);
      if (std::equal(now.begin() + k * 16, now.begin() + k * 16 + 16, before.begin() + k * 16))
        continue;
      ++moved;
      const float texel = 2.0f / static_cast<float>(kDefaultShadowSize);  // in clip units
      EXPECT_NEAR(std::abs(f.projection[3][0] - was[k].projection[3][0]), texel, 1e-5f)
          << "cascade " << k << " should move by one texel";
      EXPECT_EQ(f.projection[3][1], was[k].projection[3][1]) << "cascade " << k;
      EXPECT_EQ(f.projection[0][0], was[k].projection[0][0]) << "cascade " << k;
    }
    EXPECT_EQ(maps->passesDrawn(), moved) << "step " << i;
    kept += moved == 0;
    redrawn += moved;
    before = now;
  }
  EXPECT_LE(redrawn, cascades) << "0.9 texels: each map crosses at most one texel's edge";
  EXPECT_GE(kept, 9 - cascades);

  // A caster moved: the maps that reach it (before or after) are drawn again, no others.
  Scene moved = *scene_;
  const Box from = worldBox(moved.objects[3].world(), glm::vec3(-1.0f), glm::vec3(1.0f));
  moved.objects[3].position.x -= 1.5f;
  const Box to = worldBox(moved.objects[3].world(), glm::vec3(-1.0f), glm::vec3(1.0f));
  ASSERT_TRUE(renderer_->setValues(moved));
  *scene_ = moved;
  const Pixels frame = render();
  int reach = 0;
  for (int k = 0; k < cascades; ++k)
    reach += intersects(maps->frustum(k), from) || intersects(maps->frustum(k), to);
  EXPECT_GE(reach, 1);
  EXPECT_LT(reach, cascades) << "the far box should lie outside the nearest cascade";
  EXPECT_EQ(maps->passesDrawn(), reach);
  EXPECT_EQ(matrices(), before) << "the camera did not move";
  const PixelTally tally = compareFloor(frame);
  EXPECT_EQ(tally.bad, 0) << "after the move: " << tally.summary();
}

// ---- Opting out -----------------------------------------------------------------------------

TEST_F(Shadows, ObjectsThatOptOutLookAsWithoutShadows) {
  auto floorOf = [&](const Pixels& frame) {
    std::vector<uint8_t> out;
    for (const FloorPixel& f : floorPixels())
      out.insert(out.end(), frame.at(f.x, f.y), frame.at(f.x, f.y) + 4);
    return out;
  };
  const std::string shadowed = sun(50, 20), plain = sun(50, 20, "SHADOW OFF");
  const std::string other = "POS/DIR 0.3, 2.6, 0.2\nTYPE POINT\nCOLOR 0.3, 0.2, 0.1";
  write({plain, other}, kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  const Pixels off = render();
  const std::vector<uint8_t> floorOff = floorOf(off);
  ASSERT_GT(floorOff.size(), 4u * 20000u);

  std::vector<Occluder> noCasters = kOccluders;
  for (Occluder& o : noCasters) o.fields = "CAST_SHADOW 0";
  write({shadowed, other}, noCasters);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  EXPECT_TRUE(floorOf(render()) == floorOff) << "CAST_SHADOW 0 on every occluder";

  write({shadowed, other}, kOccluders, {0.0f, 9.0f, 7.0f}, "RECEIVE_SHADOW 0");
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  EXPECT_TRUE(floorOf(render()) == floorOff) << "RECEIVE_SHADOW 0 on the floor";

  // Without the fields at all: the whole frame as with them off.
  write({sun(50, 20, ""), other}, kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  EXPECT_EQ(renderer_->shadowMaps(), nullptr);
  EXPECT_TRUE(render().rgba == off.rgba) << "SHADOW OFF and no SHADOW field differ";
}

// ---- Where maps meet: a point light's faces, a spot's cone ---------------------------------

TEST_F(Shadows, PointLightShadowsAcrossTheCubesFaceSeams) {
  // The light at (0, 2.6, 0): the floor's seam between -Y and the side faces is the square
  // |x| or |z| = 2.6; the +X / +Z seam, the diagonal x = z.
  write({"POS/DIR 0.0, 2.6, 0.0\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"},
        {{"box", {1.4f, 0.5f, 1.4f}, {0.45f, 0.5f, 0.45f}, {0.0f, 0.785398f, 0.0f}},
         {"box", {-2.6f, 0.4f, 0.3f}, {0.4f, 0.4f, 0.4f}},
         {"sphere", {0.4f, 1.0f, -2.6f}, {0.45f, 0.45f, 0.45f}},
         {"quad", {-1.6f, 1.1f, -1.6f}, {0.5f, 1.0f, 0.5f}}});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  const PixelTally tally = compareFloor(render());
  EXPECT_GT(tally.checked, 20000);
  EXPECT_GT(checkedInShadow_, 800);
  EXPECT_EQ(tally.bad, 0) << tally.summary();
}

TEST_F(Shadows, SpotLightShadowsAtTheConesHardEdge) {
  // The cone's edge on the floor: radius 5 tan 40 degrees = 4.2 around (0, 0, 0); occluders
  // whose shadows reach it.
  write({"POS/DIR 0.0, 5.0, 0.0\nTYPE SPOT\nSPOT_DIRECTION 0.0, -1.0, 0.0\nSPOT_ANGLE 40, 40\n"
         "COLOR 0.8, 0.8, 0.8\nSHADOW ON"},
        {{"box", {3.3f, 0.5f, 0.0f}, {0.4f, 0.5f, 0.4f}},
         {"sphere", {-2.4f, 1.2f, 2.2f}, {0.5f, 0.5f, 0.5f}},
         {"quad", {0.3f, 1.5f, -3.0f}, {0.6f, 1.0f, 0.6f}}});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  const PixelTally tally = compareFloor(render());
  EXPECT_GT(tally.checked, 20000);
  EXPECT_GT(checkedInShadow_, 800);
  EXPECT_EQ(tally.bad, 0) << tally.summary();
}

// ---- Outside every map ----------------------------------------------------------------------

// A course shader (GLSL ES 1.00, as course folders write them) that compares its own light-space
// position with its shadow map's depth: white where lit, black where shadowed.
constexpr char kCourseVs[] = R"(attribute vec3 a_posL;
uniform mat4 u_WVP;
uniform mat4 u_W;
uniform mat4 u_LightSpaceMatrix;
varying vec4 v_FragPosLightSpace;
void main() {
  v_FragPosLightSpace = u_LightSpaceMatrix * u_W * vec4(a_posL, 1.0);
  gl_Position = u_WVP * vec4(a_posL, 1.0);
}
)";
constexpr char kCourseFs[] = R"(precision highp float;
uniform sampler2D u_shadowMap;
varying vec4 v_FragPosLightSpace;
void main() {
  vec3 c = v_FragPosLightSpace.xyz / v_FragPosLightSpace.w * 0.5 + 0.5;
  float lit = c.z - 0.002 > texture2D(u_shadowMap, c.xy).r ? 0.0 : 1.0;
  gl_FragColor = vec4(vec3(lit), 1.0);
}
)";

TEST_F(Shadows, CourseShadersReadTheLightSpaceMatrixAndTheMap) {
  writeFile(dir_.path() / "course.vs", kCourseVs);
  writeFile(dir_.path() / "course.fs", kCourseFs);
  shaderFiles_ = "VS course.vs\nFS course.fs";
  const std::vector<Occluder> occluders = {{"box", {0.0f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.5f}},
                                           {"sphere", {-2.5f, 1.2f, 1.5f}, {0.6f, 0.6f, 0.6f}}};
  for (const std::string& light :
       {sun(50, 30), std::string("POS/DIR 1.0, 7.0, 1.0\nTYPE SPOT\nSPOT_DIRECTION -0.1, -1.0, -0.1\n"
                                 "SPOT_ANGLE 45, 50\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON")}) {
    SCOPED_TRACE(light);
    write({light}, occluders);
    ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
    const ShadowMaps* maps = renderer_->shadowMaps();
    ASSERT_NE(maps, nullptr);
    ASSERT_NE(maps->courseTexture(0), 0u);
    const Pixels frame = render();
    EXPECT_EQ(maps->mapsUsed(0), 1) << "a course shader reads one map";
    const TriangleGroups tris = occluderTriangles();
    const LightState l = lightsOf(0, 0.0)[0];
    PixelTally tally(4.0f);
    int shadowed = 0;
    for (const FloorPixel& f : floorPixels()) {
      if (l.type == LightType::Spot && glm::dot(glm::normalize(f.p - l.position),
                                                glm::normalize(l.spotDirection)) < l.cosOuter)
        continue;  // outside the cone: the shader reads the map's edge
      if (nearShadowEdge(f.p, {0, 1, 0}, l, tris, bandAt(0, l, f.p))) continue;
      const bool blocked = occluded(f.p, l, tris);
      shadowed += blocked;
      tally.add(f.x, f.y, frame.at(f.x, f.y), glm::vec4(glm::vec3(blocked ? 0.0f : 255.0f), 255.0f),
                f.p);
    }
    EXPECT_GT(tally.checked, 5000);
    EXPECT_GT(shadowed, 500) << "the shadows themselves should be checked";
    EXPECT_EQ(tally.bad, 0) << tally.summary();
  }
}

TEST_F(Shadows, APointOutsideEveryMapIsLit) {
  // A floor far bigger than the view, a box whose shadow lies beyond what the maps are fitted
  // to: a view whose shadows reach 12 units while its picture reaches 100.
  floorHalf_ = 300.0f;
  write({sun(40, 60)},
        {{"box", {1.0f, 0.5f, -3.0f}, {0.5f, 0.5f, 0.5f}},
         {"box", {2.0f, 1.5f, -40.0f}, {3.0f, 1.5f, 3.0f}}},
        {0.0f, 3.0f, 4.0f}, "", {0.0f, 0.0f, -10.0f});
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  View view = View::of(scene_->camera, 0.0, kSize, kSize);
  view.farPlane = 12.0f;
  renderer_->draw(view);
  const Pixels frame = renderer_->readPixels(kSize, kSize);
  const TriangleGroups tris = occluderTriangles();
  const LightState sunlight = lightsOf(0, 0.0)[0];
  PixelTally inside(4.0f), outside(4.0f);
  int outsideInShadow = 0;
  for (const FloorPixel& f : floorPixels()) {
    const bool blocked = occluded(f.p, sunlight, tris);
    if (cascadeAt(0, f.p) < 0) {
      outsideInShadow += blocked;
      outside.add(f.x, f.y, frame.at(f.x, f.y), floorModel(f.p, {sunlight}), f.p);
    } else if (!nearShadowEdge(f.p, {0, 1, 0}, sunlight, tris, bandAt(0, sunlight, f.p))) {
      inside.add(f.x, f.y, frame.at(f.x, f.y),
                 floorModel(f.p, blocked ? std::vector<LightState>{} : std::vector{sunlight}), f.p);
    }
  }
  EXPECT_GT(inside.checked, 5000);
  EXPECT_GT(outside.checked, 2000);
  EXPECT_GT(outsideInShadow, 100) << "the far box's shadow should lie outside the maps";
  EXPECT_EQ(inside.bad, 0) << inside.summary(" inside the maps");
  EXPECT_EQ(outside.bad, 0) << outside.summary(" outside every map");
}

// ---- Softness -------------------------------------------------------------------------------

class ShadowsSoftness : public Shadows {
 protected:
  // A sun and a point light, both of SHADOW_SOFTNESS `softness`, against the shadow rays.
  void expectMatches(const std::string& softness) {
    write({sun(50, 200, "SHADOW ON\nSHADOW_SOFTNESS " + softness),
           "POS/DIR 0.3, 2.6, 0.2\nTYPE POINT\nCOLOR 0.5, 0.5, 0.5\nSHADOW ON\n"
           "SHADOW_SOFTNESS " +
               softness},
          kOccluders);
    ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
    ASSERT_GT(shadowedFloorPixels(), 1000);
    const PixelTally tally = compareFloor(render());
    EXPECT_GT(tally.checked, 20000);
    EXPECT_GT(checkedInShadow_, 800);
    EXPECT_EQ(tally.bad, 0) << tally.summary();
  }
};

TEST_F(ShadowsSoftness, AHardFilterMatchesTheShadowRays) { expectMatches("0"); }
TEST_F(ShadowsSoftness, AWideFilterMatchesTheShadowRays) { expectMatches("3"); }

}  // namespace
}  // namespace phong::test
