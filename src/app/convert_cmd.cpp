#include "app/convert_cmd.h"

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/exit_status.h"
#include "formats/model_file.h"
#include "formats/writers.h"
#include "scene/neighbours.h"
#include "scene/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxModelFile = size_t(1) << 30;

int usage(const std::string& message) {
  std::cerr << "phong convert: " << message << "\n";
  return kUsage;
}

}  // namespace

void addConvertOptions(CLI::App* cmd, ConvertArgs& args) {
  cmd->add_option("model", args.input, "the model to convert: .obj, .gltf or .glb")->required();
  cmd->add_option("-o,--output", args.output, "the .nfg file to write")->required();
}

int runConvert(const ConvertArgs& args) {
  const ModelFormat kind = modelFormatOf(args.input);
  if (kind == ModelFormat::Nfg)
    return usage("'" + args.input + "' is not a model to convert: expected .obj, .gltf or .glb");
  std::string why;
  std::optional<std::string> data = readFile(args.input, kMaxModelFile, why);
  if (!data) {
    std::cerr << args.input << ": error: cannot read the model: " << why << "\n";
    return kBadInput;
  }
  Diagnostics diags;
  const NfgMesh mesh = parseModel(kind, *data, args.input, diags,
                                  filesBeside(fs::path(args.input).parent_path(), kMaxModelFile));
  std::cerr << format(diags);
  if (diags.hasErrors()) {
    std::cerr << "phong convert: '" << args.input << "' is not a valid model\n";
    return kBadInput;
  }
  std::ofstream out(args.output, std::ios::binary);
  const std::string text = writeNfg(mesh);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) return usage("cannot write '" + args.output + "'");
  std::cout << "wrote " << args.output << ": " << mesh.vertices.size() << " vertices, "
            << mesh.indices.size() / 3 << " triangles\n";
  return kOk;
}

}  // namespace phong
