// What `phong check` says of the post effects: each effect with its passes (shader, inputs,
// target, data), each EM.txt shader's bindings, and warnings about what will not show.
#pragma once

#include <string>

#include "formats/diagnostics.h"
#include "gpu/post_effects.h"
#include "scene/scene.h"

namespace phong {

// The effects' listing; warnings (an FBO written and never read, a sampler no pass feeds, a
// pass input no sampler reads) go to `out` at the EM.txt lines of their passes.
std::string summarizeEffects(const Scene& scene, const PostEffects* effects, Diagnostics& out);

}  // namespace phong
