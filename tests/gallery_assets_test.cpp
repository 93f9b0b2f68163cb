// The gallery scenes' generated assets (scenes/{spot,fog,sky,glass,fire,normalmap,lights,
// shadows}/{models,textures} and scenes/tarea10/textures/materials/): `phong_make_assets SCENE
// OUTDIR` (tools/gallery.cpp) reproduces the committed files byte for byte; the meshes are well
// formed; the sky's six faces join without seams and its cross holds the same faces; the normal
// map holds unit normals facing out; the fire's textures have the channels its shader reads;
// every scene passes `phong check` and names only files that exist.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>
#include <set>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/tga.h"
#include "generated_assets.h"
#include "scene/cube.h"
#include "shading/shading.h"

namespace fs = std::filesystem;

namespace {

using namespace phong::test;

const fs::path kScenes = fs::path(PHONG_SOURCE_DIR) / "scenes";
constexpr uintmax_t kMaxGalleryBytes = 8u * 1024u * 1024u;

struct GalleryScene {
  const char* name;    // the tool's sub-command
  const char* folder;  // under scenes/
  const char* subdir;  // where its files lie inside the folder ("" : models/ and textures/)
  size_t files;        // how many it writes
  bool writesSm = false;  // and the scene's SM.txt
};

const GalleryScene kGallery[] = {
    {"spot", "spot", "", 10},
    {"fog", "fog", "", 8},
    {"sky", "sky", "", 12},
    {"glass", "glass", "", 8},
    {"fire", "fire", "", 10},
    {"normalmap", "normalmap", "", 6},
    {"lights", "lights", "", 10, true},
    {"shadows", "shadows", "", 14},
    {"tarea10-materials", "tarea10", "textures/materials", 7},
};

// Every gallery scene's assets, generated once per test process, each into a folder of its own.
class GalleryAssets : public GeneratedAssetsTest<GalleryAssets> {
 protected:
  static void SetUpTestSuite() {
    startIn("phong_gallery_assets");
    for (const GalleryScene& s : kGallery)
      problem_ += runMakeAssets(std::string(s.name) + " " + shellQuote((out_ / s.name).string()));
  }

