// glTF 2.0 meshes (.gltf JSON with external or data: buffers, or .glb), read with tinygltf into
// the same NfgMesh the NFG parser makes. Every triangle primitive of every mesh that the default
// scene (or the first scene) places is taken, flattened with its node's world transform; a file
// without scenes gives its meshes untransformed. glTF's uv v runs down from the image's top row
// and NFG's up from its bottom row: v becomes 1 - v. Both wind front faces counter-clockwise.
// Missing normals are computed (area-weighted), missing tangents from the uvs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "formats/diagnostics.h"
#include "formats/nfg.h"

namespace phong {

struct GltfOptions {
  // The bytes of a buffer the file names by a relative uri (not data:), or nothing and why.
  // Not set: such buffers are missing.
  std::function<std::optional<std::string>(const std::string& uri, std::string& why)> readExternal;
};

// Parses a .gltf (JSON text) or .glb (binary, told by its "glTF" magic). On any error the mesh
// returned is empty and `out` says where: line and column of the JSON where there are lines.
NfgMesh parseGltf(std::span<const uint8_t> bytes, std::string_view file, Diagnostics& out,
                  const GltfOptions& options = {});

}  // namespace phong
