#include "scene/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

namespace phong {

namespace {

// A mesh's positions as an affine function of its uv: pos ~ origin + u * du + v * dv.
struct GridFit {
  glm::dvec3 origin{0.0}, du{0.0}, dv{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};  // unit, to the side the mesh's normals face
  double side = 0.0;                 // the larger side of its bounding rectangle in the plane
  double residual = 0.0;             // the farthest vertex from the fitted plane map
};

std::optional<GridFit> fitGrid(const NfgMesh& mesh) {
  if (mesh.vertices.size() < 3) return std::nullopt;
  // Least squares for each coordinate c: pos.c = a0 + a1 u + a2 v.
  glm::dmat3 m(0.0);
  glm::dvec3 bx(0.0), by(0.0), bz(0.0);
  for (const NfgVertex& v : mesh.vertices) {
    const glm::dvec3 f(1.0, v.uv.x, v.uv.y);
    m += glm::outerProduct(f, f);
    bx += f * double(v.pos.x);
    by += f * double(v.pos.y);
    bz += f * double(v.pos.z);
  }
  // The uv must span an area: var(u) var(v) - cov(u, v)^2 clearly above 0, relative to
  // var(u) var(v) (a scale-free test: uv spanning 0..0.001 is as good a grid as 0..1).
  const double n = double(mesh.vertices.size());
  const double mu = m[0][1] / n, mv = m[0][2] / n;
  const double varU = m[1][1] / n - mu * mu, varV = m[2][2] / n - mv * mv;
  const double cov = m[1][2] / n - mu * mv;
  if (!(varU > 1e-14 && varV > 1e-14 && varU * varV - cov * cov > 1e-6 * varU * varV))
    return std::nullopt;
  const glm::dmat3 inv = glm::inverse(m);
  const glm::dvec3 ax = inv * bx, ay = inv * by, az = inv * bz;
  GridFit g;
  g.origin = {ax[0], ay[0], az[0]};
  g.du = {ax[1], ay[1], az[1]};
  g.dv = {ax[2], ay[2], az[2]};
  glm::dvec3 normal = glm::cross(g.du, g.dv);
  if (!(glm::length(normal) > 1e-12)) return std::nullopt;
  normal = glm::normalize(normal);
  glm::dvec3 meshNormal(0.0);
  for (const NfgVertex& v : mesh.vertices) meshNormal += glm::dvec3(v.norm);
  const glm::dvec3 facing = glm::length(meshNormal) > 1e-9 ? meshNormal : glm::dvec3(0, 1, 0);
  if (glm::dot(normal, facing) < 0.0) normal = -normal;
  g.normal = normal;

  const glm::dvec3 e1 = glm::normalize(g.du), e2 = glm::normalize(glm::cross(normal, e1));
  double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;
  for (const NfgVertex& v : mesh.vertices) {
    const glm::dvec3 p(v.pos);
    lo1 = std::min(lo1, glm::dot(p, e1));
    hi1 = std::max(hi1, glm::dot(p, e1));
    lo2 = std::min(lo2, glm::dot(p, e2));
    hi2 = std::max(hi2, glm::dot(p, e2));
    const glm::dvec3 fitted = g.origin + double(v.uv.x) * g.du + double(v.uv.y) * g.dv;
    g.residual = std::max(g.residual, glm::length(p - fitted));
  }
  g.side = std::max(hi1 - lo1, hi2 - lo2);
  return g;
}

// The median of the non-zero |delta| of one uv coordinate along the triangles' edges: a regular
// grid's cell size in that coordinate.
double cellSize(const NfgMesh& mesh, int axis) {
  std::vector<double> steps;
  // At most about 100000 triangles, evenly spread, for a big mesh.
  const size_t triangles = mesh.indices.size() / 3;
  const size_t stride = 3 * std::max<size_t>(1, triangles / 100000);
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += stride)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = mesh.indices[i + size_t(e)], b = mesh.indices[i + size_t((e + 1) % 3)];
      if (a >= mesh.vertices.size() || b >= mesh.vertices.size()) continue;
      const double d = std::fabs(double(mesh.vertices[a].uv[axis]) - double(mesh.vertices[b].uv[axis]));
      if (d > 1e-7) steps.push_back(d);
    }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

double sample(const HeightMap& map, double u, double v) {
  const int n = map.size;
  if (n <= 0 || map.heights.size() < size_t(n) * size_t(n)) return 0.0;
  if (n == 1) return map.heights[0] / 255.0;
  const double x = clamp01(u) * (n - 1), y = clamp01(v) * (n - 1);
  const int x0 = std::min(int(x), n - 2), y0 = std::min(int(y), n - 2);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int c, int r) { return double(map.heights[size_t(r) * size_t(n) + size_t(c)]); };
  const double bottom = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * fx;
  const double top = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * fx;
  return (bottom + (top - bottom) * fy) / 255.0;
}