  static fs::path generated(const GalleryScene& s) { return out_ / s.name; }
  static const GalleryScene& scene(const std::string& name) {
    for (const GalleryScene& s : kGallery)
      if (name == s.name) return s;
    return kGallery[0];
  }
};

TEST_F(GalleryAssets, GeneratorWritesExactlyTheCommittedFiles) {
  uintmax_t total = 0;
  for (const GalleryScene& s : kGallery) {
    SCOPED_TRACE(s.name);
    const fs::path committed = kScenes / s.folder;
    std::set<std::string> made = assetFiles(generated(s), s.subdir);
    std::set<std::string> kept = assetFiles(committed, s.subdir);
    if (s.writesSm) {
      made.insert("SM.txt");
      kept.insert("SM.txt");
    }
    EXPECT_EQ(made.size(), s.files);
    EXPECT_EQ(kept, made)
        << "regenerate with phong_make_assets " << s.name << " " << committed.string();
    for (const std::string& name : made) {
      SCOPED_TRACE(name);
      total += fs::file_size(generated(s) / name);
      EXPECT_TRUE(readFile(generated(s) / name) == readFile(committed / name))
          << "the generator's output differs from the committed file; regenerate with "
             "phong_make_assets "
          << s.name << " " << committed.string();
    }
  }
  EXPECT_GT(total, 0u);
  EXPECT_LE(total, kMaxGalleryBytes);
}

TEST_F(GalleryAssets, MeshesAreWellFormed) {
  for (const GalleryScene& s : kGallery)
    for (const std::string& name : assetFiles(generated(s), s.subdir)) {
      if (fs::path(name).extension() != ".nfg") continue;
      SCOPED_TRACE(std::string(s.name) + "/" + name);
      phong::Diagnostics d;
      const phong::NfgMesh mesh = phong::parseNfg(readFile(generated(s) / name), name, d);
      ASSERT_FALSE(d.hasErrors()) << phong::format(d);
      ASSERT_GT(mesh.indices.size(), 0u);
      const MeshFaults f = meshFaults(mesh);
      EXPECT_EQ(f.badUnit, 0u) << "normals, tangents or binormals not of unit length";
      EXPECT_EQ(f.badFrame, 0u) << "tangent frames whose cross(tgt, binorm) opposes the normal";
      EXPECT_EQ(f.badWinding, 0u) << "triangles wound against their normals";
    }
}

// The texel of a size x size cube face that a direction samples (NEAREST), by OpenGL's cube map
// rules (shading::cubeCoord); t = 0 is a face's first row, the loader's bottom row.
struct CubeTexel {
  int face, x, y;
};
CubeTexel cubeTexel(glm::vec3 d, int size) {
  const phong::CubeCoord c = phong::cubeCoord(d);
  auto texel = [size](float st) {
    return std::clamp(static_cast<int>(std::floor(st * static_cast<float>(size))), 0, size - 1);
  };
  return {c.face, texel(c.st.x), texel(c.st.y)};
}
// The direction of a face's texel centre (the inverse of cubeTexel).
glm::vec3 texelDirection(int face, int x, int y, int size) {
  const float n = static_cast<float>(size);
  return phong::cubeDirection(
      face, {(static_cast<float>(x) + 0.5f) / n, (static_cast<float>(y) + 0.5f) / n});
}

std::array<phong::Image, 6> skyFaces(const fs::path& dir) {
  const char* names[6] = {"sky_px.tga", "sky_nx.tga", "sky_py.tga",
                          "sky_ny.tga", "sky_pz.tga", "sky_nz.tga"};
  std::array<phong::Image, 6> faces;
  for (size_t f = 0; f < 6; ++f) {
    phong::Diagnostics d;
    faces[f] = loadTga(dir / names[f], d);
    EXPECT_FALSE(d.hasErrors()) << phong::format(d);
  }
  return faces;
}

TEST_F(GalleryAssets, SkyFacesJoinWithoutSeamsSkyAboveGroundBelow) {
  const std::array<phong::Image, 6> faces = skyFaces(generated(scene("sky")) / "textures");
  for (const phong::Image& f : faces) {
    ASSERT_EQ(f.width, 256);
    ASSERT_EQ(f.height, 256);
    ASSERT_EQ(f.channels, 3);
  }
  // Each border texel against the texel one step further on, across the edge on the next face:
  // neighbours in a smooth sky, so close in colour unless a face is turned or mirrored.
  constexpr int n = 256;
  double sum = 0.0;
  int count = 0, worst = 0;
  for (int f = 0; f < 6; ++f)
    for (int i = 0; i < n; ++i)
      for (const auto& [x, y, dx, dy] : {std::array{0, i, -1, 0}, std::array{n - 1, i, 1, 0},
                                         std::array{i, 0, 0, -1}, std::array{i, n - 1, 0, 1}}) {
        const CubeTexel t = cubeTexel(texelDirection(f, x + dx, y + dy, n), n);
        EXPECT_NE(t.face, f);
        const uint8_t* p = faces[static_cast<size_t>(f)].at(x, y);
        const uint8_t* q = faces[static_cast<size_t>(t.face)].at(t.x, t.y);
        int diff = 0;
        for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(int(p[k]) - int(q[k])));
        sum += diff;
        worst = std::max(worst, diff);
        ++count;
      }
  EXPECT_LT(sum / count, 3.0) << "mean difference across the faces' edges";
  EXPECT_LT(worst, 48) << "largest difference across an edge";
  // The zenith (+Y) is blue, the nadir (-Y) a darker ground, the horizon pale.
  const uint8_t* zenith = faces[2].at(n / 2, n / 2);
  const uint8_t* nadir = faces[3].at(n / 2, n / 2);
  EXPECT_GT(zenith[2], zenith[0] + 60);
  EXPECT_GT(phong::meanLuminance(faces[2]), phong::meanLuminance(faces[3]) + 40.0);
  const CubeTexel horizon = cubeTexel({0.0f, 0.01f, -1.0f}, n);
  const uint8_t* h = faces[static_cast<size_t>(horizon.face)].at(horizon.x, horizon.y);
  EXPECT_GT(h[0] + h[1] + h[2], zenith[0] + zenith[1] + zenith[2]);
  EXPECT_LT(nadir[0] + nadir[1] + nadir[2], h[0] + h[1] + h[2]);
  // The sun stands opposite the scenes' sun light (POS/DIR 0.3, -1, -0.4): a white texel there.
  const CubeTexel sun = cubeTexel(-glm::vec3(0.3f, -1.0f, -0.4f), n);
  const uint8_t* s = faces[static_cast<size_t>(sun.face)].at(sun.x, sun.y);
  EXPECT_GE(std::min({s[0], s[1], s[2]}), 235);
}

TEST_F(GalleryAssets, SkyCrossHoldsTheSameFacesAsTheSixFiles) {
  const std::array<phong::Image, 6> faces = skyFaces(generated(scene("sky")) / "textures");
  phong::Diagnostics d;
  const phong::Image cross = loadTga(generated(scene("glass")) / "textures/sky_cross.tga", d);
  ASSERT_FALSE(d.hasErrors()) << phong::format(d);
  std::string why;
  const auto cut = phong::splitCross(cross, why);
  ASSERT_TRUE(cut) << why;
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE((*cut)[f].pixels == faces[f].pixels) << "face " << f;
  // The default scene's proposal uses the same sky.
  const std::array<phong::Image, 6> next =
      skyFaces(generated(scene("tarea10-materials")) / "textures/materials");
  for (size_t f = 0; f < 6; ++f) EXPECT_TRUE(next[f].pixels == faces[f].pixels) << "face " << f;
}

