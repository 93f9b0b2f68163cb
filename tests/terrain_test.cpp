// Height maps (scene/terrain.h) and the terrain shader (shaders/terrain.*).
//
// Terrain: grids displaced by height maps, their sampling, the default HEIGHT_SCALE, and both
// corpus sources (an object's HEIGHTMAP naming a RAW, a model's TERRAIN_FILE TGA) applied when
// small scenes load; `phong check` on the corpus entries that have height maps.
// TerrainRender: probes as in render_test.cpp: a plane y = 0 facing +Y drawn headless with
// terrain.vs/terrain.fs, its pixels compared with shading/ (terrainTexel, shade without specular,
// fogged) at the fragment the pixel's centre ray meets, within 2/255.
#include "scene/terrain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_precision.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"
#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "probe.h"
#include "scene/scene.h"
#include "shading/shading.h"
#include "support.h"

namespace fs = std::filesystem;

namespace {

using namespace phong::test;

// A flat grid in XZ at y = 0: `cells` x `cells` cells over sizeX x sizeZ centred on the origin,
// uv 0..1 across, v growing towards -Z (as the corpus terrains and tarea10's ground have it).
phong::NfgMesh flatGrid(int cells, float sizeX, float sizeZ) {
  phong::NfgMesh m;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float u = float(i) / float(cells), v = float(j) / float(cells);
      phong::NfgVertex vx;
      vx.pos = {-sizeX / 2 + sizeX * u, 0.0f, sizeZ / 2 - sizeZ * v};
      vx.norm = {0.0f, 1.0f, 0.0f};
      vx.tgt = {1.0f, 0.0f, 0.0f};
      vx.binorm = {0.0f, 0.0f, -1.0f};
      vx.uv = {u, v};
      m.vertices.push_back(vx);
    }
  const auto id = [cells](int i, int j) { return uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
      m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j),
                                         id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

// A height map whose sample (col, row) is f(col, row); row 0 is v = 0.
template <class F>
phong::HeightMap heightMap(int n, F f) {
  phong::HeightMap h{"test", n, {}};
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) h.heights.push_back(static_cast<uint8_t>(f(c, r)));
  return h;
}

void expectNear(glm::vec3 got, glm::vec3 want, float tolerance, const std::string& what) {
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], tolerance)
        << what << " axis " << k << ": got (" << vec(got) << "), expected (" << vec(want) << ")";
}

// ---- Terrain: sampling, displacement, default scale ---------------------------------------

TEST(Terrain, BilinearSampling) {
  // Row 0 (v = 0): 10, 50; row 1 (v = 1): 90, 250.
  const phong::HeightMap h =
      heightMap(2, [](int c, int r) { return r == 0 ? (c ? 50 : 10) : (c ? 250 : 90); });
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {0.0f, 0.0f}), 10.0f / 255.0f);
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {1.0f, 0.0f}), 50.0f / 255.0f);
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {0.0f, 1.0f}), 90.0f / 255.0f);
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {1.0f, 1.0f}), 250.0f / 255.0f);
  // (0.25, 0.75): bottom 10 + 40 * 0.25 = 20, top 90 + 160 * 0.25 = 130, 20 + 110 * 0.75.
  EXPECT_NEAR(phong::sampleHeight(h, {0.25f, 0.75f}), (20.0f + 110.0f * 0.75f) / 255.0f, 1e-6f);
  EXPECT_NEAR(phong::sampleHeight(h, {0.5f, 0.5f}),
              (10.0f + 50.0f + 90.0f + 250.0f) / 4.0f / 255.0f, 1e-6f);
  // Clamped to [0, 1].
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {-1.0f, 2.0f}), 90.0f / 255.0f);
  EXPECT_FLOAT_EQ(phong::sampleHeight(h, {3.0f, -0.5f}), 50.0f / 255.0f);
}