// d h / d coordinate at uv, central over one cell either way, one-sided where that leaves [0, 1].
double slope(const HeightMap& map, double u, double v, int axis, double cell) {
  const double c = clamp01(axis == 0 ? u : v);
  const double lo = clamp01(c - cell), hi = clamp01(c + cell);
  if (hi - lo <= 0.0) return 0.0;
  const double a = axis == 0 ? sample(map, lo, v) : sample(map, u, lo);
  const double b = axis == 0 ? sample(map, hi, v) : sample(map, u, hi);
  return (b - a) / (hi - lo);
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

float sampleHeight(const HeightMap& map, glm::vec2 uv) {
  return static_cast<float>(sample(map, uv.x, uv.y));
}

float defaultHeightScale(const NfgMesh& mesh) {
  const std::optional<GridFit> g = fitGrid(mesh);
  return g ? static_cast<float>(kDefaultHeightScaleShare * g->side) : 0.0f;
}

std::optional<Displacement> displaceGrid(const NfgMesh& flat, const HeightMap& map,
                                         float heightScale, std::string& why) {
  const std::optional<GridFit> g = fitGrid(flat);
  if (!g) {
    why = flat.vertices.size() < 3 ? "it has " + std::to_string(flat.vertices.size()) +
                                         " vertices, too few for a grid"
                                   : "its uv coordinates do not span an area (they lie on a line or "
                                     "a point), so there is no grid to lay a height map on";
    return std::nullopt;
  }
  Displacement out;
  out.mesh = flat;
  if (g->residual > 1e-3 * std::max(g->side, 1e-6))
    out.warning = "is not a flat grid laid out along its uv (a vertex lies " + num(g->residual) +
                  " from the plane fitted to them): displaced along that plane's normal anyway";
  const double fallback = map.size > 1 ? 1.0 / (map.size - 1) : 1.0;
  double cu = cellSize(flat, 0), cv = cellSize(flat, 1);
  if (cu <= 0.0) cu = fallback;
  if (cv <= 0.0) cv = fallback;
  const double s = heightScale;
  for (NfgVertex& v : out.mesh.vertices) {
    const double u = v.uv.x, w = v.uv.y;
    v.pos = glm::vec3(glm::dvec3(v.pos) + g->normal * (sample(map, u, w) * s));
    const glm::dvec3 tu = g->du + g->normal * (slope(map, u, w, 0, cu) * s);
    const glm::dvec3 tv = g->dv + g->normal * (slope(map, u, w, 1, cv) * s);
    glm::dvec3 n = glm::normalize(glm::cross(tu, tv));
    if (glm::dot(n, g->normal) < 0.0) n = -n;
    v.norm = glm::vec3(n);
    v.tgt = glm::vec3(glm::normalize(tu));
    v.binorm = glm::vec3(glm::normalize(tv));
  }
  return out;
}

NfgMesh terrainFromHeights(const HeightMap& map, float scale, float offset) {
  const int n = map.size;
  NfgMesh flat;
  if (n < 2) return flat;
  const float half = float(n - 1) / 2.0f;
  flat.vertices.reserve(size_t(n) * size_t(n));
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      NfgVertex v;
      v.pos = {float(col) - half, 0.0f, half - float(row)};
      v.norm = {0.0f, 1.0f, 0.0f};
      v.uv = {float(col) / float(n - 1), float(row) / float(n - 1)};
      flat.vertices.push_back(v);
    }
  flat.indices.reserve(size_t(n - 1) * size_t(n - 1) * 6);
  auto at = [n](int col, int row) { return uint32_t(row * n + col); };
  for (int row = 0; row + 1 < n; ++row)
    for (int col = 0; col + 1 < n; ++col) {
      // Counter-clockwise seen from +Y.
      const uint32_t a = at(col, row), b = at(col + 1, row), c = at(col + 1, row + 1),
                     d = at(col, row + 1);
      flat.indices.insert(flat.indices.end(), {a, b, c, a, c, d});
    }
  std::string why;
  std::optional<Displacement> d = displaceGrid(flat, map, scale * 255.0f, why);
  if (!d) return flat;  // cannot happen for n >= 2: the grid spans its uv square
  for (NfgVertex& v : d->mesh.vertices) v.pos.y += offset;
  return std::move(d->mesh);
}

