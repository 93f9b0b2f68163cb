// Where the engine's own data lives: beside the binary in a build tree, or under the prefix.
#pragma once

#include <filesystem>

namespace phong {

std::filesystem::path executableDir();
// The shaders/ folder; empty when none is found.
std::filesystem::path engineShaderDir();
// The bundled default scene's SM.txt.
std::filesystem::path defaultScene();

}  // namespace phong
