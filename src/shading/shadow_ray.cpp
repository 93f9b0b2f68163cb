#include "shading/shadow_ray.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

namespace phong {

void appendTriangles(const NfgMesh& mesh, const glm::mat4& world, std::vector<Triangle>& out) {
  const size_t count = mesh.vertices.size();
  auto at = [&](uint32_t i) { return glm::vec3(world * glm::vec4(mesh.vertices[i].pos, 1.0f)); };
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (a >= count || b >= count || c >= count) continue;
    out.push_back({at(a), at(b), at(c)});
  }
}

float rayTriangle(glm::vec3 origin, glm::vec3 dir, const Triangle& t) {
  const glm::vec3 e1 = t.b - t.a, e2 = t.c - t.a;
  const glm::vec3 p = glm::cross(dir, e2);
  const float det = glm::dot(e1, p);
  const float scale = glm::length(e1) * glm::length(e2);
  if (!(std::abs(det) > 1e-9f * scale)) return -1.0f;
  const float inv = 1.0f / det;
  const glm::vec3 s = origin - t.a;
  const float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return -1.0f;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(dir, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return -1.0f;
  return glm::dot(e2, q) * inv;
}

namespace {

struct Ray {
  glm::vec3 dir{0.0f};
  float end = std::numeric_limits<float>::infinity();
};

// The ray from `point` toward the light; nullopt when the point is at the light.
std::optional<Ray> rayToLight(glm::vec3 point, const LightState& light, float startOffset) {
  Ray r;
  if (light.type == LightType::Directional) {
    r.dir = -glm::normalize(light.direction);
    return r;
  }
  const glm::vec3 toLight = light.position - point;
  r.end = glm::length(toLight);
  if (r.end <= startOffset) return std::nullopt;
  r.dir = toLight / r.end;
  return r;
}

bool blocks(glm::vec3 point, const Ray& r, std::span<const Triangle> triangles,
            float startOffset) {
  for (const Triangle& t : triangles) {
    const float d = rayTriangle(point, r.dir, t);
    if (d >= startOffset && d < r.end) return true;
  }
  return false;
}

// Whether the ray meets the box before its end (slabs).
bool meetsBox(glm::vec3 point, const Ray& r, const Box& b) {
  float t0 = 0.0f, t1 = r.end;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(r.dir[i]) < 1e-12f) {
      if (point[i] < b.min[i] || point[i] > b.max[i]) return false;
      continue;
    }
    float a = (b.min[i] - point[i]) / r.dir[i], c = (b.max[i] - point[i]) / r.dir[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether the shadow at `point` differs from `here` within `radius` (see nearShadowEdge).
template <class Occluded>
bool edgeNear(glm::vec3 point, glm::vec3 normal, float radius, int samples, Occluded occludedAt) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 u = glm::normalize(glm::cross(n, other));
  const glm::vec3 v = glm::cross(n, u);
  const bool here = occludedAt(point);
  for (const float r : {radius * 0.5f, radius}) {
    for (int i = 0; i < samples; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(samples);
      const glm::vec3 q = point + r * (std::cos(a) * u + std::sin(a) * v);
      if (occludedAt(q) != here) return true;
    }
  }
  return false;
}

}  // namespace

bool occluded(glm::vec3 point, const LightState& light, std::span<const Triangle> triangles,
              float startOffset) {
  const std::optional<Ray> r = rayToLight(point, light, startOffset);
  return r && blocks(point, *r, triangles, startOffset);
}

bool occluded(glm::vec3 point, const LightState& light, const TriangleGroups& triangles,
              float startOffset) {
  const std::optional<Ray> r = rayToLight(point, light, startOffset);
  if (!r) return false;
  for (size_t g = 0; g < triangles.groups.size(); ++g)
    if (meetsBox(point, *r, triangles.boxes[g]) &&
        blocks(point, *r, triangles.groups[g], startOffset))
      return true;
  return false;
}

void TriangleGroups::add(const NfgMesh& mesh, const glm::mat4& world) {
  std::vector<Triangle> group;
  appendTriangles(mesh, world, group);
  Box box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
  for (const Triangle& t : group)
    for (const glm::vec3& p : {t.a, t.b, t.c}) {
      box.min = glm::min(box.min, p);
      box.max = glm::max(box.max, p);
    }
  boxes.push_back(box);
  groups.push_back(std::move(group));
}

bool nearShadowEdge(glm::vec3 point, glm::vec3 normal, const LightState& light,
                    const TriangleGroups& triangles, float radius, int samples) {
  return edgeNear(point, normal, radius, samples,
                  [&](glm::vec3 p) { return occluded(p, light, triangles); });
}

bool nearShadowEdge(glm::vec3 point, glm::vec3 normal, const LightState& light,
                    std::span<const Triangle> triangles, float radius, int samples) {
  return edgeNear(point, normal, radius, samples,
                  [&](glm::vec3 p) { return occluded(p, light, triangles); });
}

}  // namespace phong