TEST(Terrain, SamplesSitOnTheGridCorners) {
  // 5 x 5 samples: sample (c, r) at uv (c / 4, r / 4).
  const phong::HeightMap h = heightMap(5, [](int c, int r) { return 10 * c + 50 * r; });
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      EXPECT_NEAR(phong::sampleHeight(h, {float(c) / 4.0f, float(r) / 4.0f}),
                  (10.0f * float(c) + 50.0f * float(r)) / 255.0f, 1e-6f);
  // Between samples, linear in each direction.
  EXPECT_NEAR(phong::sampleHeight(h, {0.125f, 0.0f}), 5.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(phong::sampleHeight(h, {0.0f, 0.625f}), 125.0f / 255.0f, 1e-6f);
}

// A ramp rising along u (towards +X): heights and normals of a plane tilted about Z.
TEST(Terrain, RampAlongUTiltsTheNormalsTowardsMinusX) {
  const float side = 20.0f, scale = 4.0f;
  const phong::NfgMesh flat = flatGrid(8, side, side);
  const phong::HeightMap ramp = heightMap(5, [](int c, int) { return 60 * c; });  // 0..240
  std::string why;
  const std::optional<phong::Displacement> d = phong::displaceGrid(flat, ramp, scale, why);
  ASSERT_TRUE(d) << why;
  EXPECT_TRUE(d->warning.empty()) << d->warning;
  ASSERT_EQ(d->mesh.vertices.size(), flat.vertices.size());
  EXPECT_EQ(d->mesh.indices, flat.indices);
  const float rise = scale * 240.0f / 255.0f;  // over the whole side
  const glm::vec3 normal = glm::normalize(glm::vec3(-rise, side, 0.0f));
  const glm::vec3 tangent = glm::normalize(glm::vec3(side, rise, 0.0f));
  for (size_t i = 0; i < flat.vertices.size(); ++i) {
    const phong::NfgVertex &a = flat.vertices[i], &b = d->mesh.vertices[i];
    SCOPED_TRACE("vertex " + std::to_string(i));
    expectNear(b.pos, {a.pos.x, rise * a.uv.x, a.pos.z}, 1e-4f, "position");
    expectNear(b.norm, normal, 1e-5f, "normal");
    expectNear(b.tgt, tangent, 1e-5f, "tangent");
    expectNear(b.binorm, {0.0f, 0.0f, -1.0f}, 1e-5f, "binormal");
    EXPECT_EQ(b.uv, a.uv);
  }
}

// A ramp rising along v, i.e. with the rows (row 0 at v = 0, the +Z edge): the ground rises
// towards -Z, and its normals lean towards +Z.
TEST(Terrain, RampAlongVFollowsTheRows) {
  const float side = 10.0f, scale = 2.0f;
  const phong::NfgMesh flat = flatGrid(4, side, side);
  const phong::HeightMap ramp = heightMap(3, [](int, int r) { return 100 * r; });  // 0, 100, 200
  std::string why;
  const std::optional<phong::Displacement> d = phong::displaceGrid(flat, ramp, scale, why);
  ASSERT_TRUE(d) << why;
  const float rise = scale * 200.0f / 255.0f;
  const glm::vec3 normal = glm::normalize(glm::vec3(0.0f, side, rise));
  for (size_t i = 0; i < flat.vertices.size(); ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i));
    const phong::NfgVertex &a = flat.vertices[i], &b = d->mesh.vertices[i];
    EXPECT_NEAR(b.pos.y, rise * a.uv.y, 1e-4f);
    expectNear(b.norm, normal, 1e-5f, "normal");
    expectNear(b.binorm, glm::normalize(glm::vec3(0.0f, rise, -side)), 1e-5f, "binormal");
    expectNear(b.tgt, {1.0f, 0.0f, 0.0f}, 1e-5f, "tangent");
  }
}

// A single bump: central differences one cell either way give a symmetric, upward frame.
TEST(Terrain, NormalsFromCentralDifferences) {
  const phong::NfgMesh flat = flatGrid(4, 8.0f, 8.0f);
  // 5 x 5 samples on the 4 x 4 cells: the centre sample 255, its 4 neighbours 128, the rest 0.
  const phong::HeightMap bump = heightMap(5, [](int c, int r) {
    const int d = std::abs(c - 2) + std::abs(r - 2);
    return d == 0 ? 255 : d == 1 ? 128 : 0;
  });
  std::string why;
  const std::optional<phong::Displacement> d = phong::displaceGrid(flat, bump, 2.0f, why);
  ASSERT_TRUE(d) << why;
  const auto at = [&](int i, int j) { return d->mesh.vertices[size_t(j * 5 + i)]; };
  expectNear(at(2, 2).norm, {0.0f, 1.0f, 0.0f}, 1e-6f, "top of the bump");
  EXPECT_NEAR(at(2, 2).pos.y, 2.0f, 1e-6f);
  // At (3, 2), one cell towards +X: h(2) = 2, h(4) = 0 over two cells (4 units): slope -0.5.
  expectNear(at(3, 2).norm, glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f)), 1e-5f, "east flank");
  expectNear(at(1, 2).norm, glm::normalize(glm::vec3(-0.5f, 1.0f, 0.0f)), 1e-5f, "west flank");
  // One cell towards +v (-Z): the ground falls towards -Z, the normal leans to -Z.
  expectNear(at(2, 3).norm, glm::normalize(glm::vec3(0.0f, 1.0f, -0.5f)), 1e-5f, "far flank");
  // At the border one-sided: (4, 2) sees h(3) = 128/255*2 and h(4) = 0 over one cell (2 units).
  const float s = 128.0f / 255.0f * 2.0f / 2.0f;
  expectNear(at(4, 2).norm, glm::normalize(glm::vec3(s, 1.0f, 0.0f)), 1e-5f, "edge");
  for (const phong::NfgVertex& v : d->mesh.vertices) {
    EXPECT_NEAR(glm::length(v.norm), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(v.tgt), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(v.binorm), 1.0f, 1e-5f);
    EXPECT_GT(v.norm.y, 0.0f);
    EXPECT_NEAR(glm::dot(v.norm, v.tgt), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(v.norm, v.binorm), 0.0f, 1e-5f);
  }
}

TEST(Terrain, DefaultScaleIsATenthOfTheLargerSide) {
  EXPECT_NEAR(phong::defaultHeightScale(flatGrid(4, 30.0f, 20.0f)), 3.0f, 1e-4f);
  EXPECT_NEAR(phong::defaultHeightScale(flatGrid(4, 12.0f, 50.0f)), 5.0f, 1e-4f);
  EXPECT_FLOAT_EQ(phong::kDefaultHeightScaleShare, 0.1f);
  // The corpus's terrain grid (113 units across) gets hills of at most 11.3.
}

TEST(Terrain, UvOnALineIsNoGrid) {
  phong::NfgMesh m = flatGrid(2, 4.0f, 4.0f);
  for (phong::NfgVertex& v : m.vertices) v.uv = {v.uv.x, 0.5f};
  std::string why;
  EXPECT_FALSE(phong::displaceGrid(m, heightMap(2, [](int, int) { return 9; }), 1.0f, why));
  EXPECT_NE(why.find("uv coordinates do not span an area"), std::string::npos) << why;
}

