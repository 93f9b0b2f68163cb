// Height maps on model records: `HEIGHTMAP "path"` after FILE (`HEIGHTMAP ""`: none), and a
// model whose FILE is a .raw height map, with `SCALE s` / `OFFSET o`: a terrain grid built from
// the heights (docs/TERRAIN.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "load_support.h"
#include "scene/terrain.h"

namespace phong {
namespace {
using test::loadDir;
using test::TempDir;
using test::writeBytes;
using test::writeFile;

// A flat 3 x 3 vertex grid in XZ with uv over [0, 1].
NfgMesh flatGrid() {
  NfgMesh m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      NfgVertex v;
      v.pos = {float(c), 0.0f, float(-r)};
      v.norm = {0.0f, 1.0f, 0.0f};
      v.uv = {float(c) / 2.0f, float(r) / 2.0f};
      m.vertices.push_back(v);
    }
  for (uint32_t r = 0; r < 2; ++r)
    for (uint32_t c = 0; c < 2; ++c) {
      const uint32_t a = r * 3 + c;
      m.indices.insert(m.indices.end(), {a, a + 1, a + 4, a, a + 4, a + 3});
    }
  return m;
}

test::LoadResult loadModel(const TempDir& dir, const std::string& modelLines,
                           const std::string& objectExtra = "") {
  test::writeBasics(dir.path());
  writeFile(dir / "grid.nfg", writeNfg(flatGrid()));
  writeFile(dir / "RM.txt",
            "#Models: 1\nID 0\n" + modelLines + "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n" + objectExtra);
  return loadDir(dir.path());
}

// The mesh object 0 draws.
const NfgMesh& drawnMesh(const test::LoadResult& l) {
  return l.scene->models[size_t(l.scene->objects.at(0).model)].mesh;
}

float highest(const NfgMesh& m) {
  float y = -1e30f;
  for (const NfgVertex& v : m.vertices) y = std::max(y, v.pos.y);
  return y;
}

TEST(ModelHeightMap, AnEmptyHeightmapLineMeansNone) {
  TempDir dir;
  test::LoadResult l = loadModel(dir, "FILE grid.nfg\nHEIGHTMAP \"\"\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_FALSE(l.scene->models[0].heightMap);
  EXPECT_EQ(highest(drawnMesh(l)), 0.0f);
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

TEST(ModelHeightMap, AHeightmapPathDisplacesTheModel) {
  TempDir dir;
  writeBytes(dir / "h.raw", std::vector<uint8_t>(4, 255));  // 2 x 2, all at the top
  test::LoadResult l = loadModel(dir, "FILE grid.nfg\nHEIGHTMAP \"h.raw\"\n",
                                 "NUM_SPECIFIC_PARAMETER 1\nHEIGHT_SCALE 3\n");
  ASSERT_TRUE(l.scene) << l.text();
  ASSERT_TRUE(l.scene->models[0].heightMap);
  EXPECT_NEAR(highest(drawnMesh(l)), 3.0f, 1e-5f);
  EXPECT_EQ(l.count(Severity::Warning), 0u) << l.text();
}

TEST(ModelHeightMap, ASecondHeightmapIsAnError) {
  TempDir dir;
  writeBytes(dir / "h.raw", std::vector<uint8_t>(4, 1));
  test::LoadResult l = loadModel(dir, "FILE grid.nfg\nHEIGHTMAP \"h.raw\"\nHEIGHTMAP h.raw\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:5:1:", "second height map"})) << l.text();
}

TEST(ModelHeightMap, ARawModelIsATerrainGrid) {
  TempDir dir;
  // 3 x 3: file rows top-down; heights 0..8 * 10.
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 9; ++i) bytes.push_back(uint8_t(i * 10));
  writeBytes(dir / "h.raw", bytes);
  test::LoadResult l = loadModel(dir, "FILE h.raw\nSCALE 0.05\nOFFSET -2\n");
  ASSERT_TRUE(l.scene) << l.text();
  const NfgMesh& m = drawnMesh(l);
  ASSERT_EQ(m.vertices.size(), 9u);
  EXPECT_EQ(m.indices.size(), 2u * 2u * 6u);
  // Grid (col, row), row 0 the file's last row (bottom-up as a texture), at +Z.
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      const NfgVertex& v = m.vertices[size_t(row * 3 + col)];
      const int fileRow = 2 - row;
      const float want = float(bytes[size_t(fileRow * 3 + col)]) * 0.05f - 2.0f;
      EXPECT_NEAR(v.pos.x, float(col) - 1.0f, 1e-6f);
      EXPECT_NEAR(v.pos.z, 1.0f - float(row), 1e-6f);
      EXPECT_NEAR(v.pos.y, want, 1e-4f) << "col " << col << " row " << row;
      EXPECT_NEAR(v.uv.x, float(col) / 2.0f, 1e-6f);
      EXPECT_NEAR(v.uv.y, float(row) / 2.0f, 1e-6f);
      EXPECT_GT(v.norm.y, 0.0f);  // up, whatever the slope
    }
  // Counter-clockwise seen from above.
  const glm::vec3 a = m.vertices[m.indices[0]].pos, b = m.vertices[m.indices[1]].pos,
                  c = m.vertices[m.indices[2]].pos;
  EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f);
  EXPECT_TRUE(l.has(Severity::Warning, {"RM.txt:3:6:", "model 0 is a height map",
                                        "3 x 3 terrain grid", "byte * 0.05 - 2"}))
      << l.text();
}

