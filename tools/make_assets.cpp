// phong_make_assets OUTDIR
//
// Writes the bundled default scene's meshes (OUTDIR/models/*.nfg) and textures
// (OUTDIR/textures/*.tga). Deterministic: no randomness, no clock, no input files, so the output
// is committed under scenes/tarea10/ and tests/assets_test.cpp checks it byte for byte.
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr,
                 "usage: %s OUTDIR\n  writes OUTDIR/models/*.nfg and OUTDIR/textures/*.tga\n",
                 argc > 0 ? argv[0] : "phong_make_assets");
    return 1;
  }
  try {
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
