// The viewer's panel: widgets that edit a scene's lights, materials and time, built with imgui.h
// inside a Panel frame.
#pragma once

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

// Builds the panel's window into the current ImGui frame: ambient, every light, every drawn
// object's values its program reads (`renderer` tells which), and the scene time. Edits `scene`
// and `sceneTime` in place; true when something in `scene` changed.
bool scenePanel(Scene& scene, const Renderer& renderer, double& sceneTime);

// Whether Tab, which opens and closes the panel, was pressed this frame (not while typing).
bool panelTogglePressed();

}  // namespace phong
