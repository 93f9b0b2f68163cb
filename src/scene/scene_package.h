// A scene as one package: its own files (not the engine's shaders) under the folder holding them
// all, and the settings a page opens it with (phong share, the page's Save as page).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace phong {

struct ScenePackage {
  std::filesystem::path root;                // the folder holding every file (absolute)
  std::string name;                          // its name ("scene" for the file system's root)
  std::vector<std::filesystem::path> files;  // sceneFiles, absolute and normal, under root

  // `p` from root, with '/' between its parts.
  std::string relative(const std::filesystem::path& p) const;
};

// The files `scene` was read from, less those under `engineShaders` (which the page has).
ScenePackage scenePackage(const Scene& scene, const std::filesystem::path& engineShaders);

// How a page opens a package, as web/index.html reads it (JSON).
struct PageSettings {
  std::vector<std::filesystem::path> bases;  // --base folders (those under the root are kept)
  int effect = -1;                           // an index into the scene's effects; -1: none
  double time = 0;
  bool paused = false;
  int width = 960, height = 720;
};
std::string pageSettingsJson(const ScenePackage& package, const Scene& scene,
                             const PageSettings& settings);

}  // namespace phong
