// phong bench: how long the scene takes to load, to upload, and to draw a frame, lit and unlit.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "scene/scene.h"

namespace phong {

struct BenchArgs {
  std::string size = "960x720";
  int frames = 60;    // --frames: timed frames of each variant, at least 1
  double time = 0.0;  // --time: the moment of the scene drawn, seconds
  bool quiet = false; // --quiet: no progress bar on a terminal
};

void addBenchOptions(CLI::App* cmd, BenchArgs& args);

// Exit status: 0 ok, 1 usage (bad --size, --frames, --time), 2 bad scene, 3 graphics failure.
int runBench(const LoadOptions& scene, const BenchArgs& args);

}  // namespace phong