TEST(Terrain, CurvedMeshIsDisplacedWithAWarning) {
  phong::NfgMesh m = flatGrid(4, 4.0f, 4.0f);
  for (phong::NfgVertex& v : m.vertices) v.pos.y = v.pos.x * v.pos.x;
  std::string why;
  const auto d = phong::displaceGrid(m, heightMap(2, [](int, int) { return 255; }), 1.0f, why);
  ASSERT_TRUE(d) << why;
  EXPECT_NE(d->warning.find("not a flat grid"), std::string::npos) << d->warning;
  EXPECT_NEAR(d->mesh.vertices[0].pos.y, m.vertices[0].pos.y + 1.0f, 1e-5f);
}

// ---- Terrain: loading ----------------------------------------------------------------------

struct Loaded {
  std::optional<phong::Scene> scene;
  phong::Diagnostics diags;
  std::string text() const { return phong::format(diags); }
};

Loaded load(const fs::path& sm) {
  Loaded l;
  phong::LoadOptions o;
  o.sm = sm;
  l.scene = phong::loadScene(o, l.diags);
  return l;
}

phong::Image solidImage(int n, uint8_t value) {
  phong::Image img{n, n, 3, {}};
  img.pixels.assign(size_t(n * n * 3), value);
  return img;
}

// 4 x 4 cells, 8 x 8 units: the default scale is 0.8.
constexpr float kGridSide = 8.0f;
constexpr float kGridDefault = 0.8f;

std::string object(int id, int model, const std::string& extra) {
  return "ID " + std::to_string(id) + "\nMODEL " + std::to_string(model) +
         "\nNUM_TEXTURES 0\nSHADER 0\n" + extra;
}

// Both sources: a RAW named by #Height Map and an object's HEIGHTMAP; a TGA after TERRAIN_FILE.
TEST(Terrain, BothSourcesAppliedWhenLoading) {
  TempDir dir;
  writeFile(dir / "grid.nfg", phong::writeNfg(flatGrid(4, kGridSide, kGridSide)));
  // RAW: the picture's top row first. Its first row (v = 1, the -Z edge) is 255, the rest 0.
  std::vector<uint8_t> raw(25, 0);
  std::fill(raw.begin(), raw.begin() + 5, uint8_t(255));
  writeBytes(dir / "h.raw", raw);
  // TGA: rows bottom-up; its bottom row (v = 0, the +Z edge) is 255, the rest 0.
  phong::Image tga = solidImage(5, 0);
  std::fill(tga.pixels.begin(), tga.pixels.begin() + 15, uint8_t(255));
  writeImage(dir / "h.tga", tga);
  writeFile(dir / "s.vs", "void main() { gl_Position = vec4(0.0); }\n");
  writeFile(dir / "s.fs", "void main() { gl_FragColor = vec4(1.0); }\n");
  writeFile(dir / "RM.txt",
            "#Models: 2\nID 0\nFILE grid.nfg\nID 1\nTERRAIN_FILE grid.nfg\nh.tga\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n"
            "#Height Map: 1\nID 0\nFILE h.raw\n");
  writeFile(dir / "SM.txt",
            "#Objects: 6\n" + object(0, 0, "HEIGHTMAP 0\n") +  // RAW
                object(1, 0, "") +                             // flat
                object(2, 1, "") +                             // TGA
                object(3, 0, "NUM_SPECIFIC_PARAMETER 1\nHEIGHT_SCALE 2.0\nHEIGHTMAP 0\n") +
                object(4, 0, "HEIGHTMAP 0\n") +  // as 0
                object(5, 1, "NUM_SPECIFIC_PARAMETER 1\nHEIGHT_SCALE 3.0\nHEIGHTMAP 0\n"));
  const Loaded l = load(dir / "SM.txt");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_EQ(l.diags.items().size(), 0u) << l.text();
  const phong::Scene& s = *l.scene;
  ASSERT_EQ(s.objects.size(), 6u);
  // Two models from RM.txt, then one per (model, map, scale): objects 0 and 4 share one.
  ASSERT_EQ(s.models.size(), 2u + 4u);
  const auto model = [&](int object) -> const phong::Model& {
    return s.models[size_t(s.objects[size_t(object)].model)];
  };
  const auto heightAt = [](const phong::Model& m, float v) {
    for (const phong::NfgVertex& x : m.mesh.vertices)
      if (std::fabs(x.uv.y - v) < 1e-6f && x.uv.x == 0.0f) return x.pos.y;
    return -1.0f;
  };
  EXPECT_EQ(s.objects[1].model, 0) << "an object without a height map keeps the flat model";
  EXPECT_EQ(heightAt(s.models[0], 1.0f), 0.0f) << "the flat model itself is not displaced";
  EXPECT_EQ(heightAt(s.models[1], 0.0f), 0.0f) << "the TERRAIN_FILE model itself stays flat";
  EXPECT_GE(s.objects[0].model, 2);
  EXPECT_EQ(s.objects[4].model, s.objects[0].model);
  // RAW: high at v = 1, default scale.
  EXPECT_NEAR(heightAt(model(0), 1.0f), kGridDefault, 1e-5f);
  EXPECT_NEAR(heightAt(model(0), 0.0f), 0.0f, 1e-6f);
  ASSERT_TRUE(model(0).heightMap);
  EXPECT_EQ(fs::path(model(0).heightMap->path).filename(), "h.raw");
  // TERRAIN_FILE's TGA: high at v = 0.
  EXPECT_GE(s.objects[2].model, 2);
  EXPECT_NEAR(heightAt(model(2), 0.0f), kGridDefault, 1e-5f);
  EXPECT_NEAR(heightAt(model(2), 1.0f), 0.0f, 1e-6f);
  // HEIGHT_SCALE.
  EXPECT_NEAR(heightAt(model(3), 1.0f), 2.0f, 1e-5f);
  // An object's HEIGHTMAP wins over its model's TERRAIN_FILE map.
  EXPECT_NEAR(heightAt(model(5), 1.0f), 3.0f, 1e-5f);
  EXPECT_NEAR(heightAt(model(5), 0.0f), 0.0f, 1e-6f);
  // The displaced copies keep the model's record (its ID and file).
  EXPECT_EQ(model(0).head.id, 0);
  EXPECT_EQ(model(2).head.id, 1);
  EXPECT_EQ(fs::path(model(2).path).filename(), "grid.nfg");
}

