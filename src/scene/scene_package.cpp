#include "scene/scene_package.h"

#include <cstdio>

#include "scene/scene_files.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// Whether `p` is folder `dir` or lies under it (both absolute and normal).
bool under(const fs::path& p, const fs::path& dir) {
  const fs::path rel = p.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

std::string jsonString(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::string ScenePackage::relative(const fs::path& p) const {
  return absoluteNormal(p).lexically_relative(root).generic_string();
}

ScenePackage scenePackage(const Scene& scene, const fs::path& engineShaders) {
  ScenePackage out;
  const fs::path engine = engineShaders.empty() ? fs::path() : absoluteNormal(engineShaders);
  for (const fs::path& f : sceneFiles(scene))
    if (fs::path p = absoluteNormal(f); engine.empty() || !under(p, engine)) out.files.push_back(p);
  out.root = out.files.empty() ? fs::path("/") : out.files.front().parent_path();
  for (const fs::path& f : out.files)
    while (!under(f, out.root)) out.root = out.root.parent_path();
  out.name = out.root.filename().empty() ? "scene" : out.root.filename().string();
  return out;
}

std::string pageSettingsJson(const ScenePackage& package, const Scene& scene,
                             const PageSettings& s) {
  std::string bases;
  for (const fs::path& b : s.bases)
    if (under(absoluteNormal(b), package.root))
      bases += (bases.empty() ? "" : ",") + jsonString(package.relative(b));
  char numbers[160];
  std::snprintf(numbers, sizeof numbers,
                "\"effect\":%d,\"time\":%.17g,\"paused\":%s,\"size\":\"%dx%d\"", s.effect, s.time,
                s.paused ? "true" : "false", s.width, s.height);
  return "{\"name\":" + jsonString(package.name) + ",\"sm\":" +
         jsonString(package.relative(scene.smPath)) + ",\"rm\":" +
         jsonString(package.relative(scene.rmPath)) + ",\"em\":" +
         jsonString(scene.emPath.empty() ? "" : package.relative(scene.emPath)) +
         ",\"bases\":[" + bases + "]," + numbers + "}";
}

}  // namespace phong
