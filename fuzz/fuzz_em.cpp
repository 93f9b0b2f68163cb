// libFuzzer harness: EM.txt post effects.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "formats/em.h"
#include "fuzz_common.h"

namespace {

// Every record kept has a place, and IDs are unique within its list.
template <class Desc>
void checkList(const std::vector<Desc>& list) {
  for (size_t i = 0; i < list.size(); ++i) {
    PHONG_FUZZ_CHECK(list[i].head.place.line >= 1);
    for (size_t j = 0; j < i; ++j) PHONG_FUZZ_CHECK(list[i].head.id != list[j].head.id);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  phong::Diagnostics diags;
  const phong::EmFile em = phong::parseEm(text, "EM.txt", diags);
  phong::fuzz::checkDiagnostics(diags, "EM.txt");

  checkList(em.shaders);
  checkList(em.effects);
  PHONG_FUZZ_CHECK(em.fboCount >= 0 && em.fboCount <= phong::kMaxFbos);
  for (const phong::EmShaderDesc& s : em.shaders) {
    PHONG_FUZZ_CHECK(s.vs.place.line >= 1);
    PHONG_FUZZ_CHECK(s.fs.place.line >= 1);
  }
  for (const phong::EmEffect& e : em.effects) {
    for (const phong::EmPass& p : e.passes) {
      PHONG_FUZZ_CHECK(p.place.line >= e.head.place.line);
      PHONG_FUZZ_CHECK(p.target >= 0 && p.target <= em.fboCount);
      for (const phong::PassInput& in : p.inputs) {
        if (in.kind == phong::InputKind::None) continue;
        PHONG_FUZZ_CHECK(in.fbo >= 1 && in.fbo <= em.fboCount);
        PHONG_FUZZ_CHECK(in.place.line >= 1);
      }
      if (diags.hasErrors()) continue;
      // A file without errors runs: each pass's shader exists and no pass reads its own target.
      PHONG_FUZZ_CHECK(phong::findEmShader(em, p.shader) != nullptr);
      for (const phong::PassInput& in : p.inputs)
        PHONG_FUZZ_CHECK(in.kind == phong::InputKind::None || p.target == 0 || in.fbo != p.target);
    }
    if (!diags.hasErrors()) PHONG_FUZZ_CHECK(!e.passes.empty());
  }
  return 0;
}
