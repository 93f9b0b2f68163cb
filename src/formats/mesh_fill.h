// What a mesh read from OBJ or glTF may lack, filled in the way NFG files carry it: unit normals,
// and tangent frames with tgt along +u and binorm along +v (cross(norm, tgt) = binorm).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "formats/nfg.h"

namespace phong {

// Area-weighted normals for the vertices flagged in `missing` (one flag per vertex), from the
// triangles that use them. A vertex on no triangle with an area gets (0, 1, 0).
void computeNormals(NfgMesh& mesh, const std::vector<bool>& missing);

// Tangent and binormal of the vertices flagged in `missing`, from the uvs of their triangles,
// made orthonormal to the normal. Where the uvs give no direction (no uvs, or all equal), tgt is
// any unit vector perpendicular to the normal and binorm = cross(norm, tgt).
void computeTangents(NfgMesh& mesh, const std::vector<bool>& missing);

// A unit vector perpendicular to the unit vector `n`.
glm::vec3 anyPerpendicular(glm::vec3 n);

}  // namespace phong
