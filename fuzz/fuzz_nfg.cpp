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

  if (diags.hasErrors()) {
    // On any error the mesh is empty.
    PHONG_FUZZ_CHECK(mesh.vertices.empty());
    PHONG_FUZZ_CHECK(mesh.indices.empty());
  } else {
    // Whole triangles, every index names a vertex.
    PHONG_FUZZ_CHECK(mesh.indices.size() % 3 == 0);
    for (uint32_t i : mesh.indices) PHONG_FUZZ_CHECK(i < mesh.vertices.size());
  }
  return 0;
}