TEST(ModelHeightMap, ARawModelWithoutScaleRisesATenthOfItsWidth) {
  TempDir dir;
  std::vector<uint8_t> bytes(25, 0);
  bytes[12] = 255;
  writeBytes(dir / "h.raw", bytes);
  test::LoadResult l = loadModel(dir, "FILE h.raw\n");
  ASSERT_TRUE(l.scene) << l.text();
  EXPECT_NEAR(highest(drawnMesh(l)), 0.4f, 1e-5f);  // 5 x 5: 4 units wide
  EXPECT_TRUE(l.has(Severity::Warning, {"no SCALE line"})) << l.text();
}

TEST(ModelHeightMap, ScaleOnAMeshModelIsAnError) {
  TempDir dir;
  test::LoadResult l = loadModel(dir, "FILE grid.nfg\nSCALE 0.05\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:4:1:", "SCALE sets the heights of a height map model",
                                      "'grid.nfg' is a mesh"}))
      << l.text();
}

TEST(ModelHeightMap, ARawModelThatIsNotSquareIsAnError) {
  TempDir dir;
  writeBytes(dir / "h.raw", std::vector<uint8_t>(10, 0));
  test::LoadResult l = loadModel(dir, "FILE h.raw\nSCALE 1\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:3:6:", "10 bytes", "square"})) << l.text();
}

TEST(ModelHeightMap, ARawModelTooLargeForAGridIsAnError) {
  TempDir dir;
  writeBytes(dir / "h.raw", std::vector<uint8_t>(1026 * 1026, 7));
  test::LoadResult l = loadModel(dir, "FILE h.raw\n");
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has(Severity::Error, {"RM.txt:3:6:", "1026 x 1026", "too large for a terrain grid",
                                      "at most 1025 x 1025"}))
      << l.text();
}

TEST(ModelHeightMap, TerrainFromHeightsMatchesTheSamples) {
  HeightMap map{"h", 2, {0, 100, 200, 255}};  // rows bottom-up
  const NfgMesh m = terrainFromHeights(map, 0.1f, 1.0f);
  ASSERT_EQ(m.vertices.size(), 4u);
  for (size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(m.vertices[i].pos.y, float(map.heights[i]) * 0.1f + 1.0f, 1e-4f);
}

}  // namespace
}  // namespace phong
