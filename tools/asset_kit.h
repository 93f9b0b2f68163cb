// Helpers shared by the asset generators (tools/*.cpp): mesh building, texture painting, tiling
// noise and file output. Everything is deterministic: no randomness, no clock, no input files.
//
// Mesh conventions: outward unit normals; tgt = d pos / du and binorm = d pos / dv, normalised;
// triangles counter-clockwise seen from the side the normal points to (from outside).
// Textures: rows bottom-up, as the TGA loader delivers them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/writers.h"

namespace phong::assets {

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
inline float snap(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0.0 ? 0.0f : static_cast<float>(r);
}
inline glm::vec3 snap(dvec3 v) { return {snap(v.x), snap(v.y), snap(v.z)}; }
inline glm::vec2 snap(dvec2 v) { return {snap(v.x), snap(v.y)}; }

inline NfgVertex vertex(dvec3 pos, dvec3 norm, dvec3 tgt, dvec3 binorm, dvec2 uv) {
  NfgVertex v;
  v.pos = snap(pos);
  v.norm = snap(glm::normalize(norm));
  v.tgt = snap(glm::normalize(tgt));
  v.binorm = snap(glm::normalize(binorm));
  v.uv = snap(uv);
  return v;
}

inline uint32_t indexOf(const NfgMesh& mesh) { return static_cast<uint32_t>(mesh.vertices.size()); }

inline void addTriangle(NfgMesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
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
inline void addDisc(NfgMesh& mesh, double radius, double y, bool up, int segments) {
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
inline NfgMesh box(bool inward) {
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

// Radius 1, `around` segments around Y, `rings` from the south pole (v = 0) to the north pole
// (v = 1).
inline NfgMesh sphereMesh(int around = 48, int rings = 32) {
  NfgMesh mesh;
  addGrid(mesh, around, rings, [](double u, double v) {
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

// Major radius 1 around Y, minor radius 0.35; `around` x `tube` segments (64 x 24). u is tiled 3
// times so the texture is not stretched along the ring.
inline NfgMesh torusMesh(int around = 64, int tube = 24) {
  constexpr double kMajor = 1.0, kMinor = 0.35;
  NfgMesh mesh;
  addGrid(mesh, around, tube, [](double u, double v) {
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
inline NfgMesh cubeMesh() { return box(false); }

// Radius 0.6, height 2 (y from -1 to 1), 48 segments, flat caps. u is tiled twice around the
// side so the texture keeps roughly its proportions.
inline NfgMesh cylinderMesh() {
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
inline NfgMesh skyboxMesh() { return box(true); }

// ---------------------------------------------------------------------------------------------
// Texture painting

inline double mix(double a, double b, double t) { return a + (b - a) * t; }
inline dvec3 mix(dvec3 a, dvec3 b, double t) { return a + (b - a) * t; }
inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
inline dvec3 rgb(int r, int g, int b) { return dvec3(r, g, b) / 255.0; }

// A small integer hash in [0, 1): fixed per-cell variation without a random generator.
inline double hash01(uint32_t x, uint32_t y) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return double(h & 0xffffu) / 65536.0;
}

// Fills a w x h image of `channels` channels from colour(x, y), whose first `channels`
// components are in [0, 1]; y = 0 is the bottom row.
template <int channels, class Colour>
Image paintChannels(int w, int h, Colour colour) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = channels;
  img.pixels.reserve(static_cast<size_t>(w) * static_cast<size_t>(h) * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto c = colour(x, y);
      for (int k = 0; k < channels; ++k)
        img.pixels.push_back(static_cast<uint8_t>(std::lround(clamp01(c[k]) * 255.0)));
    }
  return img;
}

// An RGB image from colour(x, y) -> dvec3.
template <class Colour>
Image paint(int w, int h, Colour colour) {
  return paintChannels<3>(w, h, colour);
}

// The same with an alpha channel: colour(x, y) gives r, g, b, a as a dvec4.
template <class Colour>
Image paintRgba(int w, int h, Colour colour) {
  return paintChannels<4>(w, h, colour);
}

constexpr int kSize = 256;

// ---------------------------------------------------------------------------------------------
// Tiling noise

inline double smooth(double t) { return t * t * (3.0 - 2.0 * t); }
inline double smoothstep(double a, double b, double x) {
  return smooth(clamp01((x - a) / (b - a)));
}
inline int wrap(int i, int period) { return ((i % period) + period) % period; }

// Value noise on a lattice of px x py cells across [0, 1)^2 that wraps: it tiles seamlessly.
// Each seed shifts its lattice by a fraction of a cell (still periodic), so that the octaves'
// lattice points, where value noise varies the most, do not line up along the tile's edges.
inline double tiledNoise(double s, double t, int px, int py, uint32_t seed) {
  const double x = s * px + hash01(seed, 1u), y = t * py + hash01(seed, 2u);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = smooth(x - x0), fy = smooth(y - y0);
  auto at = [&](int i, int j) {
    return hash01(static_cast<uint32_t>(wrap(i, px)) + seed * 7919u,
                  static_cast<uint32_t>(wrap(j, py)) + seed * 104729u);
  };
  return mix(mix(at(x0, y0), at(x0 + 1, y0), fx), mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}
inline double tiledNoise(double s, double t, int period, uint32_t seed) {
  return tiledNoise(s, t, period, period, seed);
}

// Octaves of tiledNoise from `period` up, each twice as fine and half as strong; about 0..1.
inline double tiledFbm(double s, double t, int period, int octaves, uint32_t seed) {
  double sum = 0.0, amplitude = 0.5, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * tiledNoise(s, t, period << o, seed + static_cast<uint32_t>(o));
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

// ---------------------------------------------------------------------------------------------
// Output

inline void writeFile(const fs::path& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

inline void writeMesh(const fs::path& dir, const char* name, const NfgMesh& mesh) {
  const std::string text = phong::writeNfg(mesh);
  writeFile(dir / name, text.data(), text.size());
}

inline void writeImage(const fs::path& dir, const char* name, const Image& image, bool rle) {
  const std::vector<uint8_t> bytes = phong::writeTga(image, rle);
  writeFile(dir / name, bytes.data(), bytes.size());
}

}  // namespace phong::assets