TEST_F(GalleryAssets, NormalMapHoldsUnitNormalsFacingOut) {
  for (const char* s : {"normalmap", "fire"}) {
    SCOPED_TRACE(s);
    phong::Diagnostics d;
    const phong::Image map = loadTga(generated(scene(s)) / "textures/bricks_normal.tga", d);
    ASSERT_FALSE(d.hasErrors()) << phong::format(d);
    ASSERT_EQ(map.channels, 3);
    int bad = 0, tilted = 0;
    for (size_t i = 0; i + 2 < map.pixels.size(); i += 3) {
      const glm::dvec3 n =
          glm::dvec3(map.pixels[i], map.pixels[i + 1], map.pixels[i + 2]) / 127.5 - 1.0;
      if (std::fabs(glm::length(n) - 1.0) > 0.02 || n.z <= 0.0) ++bad;
      if (n.z < 0.9) ++tilted;
    }
    EXPECT_EQ(bad, 0) << "texels that do not decode to a unit normal facing out";
    // The bevels tilt the normal; the brick faces and joints are nearly flat.
    const int texels = map.width * map.height;
    EXPECT_GT(tilted, texels / 20);
    EXPECT_LT(tilted, texels / 2);
  }
}

TEST_F(GalleryAssets, FireTexturesHaveTheChannelsItsShaderReads) {
  const fs::path dir = generated(scene("fire")) / "textures";
  phong::Diagnostics d;
  const phong::Image colour = loadTga(dir / "fire.tga", d);
  const phong::Image noise = loadTga(dir / "fire_displacement.tga", d);
  const phong::Image mask = loadTga(dir / "fire_mask.tga", d);
  ASSERT_FALSE(d.hasErrors()) << phong::format(d);
  EXPECT_EQ(colour.channels, 4);
  EXPECT_EQ(mask.channels, 4);
  EXPECT_EQ(noise.channels, 3);
  // The colour's alpha fades out towards the top; the mask is empty at the quad's border and
  // full in the flame's body, low and in the middle.
  EXPECT_GT(colour.at(64, 4)[3], 200);
  EXPECT_LT(colour.at(64, 127)[3], 40);
  for (int i = 0; i < mask.width; ++i) {
    EXPECT_EQ(mask.at(i, 0)[0], 0);
    EXPECT_EQ(mask.at(i, mask.height - 1)[0], 0);
    EXPECT_EQ(mask.at(0, i)[0], 0);
    EXPECT_EQ(mask.at(mask.width - 1, i)[0], 0);
  }
  EXPECT_EQ(mask.at(64, 36)[0], 255);
  // The displacement repeats: its opposite edges are neighbours.
  int seam = 0;
  for (int i = 0; i < noise.width; ++i)
    for (int k = 0; k < 2; ++k) {
      seam =
          std::max(seam, std::abs(int(noise.at(0, i)[k]) - int(noise.at(noise.width - 1, i)[k])));
      seam =
          std::max(seam, std::abs(int(noise.at(i, 0)[k]) - int(noise.at(i, noise.height - 1)[k])));
    }
  EXPECT_LT(seam, 16);
}

// Every gallery scene loads without a warning; RM.txt names only files that exist; both files
// use LF endings and end in a newline.
TEST(GalleryScenes, CheckCleanlyAndNameExistingFiles) {
  struct Files {
    const char* folder;
    const char* sm;
    const char* rm;
  };
  const Files kFiles[] = {
      {"spot", "SM.txt", "RM.txt"},    {"fog", "SM.txt", "RM.txt"},
      {"sky", "SM.txt", "RM.txt"},     {"glass", "SM.txt", "RM.txt"},
      {"fire", "SM.txt", "RM.txt"},    {"normalmap", "SM.txt", "RM.txt"},
      {"tarea10", "SM.txt", "RM.txt"},
  };
  for (const Files& f : kFiles) {
    SCOPED_TRACE(f.folder);
    const fs::path dir = kScenes / f.folder;
    ASSERT_NO_FATAL_FAILURE(expectLfText(dir, {f.sm, f.rm}));
    expectRmFilesExist(dir, f.rm);
    const CommandResult r =
        runCommand(shellQuote(PHONG_BINARY) + " check " + shellQuote((dir / f.sm).string()) +
                   " --rm " + shellQuote((dir / f.rm).string()));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(r.has("0 errors, 0 warnings")) << r.output;
  }
}

}  // namespace
