// Material probes: the engine's mirror, paint and glass shaders and the fog of the lit shaders,
// rendered headless and compared pixel by pixel with src/shading/ within 2/255. The sky is a cube
// texture whose six faces have different flat colours, so a wrong reflection or refraction
// direction shows as a wrong face. Each pixel's fragment is found by casting the camera ray
// through the pixel's centre onto the mesh's triangles, with the normal interpolated as the GPU
// does; pixels at a silhouette or where a direction lies on a face border are left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/mat4x4.hpp>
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

constexpr int kSize = 65;           // odd: the centre pixel's ray is the camera's axis
constexpr float kTolerance = 2.0f;  // of 255

using namespace phong::test;

// ---- Meshes ----------------------------------------------------------------------------------

// Where a ray first meets a mesh, with the normal interpolated there (identity world).
struct Hit {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
};

std::optional<Hit> castRay(const phong::NfgMesh& m, glm::vec3 from, glm::vec3 dir) {
  std::optional<Hit> best;
  float bestT = 1e30f;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const phong::NfgVertex& a = m.vertices[m.indices[i]];
    const phong::NfgVertex& b = m.vertices[m.indices[i + 1]];
    const phong::NfgVertex& c = m.vertices[m.indices[i + 2]];
    // Moller-Trumbore.
    const glm::vec3 e1 = b.pos - a.pos, e2 = c.pos - a.pos;
    const glm::vec3 p = glm::cross(dir, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) continue;
    const glm::vec3 s = from - a.pos;
    const float u = glm::dot(s, p) / det;
    if (u < 0.0f || u > 1.0f) continue;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(dir, q) / det;
    if (v < 0.0f || u + v > 1.0f) continue;
    const float t = glm::dot(e2, q) / det;
    if (t <= 0.0f || t >= bestT) continue;
    bestT = t;
    best = Hit{from + t * dir, (1.0f - u - v) * a.norm + u * b.norm + v * c.norm};
  }
  return best;
}

// ---- Probe scenes ----------------------------------------------------------------------------

// Six flat sky colours, +X, -X, +Y, -Y, +Z, -Z, each far from the others.
constexpr std::array<glm::u8vec4, 6> kSkyFaces = {{{230, 40, 40, 255},
                                                   {40, 200, 200, 255},
                                                   {250, 250, 120, 255},
                                                   {60, 40, 20, 255},
                                                   {40, 200, 60, 255},
                                                   {80, 60, 230, 255}}};

phong::FlatCube skyCube() {
  phong::FlatCube c;
  for (size_t f = 0; f < 6; ++f) c.faces[f] = glm::vec4(kSkyFaces[f]) / 255.0f;
  return c;
}

struct Probe {
  phong::NfgMesh mesh = sphereMesh(48, 24);
  std::string vs = "mirror.vs", fs = "mirror.fs";
  std::vector<std::string> parameters;  // "REFLECTIVITY 0.3"
  std::vector<std::string> lights;      // each light's lines after its ID
  glm::vec3 ambientColor{1.0f};
  float ambientWeight = 0.2f;
  float specularPower = 10.0f;
  glm::u8vec4 texel{255, 255, 255, 255};
  std::optional<phong::Fog> fog;
  glm::vec3 camera{0.4f, 0.7f, 2.6f};
  glm::vec3 target{0.0f};
  float fovY = 1.0f;

  glm::vec4 texelColour() const { return glm::vec4(texel) / 255.0f; }
};