TEST(Terrain, HeightScaleWithoutAHeightMapIsAWarning) {
  TempDir dir;
  writeFile(dir / "grid.nfg", phong::writeNfg(flatGrid(2, 4.0f, 4.0f)));
  writeFile(dir / "s.vs", "void main() { gl_Position = vec4(0.0); }\n");
  writeFile(dir / "s.fs", "void main() { gl_FragColor = vec4(1.0); }\n");
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE grid.nfg\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt",
            "#Objects: 1\n" + object(0, 0, "NUM_SPECIFIC_PARAMETER 1\nHEIGHT_SCALE 2.0\n"));
  const Loaded l = load(dir / "SM.txt");
  ASSERT_TRUE(l.scene) << l.text();
  ASSERT_EQ(l.diags.items().size(), 1u) << l.text();
  EXPECT_NE(l.text().find("SM.txt:2:1: warning: object 0 has HEIGHT_SCALE 2 but no height map"),
            std::string::npos)
      << l.text();
  EXPECT_EQ(l.text().find("unknown specific parameter"), std::string::npos) << l.text();
  EXPECT_EQ(l.scene->models.size(), 1u);
}

TEST(Terrain, HeightMapOnAMeshWithoutAGridIsAWarning) {
  TempDir dir;
  phong::NfgMesh line = flatGrid(2, 4.0f, 4.0f);
  for (phong::NfgVertex& v : line.vertices) v.uv = {0.5f, v.uv.y};
  writeFile(dir / "line.nfg", phong::writeNfg(line));
  writeBytes(dir / "h.raw", std::vector<uint8_t>(4, 100));
  writeFile(dir / "s.vs", "void main() { gl_Position = vec4(0.0); }\n");
  writeFile(dir / "s.fs", "void main() { gl_FragColor = vec4(1.0); }\n");
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\nFILE line.nfg\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n"
            "#Height Map: 1\nID 0\nFILE h.raw\n");
  writeFile(dir / "SM.txt", "#Objects: 1\n" + object(0, 0, "HEIGHTMAP 0\n"));
  const Loaded l = load(dir / "SM.txt");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_NE(l.text().find("SM.txt:2:1: warning: object 0 has height map 'h.raw', but cannot lay "
                          "it on model 0 ('line.nfg'): its uv coordinates do not span an area"),
            std::string::npos)
      << l.text();
  EXPECT_NE(l.text().find("; drawn flat"), std::string::npos) << l.text();
  EXPECT_EQ(l.scene->objects[0].model, 0);
  EXPECT_EQ(l.scene->models.size(), 1u);
}

// ---- Terrain: the corpus -------------------------------------------------------------------

TEST(Terrain, CorpusNhan1989HeightMapApplied) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  const auto r = runPhongInCorpus("Nhan1989__SimpleOpenGLESFramework",
                                  "check Resources/SM.txt --rm Resources/RM.txt");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  // 7 models and the terrain's displaced copy.
  EXPECT_TRUE(r.has("resources: 8 models,")) << r.output;
  EXPECT_TRUE(
      r.lineHas({"model 5:", "Terrain.nfg", "1089 vertices", "height map heightmap.raw 128x128"}))
      << r.output;
}

TEST(Terrain, CorpusGameGlTerrainFileApplied) {
  REQUIRE_CORPUS("precision19__Game-GL");
  const auto r = runPhongInCorpus(
      "precision19__Game-GL",
      "check TrainingFramework/Managers/SM.txt --rm TrainingFramework/Managers/RM.txt");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  EXPECT_TRUE(r.has("resources: 7 models,")) << r.output;
  EXPECT_TRUE(r.lineHas({"model 3:", "Terrain.nfg", "height map heightmap.tga 128x128"}))
      << r.output;
}

