#include "scene/scene_files.h"

#include <set>

namespace phong {

std::vector<std::filesystem::path> sceneFiles(const Scene& s) {
  std::vector<std::filesystem::path> files{s.smPath, s.rmPath};
  for (const Model& m : s.models) {
    files.emplace_back(m.path);
    if (m.heightMap) files.emplace_back(m.heightMap->path);  // TERRAIN_FILE's
    files.insert(files.end(), m.besideFiles.begin(), m.besideFiles.end());
  }
  for (const Texture& t : s.textures) files.emplace_back(t.path);
  for (const CubeTexture& c : s.cubeTextures)
    files.insert(files.end(), c.paths.begin(), c.paths.end());
  for (const HeightMap& h : s.heightMaps) files.emplace_back(h.path);
  if (!s.emPath.empty()) files.push_back(s.emPath);
  for (const std::vector<Shader>* list : {&s.shaders, &s.effectShaders})
    for (const Shader& sh : *list) {
      files.emplace_back(sh.vsPath);
      files.emplace_back(sh.fsPath);
      for (const SourceMap* map : {&sh.vsMap, &sh.fsMap})
        for (const SourceMap::File& f : map->files) files.emplace_back(f.path);
    }
  std::vector<std::filesystem::path> once;
  std::set<std::filesystem::path> seen;
  for (std::filesystem::path& f : files)
    if (!f.empty() && seen.insert(f).second) once.push_back(std::move(f));
  return once;
}

}  // namespace phong
