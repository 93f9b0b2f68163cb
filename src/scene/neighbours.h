// The files a model names beside itself (an OBJ's .mtl, a glTF's .bin), for the pure loaders.
#pragma once

#include <cstddef>
#include <filesystem>

#include "formats/model_file.h"

namespace phong {

// Finds names in `folder` like any scene path (quotes, '\' separators, letter case) and reads
// files of up to `limit` bytes.
ModelNeighbours filesBeside(const std::filesystem::path& folder, size_t limit);

}  // namespace phong
