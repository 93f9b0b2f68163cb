#include "scene/neighbours.h"

#include <optional>
#include <string>
#include <vector>

#include "scene/paths.h"

namespace phong {

ModelNeighbours filesBeside(const std::filesystem::path& folder, size_t limit,
                            std::vector<std::string>* read) {
  namespace fs = std::filesystem;
  const fs::path root = folder.empty() ? fs::path(".") : folder;
  auto find = [root](const std::string& name) -> std::optional<fs::path> {
    std::vector<fs::path> tried;
    std::optional<Resolved> r = resolvePath(name, {root}, false, tried);
    if (!r) return std::nullopt;
    return r->path;
  };
  ModelNeighbours n;
  n.exists = [find](const std::string& name) { return find(name).has_value(); };
  n.read = [find, limit, read](const std::string& name,
                               std::string& why) -> std::optional<std::string> {
    std::optional<fs::path> p = find(name);
    if (!p) {
      why = "no such file beside the model";
      return std::nullopt;
    }
    if (read) read->push_back(p->string());
    return readFile(*p, limit, why);
  };
  return n;
}

}  // namespace phong
