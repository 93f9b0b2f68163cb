// The viewer's panel: widgets that edit a scene's lights, materials and time, built with imgui.h
// inside a Panel frame.
#pragma once

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

// The panel's buttons pressed this frame.
struct PanelActions {
  bool save = false, undo = false, redo = false;
};

// Builds the panel's window into the current ImGui frame: Save, Undo and Redo (`unsaved`: the
// scene differs from its files), ambient, every light, every drawn object's values its program
// reads (`renderer` tells which), and the scene time. Edits `scene` and `sceneTime` in place;
// true when something in `scene` changed.
bool scenePanel(Scene& scene, const Renderer& renderer, double& sceneTime, bool unsaved,
                PanelActions& actions);

// Whether a widget is held (a drag not yet let go).
bool panelHolding();

// Whether Tab, which opens and closes the panel, was pressed this frame (not while typing).
bool panelTogglePressed();

}  // namespace phong
