#include "app/effect_choice.h"

#include <iostream>

namespace phong {

std::optional<Effects> effectsOrComplain(const Scene& scene, const std::string& name,
                                         const char* verb) {
  const PostEffect* chosen = nullptr;
  if (!name.empty()) {
    const std::optional<size_t> found = findEffect(scene.effects, name);
    if (found) chosen = &scene.effects[*found];
    if (!chosen) {
      std::cerr << "phong " << verb << ": unknown --effect '" << name
                << "': expected one of " << effectList(scene.effects) << "\n";
      return std::nullopt;
    }
  }
  Diagnostics diags;
  Effects out{PostEffects::create(scene, diags), chosen};
  std::cerr << format(diags);
  if (chosen && !out.effects.drawable(*chosen)) {
    std::cerr << "phong " << verb << ": the effect '" << name
              << "' cannot be drawn: its shaders did not build\n";
    return std::nullopt;
  }
  return out;
}

}  // namespace phong
