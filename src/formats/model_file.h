// Model files by their extension: .obj (tinyobjloader), .gltf and .glb (tinygltf), anything else
// NFG. Every format gives the same NfgMesh, so the renderer does not know which it was.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "formats/diagnostics.h"
#include "formats/nfg.h"

namespace phong {

enum class ModelFormat { Nfg, Obj, Gltf };

// From the extension, in any letter case: ".obj", ".gltf" / ".glb", else NFG.
ModelFormat modelFormatOf(std::string_view path);

// The files a model names beside itself (an OBJ's .mtl, a glTF's .bin), relative to its folder.
struct ModelNeighbours {
  std::function<bool(const std::string& name)> exists;
  std::function<std::optional<std::string>(const std::string& name, std::string& why)> read;
};

// Parses `data` (the whole file) as `format`. On any error the mesh is empty and `out` says why.
NfgMesh parseModel(ModelFormat format, std::string_view data, std::string_view file,
                   Diagnostics& out, const ModelNeighbours& neighbours = {});

}  // namespace phong
