// Programs by shader and #defines, each built once and kept while the cache lives: the scene's
// shaders, their per-light-signature variants, and the engine's own passes share it.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "gpu/program.h"

namespace phong {

struct ProgramKey {
  std::string shader;   // who names the sources: "scene 3" for Scene::shaders[3], "stats"...
  std::string defines;  // inserted after the #version line of both stages; empty: as written
  // Not <=>: the web build's libc++ has no three-way comparison of strings.
  bool operator<(const ProgramKey& o) const {
    return std::tie(shader, defines) < std::tie(o.shader, o.defines);
  }
};

class ProgramCache {
 public:
  using Build = std::function<std::optional<ShaderProgram>()>;
  // The program of `key`: built by `build` the first time it is asked for, nullptr when that
  // build failed (it is not tried again). Pointers stay valid while the cache lives.
  const ShaderProgram* get(const ProgramKey& key, const Build& build);
  // How many keys with defines were asked for.
  size_t variantCount() const;

 private:
  std::map<ProgramKey, std::optional<ShaderProgram>> programs_;  // nodes do not move
};

// `shader` with `defines` inserted after the #version line of both of its stages.
Shader withDefines(const Shader& shader, const std::string& defines);

// The key of scene shader `index` with `defines`.
ProgramKey sceneProgramKey(int index, std::string defines = {});

}  // namespace phong
