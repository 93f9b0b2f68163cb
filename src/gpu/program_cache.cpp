#include "gpu/program_cache.h"

#include <algorithm>

#include "gpu/program.h"

namespace phong {

const ShaderProgram* ProgramCache::get(const ProgramKey& key, const Build& build) {
  auto at = programs_.find(key);
  if (at == programs_.end()) at = programs_.emplace(key, build()).first;
  return at->second ? &*at->second : nullptr;
}

size_t ProgramCache::variantCount() const {
  return static_cast<size_t>(std::count_if(programs_.begin(), programs_.end(),
                                           [](const auto& p) { return !p.first.defines.empty(); }));
}

Shader withDefines(const Shader& shader, const std::string& defines) {
  Shader variant = shader;
  variant.vsSource = insertAfterVersion(shader.vsSource, defines);
  variant.fsSource = insertAfterVersion(shader.fsSource, defines);
  return variant;
}

ProgramKey sceneProgramKey(int index, std::string defines) {
  return {"scene " + std::to_string(index), std::move(defines)};
}

}  // namespace phong
