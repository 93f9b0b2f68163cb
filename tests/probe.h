// Headless render probes: small scenes written to a temporary folder, drawn by the Renderer into
// Pixels, and compared pixel by pixel with a reference from shading/.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/gtc/type_precision.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"
#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "scene/scene.h"
#include "shading/shading.h"
#include "support.h"

namespace phong::test {

inline const std::filesystem::path kEngineShaders =
    std::filesystem::path(PHONG_SOURCE_DIR) / "shaders";

// "x, y, z", as scene files write a vector.
inline std::string vec(glm::vec3 v) {
  std::ostringstream s;
  s << v.x << ", " << v.y << ", " << v.z;
  return s.str();
}

// ---- Meshes and textures ------------------------------------------------------------------

// The plane y = 0, from -half to +half in X and Z, facing +Y (counter-clockwise seen from above),
// u = (x + half) / 2 half, v = (half - z) / 2 half; its binormal is (0, 0, binormalZ).
inline NfgMesh planeMesh(float half, float binormalZ = 1.0f) {
  NfgMesh m;
  const float xz[4][2] = {{-half, -half}, {-half, half}, {half, half}, {half, -half}};
  for (const auto& c : xz) {
    NfgVertex v;
    v.pos = {c[0], 0.0f, c[1]};
    v.norm = {0.0f, 1.0f, 0.0f};
    v.binorm = {0.0f, 0.0f, binormalZ};
    v.tgt = {1.0f, 0.0f, 0.0f};
    v.uv = {c[0] > 0 ? 1.0f : 0.0f, c[1] > 0 ? 0.0f : 1.0f};
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A vertex with its position, normal and uv; binormal +Z, tangent +X.
inline NfgVertex meshVertex(glm::vec3 pos, glm::vec3 norm, glm::vec2 uv) {
  NfgVertex v;
  v.pos = pos;
  v.norm = norm;
  v.binorm = {0.0f, 0.0f, 1.0f};
  v.tgt = {1.0f, 0.0f, 0.0f};
  v.uv = uv;
  return v;
}

// A unit sphere at the origin, counter-clockwise seen from outside, with exact unit normals.
inline NfgMesh sphereMesh(int slices, int stacks) {
  NfgMesh m;
  const float pi = 3.14159265358979f;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float theta = pi * static_cast<float>(i) / static_cast<float>(stacks);
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      m.vertices.push_back(meshVertex(p, p,
                                  {static_cast<float>(j) / static_cast<float>(slices),
                                   static_cast<float>(i) / static_cast<float>(stacks)}));
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j)
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

// A 4x4 texture of one colour, given as bytes so the shader's sample is exact.
inline Image flatImage(glm::u8vec4 c) {
  Image img{4, 4, 4, {}};
  for (int i = 0; i < 16; ++i) img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b, c.a});
  return img;
}

// ---- Probe scene blocks ------------------------------------------------------------------

// An SM.txt's #LIGHTS block: the ambient light, then each light's lines after its ID.
inline void writeLightsBlock(std::ostream& sm, glm::vec3 ambientColor, float ambientWeight,
                             const std::vector<std::string>& lights) {
  sm << "#LIGHTS: " << lights.size() << "\nAMBIENTCOLOR " << vec(ambientColor) << "\nAMBIENTWEIGHT "
     << ambientWeight << "\n";
  for (size_t i = 0; i < lights.size(); ++i) sm << "\nID " << i << "\n" << lights[i] << "\n";
}

// An SM.txt's #CAMERA block, up +Y, seeing from 0.1 to 100.
inline void writeCameraBlock(std::ostream& sm, float fovY, glm::vec3 position, glm::vec3 target) {
  sm << "\n#CAMERA\nNEAR 0.1\nFAR 100.0\nFOV " << fovY << "\nSPEED 5.0\nSPEED_ROT 1.0\nPOSITION "
     << vec(position) << "\nTARGET " << vec(target) << "\nUP 0.0, 1.0, 0.0\n";
}

inline void writeFogBlock(std::ostream& sm, const Fog& fog) {
  sm << "\n#FOG\nFOG_COLOR " << vec(fog.color) << "\nFOG_START " << fog.start << "\nFOG_RANGE "
     << fog.range << "\n";
}

// ---- Camera rays --------------------------------------------------------------------------

// The camera's projection times view, as the Renderer draws a square frame.
inline glm::mat4 viewProjection(const Camera& c, int size) {
  return projectionMatrix(c, size, size) * viewMatrix(c);
}

// The ray through (px, py) in pixels of a size x size frame ((0, 0) the top-left corner), from
// the near plane to the far plane.
struct PixelRay {
  glm::vec3 from, to;
};
inline PixelRay pixelRay(const Camera& c, int size, float px, float py) {
  const glm::mat4 inverse = glm::inverse(viewProjection(c, size));
  const float n = static_cast<float>(size);
  const float nx = px / n * 2.0f - 1.0f, ny = 1.0f - py / n * 2.0f;
  const glm::vec4 a = inverse * glm::vec4(nx, ny, -1.0f, 1.0f);
  const glm::vec4 b = inverse * glm::vec4(nx, ny, 1.0f, 1.0f);
  return {glm::vec3(a) / a.w, glm::vec3(b) / b.w};
}

// Where a ray meets the plane y = 0 between the near and far planes, clear of the edges of a
// plane of half size `half` (where a pixel may be half plane, half background).
inline std::optional<glm::vec3> onPlane(const PixelRay& r, float half) {
  const glm::vec3 dir = r.to - r.from;
  if (std::abs(dir.y) < 1e-6f) return std::nullopt;
  const float s = -r.from.y / dir.y;
  if (s <= 0.0f || s >= 1.0f) return std::nullopt;
  const glm::vec3 p = r.from + s * dir;
  const float margin = half - 0.1f;
  if (std::abs(p.x) > margin || std::abs(p.z) > margin) return std::nullopt;
  return p;
}

// ---- Pixel comparison ---------------------------------------------------------------------

// Pixels compared with a reference (0..255, unrounded) within `tolerance`, and the worst one.
struct PixelTally {
  explicit PixelTally(float limit) : tolerance(limit) {}

