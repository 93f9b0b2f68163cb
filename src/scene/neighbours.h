// The files a model names beside itself (an OBJ's .mtl, a glTF's .bin), for the pure loaders.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/model_file.h"

namespace phong {

// Finds names in `folder` like any scene path (quotes, '\' separators, letter case) and reads
// files of up to `limit` bytes, adding the path of each file read to `read` when given (the
// viewer watches them). `read` must outlive the loader's use of the result.
ModelNeighbours filesBeside(const std::filesystem::path& folder, size_t limit,
                            std::vector<std::string>* read = nullptr);

}  // namespace phong