// The two corpus copies of the course's height map (Nhan1989's RAW, Game-GL's TGA) agree once
// loaded: the reason a RAW's first row is read as the picture's top.
TEST(Terrain, CorpusRawAndTgaCopiesAgree) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  REQUIRE_CORPUS("precision19__Game-GL");
  const fs::path corpus(PHONG_CORPUS_DIR);
  const Loaded a = load(corpus / "Nhan1989__SimpleOpenGLESFramework/Resources/SM.txt");
  const Loaded b = load(corpus / "precision19__Game-GL/TrainingFramework/Managers/SM.txt");
  ASSERT_TRUE(a.scene) << a.text();
  ASSERT_TRUE(b.scene) << b.text();
  ASSERT_EQ(a.scene->heightMaps.size(), 1u);
  const phong::HeightMap& raw = a.scene->heightMaps[0];
  const phong::HeightMap* tga = nullptr;
  for (const phong::Model& m : b.scene->models)
    if (m.heightMap) tga = &*m.heightMap;
  ASSERT_TRUE(tga);
  ASSERT_EQ(raw.size, tga->size);
  double close = 0;
  for (size_t i = 0; i < raw.heights.size(); ++i)
    close += std::abs(int(raw.heights[i]) - int(tga->heights[i])) <= 8 ? 1 : 0;
  EXPECT_GT(close / double(raw.heights.size()), 0.9);
}

// ---- TerrainRender: probes -----------------------------------------------------------------

constexpr int kSize = 64;
constexpr float kTolerance = 2.0f;

using Rgba = glm::u8vec4;

// A w x 1 image of the given colours, left to right.
phong::Image strip(const std::vector<Rgba>& colours) {
  phong::Image img{int(colours.size()), 1, 4, {}};
  for (Rgba c : colours) img.pixels.insert(img.pixels.end(), {c.r, c.g, c.b, c.a});
  return img;
}

glm::vec4 unit(Rgba c) { return glm::vec4(c) / 255.0f; }

struct TerrainProbe {
  std::vector<Rgba> blend{{255, 0, 0, 255}};  // strip, NEAREST, CLAMP
  std::vector<Rgba> t1{{200, 60, 40, 255}}, t2{{50, 180, 70, 255}}, t3{{40, 70, 200, 255}};
  float tiling = 1.0f;
  std::vector<std::string> lights = {
      "POS/DIR 0.3, -1.0, 0.2\nTYPE DIRECTIONAL\nCOLOR 0.9, 0.85, 0.8"};
  glm::vec3 ambientColor{0.5f, 0.6f, 0.7f};
  float ambientWeight = 0.2f;
  std::optional<std::string> fog;  // the #FOG block's lines
  glm::vec3 camera{0.0f, 3.0f, 3.0f}, target{0.0f};
  float half = 6.0f;
};

fs::path writeProbe(const fs::path& dir, const TerrainProbe& p) {
  writeFile(dir / "plane.nfg", phong::writeNfg(planeMesh(p.half, -1.0f)));
  writeImage(dir / "blend.tga", strip(p.blend));
  writeImage(dir / "t1.tga", strip(p.t1));
  writeImage(dir / "t2.tga", strip(p.t2));
  writeImage(dir / "t3.tga", strip(p.t3));
  std::string rm = "#Models: 1\nID 0\nFILE plane.nfg\n#2D Textures: 4\n";
  rm += "ID 0\nFILE blend.tga\nTILING CLAMP\nFILTER NEAREST NEAREST\n";
  for (int i = 1; i <= 3; ++i)
    rm += "ID " + std::to_string(i) + "\nFILE t" + std::to_string(i) +
          ".tga\nTILING REPEAT\nFILTER NEAREST NEAREST\n";
  rm +=
      "#Shaders: 1\nID 0\nVS terrain.vs\nFS terrain.fs\nSTATES 2\nSTATE CULLING\nSTATE "
      "DEPTH_TEST\n";
  writeFile(dir / "RM.txt", rm);
  std::ostringstream sm;
  sm << "#Objects: 1\nID 0\nMODEL 0\nNUM_TEXTURES 4\nTEXTURE 0\nTEXTURE 1\nTEXTURE 2\nTEXTURE "
        "3\nSHADER 0\nNUM_LIGHTS "
     << p.lights.size() << "\n";
  for (size_t i = 0; i < p.lights.size(); ++i) sm << "LIGHT " << i << "\n";
  sm << "TILING_FACTOR " << p.tiling << "\n\n";
  writeLightsBlock(sm, p.ambientColor, p.ambientWeight, p.lights);
  if (p.fog) sm << "\n#FOG\n" << *p.fog << "\n";
  writeCameraBlock(sm, 0.9f, p.camera, p.target);
  writeFile(dir / "SM.txt", sm.str());
  return dir / "SM.txt";
}

class TerrainRender : public HeadlessScene {
 protected:
  TerrainRender() : HeadlessScene(kSize, "terrain probe") {}

  ::testing::AssertionResult load(const TerrainProbe& p) {
    ::testing::AssertionResult loaded = loadAndUpload(writeProbe(dir_.path(), p), true);
    if (loaded) probe_ = p;
    return loaded;
  }

  // Where the ray through (px, py) in pixels (0, 0 the top-left corner) meets the plane.
  std::optional<glm::vec3> planeAt(float px, float py) const {
    return onPlane(pixelRay(px, py), probe_.half);
  }

  glm::vec2 uvOf(glm::vec3 p) const {
    return {(p.x + probe_.half) / (2.0f * probe_.half), (probe_.half - p.z) / (2.0f * probe_.half)};
  }

  // NEAREST lookups, as the GPU makes them: the texel a coordinate falls in (REPEAT or CLAMP).
  static glm::vec4 nearest(const std::vector<Rgba>& strip, float u, bool repeat) {
    const int n = int(strip.size());
    float x = repeat ? u - std::floor(u) : std::clamp(u, 0.0f, 1.0f);
    const int i = std::clamp(int(std::floor(x * float(n))), 0, n - 1);
    return unit(strip[size_t(i)]);
  }
  // The texels' indices at uv: which blend texel, which tiled texel; for spotting pixels that
  // straddle a texel edge.
  std::pair<int, int> texelIndices(glm::vec2 uv) const {
    const int nb = int(probe_.blend.size());
    const float t = uv.x * probe_.tiling;
    const int nt = int(std::max({probe_.t1.size(), probe_.t2.size(), probe_.t3.size()}));
    return {std::clamp(int(std::floor(uv.x * float(nb))), 0, nb - 1),
            int(std::floor((t - std::floor(t)) * float(nt))) + nt * int(std::floor(t))};
  }

