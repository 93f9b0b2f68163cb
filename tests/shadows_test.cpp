// Shadows drawn by the renderer against the CPU reference (shading/shadow_ray.h): a floor with
// occluders under each type of light, pixel by pixel away from a band around the shadow's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "formats/writers.h"
#include "probe.h"
#include "gpu/shadow_maps.h"
#include "shading/shadow_frustum.h"
#include "shading/shadow_ray.h"

namespace phong::test {
namespace {

constexpr int kSize = 256;
constexpr float kFloorHalf = 6.0f;

NfgVertex vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  NfgVertex v;
  v.pos = p;
  v.norm = n;
  v.binorm = {0.0f, 0.0f, 1.0f};
  v.tgt = {1.0f, 0.0f, 0.0f};
  v.uv = uv;
  return v;
}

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
        m.vertices.push_back(vertex(n + c.x * u + c.y * v, n, c * 0.5f + 0.5f));
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return m;
}

// A unit sphere, counter-clockwise seen from outside.
NfgMesh sphereMesh(int slices, int stacks) {
  NfgMesh m;
  const float pi = 3.14159265358979f;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float theta = pi * static_cast<float>(i) / static_cast<float>(stacks);
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      m.vertices.push_back(vertex(p, p, {0.0f, 0.0f}));
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j)
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

struct Occluder {
  std::string model;  // box, sphere or quad
  glm::vec3 position, scale;
};

class Shadows : public HeadlessScene {
 protected:
  Shadows() : HeadlessScene(kSize, "shadow test") {}

  // The floor (object 0), the occluders after it, every object lit by `lights`.
  void write(const std::vector<std::string>& lights, const std::vector<Occluder>& occluders,
             glm::vec3 camera = {0.0f, 9.0f, 7.0f}, const std::string& floorExtra = "") {
    writeFile(dir_.path() / "floor.nfg", writeNfg(planeMesh(kFloorHalf)));
    writeFile(dir_.path() / "box.nfg", writeNfg(boxMesh()));
    writeFile(dir_.path() / "sphere.nfg", writeNfg(sphereMesh(48, 24)));
    writeFile(dir_.path() / "quad.nfg", writeNfg(planeMesh(1.0f)));
    writeImage(dir_.path() / "white.tga", flatImage({255, 255, 255, 255}));
    writeFile(dir_.path() / "RM.txt",
              "#Models: 4\nID 0\nFILE floor.nfg\nID 1\nFILE box.nfg\nID 2\nFILE sphere.nfg\n"
              "ID 3\nFILE quad.nfg\n#2D Textures: 1\nID 0\nFILE white.tga\nTILING REPEAT\n"
              "#Cube Textures: 0\n#Shaders: 1\nID 0\nVS phong.vs\nFS phong.fs\nSTATES 2\n"
              "STATE CULLING\nSTATE DEPTH_TEST\n");
    std::ofstream sm(dir_.path() / "SM.txt");
    sm << "#Objects: " << occluders.size() + 1 << "\n";
    auto object = [&](size_t id, int model, glm::vec3 p, glm::vec3 s, const std::string& extra) {
      sm << "\nID " << id << "\nMODEL " << model << "\nNUM_TEXTURES 1\nTEXTURE 0\n"
         << "NUM_CUBE_TEXTURES 0\nSHADER 0\nNUM_LIGHTS " << lights.size() << "\n";
      for (size_t l = 0; l < lights.size(); ++l) sm << "LIGHT " << l << "\n";
      sm << "POSITION " << vec(p) << "\nROTATION 0, 0, 0\nSCALE " << vec(s) << "\n" << extra;
    };
    object(0, 0, glm::vec3(0.0f), glm::vec3(1.0f), floorExtra);
    for (size_t i = 0; i < occluders.size(); ++i) {
      const Occluder& o = occluders[i];
      const int model = o.model == "box" ? 1 : o.model == "sphere" ? 2 : 3;
      object(i + 1, model, o.position, o.scale, "");
    }
    writeLightsBlock(sm, glm::vec3(1.0f), 0.2f, lights);
    writeCameraBlock(sm, 0.9f, camera, glm::vec3(0.0f));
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
        const auto p = onPlane(pixelRay(static_cast<float>(x) + 0.5f,
                                        static_cast<float>(y) + 0.5f),
                               kFloorHalf);
        if (!p || occluded(*p, eye, tris)) continue;  // off the floor, or hidden by an occluder
        std::vector<LightState> reaching;
        bool nearEdge = false;
        for (size_t l = 0; l < lights.size(); ++l) {
          const auto index = static_cast<size_t>(scene_->objects[0].lights[l]);
          const bool shadowed = scene_->lights[index].shadow;
          if (shadowed && nearShadowEdge(*p, {0, 1, 0}, lights[l], tris,
                                         bandAt(index, lights[l], *p)))
            nearEdge = true;
          if (!shadowed || !occluded(*p, lights[l], tris)) reaching.push_back(lights[l]);
        }
        if (nearEdge) continue;
        checkedInShadow_ += reaching.size() < lights.size();
        const glm::vec4 want = glm::clamp(shade({*p, {0, 1, 0}, glm::vec4(1.0f)}, around,
                                                reaching),
                                          0.0f, 1.0f) *
                               255.0f;
        tally.add(x, y, &frame.rgba[(static_cast<size_t>(y) * kSize + x) * 4], want, *p);
      }
    return tally;
  }

  // How many floor pixels the model puts in some light's shadow.
  int shadowedFloorPixels(double t = 0.0) {
    const TriangleGroups tris = occluderTriangles();
    const std::vector<LightState> lights = lightsOf(0, t);
    int n = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const auto p = onPlane(pixelRay(static_cast<float>(x) + 0.5f,
                                        static_cast<float>(y) + 0.5f),
                               kFloorHalf);
        if (!p) continue;
        for (const LightState& l : lights)
          if (occluded(*p, l, tris)) {
            ++n;
            break;
          }
      }
    return n;
  }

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
  const PixelTally tally = compareFloor(render());
  EXPECT_GT(tally.checked, 20000);
  EXPECT_GT(checkedInShadow_, 800) << "the shadows themselves should be checked";
  EXPECT_EQ(tally.bad, 0) << tally.summary();
}

TEST_F(Shadows, SpotLightMatchesTheShadowRays) {
  write({"POS/DIR 0.6, 5.0, 0.4\nTYPE SPOT\nSPOT_DIRECTION 0.0, -1.0, 0.0\n"
         "SPOT_ANGLE 55, 60\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"},
        kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  const PixelTally tally = compareFloor(render());
  EXPECT_GT(tally.checked, 20000);
  EXPECT_GT(checkedInShadow_, 800) << "the shadows themselves should be checked";
  EXPECT_EQ(tally.bad, 0) << tally.summary();
}

TEST_F(Shadows, PointLightMatchesTheShadowRays) {
  write({"POS/DIR 0.3, 2.6, 0.2\nTYPE POINT\nCOLOR 0.8, 0.8, 0.8\nSHADOW ON"}, kOccluders);
  ASSERT_TRUE(loadAndUpload(dir_.path() / "SM.txt"));
  ASSERT_GT(shadowedFloorPixels(), 1000);
  const PixelTally tally = compareFloor(render());
  EXPECT_GT(tally.checked, 20000);
  EXPECT_GT(checkedInShadow_, 800) << "the shadows themselves should be checked";
  EXPECT_EQ(tally.bad, 0) << tally.summary();
}

}  // namespace
}  // namespace phong::test
