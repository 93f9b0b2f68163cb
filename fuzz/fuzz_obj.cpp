// libFuzzer harness: Wavefront OBJ models (our checks, then tinyobjloader).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/obj.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  phong::Diagnostics diags;
  phong::ObjOptions options;
  options.materialExists = [](const std::string& name) { return name.size() % 2 == 0; };
  const phong::NfgMesh mesh = phong::parseObj(text, "model.obj", diags, options);
  phong::fuzz::checkDiagnostics(diags, "model.obj");
  phong::fuzz::checkMesh(mesh, diags);
  return 0;
}