  glm::vec4 texelAt(glm::vec2 uv) const {
    const float tu = uv.x * probe_.tiling;
    return phong::terrainTexel(glm::vec3(nearest(probe_.blend, uv.x, false)),
                               nearest(probe_.t1, tu, true), nearest(probe_.t2, tu, true),
                               nearest(probe_.t3, tu, true));
  }

  // Ambient + diffuse: the lighting model with every specular colour zero.
  glm::vec4 litAt(glm::vec3 p, glm::vec4 texel) const {
    std::vector<phong::LightState> lights = lightsOf(0, 0.0);
    for (phong::LightState& l : lights) l.specularColor = glm::vec3(0.0f);
    const phong::Fragment f{p, {0.0f, 1.0f, 0.0f}, texel};
    const phong::Surroundings s{scene_->camera.position, scene_->ambientColor,
                                scene_->ambientWeight, 10.0f};
    return phong::shade(f, s, lights);
  }

  glm::vec4 expectedAt(glm::vec3 p) const {
    glm::vec4 c = litAt(p, texelAt(uvOf(p)));
    if (scene_->fog) c = phong::fogged(c, *scene_->fog, glm::distance(scene_->camera.position, p));
    return phong::toPixel(c);
  }

  // Every pixel whose centre falls on the plane, and whose corners fall in the same texels,
  // against the reference; returns how many were compared.
  int compareWithReference(const phong::Pixels& got) {
    PixelTally tally{kTolerance};
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const std::optional<glm::vec3> p = planeAt(float(x) + 0.5f, float(y) + 0.5f);
        if (!p) continue;
        bool straddles = false;
        for (glm::vec2 corner :
             {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)}) {
          const std::optional<glm::vec3> q = planeAt(float(x) + corner.x, float(y) + corner.y);
          straddles |= !q || texelIndices(uvOf(*q)) != texelIndices(uvOf(*p));
        }
        if (straddles) continue;
        tally.add(x, y, got.at(x, y), expectedAt(*p), *p);
      }
    const int checked = tally.checked;
    EXPECT_EQ(tally.bad, 0) << tally.summary();
    EXPECT_GT(checked, 300) << "too few pixels fall on the probe plane";
    return checked;
  }

  glm::vec3 colourAt(const phong::Pixels& got, glm::vec3 world) const {
    const glm::ivec2 px = pixelOf(world);
    if (px.x < 0 || px.y < 0 || px.x >= kSize || px.y >= kSize) {
      ADD_FAILURE() << "(" << vec(world) << ") is outside the frame";
      return glm::vec3(-1.0f);
    }
    const uint8_t* c = got.at(px.x, px.y);
    return {c[0], c[1], c[2]};
  }

  TerrainProbe probe_;
};

const Rgba kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255};

// Three bands of the blend map, pure red, green and blue, select textures 1, 2 and 3.
TEST_F(TerrainRender, BlendWeightsSelectTheTextures) {
  TerrainProbe p;
  p.blend = {kRed, kGreen, kBlue};
  p.half = 3.0f;
  p.camera = {0.0f, 5.0f, 4.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  compareWithReference(got);
  // The middle of each band (u = 1/6, 1/2, 5/6 at z = 0) has that texture's colour, lit.
  const float h = p.half;
  const std::vector<Rgba>* textures[] = {&p.t1, &p.t2, &p.t3};
  for (int band = 0; band < 3; ++band) {
    SCOPED_TRACE("band " + std::to_string(band));
    const glm::vec3 at(-h + 2.0f * h * (float(band) + 0.5f) / 3.0f, 0.0f, 0.0f);
    const glm::vec3 want = glm::vec3(phong::toPixel(litAt(at, unit((*textures[band])[0]))));
    const glm::vec3 c = colourAt(got, at);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], want[k], 2.5f) << "channel " << k;
  }
}

