// The viewer's panel: widgets that edit a scene's lights, materials and time, built with imgui.h
// inside a Panel frame.
#pragma once

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

// The panel's buttons pressed this frame.
struct PanelActions {
  bool save = false, undo = false, redo = false;
  int effect = -1;            // in: the post effect shown (-1: none); out: the one chosen
  bool effectChosen = false;  // a choice was made this frame
};

// Builds the panel's window into the current ImGui frame: Save, Undo and Redo (`unsaved`: the
// scene differs from its files), ambient, every light, every drawn object's values its program
// reads (`renderer` tells which), the scene time, and the post effects: which one is shown and
// each pass's OtherData (edited in scene.effects, which no file keeps). Edits `scene` and
// `sceneTime` in place; true when something the scene's files hold changed.
bool scenePanel(Scene& scene, const Renderer& renderer, double& sceneTime, bool unsaved,
                PanelActions& actions);

// Whether a widget is held (a drag not yet let go).
bool panelHolding();

// Whether Tab, which opens and closes the panel, was pressed this frame (not while typing).
bool panelTogglePressed();

}  // namespace phong
