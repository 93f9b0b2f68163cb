// phong_make_assets OUTDIR
// phong_make_assets terrain OUTDIR
//
// Writes the bundled default scene's meshes (OUTDIR/models/*.nfg) and textures
// (OUTDIR/textures/*.tga); with `terrain`, the terrain gallery scene's instead (a grid, a sky box,
// a RAW height map, a blend map and three ground textures). Deterministic: no randomness, no
// clock, no input files, so the output is committed under scenes/tarea10/ and scenes/terrain/
// and tests/assets_test.cpp and tests/terrain_assets_test.cpp check it byte for byte.
//
// Mesh conventions: outward unit normals; tgt = d pos / du and binorm = d pos / dv, normalised;
// triangles counter-clockwise seen from the side the normal points to (from outside).
// Textures: 24-bit RGB, rows bottom-up, every pattern tiles seamlessly.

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

#include "formats/writers.h"

namespace {

namespace fs = std::filesystem;
using glm::dvec2;
using glm::dvec3;
using phong::Image;
using phong::NfgMesh;
using phong::NfgVertex;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// ---------------------------------------------------------------------------------------------
// Mesh building

// Rounds to the 6 decimals NFG files are written with and turns -0 into 0, so the text does not
// depend on the last bits of sin/cos (which differ between maths libraries).
float snap(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0.0 ? 0.0f : static_cast<float>(r);
}
glm::vec3 snap(dvec3 v) { return {snap(v.x), snap(v.y), snap(v.z)}; }
glm::vec2 snap(dvec2 v) { return {snap(v.x), snap(v.y)}; }

NfgVertex vertex(dvec3 pos, dvec3 norm, dvec3 tgt, dvec3 binorm, dvec2 uv) {
  NfgVertex v;
  v.pos = snap(pos);
  v.norm = snap(glm::normalize(norm));
  v.tgt = snap(glm::normalize(tgt));
  v.binorm = snap(glm::normalize(binorm));
  v.uv = snap(uv);
  return v;
}

uint32_t indexOf(const NfgMesh& mesh) { return static_cast<uint32_t>(mesh.vertices.size()); }

void addTriangle(NfgMesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
  const auto& vs = mesh.vertices;
  // A triangle with two corners in one place (at a sphere's poles) draws nothing: leave it out.
  if (vs[a].pos == vs[b].pos || vs[b].pos == vs[c].pos || vs[c].pos == vs[a].pos) return;
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A grid of (nu + 1) x (nv + 1) vertices from at(u, v), u and v in [0, 1], two triangles a cell.
// at() must give cross(tgt, binorm) along the normal; the cells are then counter-clockwise.
template <class At>
void addGrid(NfgMesh& mesh, int nu, int nv, At at) {
  const uint32_t first = indexOf(mesh);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) mesh.vertices.push_back(at(double(i) / nu, double(j) / nv));
  const auto id = [&](int i, int j) { return first + static_cast<uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      addTriangle(mesh, id(i, j), id(i + 1, j), id(i + 1, j + 1));
      addTriangle(mesh, id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
}

// A flat disc at height y, facing up (+Y) or down (-Y): a fan around its centre, uv mapped from
// above (up) or below (down) so that tgt = +X in both.
void addDisc(NfgMesh& mesh, double radius, double y, bool up, int segments) {
  const dvec3 n(0.0, up ? 1.0 : -1.0, 0.0);
  const dvec3 tgt(1.0, 0.0, 0.0);
  const dvec3 binorm(0.0, 0.0, up ? -1.0 : 1.0);  // cross(tgt, binorm) = n
  const auto uvOf = [&](double x, double z) {
    return dvec2(0.5 + x / (2.0 * radius), 0.5 + (up ? -z : z) / (2.0 * radius));
  };
  const uint32_t centre = indexOf(mesh);
  mesh.vertices.push_back(vertex(dvec3(0.0, y, 0.0), n, tgt, binorm, uvOf(0.0, 0.0)));
  for (int i = 0; i <= segments; ++i) {
    const double a = kTwoPi * i / segments;
    const double x = radius * std::cos(a), z = -radius * std::sin(a);
    mesh.vertices.push_back(vertex(dvec3(x, y, z), n, tgt, binorm, uvOf(x, z)));
  }
  for (int i = 0; i < segments; ++i) {
    const uint32_t a = centre + 1 + static_cast<uint32_t>(i), b = a + 1;
    // The ring runs counter-clockwise seen from above.
    if (up)
      addTriangle(mesh, centre, a, b);
    else
      addTriangle(mesh, centre, b, a);
  }
}

// The six faces of the cube [-1, 1]^3, four vertices each, flat normals: outward, or inward (a
// sky box seen from inside, its faces mirrored so that they read right from there).
NfgMesh box(bool inward) {
  struct Face {
    dvec3 n, tgt, binorm;  // outward normal; cross(tgt, binorm) = n
  };
  const Face faces[] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  NfgMesh mesh;
  for (const Face& f : faces) {
    const dvec3 n = inward ? -f.n : f.n;
    const dvec3 tgt = inward ? -f.tgt : f.tgt;  // cross(-tgt, binorm) = -n
    const uint32_t first = indexOf(mesh);
    const dvec2 corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (dvec2 uv : corners)
      mesh.vertices.push_back(vertex(f.n + (2.0 * uv.x - 1.0) * tgt + (2.0 * uv.y - 1.0) * f.binorm,
                                     n, tgt, f.binorm, uv));
    addTriangle(mesh, first, first + 1, first + 2);
    addTriangle(mesh, first, first + 2, first + 3);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// Meshes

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

// Radius 1, 48 segments around Y, 32 from the south pole (v = 0) to the north pole (v = 1).
NfgMesh sphereMesh() {
  NfgMesh mesh;
  addGrid(mesh, 48, 32, [](double u, double v) {
    const double theta = kTwoPi * u, phi = kPi * (v - 0.5);
    const dvec3 p(std::cos(phi) * std::cos(theta), std::sin(phi), -std::cos(phi) * std::sin(theta));
    // d p / d theta, normalised by hand so that it is defined at the poles too.
    const dvec3 tgt(-std::sin(theta), 0.0, -std::cos(theta));
    const dvec3 binorm(-std::sin(phi) * std::cos(theta), std::cos(phi),
                       std::sin(phi) * std::sin(theta));
    return vertex(p, p, tgt, binorm, dvec2(u, v));
  });
  return mesh;
}

// Major radius 1 around Y, minor radius 0.35; 64 x 24 segments. u is tiled 3 times so the
// texture is not stretched along the ring.
NfgMesh torusMesh() {
  constexpr double kMajor = 1.0, kMinor = 0.35;
  NfgMesh mesh;
  addGrid(mesh, 64, 24, [](double u, double v) {
    const double a = kTwoPi * u, b = kTwoPi * v;
    const dvec3 n(std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a));
    const dvec3 centre(kMajor * std::cos(a), 0.0, -kMajor * std::sin(a));
    const dvec3 tgt(-std::sin(a), 0.0, -std::cos(a));
    const dvec3 binorm(-std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a));
    return vertex(centre + kMinor * n, n, tgt, binorm, dvec2(3.0 * u, v));
  });
  return mesh;
}

// Side 2 (from -1 to 1), 24 vertices, flat per-face normals, uv 0..1 on every face.
NfgMesh cubeMesh() { return box(false); }

// Radius 0.6, height 2 (y from -1 to 1), 48 segments, flat caps. u is tiled twice around the
// side so the texture keeps roughly its proportions.
NfgMesh cylinderMesh() {
  constexpr double kRadius = 0.6;
  constexpr int kSegments = 48;
  NfgMesh mesh;
  addGrid(mesh, kSegments, 1, [](double u, double v) {
    const double a = kTwoPi * u;
    const dvec3 n(std::cos(a), 0.0, -std::sin(a));
    const dvec3 p(kRadius * n.x, -1.0 + 2.0 * v, kRadius * n.z);
    return vertex(p, n, dvec3(-std::sin(a), 0.0, -std::cos(a)), dvec3(0, 1, 0), dvec2(2.0 * u, v));
  });
  addDisc(mesh, kRadius, 1.0, true, kSegments);
  addDisc(mesh, kRadius, -1.0, false, kSegments);
  return mesh;
}

// Side 2, 24 vertices, facing inward: seen from inside.
NfgMesh skyboxMesh() { return box(true); }

// ---------------------------------------------------------------------------------------------
// Texture painting

double mix(double a, double b, double t) { return a + (b - a) * t; }
dvec3 mix(dvec3 a, dvec3 b, double t) { return a + (b - a) * t; }
double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
dvec3 rgb(int r, int g, int b) { return dvec3(r, g, b) / 255.0; }

// A small integer hash in [0, 1): fixed per-cell variation without a random generator.
double hash01(uint32_t x, uint32_t y) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return double(h & 0xffffu) / 65536.0;
}

// Fills a w x h RGB image from colour(x, y) in [0, 1]^3; y = 0 is the bottom row.
template <class Colour>
Image paint(int w, int h, Colour colour) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = 3;
  img.pixels.reserve(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const dvec3 c = colour(x, y);
      for (int k = 0; k < 3; ++k)
        img.pixels.push_back(static_cast<uint8_t>(std::lround(clamp01(c[k]) * 255.0)));
    }
  return img;
}

constexpr int kSize = 256;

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

// White marble with grey veins: a diagonal sine warped by a sum of sines (integer frequencies,
// so it tiles).
Image marbleTexture() {
  return paint(kSize, kSize, [](int x, int y) {
    const double s = double(x) / kSize, t = double(y) / kSize;
    const double warp = 0.50 * std::sin(kTwoPi * (1.0 * s + 2.0 * t) + 0.3) +
                        0.25 * std::sin(kTwoPi * (3.0 * s - 1.0 * t) + 1.7) +
                        0.12 * std::sin(kTwoPi * (5.0 * s + 4.0 * t) + 4.1) +
                        0.06 * std::sin(kTwoPi * (9.0 * s - 7.0 * t) + 2.3);
    const double phase = kTwoPi * (2.0 * s + 1.0 * t) + 3.0 * warp;
    const double vein = std::pow(1.0 - std::fabs(std::sin(phase)), 5.0);  // 1 on a vein, thin
    const double cloud = 0.5 + 0.5 * std::sin(kTwoPi * (1.0 * s - 1.0 * t) + 2.0 * warp);
    const dvec3 base = mix(rgb(244, 243, 240), rgb(222, 222, 224), cloud);
    return mix(base, rgb(110, 114, 122), 0.85 * vein);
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

// Warm brown wood: wavy growth rings running along v, with a fine grain.
Image woodTexture() {
  return paint(kSize, kSize, [](int x, int y) {
    const double s = double(x) / kSize, t = double(y) / kSize;
    const double r = 5.0 * s + 0.22 * std::sin(kTwoPi * (1.0 * t + 1.0 * s)) +
                     0.07 * std::sin(kTwoPi * (3.0 * t + 2.0 * s) + 1.3);
    const double ring = std::pow(0.5 + 0.5 * std::sin(kTwoPi * r), 0.6);
    const double grain = 0.04 * std::sin(kTwoPi * (48.0 * s + 0.8 * std::sin(kTwoPi * 3.0 * t)));
    return mix(rgb(112, 62, 30), rgb(194, 130, 74), ring) * (1.0 + grain);
  });
}

// Off-white plastic with a subtle 32 px grid.
Image plasticTexture() {
  return paint(kSize, kSize, [](int x, int y) {
    return (x % 32 == 0 || y % 32 == 0) ? rgb(222, 220, 213) : rgb(238, 236, 230);
  });
}

// 8 x 8 pure white: shows the lighting alone.
Image whiteTexture() {
  return paint(8, 8, [](int, int) { return dvec3(1.0); });
}

// ---------------------------------------------------------------------------------------------
// The terrain scene (scenes/terrain/)

constexpr int kTerrainCells = 64;        // grid cells a side: 65 x 65 vertices
constexpr double kTerrainSide = 64.0;    // model units, centred on the origin in XZ
constexpr int kHeightMapSize = 128;      // RAW height map, 128 x 128 bytes
constexpr int kGroundTextureSize = 128;  // the three tiled ground textures
constexpr int kBlendMapSize = 128;

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }
double smoothstep(double a, double b, double x) { return smooth(clamp01((x - a) / (b - a))); }
int wrap(int i, int period) { return ((i % period) + period) % period; }

// Value noise on a lattice of px x py cells across [0, 1)^2 that wraps: it tiles seamlessly.
// Each seed shifts its lattice by a fraction of a cell (still periodic), so that the octaves'
// lattice points, where value noise varies the most, do not line up along the tile's edges.
double tiledNoise(double s, double t, int px, int py, uint32_t seed) {
  const double x = s * px + hash01(seed, 1u), y = t * py + hash01(seed, 2u);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = smooth(x - x0), fy = smooth(y - y0);
  auto at = [&](int i, int j) {
    return hash01(static_cast<uint32_t>(wrap(i, px)) + seed * 7919u,
                  static_cast<uint32_t>(wrap(j, py)) + seed * 104729u);
  };
  return mix(mix(at(x0, y0), at(x0 + 1, y0), fx), mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}
double tiledNoise(double s, double t, int period, uint32_t seed) {
  return tiledNoise(s, t, period, period, seed);
}

// Octaves of tiledNoise from `period` up, each twice as fine and half as strong; about 0..1.
double tiledFbm(double s, double t, int period, int octaves, uint32_t seed) {
  double sum = 0.0, amplitude = 0.5, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * tiledNoise(s, t, period << o, seed + static_cast<uint32_t>(o));
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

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

// ---------------------------------------------------------------------------------------------
// Output

void writeFile(const fs::path& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

void writeMesh(const fs::path& dir, const char* name, const NfgMesh& mesh) {
  const std::string text = phong::writeNfg(mesh);
  writeFile(dir / name, text.data(), text.size());
}

void writeImage(const fs::path& dir, const char* name, const Image& image, bool rle) {
  const std::vector<uint8_t> bytes = phong::writeTga(image, rle);
  writeFile(dir / name, bytes.data(), bytes.size());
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

}  // namespace

int main(int argc, char** argv) {
  const bool terrain = argc == 3 && std::string(argv[1]) == "terrain";
  if (argc != 2 && !terrain) {
    std::fprintf(stderr,
                 "usage: %s OUTDIR\n  writes OUTDIR/models/*.nfg and OUTDIR/textures/*.tga "
                 "(scenes/tarea10)\n       %s terrain OUTDIR\n  writes the same for "
                 "scenes/terrain, with textures/hills.raw\n",
                 argc > 0 ? argv[0] : "phong_make_assets", argc > 0 ? argv[0] : "phong_make_assets");
    return 1;
  }
  try {
    if (terrain) {
      writeTerrain(fs::path(argv[2]));
      return 0;
    }
    const fs::path out(argv[1]);
    const fs::path models = out / "models", textures = out / "textures";
    fs::create_directories(models);
    fs::create_directories(textures);

    writeMesh(models, "ground.nfg", groundMesh());
    writeMesh(models, "sphere.nfg", sphereMesh());
    writeMesh(models, "torus.nfg", torusMesh());
    writeMesh(models, "cube.nfg", cubeMesh());
    writeMesh(models, "cylinder.nfg", cylinderMesh());
    writeMesh(models, "skybox.nfg", skyboxMesh());

    // RLE where the pattern has long runs; the noisy ones stay uncompressed.
    writeImage(textures, "ground.tga", groundTexture(), true);
    writeImage(textures, "marble.tga", marbleTexture(), false);
    writeImage(textures, "bricks.tga", bricksTexture(), true);
    writeImage(textures, "wood.tga", woodTexture(), false);
    writeImage(textures, "plastic.tga", plasticTexture(), true);
    writeImage(textures, "white.tga", whiteTexture(), true);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phong_make_assets: %s\n", e.what());
    return 2;
  }
  return 0;
}
