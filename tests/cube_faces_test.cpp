// Cube textures, from each layout an RM.txt may give them in, drawn by the engine's sky shader.
// The faces are generated from a function of direction, folded into the layout by OpenGL's cube
// map rule (shading::cubeDirection) and docs/FORMATS.md's cross cells; every pixel of a view along
// each axis must show that function of its view ray. So each face sits where its name says, is
// neither flipped nor turned, and the sky has no seams (docs/MATERIALS.md, "Cube faces").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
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

constexpr int kSize = 65;  // odd: the centre pixel's ray is the view axis
constexpr int kFace = 32;  // texels along a face's side

using namespace phong::test;

glm::u8vec4 toBytes(glm::vec3 c) {
  const glm::vec3 b = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return {static_cast<uint8_t>(b.r), static_cast<uint8_t>(b.g), static_cast<uint8_t>(b.b), 255};
}

// The sky each test draws: a colour per direction.
using SkyFunction = std::function<glm::vec3(glm::vec3 direction)>;

// The colour of a direction, smooth across the whole sphere: direction * 0.5 + 0.5.
glm::vec3 gradient(glm::vec3 d) { return glm::normalize(d) * 0.5f + 0.5f; }

// A flat colour per face, each far from the others; +Y brighter than -Y.
constexpr std::array<glm::vec3, 6> kFlat = {{{0.9f, 0.15f, 0.15f},
                                             {0.15f, 0.8f, 0.8f},
                                             {0.95f, 0.95f, 0.5f},
                                             {0.25f, 0.15f, 0.1f},
                                             {0.15f, 0.8f, 0.25f},
                                             {0.3f, 0.25f, 0.9f}}};
glm::vec3 flat(glm::vec3 d) { return kFlat[static_cast<size_t>(phong::cubeCoord(d).face)]; }

// The six faces, +X, -X, +Y, -Y, +Z, -Z, each texel the function at its centre's direction:
// texel (i, j) of a face, j counting the image's rows in the order they are stored (first row
// first, as the TGA loader gives them and glTexImage2D reads them), is (s, t) = ((i + 0.5) / n,
// (j + 0.5) / n) in OpenGL's cube map rule.
std::array<phong::Image, 6> makeFaces(const SkyFunction& sky) {
  std::array<phong::Image, 6> faces;
  for (int f = 0; f < 6; ++f) {
    phong::Image& img = faces[static_cast<size_t>(f)];
    img = {kFace, kFace, 3, {}};
    for (int j = 0; j < kFace; ++j)
      for (int i = 0; i < kFace; ++i) {
        const glm::vec2 st((static_cast<float>(i) + 0.5f) / kFace,
                           (static_cast<float>(j) + 0.5f) / kFace);
        const glm::u8vec4 c = toBytes(sky(phong::cubeDirection(f, st)));
        img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b});
      }
  }
  return faces;
}

// docs/FORMATS.md's cross: 4 x 3 cells, (column, row), rows counted in storage order (bottom-up
// in the TGA file): +X (2, 1), -X (0, 1), +Y (1, 0), -Y (1, 2), +Z (1, 1), -Z (3, 1). The
// unused cells are magenta.
phong::Image makeCross(const std::array<phong::Image, 6>& faces) {
  constexpr int kCells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  phong::Image cross{4 * kFace, 3 * kFace, 3, {}};
  for (int i = 0; i < cross.width * cross.height; ++i)
    cross.pixels.insert(cross.pixels.end(), {255, 0, 255});
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < kFace; ++y)
      for (int x = 0; x < kFace; ++x) {
        const uint8_t* from = faces[static_cast<size_t>(f)].at(x, y);
        uint8_t* to =
            cross.pixels.data() + (static_cast<size_t>(kCells[f][1] * kFace + y) * cross.width +
                                   static_cast<size_t>(kCells[f][0] * kFace + x)) *
                                      3;
        std::copy(from, from + 3, to);
      }
  return cross;
}

enum class Layout {
  Cross,
  SixFiles,
  NamedFaces,
  Folder,
  FolderOfNames,
  NamePrefix,
  CrossWithComponents
};

std::string layoutName(Layout l) {
  switch (l) {
    case Layout::Cross:
      return "Cross";
    case Layout::SixFiles:
      return "SixFiles";
    case Layout::NamedFaces:
      return "NamedFaces";
    case Layout::Folder:
      return "Folder";
    case Layout::FolderOfNames:
      return "FolderOfNames";
    case Layout::NamePrefix:
      return "NamePrefix";
    case Layout::CrossWithComponents:
      return "CrossWithComponents";
  }
  return "?";
}

