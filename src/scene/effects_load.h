// Reading the post effects into a scene: the EM.txt (given, or beside the RM.txt) and the
// engine's own effects. Called by loadScene.
#pragma once

#include "formats/diagnostics.h"
#include "scene/scene.h"

namespace phong {

// Fills scene.effectShaders, scene.effects and scene.emPath. When the effects are not needed
// (options.effectsNeeded unset and no --em), what would be an error is a warning and the
// effects of a broken EM.txt are left out.
void loadEffects(Scene& scene, const LoadOptions& options, Diagnostics& out);

}  // namespace phong
