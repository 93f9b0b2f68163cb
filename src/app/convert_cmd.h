// phong convert: an OBJ or glTF model written as the course's NFG text.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace phong {

struct ConvertArgs {
  std::string input;   // .obj, .gltf or .glb
  std::string output;  // -o: the .nfg to write
};

void addConvertOptions(CLI::App* cmd, ConvertArgs& args);

// Exit status: 0 ok, 1 usage (not a model extension, -o not writable), 2 bad input.
int runConvert(const ConvertArgs& args);

}  // namespace phong