// Mixed weights are normalised by their sum: (128, 64, 0) is 2/3 texture 1 and 1/3 texture 2,
// and (255, 255, 255) the mean of all three; black gives opaque black.
TEST_F(TerrainRender, MixedWeightsAreNormalised) {
  TerrainProbe p;
  p.blend = {{128, 64, 0, 255}, {255, 255, 255, 255}, {0, 0, 0, 255}};
  p.half = 3.0f;
  p.camera = {0.0f, 5.0f, 4.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  compareWithReference(got);
  const glm::vec4 mean = (unit(p.t1[0]) + unit(p.t2[0]) + unit(p.t3[0])) / 3.0f;
  EXPECT_NEAR(
      phong::terrainTexel({0.5f, 0.25f, 0.0f}, unit(p.t1[0]), unit(p.t2[0]), unit(p.t3[0])).r,
      (2.0f * 200.0f + 50.0f) / 3.0f / 255.0f, 1e-6f);
  const glm::vec4 all =
      phong::terrainTexel({1.0f, 1.0f, 1.0f}, unit(p.t1[0]), unit(p.t2[0]), unit(p.t3[0]));
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(all[k], mean[k], 1e-6f);
  EXPECT_EQ(phong::terrainTexel({0.0f, 0.0f, 0.0f}, unit(p.t1[0]), unit(p.t2[0]), unit(p.t3[0])),
            glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const glm::vec3 dark = colourAt(got, {p.half * 2.0f / 3.0f, 0.0f, 0.0f});
  EXPECT_EQ(dark, glm::vec3(0.0f));
}

// The tiled textures repeat TILING_FACTOR times across the terrain; the blend map does not.
TEST_F(TerrainRender, TilingRepeatsTheTexturesNotTheBlendMap) {
  TerrainProbe p;
  p.blend = {kRed, kGreen};  // texture 1 on the left half (x < 0), texture 2 on the right
  p.t1 = {{230, 230, 230, 255}, {30, 30, 30, 255}};  // a light and a dark stripe
  p.t2 = {{60, 200, 90, 255}};
  p.tiling = 3.0f;
  p.half = 3.0f;
  p.camera = {0.0f, 5.0f, 4.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  compareWithReference(got);
  // Along z = 0, u = (x + 3) / 6: texture 1 repeats 3 times across the whole width, its light
  // and dark stripes 1 unit each (light from x = -3, dark from -2, light from -1); the blend
  // map, not tiled, gives texture 1 for x < 0 and texture 2 for x > 0.
  const glm::vec3 a = colourAt(got, {-2.5f, 0.0f, 0.0f}), b = colourAt(got, {-1.5f, 0.0f, 0.0f}),
                  c = colourAt(got, {-0.5f, 0.0f, 0.0f});
  EXPECT_GT(a.r, b.r + 100.0f) << "light, then dark: texture 1 tiled (untiled it is light there)";
  EXPECT_GT(c.r, b.r + 100.0f) << "dark, then light again";
  EXPECT_LT(b.g, 60.0f) << "at x = -1.5 the blend map is still red (tiled, it would be green)";
  for (float x : {0.5f, 1.5f, 2.5f}) {
    const glm::vec3 right = colourAt(got, {x, 0.0f, 0.0f});
    EXPECT_GT(right.g, right.r + 60.0f) << "texture 2 (green) at x = " << x;
  }
}

// Rough ground: ambient + diffuse, no highlight where phong.fs would have one.
TEST_F(TerrainRender, AmbientAndDiffuseWithoutSpecular) {
  const glm::vec3 light(-0.5f, -2.0f, 2.5f);
  TerrainProbe p;
  p.t1 = {{180, 180, 180, 255}};
  p.lights = {"POS/DIR " + vec(light) + "\nTYPE DIRECTIONAL\nCOLOR 1.0, 1.0, 1.0",
              "POS/DIR 1.0, 1.0, -1.0\nTYPE POINT\nCOLOR 0.2, 0.3, 0.4",
              "POS/DIR -1.0, 2.0, 0.0\nTYPE SPOT\nCOLOR 0.3, 0.2, 0.1\nSPOT_DIRECTION 0, -1, "
              "0\nSPOT_ANGLE 20, 30"};
  p.ambientWeight = 0.1f;
  // The camera where the plane mirrors the sun into it: phong.fs would be brightest at the centre.
  p.target = {0.0f, 0.0f, 0.0f};
  p.camera = 3.0f * glm::normalize(glm::vec3(light.x, -light.y, light.z));
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  compareWithReference(got);
  // At the centre pixel phong.fs's model has its highlight: well above what is drawn.
  const std::optional<glm::vec3> at = planeAt(kSize / 2 + 0.5f, kSize / 2 + 0.5f);
  ASSERT_TRUE(at);
  const std::vector<phong::LightState> lights = lightsOf(0, 0.0);
  const glm::vec4 phongColour = phong::toPixel(phong::shade(
      {*at, {0, 1, 0}, unit(p.t1[0])},
      {scene_->camera.position, scene_->ambientColor, scene_->ambientWeight, 10.0f}, lights));
  const uint8_t* centre = got.at(kSize / 2, kSize / 2);
  EXPECT_GT(phongColour.b, 250.0f);
  EXPECT_LT(float(centre[2]), phongColour.b - 60.0f) << "no highlight";
  // Only the ambient term where no light reaches: every light off.
  p.lights.clear();
  ASSERT_TRUE(load(p));
  const glm::vec3 ambient = colourAt(render(), {0.0f, 0.0f, 0.0f});
  EXPECT_NEAR(ambient.r, 0.5f * 0.1f * 180.0f, 1.0f);
  EXPECT_NEAR(ambient.b, 0.7f * 0.1f * 180.0f, 1.0f);
}

// Linear fog: before START the lit colour, from START + RANGE on the fog colour, the average
// halfway.
TEST_F(TerrainRender, LinearFog) {
  TerrainProbe p;
  p.fog = "FOG_COLOR 0.9, 0.5, 0.2\nFOG_START 4.5\nFOG_RANGE 3.0";
  p.camera = {0.0f, 2.0f, 5.0f};
  p.target = {0.0f, 0.0f, -1.0f};
  ASSERT_TRUE(load(p));
  const phong::Pixels got = render();
  compareWithReference(got);
  // Each pixel by the distance of its fragment from the camera.
  const glm::vec3 fog(0.9f * 255, 0.5f * 255, 0.2f * 255);
  int before = 0, beyond = 0, halfway = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::optional<glm::vec3> at = planeAt(float(x) + 0.5f, float(y) + 0.5f);
      if (!at) continue;
      const float d = glm::distance(scene_->camera.position, *at);
      const glm::vec3 lit = glm::vec3(phong::toPixel(litAt(*at, unit(p.t1[0]))));
      const uint8_t* px = got.at(x, y);
      const glm::vec3 c(px[0], px[1], px[2]);
      SCOPED_TRACE("pixel " + std::to_string(x) + ", " + std::to_string(y) + " at distance " +
                   std::to_string(d));
      if (d < 4.4f) {
        ++before;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], lit[k], kTolerance);
      } else if (d > 7.6f) {
        ++beyond;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], fog[k], 1.0f);
      } else if (std::abs(d - 6.0f) < 0.03f) {
        ++halfway;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], (lit[k] + fog[k]) / 2.0f, kTolerance);
      }
    }
  EXPECT_GT(before, 20);
  EXPECT_GT(beyond, 20);
  EXPECT_GT(halfway, 5);
  // The CPU helper: the same three cases.
  const phong::Fog f{{0.9f, 0.5f, 0.2f}, 4.5f, 3.0f};
  const glm::vec4 colour(0.1f, 0.2f, 0.3f, 0.7f);
  EXPECT_EQ(phong::fogged(colour, f, 4.0f), colour);
  EXPECT_EQ(phong::fogged(colour, f, 9.0f), glm::vec4(0.9f, 0.5f, 0.2f, 0.7f));
  const glm::vec4 half = phong::fogged(colour, f, 6.0f);
  EXPECT_NEAR(half.r, 0.5f, 1e-6f);
  EXPECT_NEAR(half.g, 0.35f, 1e-6f);
  EXPECT_NEAR(half.b, 0.25f, 1e-6f);
  EXPECT_EQ(half.a, 0.7f);
}

