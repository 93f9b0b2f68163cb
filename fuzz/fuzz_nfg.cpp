// libFuzzer harness: NFG text meshes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/nfg.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  phong::Diagnostics diags;
  const phong::NfgMesh mesh = phong::parseNfg(text, "mesh.nfg", diags);
  phong::fuzz::checkDiagnostics(diags, "mesh.nfg");

  phong::fuzz::checkMesh(mesh, diags);
  return 0;
}
