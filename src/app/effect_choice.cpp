#include "app/effect_choice.h"

#include <iostream>

namespace phong {

std::optional<Effects> effectsOrComplain(const Scene& scene, const std::string& name,
                                         const char* verb) {
  if (name.empty()) return Effects{};  // no programs to build: the frame is drawn straight
  const std::optional<size_t> found = findEffect(scene.effects, name);
  if (!found) {
    std::cerr << "phong " << verb << ": unknown --effect '" << name << "': expected one of "
              << effectList(scene.effects) << "\n";
    return std::nullopt;
  }
  const PostEffect* chosen = &scene.effects[*found];
  Diagnostics diags;
  Effects out{PostEffects::create(scene, diags), chosen};
  std::cerr << format(diags);
  if (!out.effects->drawable(*chosen)) {
    std::cerr << "phong " << verb << ": the effect '" << name
              << "' cannot be drawn: its shaders did not build\n";
    return std::nullopt;
  }
  return out;
}

}  // namespace phong