float defaultHeightMapScale(const HeightMap& map) {
  return map.size > 1 ? kDefaultHeightScaleShare * float(map.size - 1) / 255.0f : 0.0f;
}

void applyHeightMaps(Scene& scene, SourceReporter& sm) {
  // (model, map: its index in scene.heightMaps or -1 for the model's own, scale bits) -> model.
  std::map<std::tuple<int, int, uint32_t>, int> made;
  const size_t original = scene.models.size();
  for (Object& o : scene.objects) {
    if (o.model < 0 || size_t(o.model) >= original) continue;
    const Place& at = o.head.place;
    const std::string name = "object " + std::to_string(o.head.id);
    const auto given = o.parameters.find("HEIGHT_SCALE");
    const int mapIndex =
        o.heightMap >= 0 && size_t(o.heightMap) < scene.heightMaps.size() ? o.heightMap : -1;
    const Model& source = scene.models[size_t(o.model)];
    if (mapIndex < 0 && !source.heightMap) {
      if (given != o.parameters.end())
        sm.warning(at.line, at.col, at.length,
                   name + " has HEIGHT_SCALE " + num(given->second) +
                       " but no height map (no HEIGHTMAP line, and model " +
                       std::to_string(source.head.id) + " is no TERRAIN_FILE): nothing reads it");
      continue;
    }
    const HeightMap map = mapIndex >= 0 ? scene.heightMaps[size_t(mapIndex)] : *source.heightMap;
    float scale = 0.0f;
    if (given != o.parameters.end()) {
      scale = given->second;
      if (!std::isfinite(scale)) {
        sm.error(at.line, at.col, at.length,
                 name + " has HEIGHT_SCALE " + num(scale) + ": expected a finite number");
        continue;
      }
    } else {
      scale = defaultHeightScale(source.mesh);
    }
    uint32_t bits = 0;
    std::memcpy(&bits, &scale, sizeof bits);
    const auto key = std::make_tuple(o.model, mapIndex, bits);
    if (auto it = made.find(key); it != made.end()) {
      o.model = it->second;
      continue;
    }
    std::string why;
    std::optional<Displacement> d = displaceGrid(source.mesh, map, scale, why);
    const std::string what = "model " + std::to_string(source.head.id) + " ('" +
                             std::filesystem::path(source.path).filename().string() + "')";
    if (!d) {
      sm.warning(at.line, at.col, at.length,
                 name + " has height map '" + std::filesystem::path(map.path).filename().string() +
                     "', but cannot lay it on " + what + ": " + why + "; drawn flat");
      continue;
    }
    if (!d->warning.empty())
      sm.warning(at.line, at.col, at.length, name + ": its height map's " + what + " " + d->warning);
    Model displaced{source.head, source.path, std::move(d->mesh), map};
    scene.models.push_back(std::move(displaced));
    o.model = static_cast<int>(scene.models.size() - 1);
    made.emplace(key, o.model);
  }
}

}  // namespace phong