// A displaced terrain drawn with the engine's terrain shader: hills, lit from the side, are
// brighter on the flank facing the light than on the one turned away.
TEST_F(TerrainRender, DisplacedTerrainIsShadedByItsSlopes) {
  TempDir dir;
  writeFile(dir / "grid.nfg", phong::writeNfg(flatGrid(32, 8.0f, 8.0f)));
  // One ridge along v at u = 0.5 (x = 0): a tent profile in u.
  std::vector<uint8_t> raw;
  for (int r = 0; r < 33; ++r)
    for (int c = 0; c < 33; ++c) raw.push_back(uint8_t(255 - std::abs(c - 16) * 15));
  writeBytes(dir / "ridge.raw", raw);
  writeImage(dir / "white.tga", strip({{255, 255, 255, 255}}));
  writeImage(dir / "red.tga", strip({kRed}));
  writeFile(
      dir / "RM.txt",
      "#Models: 1\nID 0\nFILE grid.nfg\n#2D Textures: 2\nID 0\nFILE red.tga\nTILING REPEAT\nID 1\n"
      "FILE white.tga\nTILING REPEAT\n"
      "#Shaders: 1\nID 0\nVS terrain.vs\nFS terrain.fs\n#Height Map: 1\nID 0\nFILE ridge.raw\n");
  writeFile(
      dir / "SM.txt",
      "#Objects: 1\nID 0\nMODEL 0\nNUM_TEXTURES 4\nTEXTURE 0\nTEXTURE 1\nTEXTURE 1\nTEXTURE 1\n"
      "SHADER 0\nNUM_LIGHTS 1\nLIGHT 0\nNUM_SPECIFIC_PARAMETER 1\nHEIGHT_SCALE 2.0\nHEIGHTMAP 0\n"
      "#LIGHTS: 1\nAMBIENTCOLOR 1, 1, 1\nAMBIENTWEIGHT 0.1\nID 0\nPOS/DIR 1.0, -0.5, 0.0\nTYPE "
      "DIRECTIONAL\nCOLOR 1, 1, 1\n"
      "#CAMERA\nPOSITION 0.0, 6.0, 8.0\nTARGET 0.0, 0.5, 0.0\nFOV 0.9\n");
  phong::LoadOptions o;
  o.sm = dir / "SM.txt";
  o.engineShaders = kEngineShaders;
  phong::Diagnostics d;
  scene_ = phong::loadScene(o, d);
  ASSERT_TRUE(scene_) << phong::format(d);
  renderer_ = phong::Renderer::create(*scene_, d);
  ASSERT_TRUE(renderer_) << phong::format(d);
  const phong::Pixels got = render();
  // The light travels towards +X: the west flank (x < 0, facing -X and up) is lit, the east one
  // gets little. Heights there: 2 * (255 - 15 * 8) / 255 at x = -+2.
  const float y = 2.0f * (255.0f - 15.0f * 8.0f) / 255.0f;
  const glm::vec3 west = colourAt(got, {-2.0f, y, 0.0f}), east = colourAt(got, {2.0f, y, 0.0f});
  EXPECT_GT(west.r, east.r + 60.0f) << "west " << vec(west) << ", east " << vec(east);
  // Both lit as the reference says: the flank's normal from the slope 30/255*2 per 0.25 unit.
  const float slope = 15.0f / 255.0f * 2.0f / (8.0f / 32.0f);
  const glm::vec3 n = glm::normalize(glm::vec3(-slope, 1.0f, 0.0f));
  const float lambert = std::max(glm::dot(n, -glm::normalize(glm::vec3(1.0f, -0.5f, 0.0f))), 0.0f);
  EXPECT_NEAR(west.r, (0.1f + 0.9f * lambert) * 255.0f, 3.0f);
}

}  // namespace
