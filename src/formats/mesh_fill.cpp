#include "formats/mesh_fill.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace phong {
namespace {

bool usable(glm::vec3 v) { return std::isfinite(glm::dot(v, v)) && glm::dot(v, v) > 1e-30f; }

}  // namespace

glm::vec3 anyPerpendicular(glm::vec3 n) {
  // The axis least aligned with n, made perpendicular to it.
  const glm::vec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                          ? glm::vec3(1, 0, 0)
                      : std::abs(n.y) <= std::abs(n.z) ? glm::vec3(0, 1, 0)
                                                       : glm::vec3(0, 0, 1);
  const glm::vec3 t = a - n * glm::dot(n, a);
  return usable(t) ? glm::normalize(t) : glm::vec3(1, 0, 0);
}

void computeNormals(NfgMesh& mesh, const std::vector<bool>& missing) {
  std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (!missing[a] && !missing[b] && !missing[c]) continue;
    const glm::vec3 pa = mesh.vertices[a].pos;
    // Twice the triangle's area, along its normal: larger faces weigh more.
    const glm::vec3 n = glm::cross(mesh.vertices[b].pos - pa, mesh.vertices[c].pos - pa);
    if (!usable(n)) continue;
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (missing[v])
      mesh.vertices[v].norm = usable(sum[v]) ? glm::normalize(sum[v]) : glm::vec3(0, 1, 0);
}

void computeTangents(NfgMesh& mesh, const std::vector<bool>& missing) {
  std::vector<glm::vec3> tSum(mesh.vertices.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> bSum(mesh.vertices.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (!missing[a] && !missing[b] && !missing[c]) continue;
    const NfgVertex &va = mesh.vertices[a], &vb = mesh.vertices[b], &vc = mesh.vertices[c];
    const glm::vec3 e1 = vb.pos - va.pos, e2 = vc.pos - va.pos;
    const glm::vec2 d1 = vb.uv - va.uv, d2 = vc.uv - va.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20f)) continue;  // no uv direction on this triangle
    // d pos / du and d pos / dv, weighted by the triangle's area.
    const float area = glm::length(glm::cross(e1, e2));
    const glm::vec3 t = (e1 * d2.y - e2 * d1.y) * (area / det);
    const glm::vec3 bi = (e2 * d1.x - e1 * d2.x) * (area / det);
    if (!usable(t) || !usable(bi)) continue;
    for (uint32_t v : {a, b, c}) {
      tSum[v] += t;
      bSum[v] += bi;
    }
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!missing[v]) continue;
    NfgVertex& x = mesh.vertices[v];
    const glm::vec3 n = usable(x.norm) ? glm::normalize(x.norm) : glm::vec3(0, 1, 0);
    glm::vec3 t = tSum[v] - n * glm::dot(n, tSum[v]);  // Gram-Schmidt against the normal
    if (!usable(t)) {
      x.tgt = anyPerpendicular(n);
      x.binorm = glm::cross(n, x.tgt);
      continue;
    }
    x.tgt = glm::normalize(t);
    const glm::vec3 b = glm::cross(n, x.tgt);
    // Mirrored uvs put +v on the other side.
    x.binorm = glm::dot(b, bSum[v]) < 0.0f ? -b : b;
  }
}

}  // namespace phong
