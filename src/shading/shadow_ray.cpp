#include "shading/shadow_ray.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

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

bool occluded(glm::vec3 point, const LightState& light, std::span<const Triangle> triangles,
              float startOffset) {
  glm::vec3 dir;
  float end = std::numeric_limits<float>::infinity();
  if (light.type == LightType::Directional) {
    dir = -glm::normalize(light.direction);
  } else {
    const glm::vec3 toLight = light.position - point;
    end = glm::length(toLight);
    if (end <= startOffset) return false;
    dir = toLight / end;
  }
  for (const Triangle& t : triangles) {
    const float d = rayTriangle(point, dir, t);
    if (d >= startOffset && d < end) return true;
  }
  return false;
}

bool nearShadowEdge(glm::vec3 point, glm::vec3 normal, const LightState& light,
                    std::span<const Triangle> triangles, float radius, int samples) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 u = glm::normalize(glm::cross(n, other));
  const glm::vec3 v = glm::cross(n, u);
  const bool here = occluded(point, light, triangles);
  for (const float r : {radius * 0.5f, radius}) {
    for (int i = 0; i < samples; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(samples);
      const glm::vec3 q = point + r * (std::cos(a) * u + std::sin(a) * v);
      if (occluded(q, light, triangles) != here) return true;
    }
  }
  return false;
}

}  // namespace phong