fs::path writeProbe(const fs::path& dir, const Probe& p) {
  writeFile(dir / "mesh.nfg", phong::writeNfg(p.mesh));
  writeImage(dir / "tex.tga", flatImage(p.texel));
  std::ostringstream rm;
  rm << "#Models: 1\nID 0\nFILE mesh.nfg\n#2D Textures: 1\nID 0\nFILE tex.tga\nTILING REPEAT\n";
  rm << "#Cube Textures: 1\nID 0\n";
  for (size_t f = 0; f < 6; ++f) {
    const glm::u8vec4 c = kSkyFaces[f];
    phong::Image face{2, 2, 4, {}};
    for (int i = 0; i < 4; ++i) face.pixels.insert(face.pixels.end(), {c.r, c.g, c.b, c.a});
    const std::string name = "face" + std::to_string(f) + ".tga";
    writeImage(dir / name, face);
    rm << "FILE " << name << "\n";
  }
  rm << "WRAP CLAMP\nFILTER NEAREST NEAREST\n";
  rm << "#Shaders: 1\nID 0\nVS " << p.vs << "\nFS " << p.fs
     << "\nSTATES 2\nSTATE CULLING\nSTATE DEPTH_TEST\n";
  writeFile(dir / "RM.txt", rm.str());

  std::ostringstream sm;
  sm << "#Objects: 1\nID 0\nMODEL 0\nNUM_TEXTURES 1\nTEXTURE 0\nNUM_CUBE_TEXTURES 1\nCUBETEX 0\n"
        "SHADER 0\n";
  sm << "NUM_LIGHTS " << p.lights.size() << "\n";
  for (size_t i = 0; i < p.lights.size(); ++i) sm << "LIGHT " << i << "\n";
  sm << "NUM_SPECIFIC_PARAMETER " << p.parameters.size() + 1 << "\nSPECULAR_POWER "
     << p.specularPower << "\n";
  for (const std::string& line : p.parameters) sm << line << "\n";
  sm << "POSITION 0.0, 0.0, 0.0\nROTATION 0.0, 0.0, 0.0\nSCALE 1.0, 1.0, 1.0\n\n";
  writeLightsBlock(sm, p.ambientColor, p.ambientWeight, p.lights);
  writeCameraBlock(sm, p.fovY, p.camera, p.target);
  if (p.fog) writeFogBlock(sm, *p.fog);
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

// The reference colour (0..1, unclamped) of a fragment, or nothing to leave the pixel out.
using Reference = std::function<std::optional<glm::vec4>(const Hit&)>;

class Materials : public HeadlessScene {
 protected:
  Materials() : HeadlessScene(kSize, "material probe") {}

  ::testing::AssertionResult load(const Probe& p) {
    ::testing::AssertionResult loaded = loadAndUpload(writeProbe(dir_.path(), p));
    if (loaded) probe_ = p;
    return loaded;
  }

  // The camera ray through pixel (x, y)'s centre, row 0 at the top: origin and direction.
  std::pair<glm::vec3, glm::vec3> rayAt(int x, int y) const {
    const PixelRay r = pixelRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    return {r.from, glm::normalize(r.to - r.from)};
  }

  // The reference with the probe's fog, if it has one.
  glm::vec4 withFog(glm::vec4 colour, const Hit& h) const {
    if (!probe_.fog) return colour;
    return phong::fogged(colour, *probe_.fog, glm::distance(scene_->camera.position, h.position));
  }

  // Compares every pixel whose four neighbours are on the mesh too with `reference`; returns
  // how many were compared.
  int compare(const phong::Pixels& got, const Reference& reference) {
    std::vector<std::optional<Hit>> hits(kSize * kSize);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        auto [from, dir] = rayAt(x, y);
        hits[static_cast<size_t>(y * kSize + x)] = castRay(probe_.mesh, from, dir);
      }
    auto hitAt = [&](int x, int y) -> const std::optional<Hit>& {
      return hits[static_cast<size_t>(y * kSize + x)];
    };
    PixelTally tally{kTolerance};
    for (int y = 1; y + 1 < kSize; ++y)
      for (int x = 1; x + 1 < kSize; ++x) {
        const std::optional<Hit>& h = hitAt(x, y);
        if (!h || !hitAt(x - 1, y) || !hitAt(x + 1, y) || !hitAt(x, y - 1) || !hitAt(x, y + 1))
          continue;
        if (const std::optional<glm::vec4> want = reference(*h))
          tally.add(x, y, got.at(x, y), phong::toPixel(*want), h->position);
      }
    const int checked = tally.checked;
    EXPECT_EQ(tally.bad, 0) << tally.summary();
    EXPECT_GT(checked, 400) << "too few pixels fall on the probe";
    return checked;
  }

  // A direction the GPU might see on the other side of a face border: left out.
  static bool onBorder(glm::vec3 d) { return phong::cubeCoord(d).edge < 0.01f; }

  Probe probe_;
};

