// --effect: the post effect a command draws the scene through, chosen by name or ID.
#pragma once

#include <optional>
#include <string>

#include "gpu/post_effects.h"
#include "scene/scene.h"

namespace phong {

// The effect `name` chooses and its programs (empty: none, and no programs built), or nothing
// after printing why (an unknown name, with the effects there are; a shader that did not build).
struct Effects {
  std::optional<PostEffects> effects;
  const PostEffect* chosen = nullptr;  // one of the scene's
  EffectChoice choice() { return {effects ? &*effects : nullptr, chosen}; }
};
std::optional<Effects> effectsOrComplain(const Scene& scene, const std::string& name,
                                         const char* verb);

}  // namespace phong
