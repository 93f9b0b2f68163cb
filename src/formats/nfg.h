// NFG text meshes: "NrVertices: n", n vertex records, "NrIndices: m", m/3 triangle lines.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "formats/diagnostics.h"

namespace phong {

struct NfgVertex {
  glm::vec3 pos{0.0f};
  glm::vec3 norm{0.0f};
  glm::vec3 binorm{0.0f};
  glm::vec3 tgt{0.0f};
  glm::vec2 uv{0.0f};
};

struct NfgMesh {
  std::vector<NfgVertex> vertices;
  std::vector<uint32_t> indices;  // three per triangle
};

// Parses an NFG mesh. On any error the mesh returned is empty and `out` names the line.
NfgMesh parseNfg(std::string_view text, std::string_view file, Diagnostics& out);

}  // namespace phong
