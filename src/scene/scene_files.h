// The files a loaded scene was read from.
#pragma once

#include <filesystem>
#include <vector>

#include "scene/scene.h"

namespace phong {

// SM.txt, RM.txt, EM.txt, each mesh (and the files read beside it and its height map), image and
// shader, and the files the shaders include; each once, in that order, as the loader found them.
std::vector<std::filesystem::path> sceneFiles(const Scene& scene);

}  // namespace phong