const char* kSun = "POS/DIR -0.4, -1.0, -0.6\nTYPE DIRECTIONAL\nCOLOR 0.9, 0.8, 0.7";
const char* kLamp = "POS/DIR 1.5, 1.0, 1.5\nTYPE POINT\nCOLOR 0.3, 0.4, 0.6";

// ---- Mirror ----------------------------------------------------------------------------------

// A mirror ball shows every face of the sky, each where reflect(-V, N) points.
TEST_F(Materials, MirrorBallReflectsEachFaceOfTheSky) {
  for (bool fogged : {false, true}) {
    SCOPED_TRACE(fogged ? "with fog" : "without fog");
    Probe p;
    if (fogged) p.fog = phong::Fog{{0.5f, 0.6f, 0.7f}, 2.0f, 1.2f};  // the ball spans 1.8..2.9
    ASSERT_TRUE(load(p));
    const phong::FlatCube sky = skyCube();
    std::array<int, 6> seen{};
    compare(render(), [&](const Hit& h) -> std::optional<glm::vec4> {
      const glm::vec3 v = glm::normalize(p.camera - h.position);
      const glm::vec3 r = glm::reflect(-v, glm::normalize(h.normal));
      if (onBorder(r)) return std::nullopt;
      ++seen[static_cast<size_t>(phong::cubeCoord(r).face)];
      return withFog(phong::mirror({h.position, h.normal, glm::vec4(1.0f)}, p.camera, sky), h);
    });
    for (size_t f = 0; f < 6; ++f) EXPECT_GE(seen[f], 3) << "face " << f << " hardly reflected";
  }
}

// Seen from above at a slant, a mirror floor shows the top of the sky near, the far side away.
TEST_F(Materials, MirrorFloor) {
  Probe p;
  p.mesh = planeMesh(8.0f);
  p.camera = {1.0f, 1.5f, 3.0f};
  p.target = {-0.5f, 0.0f, -1.0f};
  ASSERT_TRUE(load(p));
  const phong::FlatCube sky = skyCube();
  std::array<int, 6> seen{};
  const phong::Pixels got = render();
  compare(got, [&](const Hit& h) -> std::optional<glm::vec4> {
    const glm::vec3 r = glm::reflect(-glm::normalize(p.camera - h.position), glm::vec3(0, 1, 0));
    if (onBorder(r)) return std::nullopt;
    ++seen[static_cast<size_t>(phong::cubeCoord(r).face)];
    return phong::mirror({h.position, h.normal, glm::vec4(1.0f)}, p.camera, sky);
  });
  EXPECT_GT(seen[2], 100) << "the top face (+Y) should fill the near floor";
  EXPECT_GT(seen[5], 20) << "the far face (-Z) should show towards the horizon";
  EXPECT_EQ(seen[3], 0) << "a floor never reflects the bottom face";
  // The bottom row is the near floor: +Y's colour.
  const uint8_t* near = got.at(kSize / 2, kSize - 2);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(near[c], kSkyFaces[2][c], 1);
}

// ---- Paint -----------------------------------------------------------------------------------

TEST_F(Materials, PaintMixesDiffuseWithTheReflection) {
  for (float reflectivity : {0.5f, 0.3f, 0.8f}) {
    for (bool fogged : {false, true}) {
      SCOPED_TRACE("REFLECTIVITY " + std::to_string(reflectivity) + (fogged ? ", fog" : ""));
      Probe p;
      p.vs = "paint.vs";
      p.fs = "paint.fs";
      p.lights = {kSun, kLamp};
      p.texel = {200, 40, 30, 255};
      p.ambientColor = {0.9f, 0.9f, 1.0f};
      p.ambientWeight = 0.25f;
      if (reflectivity != 0.5f)  // 0.5: the default, with no REFLECTIVITY line
        p.parameters = {"REFLECTIVITY " + std::to_string(reflectivity)};
      if (fogged) p.fog = phong::Fog{{0.8f, 0.8f, 0.8f}, 2.2f, 1.0f};
      ASSERT_TRUE(load(p));
      const phong::FlatCube sky = skyCube();
      const std::vector<phong::LightState> ls = lightsOf(0, 0.0);
      compare(render(), [&](const Hit& h) -> std::optional<glm::vec4> {
        const glm::vec3 r =
            glm::reflect(-glm::normalize(p.camera - h.position), glm::normalize(h.normal));
        if (onBorder(r)) return std::nullopt;
        return withFog(phong::paint({h.position, h.normal, p.texelColour()}, surroundingsOf(0), ls,
                                    sky, reflectivity),
                       h);
      });
    }
  }
}

