// phong_make_assets OUTDIR
// phong_make_assets terrain OUTDIR
// phong_make_assets spot|fog|sky|glass|fire|normalmap|tarea10-materials OUTDIR
//
// Writes the bundled default scene's meshes (OUTDIR/models/*.nfg) and textures
// (OUTDIR/textures/*.tga); with `terrain`, the terrain gallery scene's instead (a grid, a sky box,
// a RAW height map, a blend map and three ground textures); with a gallery scene's name, that
// scene's (tools/gallery.cpp). Deterministic: no randomness, no clock, no input files, so the
// output is committed under scenes/ and tests/assets_test.cpp, tests/terrain_assets_test.cpp and
// tests/gallery_assets_test.cpp check it byte for byte.
//
// Conventions (tools/asset_kit.h): outward unit normals, tgt = d pos / du, binorm = d pos / dv;
// counter-clockwise triangles seen from outside; 24-bit RGB textures, rows bottom-up, every
// pattern here tiles seamlessly.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "asset_kit.h"
#include "formats/writers.h"
#include "gallery.h"

namespace {

using namespace phong::assets;

// 20 x 20 in XZ at y = 0, 32 x 32 cells, uv 0..1 across (TILING_FACTOR tiles it). v grows
// towards -Z, so the texture stands upright seen from a camera on +Z.
NfgMesh groundMesh() {
  NfgMesh mesh;
  addGrid(mesh, 32, 32, [](double u, double v) {
    return vertex(dvec3(-10.0 + 20.0 * u, 0.0, 10.0 - 20.0 * v), dvec3(0, 1, 0), dvec3(1, 0, 0),
                  dvec3(0, 0, -1), dvec2(u, v));
  });
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// Textures

// 2 x 2 stone tiles of 128 px in two tones (light grey, beige) with 6 px mortar lines and a soft
// bevel towards the joints. Tiled 8 times on the ground.
Image groundTexture() {
  constexpr int kTile = 128, kMortar = 3, kBevel = 10;
  return paint(kSize, kSize, [](int x, int y) {
    const int tx = x % kTile, ty = y % kTile;
    const int edge = std::min(std::min(tx, kTile - 1 - tx), std::min(ty, kTile - 1 - ty));
    if (edge < kMortar) return rgb(152, 148, 140);
    const bool beige = ((x / kTile) + (y / kTile)) % 2 == 1;
    const dvec3 stone = beige ? rgb(216, 204, 180) : rgb(200, 199, 194);
    const double bevel = clamp01(double(edge - kMortar) / kBevel);
    return stone * mix(0.88, 1.0, bevel);
  });
}

// Red-brown bricks of 64 x 32 px, every other course shifted by half a brick, 4 px light mortar;
// each brick's tone varies a little.
Image bricksTexture() {
  constexpr int kW = 64, kH = 32, kMortar = 4;
  return paint(kSize, kSize, [](int x, int y) {
    const int course = y / kH;
    const int xs = x + (course % 2) * (kW / 2);
    if (y % kH < kMortar || xs % kW < kMortar) return rgb(206, 200, 188);
    const int column = (xs / kW) % (kSize / kW);
    const double h = hash01(static_cast<uint32_t>(column), static_cast<uint32_t>(course));
    const double k =
        hash01(static_cast<uint32_t>(course) + 17u, static_cast<uint32_t>(column) + 5u);
    return mix(rgb(150, 66, 44), rgb(128, 72, 52), k) * mix(0.86, 1.08, h);
  });
}

// Off-white plastic with a subtle 32 px grid.
Image plasticTexture() {
  return paint(kSize, kSize, [](int x, int y) {
    return (x % 32 == 0 || y % 32 == 0) ? rgb(222, 220, 213) : rgb(238, 236, 230);
  });
}

// ---------------------------------------------------------------------------------------------
// The terrain scene (scenes/terrain/)

constexpr int kTerrainCells = 64;        // grid cells a side: 65 x 65 vertices
constexpr double kTerrainSide = 64.0;    // model units, centred on the origin in XZ
constexpr int kHeightMapSize = 128;      // RAW height map, 128 x 128 bytes
constexpr int kGroundTextureSize = 128;  // the three tiled ground textures
constexpr int kBlendMapSize = 128;

// Where the valley runs: u of its floor at v (a gentle S from the near edge to the far one).
double valleyU(double v) { return 0.5 + 0.1 * std::sin(kTwoPi * (0.8 * v + 0.05)); }

// The hills, before normalising, at (u, v) in [0, 1]^2, v = 0 at the near (+Z) edge: rounded
// hills of several sizes, higher towards the far edge, with a valley and its path winding
// between them from the near edge to the far one, and a gentle roughness.
double hillsAt(double u, double v) {
  struct Bump {
    double u, v, radius, height;
  };
  static constexpr Bump kBumps[] = {
      {0.15, 0.25, 0.10, 0.50}, {0.86, 0.20, 0.12, 0.55}, {0.22, 0.55, 0.12, 0.75},
      {0.76, 0.50, 0.10, 0.60}, {0.50, 0.46, 0.06, 0.30}, {0.10, 0.86, 0.13, 0.90},
      {0.36, 0.90, 0.11, 1.00}, {0.63, 0.88, 0.14, 1.10}, {0.91, 0.80, 0.12, 0.85},
      {0.40, 0.18, 0.05, 0.22}, {0.65, 0.30, 0.06, 0.32}, {0.96, 0.46, 0.08, 0.42},
      {0.04, 0.52, 0.08, 0.46}, {0.48, 0.70, 0.07, 0.40},
  };
  double h = 0.05 + 0.15 * v;
  for (const Bump& b : kBumps) {
    const double du = u - b.u, dv = v - b.v;
    h += b.height * std::exp(-(du * du + dv * dv) / (2.0 * b.radius * b.radius));
  }
  const double across = std::fabs(u - valleyU(v));
  h *= 0.3 + 0.7 * smoothstep(0.02, 0.16, across);
  return h + 0.04 * (tiledFbm(u, v, 6, 3, 11u) - 0.5);
}

// The height field on the map's samples, 0..1, row 0 at v = 0.
std::vector<double> hillsField() {
  constexpr int n = kHeightMapSize;
  std::vector<double> h(static_cast<size_t>(n * n));
  double lo = 1e9, hi = -1e9;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = hillsAt(double(c) / (n - 1), double(r) / (n - 1));
      h[static_cast<size_t>(r * n + c)] = x;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  for (double& x : h) x = (x - lo) / (hi - lo);
  return h;
}

// The RAW file: 8-bit heights, the picture's top row (v = 1, the far edge) first.
std::vector<uint8_t> hillsRaw() {
  constexpr int n = kHeightMapSize;
  const std::vector<double> h = hillsField();
  std::vector<uint8_t> raw;
  raw.reserve(static_cast<size_t>(n * n));
  for (int r = n - 1; r >= 0; --r)
    for (int c = 0; c < n; ++c)
      raw.push_back(static_cast<uint8_t>(std::lround(h[static_cast<size_t>(r * n + c)] * 255.0)));
  return raw;
}

// Bilinear in the height field at (u, v) in [0, 1]^2.
double fieldAt(const std::vector<double>& h, double u, double v) {
  constexpr int n = kHeightMapSize;
  const double x = clamp01(u) * (n - 1), y = clamp01(v) * (n - 1);
  const int x0 = std::min(static_cast<int>(x), n - 2), y0 = std::min(static_cast<int>(y), n - 2);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int c, int r) { return h[static_cast<size_t>(r * n + c)]; };
  return mix(mix(at(x0, y0), at(x0 + 1, y0), fx), mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// The blend map: red grass, green rock, blue dirt (the terrain shader's textures 1, 2, 3). Rock on
// the steep flanks and the tops, dirt in the low meadow and along a winding path, grass between.
// The slope is that of the scene's terrain: HEIGHT_SCALE 8 on its side of 64 (SM.txt).
Image blendMap() {
  const std::vector<double> h = hillsField();
  constexpr int n = kBlendMapSize;
  return paint(n, n, [&h](int x, int y) {
    const double u = (x + 0.5) / n, v = (y + 0.5) / n, e = 1.0 / kHeightMapSize;
    const double height = fieldAt(h, u, v);
    const double gu = (fieldAt(h, u + e, v) - fieldAt(h, u - e, v)) / (2.0 * e);
    const double gv = (fieldAt(h, u, v + e) - fieldAt(h, u, v - e)) / (2.0 * e);
    const double slope = 0.125 * std::sqrt(gu * gu + gv * gv);  // rise over run in the scene
    const double patches = tiledFbm(u, v, 8, 3, 23u);
    double rock = std::max(smoothstep(0.3, 0.46, slope + 0.12 * (patches - 0.5)),
                           smoothstep(0.8, 0.92, height + 0.1 * (patches - 0.5)));
    const double path = std::fabs(u - valleyU(v) - 0.015 * std::sin(kTwoPi * 5.0 * v));
    double dirt = std::max(smoothstep(0.07, 0.0, height + 0.08 * (patches - 0.5)),
                           smoothstep(0.022, 0.01, path) * smoothstep(0.55, 0.4, height));
    dirt *= 1.0 - rock;
    const double grass = std::max(0.0, 1.0 - rock - dirt);
    return dvec3(grass, rock, dirt);
  });
}

// Tileable grass: two greens in broad patches, fine blades as streaks, a few dry spots.
Image grassTexture() {
  constexpr int n = kGroundTextureSize;
  return paint(n, n, [](int x, int y) {
    const double s = double(x) / n, t = double(y) / n;
    const double patch = tiledFbm(s, t, 4, 4, 31u);
    const double tufts = tiledNoise(s, t, 32, 37u);
    const double fine = tiledNoise(s, t, 64, 41u);
    dvec3 c = mix(rgb(62, 98, 36), rgb(98, 134, 50), smoothstep(0.3, 0.7, patch));
    c = mix(c, rgb(136, 140, 72), 0.35 * smoothstep(0.62, 0.8, tiledFbm(s, t, 8, 2, 43u)));
    return c * (0.84 + 0.2 * tufts + 0.16 * (fine - 0.5));
  });
}

// Tileable rock: grey-brown stone with darker cracks along the noise's ridges.
Image rockTexture() {
  constexpr int n = kGroundTextureSize;
  return paint(n, n, [](int x, int y) {
    const double s = double(x) / n, t = double(y) / n;
    const double base = tiledFbm(s, t, 4, 5, 53u);
    const double ridge = 1.0 - std::fabs(2.0 * tiledFbm(s, t, 8, 3, 59u) - 1.0);
    const double crack = smoothstep(0.9, 0.98, ridge);
    dvec3 c = mix(rgb(104, 98, 92), rgb(150, 145, 136), smoothstep(0.3, 0.72, base));
    c = mix(c, rgb(122, 108, 88), 0.3 * tiledNoise(s, t, 4, 61u));
    const double grain = tiledNoise(s, t, 64, 67u) + 0.5 * tiledNoise(s, t, 128, 69u);
    return c * (1.0 - 0.35 * crack) * (0.84 + 0.2 * grain);
  });
}

// Tileable dirt: warm brown earth with pebbles.
Image dirtTexture() {
  constexpr int n = kGroundTextureSize;
  return paint(n, n, [](int x, int y) {
    const double s = double(x) / n, t = double(y) / n;
    const double base = tiledFbm(s, t, 4, 4, 71u);
    const double pebble = smoothstep(0.72, 0.8, tiledNoise(s, t, 32, 73u));
    dvec3 c = mix(rgb(98, 72, 48), rgb(138, 106, 72), smoothstep(0.3, 0.7, base));
    c = mix(c, rgb(168, 152, 128), 0.7 * pebble);
    return c * (0.9 + 0.2 * tiledNoise(s, t, 64, 79u));
  });
}

// The sky box's sides: the horizon's haze (the fog colour, 0.72 0.8 0.88) up to half height, then
// a deepening blue. 4 x 128, clamped; the sky box is centred on the camera, so half height is the
// horizon.
Image skyTexture() {
  return paint(4, 128, [](int, int y) {
    const double t = (y + 0.5) / 128.0;
    const double up = smoothstep(0.5, 1.0, t);
    return mix(rgb(184, 204, 224), rgb(70, 118, 186), std::pow(up, 0.7));
  });
}

// 64 x 64 cells over 64 x 64 units in XZ at y = 0, uv 0..1 across, v growing towards -Z (like the
// ground of tarea10): the height map displaces it when the scene is loaded.
NfgMesh terrainMesh() {
  NfgMesh mesh;
  const double half = kTerrainSide / 2.0;
  addGrid(mesh, kTerrainCells, kTerrainCells, [half](double u, double v) {
    return vertex(dvec3(-half + kTerrainSide * u, 0.0, half - kTerrainSide * v), dvec3(0, 1, 0),
                  dvec3(1, 0, 0), dvec3(0, 0, -1), dvec2(u, v));
  });
  return mesh;
}

void writeTerrain(const fs::path& out) {
  const fs::path models = out / "models", textures = out / "textures";
  fs::create_directories(models);
  fs::create_directories(textures);
  writeMesh(models, "terrain.nfg", terrainMesh());
  writeMesh(models, "sky.nfg", skyboxMesh());
  const std::vector<uint8_t> raw = hillsRaw();
  writeFile(textures / "hills.raw", raw.data(), raw.size());
  writeImage(textures, "blend.tga", blendMap(), true);
  writeImage(textures, "grass.tga", grassTexture(), false);
  writeImage(textures, "rock.tga", rockTexture(), false);
  writeImage(textures, "dirt.tga", dirtTexture(), false);
  writeImage(textures, "sky.tga", skyTexture(), true);
}

void writeTarea10(const fs::path& out) {
  const fs::path models = out / "models", textures = out / "textures";
  fs::create_directories(models);
  fs::create_directories(textures);

  writeMesh(models, "ground.nfg", groundMesh());
  writeMesh(models, "sphere.nfg", sphereMesh());
  writeMesh(models, "torus.nfg", torusMesh());
  writeMesh(models, "cylinder.nfg", cylinderMesh());
  writeMesh(models, "skybox.nfg", skyboxMesh());

  // RLE where the pattern has long runs; the noisy ones stay uncompressed.
  writeImage(textures, "ground.tga", groundTexture(), true);
  writeImage(textures, "bricks.tga", bricksTexture(), true);
  writeImage(textures, "plastic.tga", plasticTexture(), true);
}

int usage(const char* self) {
  std::fprintf(stderr,
               "usage: %s OUTDIR\n"
               "         writes OUTDIR/models/*.nfg and OUTDIR/textures/*.tga (scenes/tarea10)\n"
               "       %s SCENE OUTDIR\n"
               "         the same for scenes/SCENE, SCENE one of: terrain",
               self, self);
  for (std::string_view name : kGalleryScenes)
    std::fprintf(stderr, ", %.*s", static_cast<int>(name.size()), name.data());
  std::fprintf(stderr,
               "\n         (tarea10-materials: the sky and paint textures of scenes/tarea10, under "
               "OUTDIR/textures/materials/)\n");
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* self = argc > 0 ? argv[0] : "phong_make_assets";
  if (argc != 2 && argc != 3) return usage(self);
  try {
    if (argc == 2) {
      writeTarea10(fs::path(argv[1]));
      return 0;
    }
    const std::string scene = argv[1];
    const fs::path out(argv[2]);
    if (scene == "terrain")
      writeTerrain(out);
    else if (!writeGalleryScene(scene, out))
      return usage(self);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phong_make_assets: %s\n", e.what());
    return 2;
  }
  return 0;
}
