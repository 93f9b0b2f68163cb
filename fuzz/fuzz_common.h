// Shared checks for the libFuzzer harnesses: invariants every parse's diagnostics must keep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"

namespace phong::fuzz {

// Aborts the run (a crash libFuzzer reports and saves) when an invariant does not hold.
#define PHONG_FUZZ_CHECK(cond) \
  do {                         \
    if (!(cond)) __builtin_trap(); \
  } while (0)

// Formats the diagnostics (fuzzing the formatter) and checks what every report must satisfy.
inline void checkDiagnostics(const Diagnostics& diags, const std::string& file) {
  const std::string text = format(diags);
  PHONG_FUZZ_CHECK(text.empty() == diags.items().empty());
  PHONG_FUZZ_CHECK(diags.errorCount() <= Diagnostics::kMaxErrors);
  for (const Diagnostic& d : diags.items()) {
    PHONG_FUZZ_CHECK(d.file == file);
    PHONG_FUZZ_CHECK(d.line >= 0);
    PHONG_FUZZ_CHECK(d.col >= 0);
    PHONG_FUZZ_CHECK(!d.message.empty());
    PHONG_FUZZ_CHECK(d.caret >= 0);
    // The excerpt is one line without control bytes (a window of 120 source bytes of a long
    // one, between "..."), each byte shown as itself, within a UTF-8 character, or as "<A5>".
    PHONG_FUZZ_CHECK(d.excerpt.size() <= 3 + 4 * 120 + 3);
    for (char c : d.excerpt) PHONG_FUZZ_CHECK(c == '\t' || (c >= 32 && c != 127) || c < 0);
    PHONG_FUZZ_CHECK(!format(d).empty());
  }
}

// A mesh loader's result: empty after any error; else whole triangles, every index naming a
// vertex.
inline void checkMesh(const NfgMesh& mesh, const Diagnostics& diags) {
  if (diags.hasErrors()) {
    PHONG_FUZZ_CHECK(mesh.vertices.empty());
    PHONG_FUZZ_CHECK(mesh.indices.empty());
    return;
  }
  PHONG_FUZZ_CHECK(mesh.indices.size() % 3 == 0);
  for (uint32_t i : mesh.indices) PHONG_FUZZ_CHECK(i < mesh.vertices.size());
}

}  // namespace phong::fuzz