// The texture's alpha passes through paint, as through phong.
TEST_F(Materials, PaintKeepsTheTextureAlpha) {
  Probe p;
  p.vs = "paint.vs";
  p.fs = "paint.fs";
  p.lights = {kSun};
  p.texel = {90, 160, 220, 128};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  EXPECT_EQ(got.at(kSize / 2, kSize / 2)[3], 128);
}

// ---- Glass -----------------------------------------------------------------------------------

TEST_F(Materials, GlassMixesRefractionAndReflectionByFresnel) {
  for (float eta : {1.33f, 1.5f, 2.4f}) {
    for (bool fogged : {false, true}) {
      SCOPED_TRACE("REFRACTION_INDEX " + std::to_string(eta) + (fogged ? ", fog" : ""));
      Probe p;
      p.vs = "glass.vs";
      p.fs = "glass.fs";
      if (eta != 1.33f) p.parameters = {"REFRACTION_INDEX " + std::to_string(eta)};
      if (fogged) p.fog = phong::Fog{{0.1f, 0.1f, 0.1f}, 1.9f, 0.9f};
      ASSERT_TRUE(load(p));
      const phong::FlatCube sky = skyCube();
      compare(render(), [&](const Hit& h) -> std::optional<glm::vec4> {
        const glm::vec3 n = glm::normalize(h.normal);
        const glm::vec3 v = glm::normalize(p.camera - h.position);
        if (onBorder(glm::reflect(-v, n)) || onBorder(glm::refract(-v, n, 1.0f / eta)))
          return std::nullopt;
        return withFog(phong::glass({h.position, h.normal, glm::vec4(1.0f)}, p.camera, sky, eta),
                       h);
      });
    }
  }
}

// Schlick's term: F0 head on, 1 at grazing, rising in between.
TEST(MaterialsShading, FresnelSchlick) {
  const float f0 = std::pow(0.33f / 2.33f, 2.0f);
  EXPECT_NEAR(phong::fresnel(1.0f, 1.33f), f0, 1e-6f);
  EXPECT_NEAR(phong::fresnel(0.0f, 1.33f), 1.0f, 1e-6f);
  EXPECT_NEAR(phong::fresnel(0.5f, 1.5f), 0.04f + 0.96f * std::pow(0.5f, 5.0f), 1e-6f);
  EXPECT_LT(phong::fresnel(0.9f, 1.33f), phong::fresnel(0.3f, 1.33f));
}

// Head on, glass shows the face behind it, mostly: (1 - F0) of it.
TEST(MaterialsShading, GlassHeadOnIsMostlyRefraction) {
  const phong::FlatCube sky = skyCube();
  const glm::vec4 c =
      phong::glass({{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, glm::vec4(1.0f)}, {0, 0, 5}, sky, 1.5f);
  const glm::vec4 want = 0.96f * sky.faces[5] + 0.04f * sky.faces[4];  // -Z through, +Z back
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], want[i], 1e-5f);
}

// ---- Fog in phong ----------------------------------------------------------------------------

