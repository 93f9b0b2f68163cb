// The CPU reference for shadows (issue 20): a shadow ray from a surface point to a light against
// the scene's triangles, what the tests hold the shadow maps to.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "formats/nfg.h"
#include "scene/scene.h"
#include "shading/shadow_frustum.h"

namespace phong {

struct Triangle {
  glm::vec3 a, b, c;
};

// Every triangle of a mesh (positions + indices) moved to world by `world`; triangles naming a
// vertex the mesh lacks are skipped.
void appendTriangles(const NfgMesh& mesh, const glm::mat4& world, std::vector<Triangle>& out);

// The distance along the ray (origin, unit dir) to the triangle, either side, or a negative value
// when it misses (Möller–Trumbore).
float rayTriangle(glm::vec3 origin, glm::vec3 dir, const Triangle& t);

// Whether the segment from `point` toward the light is blocked by a triangle (either side: one-
// sided quads cast): directional: along -direction to infinity; point/spot: up to the light's
// position. Hits nearer than `startOffset` along the ray are ignored.
bool occluded(glm::vec3 point, const LightState& light, std::span<const Triangle> triangles,
              float startOffset = 1e-4f);

// Whether the shadow changes within `radius` of `point` on the plane through it with normal
// `normal`: occluded() at `samples` points on each of the circles of radius/2 and radius around
// it differs from occluded() at the point.
bool nearShadowEdge(glm::vec3 point, glm::vec3 normal, const LightState& light,
                    std::span<const Triangle> triangles, float radius, int samples = 16);

// Triangles in groups, each with its box: a ray that misses a group's box skips its triangles.
struct TriangleGroups {
  std::vector<Box> boxes;
  std::vector<std::vector<Triangle>> groups;
  // A mesh's triangles moved to world by `world`, as one group.
  void add(const NfgMesh& mesh, const glm::mat4& world);
};

// occluded and nearShadowEdge against grouped triangles.
bool occluded(glm::vec3 point, const LightState& light, const TriangleGroups& triangles,
              float startOffset = 1e-4f);
bool nearShadowEdge(glm::vec3 point, glm::vec3 normal, const LightState& light,
                    const TriangleGroups& triangles, float radius, int samples = 16);

}  // namespace phong
