// phong view: the scene live in a window, with the course's camera controls.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace phong {

struct ViewArgs {
  int exitAfter = 0;        // --exit-after N: close after N frames (0: run until Esc)
  std::string screenshot;   // --screenshot file.png: saved from the last frame
  bool showLights = false;  // --show-lights: start with the light markers on (L toggles)
  bool noWatch = false;     // --no-watch: do not reload when a file of the scene changes
  bool panel = false;       // --panel: start with the light and material panel open (Tab toggles)
  std::optional<double> orbit;  // --orbit SECONDS: the camera turns about its target until moved
};

void addViewOptions(CLI::App* cmd, ViewArgs& args);

// Exit status: 0 ok, 2 bad scene (and no window to show its errors in), 3 no window or GL failure.
// With a window, a scene with errors shows them and waits for its files to change.
int runView(const LoadOptions& scene, const ViewArgs& args);

}  // namespace phong
