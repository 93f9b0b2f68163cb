// The gallery scenes' assets (tools/gallery.cpp): one sub-command of phong_make_assets each.
#pragma once

#include <filesystem>
#include <string_view>

namespace phong::assets {

// The scenes, by sub-command: scenes/NAME/ holds each one's output, except tarea10-materials, whose
// files go under scenes/tarea10/textures/materials/ (the default scene's sky and paint).
inline constexpr std::string_view kGalleryScenes[] = {
    "spot", "fog", "sky", "glass", "fire", "normalmap", "lights", "shadows",
    "tarea10-materials"};

// Writes scene `name`'s models/ and textures/ (lights: and its SM.txt) under `out`; false when there is no such scene.
bool writeGalleryScene(std::string_view name, const std::filesystem::path& out);

}  // namespace phong::assets