  float tolerance;  // of 255
  int checked = 0, bad = 0;
  float worst = 0.0f;
  std::string worstAt;

  // Compares pixel (x, y), whose fragment is at `world` where given; returns its largest error.
  float add(int x, int y, const uint8_t* px, glm::vec4 want,
            std::optional<glm::vec3> world = std::nullopt) {
    ++checked;
    float diff = 0.0f;
    for (int c = 0; c < 4; ++c)
      diff = std::max(diff, std::abs(static_cast<float>(px[c]) - want[c]));
    if (diff > tolerance) ++bad;
    if (diff > worst) {
      worst = diff;
      std::ostringstream s;
      s << "pixel (" << x << ", " << y << ")";
      if (world) s << " at world (" << vec(*world) << ")";
      s << ": got " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]) << " " << int(px[3])
        << ", expected " << want.r << " " << want.g << " " << want.b << " " << want.a;
      worstAt = s.str();
    }
    return diff;
  }

  // "B of N pixels differ by more than T/255<when>; the worst, by W: ..."
  std::string summary(std::string_view when = "") const {
    std::ostringstream s;
    s << bad << " of " << checked << " pixels differ by more than " << tolerance << "/255" << when
      << "; the worst, by " << worst << ": " << worstAt;
    return s.str();
  }
};

// ---- The fixture --------------------------------------------------------------------------

// A headless context of size x size pixels, a temporary folder, and one scene with its Renderer.
class HeadlessScene : public ::testing::Test {
 protected:
  // `what` names what cannot run without a context ("lighting probe").
  HeadlessScene(int size, std::string what) : size_(size), what_(std::move(what)) {}

  void SetUp() override {
    std::string error;
    context_ = GlContext::createHeadless(size_, size_, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context, so no " << what_
                          << " can run: " << error;
  }
  void TearDown() override {
    renderer_.reset();  // before the context
    context_.reset();
  }

  // Loads the scene at `sm` (engine shaders as the last root) and uploads it; a failure, or a
  // warning (any message at all with `anyMessageFails`), fails with the messages.
  ::testing::AssertionResult loadAndUpload(const std::filesystem::path& sm,
                                           bool anyMessageFails = false) {
    renderer_.reset();
    LoadOptions o;
    o.sm = sm;
    o.engineShaders = kEngineShaders;
    Diagnostics d;
    scene_ = loadScene(o, d);
    if (!scene_)
      return ::testing::AssertionFailure() << "the " << what_ << " scene does not load:\n"
                                           << format(d);
    renderer_ = Renderer::create(*scene_, d);
    if (!renderer_)
      return ::testing::AssertionFailure() << "the renderer refused the " << what_ << " scene:\n"
                                           << format(d);
    size_t expected = 0;
    for (const Diagnostic& m : d.items())
      expected += !expectedWarning_.empty() && m.severity == Severity::Warning &&
                  m.message.find(expectedWarning_) != std::string::npos;
    if (!expectedWarning_.empty() && expected == 0)
      return ::testing::AssertionFailure()
             << "no warning holding '" << expectedWarning_ << "':\n" << format(d);
    if (anyMessageFails ? d.items().size() > expected : d.warningCount() > expected)
      return ::testing::AssertionFailure() << "unexpected messages:\n" << format(d);
    return ::testing::AssertionSuccess();
  }

  // Warnings holding this text are expected (at least one), not failures.
  std::string expectedWarning_;

  Pixels render(const Camera& c, double t = 0.0) {
    renderer_->draw(phong::View::of(c, t, size_, size_));
    return renderer_->readPixels(size_, size_);
  }
  Pixels render(double t = 0.0) { return render(scene_->camera, t); }

  glm::mat4 viewProjection() const { return test::viewProjection(scene_->camera, size_); }
  PixelRay pixelRay(float px, float py) const {
    return test::pixelRay(scene_->camera, size_, px, py);
  }
  // Object `index`'s lights at time t, as the Renderer places them.
  std::vector<LightState> lightsOf(size_t index, double t) const {
    std::vector<LightState> out;
    for (int i : scene_->objects.at(index).lights)
      out.push_back(lightAt(scene_->lights.at(static_cast<size_t>(i)), t));
    return out;
  }
  // What the lighting model needs of the scene around object `index`.
  Surroundings surroundingsOf(size_t index) const {
    return {scene_->camera.position, scene_->ambientColor, scene_->ambientWeight,
            scene_->objects.at(index).specularPower};
  }
  // The pixel a world point falls in.
  glm::ivec2 pixelOf(glm::vec3 world) const {
    const glm::vec4 c = viewProjection() * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    const float n = static_cast<float>(size_);
    return {static_cast<int>(std::floor((ndc.x + 1.0f) * 0.5f * n)),
            static_cast<int>(std::floor((1.0f - ndc.y) * 0.5f * n))};
  }

  int size_;
  std::string what_;
  TempDir dir_;
  std::optional<GlContext> context_;
  std::optional<Scene> scene_;
  std::optional<Renderer> renderer_;
};

}  // namespace phong::test