// Writes the faces in `layout` into `dir` and returns the cube texture's RM record lines.
std::string writeCube(const fs::path& dir, Layout layout,
                      const std::array<phong::Image, 6>& faces) {
  static const char* kFiles[6] = {"px.tga", "nx.tga", "py.tga", "ny.tga", "pz.tga", "nz.tga"};
  std::string lines;
  switch (layout) {
    case Layout::Cross:
      writeImage(dir / "sky_cross.tga", makeCross(faces));
      return "FILE sky_cross.tga\n";
    case Layout::SixFiles:
      for (int f = 0; f < 6; ++f) {
        writeImage(dir / kFiles[f], faces[static_cast<size_t>(f)]);
        lines += std::string("FILE ") + kFiles[f] + "\n";
      }
      return lines;
    case Layout::NamedFaces: {
      // Listed out of order: the names say where each goes.
      static const char* kNames[6] = {"RIGHT", "LEFT", "TOP", "BOTTOM", "FRONT", "BACK"};
      for (int f : {5, 2, 1, 4, 0, 3}) {
        writeImage(dir / kFiles[f], faces[static_cast<size_t>(f)]);
        lines += std::string(kNames[f]) + " " + kFiles[f] + "\n";
      }
      return lines;
    }
    case Layout::Folder:
      for (int f = 0; f < 6; ++f)
        writeImage(dir / "sky_faces" / (std::to_string(f) + ".tga"), faces[static_cast<size_t>(f)]);
      return "FILE sky_faces\n";
    // Faces by name (docs/DIALECTS.md): front is +Z, back -Z.
    case Layout::FolderOfNames: {
      static const char* kWords[6] = {"right", "left", "top", "bottom", "front", "back"};
      for (int f = 0; f < 6; ++f)
        writeImage(dir / "Skydome2" / (std::string(kWords[f]) + ".tga"),
                   faces[static_cast<size_t>(f)]);
      return "FILE \"Skydome2/\"\n";
    }
    case Layout::NamePrefix: {
      static const char* kWords[6] = {"Right", "Left", "Top", "Bottom", "Front", "Back"};
      for (int f = 0; f < 6; ++f)
        writeImage(dir / "Skydome" / (std::string("skybox_") + kWords[f] + ".tga"),
                   faces[static_cast<size_t>(f)]);
      return "FILE Skydome/skybox_\n";
    }
    case Layout::CrossWithComponents: {
      // The cross holds the faces in the wrong cells; the components are right and win.
      std::array<phong::Image, 6> wrong = faces;
      std::rotate(wrong.begin(), wrong.begin() + 1, wrong.end());
      writeImage(dir / "envMap.tga", makeCross(wrong));
      lines = "FILE envMap.tga\n";
      for (int f = 0; f < 6; ++f) {
        writeImage(dir / "components" / kFiles[f], faces[static_cast<size_t>(f)]);
        lines += std::string("COMPONENT components/") + kFiles[f] + "\n";
      }
      return lines;
    }
  }
  return lines;
}

// A box around the origin, half size 1, each face split in two triangles.
phong::NfgMesh boxMesh() {
  phong::NfgMesh m;
  for (int corner = 0; corner < 8; ++corner) {
    phong::NfgVertex v;
    v.pos = {corner & 1 ? 1.0f : -1.0f, corner & 2 ? 1.0f : -1.0f, corner & 4 ? 1.0f : -1.0f};
    m.vertices.push_back(v);  // zero normals, as course sky boxes have
  }
  m.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
               2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  return m;
}