// The scene's linear fog on phong.fs, both as the renderer specialises it per light signature
// and as written (a copy without the marker line, which the renderer compiles unchanged): before
// START the lit colour, at START + RANGE / 2 the average of the lit colour and the fog's, beyond
// START + RANGE the fog colour; every pixel as shading/ has it.
TEST_F(Materials, FogOnPhongBothPaths) {
  const std::string phongFs = readFile(kEngineShaders / "phong.fs");
  const std::string marker = "// phong:specialise-lights\n";
  const size_t at = phongFs.find(marker);
  ASSERT_NE(at, std::string::npos) << "phong.fs has lost its specialisation marker";
  std::string general = phongFs;
  general.erase(at, marker.size());
  writeFile(dir_.path() / "phong_general.fs", general);

  const phong::Fog fog{{0.7f, 0.75f, 0.8f}, 6.0f, 8.0f};
  const glm::vec3 camera{0.0f, 2.0f, 6.0f};
  for (const std::string fsName : {"phong.fs", "phong_general.fs"}) {
    // The centre pixel looks at a point of the floor this far away.
    for (float distance :
         {0.5f * fog.start, fog.start + 0.5f * fog.range, fog.start + 1.5f * fog.range}) {
      SCOPED_TRACE(fsName + ", centre at distance " + std::to_string(distance));
      Probe p;
      p.mesh = planeMesh(40.0f);
      p.vs = "phong.vs";
      p.fs = fsName;
      p.lights = {kSun, kLamp};
      p.texel = {220, 160, 60, 255};
      p.specularPower = 12.0f;
      p.fog = fog;
      p.camera = camera;
      const float along = std::sqrt(distance * distance - camera.y * camera.y);
      p.target = {0.0f, 0.0f, camera.z - along};
      ASSERT_TRUE(load(p));
      const std::vector<phong::LightState> ls = lightsOf(0, 0.0);
      auto lit = [&](glm::vec3 point) {
        return phong::shade({point, {0.0f, 1.0f, 0.0f}, p.texelColour()}, surroundingsOf(0), ls);
      };
      const phong::Pixels got = render();
      compare(got, [&](const Hit& h) -> std::optional<glm::vec4> {
        return withFog(lit(h.position), h);
      });
      const glm::vec4 l = phong::toPixel(lit(p.target));
      const glm::vec4 f = phong::toPixel(glm::vec4(fog.color, 1.0f));
      const glm::vec4 want = distance < fog.start               ? l
                             : distance > fog.start + fog.range ? f
                                                                : 0.5f * (l + f);
      const uint8_t* c = got.at(kSize / 2, kSize / 2);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], want[i], kTolerance) << "channel " << i;
      EXPECT_GT(std::abs(l.r - f.r) + std::abs(l.b - f.b), 60.0f)
          << "the lit and fog colours should differ, or the check proves nothing";
    }
  }
}

// Without #FOG the lit shaders show no trace of fog however far the surface is.
TEST_F(Materials, NoFogWithoutAFogSection) {
  Probe p;
  p.mesh = planeMesh(40.0f);
  p.vs = "phong.vs";
  p.fs = "phong.fs";
  p.lights = {kSun};
  p.camera = {0.0f, 1.0f, 6.0f};
  p.target = {0.0f, 0.0f, -30.0f};
  ASSERT_TRUE(load(p));
  const std::vector<phong::LightState> ls = lightsOf(0, 0.0);
  compare(render(), [&](const Hit& h) -> std::optional<glm::vec4> {
    return phong::shade({h.position, {0.0f, 1.0f, 0.0f}, p.texelColour()}, surroundingsOf(0), ls);
  });
}

// ---- Cube sampling helper --------------------------------------------------------------------

// cubeDirection inverts cubeCoord, and the face of a direction is its largest axis.
TEST(MaterialsShading, CubeCoordInvertsCubeDirection) {
  for (int face = 0; face < 6; ++face)
    for (float s : {0.1f, 0.5f, 0.8f})
      for (float t : {0.2f, 0.5f, 0.95f}) {
        const phong::CubeCoord c = phong::cubeCoord(2.5f * phong::cubeDirection(face, {s, t}));
        EXPECT_EQ(c.face, face);
        EXPECT_NEAR(c.st.x, s, 1e-6f);
        EXPECT_NEAR(c.st.y, t, 1e-6f);
      }
  EXPECT_EQ(phong::cubeCoord({0.2f, -3.0f, 1.0f}).face, 3);
  EXPECT_EQ(phong::cubeCoord({0.2f, 0.3f, -1.0f}).face, 5);
  // OpenGL's table: +Z's s grows with x, its t (rows) with -y; +Y's t with z.
  EXPECT_NEAR(phong::cubeCoord({0.5f, 0.0f, 1.0f}).st.x, 0.75f, 1e-6f);
  EXPECT_NEAR(phong::cubeCoord({0.0f, 0.5f, 1.0f}).st.y, 0.25f, 1e-6f);
  EXPECT_NEAR(phong::cubeCoord({0.0f, 1.0f, 0.5f}).st.y, 0.75f, 1e-6f);
}

}  // namespace
