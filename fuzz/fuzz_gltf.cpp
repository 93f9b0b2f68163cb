// libFuzzer harness: glTF models, as .gltf JSON or .glb (tinygltf, then our checks). A buffer
// named by uri "a.bin" is the input itself; any other uri is missing.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "formats/gltf.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  phong::Diagnostics diags;
  phong::GltfOptions options;
  options.readExternal = [&](const std::string& uri,
                             std::string& why) -> std::optional<std::string> {
    if (uri == "a.bin") return std::string(reinterpret_cast<const char*>(data), size);
    why = "not there";
    return std::nullopt;
  };
  const phong::NfgMesh mesh =
      phong::parseGltf(std::span<const uint8_t>(data, size), "model.gltf", diags, options);
  phong::fuzz::checkDiagnostics(diags, "model.gltf");
  phong::fuzz::checkMesh(mesh, diags);
  return 0;
}