// A 2 x 2 square in the plane z = 0, facing +Z.
phong::NfgMesh squareMesh() {
  phong::NfgMesh m;
  for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
    phong::NfgVertex v;
    v.pos = {c.x, c.y, 0.0f};
    v.norm = {0.0f, 0.0f, 1.0f};
    v.uv = c * 0.5f + 0.5f;
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

struct View {
  glm::vec3 axis;
  glm::vec3 up;
  const char* name;
};
const View kViews[6] = {{{1, 0, 0}, {0, 1, 0}, "+X"},  {{-1, 0, 0}, {0, 1, 0}, "-X"},
                        {{0, 1, 0}, {0, 0, -1}, "+Y"}, {{0, -1, 0}, {0, 0, 1}, "-Y"},
                        {{0, 0, 1}, {0, 1, 0}, "+Z"},  {{0, 0, -1}, {0, 1, 0}, "-Z"}};

// Somewhere off the origin: the sky follows the camera.
const glm::vec3 kEye{3.0f, -1.5f, 7.0f};

class SkyScene : public HeadlessScene {
 protected:
  SkyScene() : HeadlessScene(kSize, "sky probe") {}

  // A scene of the sky box alone (SCALE far beyond the far plane: z = w keeps it), with the
  // cube texture of `sky` in `layout`; with `squareOrder` < 0 a white square drawn by unlit
  // before the sky, > 0 after it.
  ::testing::AssertionResult load(Layout layout, const SkyFunction& sky, const char* filter,
                                  int squareOrder = 0) {
    renderer_.reset();
    const fs::path& dir = dir_.path();
    writeFile(dir / "box.nfg", phong::writeNfg(boxMesh()));
    writeFile(dir / "square.nfg", phong::writeNfg(squareMesh()));
    writeImage(dir / "white.tga", phong::Image{1, 1, 3, {255, 255, 255}});
    writeFile(dir / "RM.txt",
              "#Models: 2\nID 0\nFILE box.nfg\nID 1\nFILE square.nfg\n"
              "#2D Textures: 1\nID 0\nFILE white.tga\nTILING CLAMP\n"
              "#Cube Textures: 1\nID 0\n" +
                  writeCube(dir, layout, makeFaces(sky)) + "WRAP CLAMP\nFILTER " + filter +
                  "\n#Shaders: 2\nID 0\nVS sky.vs\nFS sky.fs\nSTATES 1\nSTATE DEPTH_TEST\n"
                  "ID 1\nVS unlit.vs\nFS unlit.fs\nSTATES 1\nSTATE DEPTH_TEST\n");
    const std::string skyObject =
        "ID 0\nMODEL 0\nNUM_TEXTURES 0\nNUM_CUBE_TEXTURES 1\nCUBETEX 0\nSHADER 0\nNUM_LIGHTS 0\n"
        "POSITION 0, 0, 0\nROTATION 0, 0, 0\nSCALE 500, 500, 500\n";
    const std::string square =
        "ID 1\nMODEL 1\nNUM_TEXTURES 1\nTEXTURE 0\nNUM_CUBE_TEXTURES 0\nSHADER 1\nNUM_LIGHTS 0\n"
        "POSITION " +
        vec(kEye + glm::vec3(0.0f, 0.0f, -4.0f)) + "\nROTATION 0, 0, 0\nSCALE 1, 1, 1\n";
    std::string objects;
    if (squareOrder == 0)
      objects = "#Objects: 1\n" + skyObject;
    else if (squareOrder < 0)
      objects = "#Objects: 2\n" + square + skyObject;
    else
      objects = "#Objects: 2\n" + skyObject + square;
    writeFile(dir / "SM.txt", objects + "\n#CAMERA\nNEAR 0.1\nFAR 50\nFOV 1.2\nPOSITION " +
                                  vec(kEye) + "\nTARGET " + vec(kEye + glm::vec3(0, 0, -1)) +
                                  "\nUP 0, 1, 0\n");
    return loadAndUpload(dir / "SM.txt");
  }

  phong::Camera camera(const View& v) const {
    phong::Camera c = scene_->camera;
    c.position = kEye;
    c.target = kEye + v.axis;
    c.up = v.up;
    return c;
  }

  // The world direction of the ray through pixel (x, y)'s centre, row 0 at the top.
  static glm::vec3 rayAt(const phong::Camera& c, int x, int y) {
    const PixelRay r =
        phong::test::pixelRay(c, kSize, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    return glm::normalize(r.to - r.from);
  }

  // Compares every pixel with the sky function along its ray; returns the worst difference.
  float compareWithSky(const phong::Pixels& got, const phong::Camera& c, const SkyFunction& sky,
                       float tolerance, const std::function<bool(glm::vec3)>& skip = {}) {
    int bad = 0, checked = 0;
    float worst = 0.0f;
    std::string worstAt;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec3 d = rayAt(c, x, y);
        if (skip && skip(d)) continue;
        const glm::vec4 want(toBytes(sky(d)));
        const uint8_t* px = got.at(x, y);
        ++checked;
        float diff = 0.0f;
        for (int i = 0; i < 3; ++i) diff = std::max(diff, std::abs(float(px[i]) - want[i]));
        if (diff > tolerance) ++bad;
        if (diff > worst) {
          worst = diff;
          std::ostringstream s;
          s << "pixel (" << x << ", " << y << ") looking along (" << vec(d) << "): got "
            << int(px[0]) << " " << int(px[1]) << " " << int(px[2]) << ", expected " << want.r
            << " " << want.g << " " << want.b;
          worstAt = s.str();
        }
      }
    EXPECT_EQ(bad, 0) << bad << " of " << checked << " pixels differ by more than " << tolerance
                      << "/255; the worst, by " << worst << ": " << worstAt;
    EXPECT_GT(checked, kSize * kSize / 2);
    return worst;
  }
};

class CubeFaces : public SkyScene, public ::testing::WithParamInterface<Layout> {};

// One colour per face: the centre of the view along each axis is that face's colour, and so is
// every pixel away from the face borders.
TEST_P(CubeFaces, EachAxisShowsItsFace) {
  ASSERT_TRUE(load(GetParam(), flat, "NEAREST NEAREST"));
  for (int f = 0; f < 6; ++f) {
    const View& v = kViews[f];
    SCOPED_TRACE(std::string("looking along ") + v.name);
    const phong::Camera c = camera(v);
    const phong::Pixels got = render(c);
    const uint8_t* centre = got.at(kSize / 2, kSize / 2);
    const glm::u8vec4 want = toBytes(kFlat[static_cast<size_t>(f)]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(centre[i], want[i]) << "channel " << i;
    compareWithSky(got, c, flat, 0.0f,
                   [](glm::vec3 d) { return phong::cubeCoord(d).edge < 0.01f; });
  }
}

// Colour = direction * 0.5 + 0.5 everywhere, filtered linearly: every pixel of every view
// matches its ray, borders and corners included.
TEST_P(CubeFaces, FacesAreNeitherFlippedNorTurned) {
  ASSERT_TRUE(load(GetParam(), gradient, "LINEAR LINEAR"));
  for (const View& v : kViews) {
    SCOPED_TRACE(std::string("looking along ") + v.name);
    const phong::Camera c = camera(v);
    compareWithSky(render(c), c, gradient, 3.0f);
  }
  // And a view across a corner, where three faces meet.
  phong::Camera c = scene_->camera;
  c.position = kEye;
  c.target = kEye + glm::vec3(1.0f, 1.0f, -1.0f);
  c.up = {0.0f, 1.0f, 0.0f};
  SCOPED_TRACE("looking at the corner +X +Y -Z");
  compareWithSky(render(c), c, gradient, 3.0f);
}

INSTANTIATE_TEST_SUITE_P(EachLayout, CubeFaces,
                         ::testing::Values(Layout::Cross, Layout::SixFiles, Layout::NamedFaces,
                                           Layout::Folder, Layout::FolderOfNames,
                                           Layout::NamePrefix, Layout::CrossWithComponents),
                         [](const ::testing::TestParamInfo<Layout>& p) {
                           return layoutName(p.param);
                         });

// The sky is behind everything, whichever is drawn first: a square in front of the camera
// keeps its pixels, the sky fills the rest.
using SkyDepth = SkyScene;

TEST_F(SkyDepth, SkyIsBehindWhicheverIsDrawnFirst) {
  for (int order : {-1, 1}) {
    SCOPED_TRACE(order < 0 ? "square first" : "sky first");
    ASSERT_TRUE(load(Layout::SixFiles, gradient, "LINEAR LINEAR", order));
    const phong::Camera c = camera(kViews[5]);
    const phong::Pixels got = render(c);
    const uint8_t* centre = got.at(kSize / 2, kSize / 2);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(centre[i], 255) << "the white square is hidden";
    // The square, 2 wide at distance 4 with a vertical view of 1.2 rad, spans about 37% of the
    // frame: the corners show the sky.
    compareWithSky(got, c, gradient, 3.0f, [&](glm::vec3 d) {
      const glm::vec3 onSquarePlane = d * (4.0f / -d.z);
      return std::abs(onSquarePlane.x) < 1.1f && std::abs(onSquarePlane.y) < 1.1f;
    });
  }
}

}  // namespace
