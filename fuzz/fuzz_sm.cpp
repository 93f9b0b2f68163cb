// libFuzzer harness: SM.txt scenes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/sm.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  phong::Diagnostics diags;
  const phong::SmFile sm = phong::parseSm(text, "SM.txt", diags);
  phong::fuzz::checkDiagnostics(diags, "SM.txt");

  // Object IDs are unique within a purpose's list; light IDs are unique.
  for (size_t i = 0; i < sm.objects.size(); ++i) {
    PHONG_FUZZ_CHECK(sm.objects[i].head.place.line >= 1);
    for (size_t j = 0; j < i; ++j)
      PHONG_FUZZ_CHECK(sm.objects[i].head.id != sm.objects[j].head.id ||
                       sm.objects[i].head.purpose != sm.objects[j].head.purpose);
  }
  for (size_t i = 0; i < sm.lights.size(); ++i) {
    const phong::LightDesc& l = sm.lights[i];
    PHONG_FUZZ_CHECK(l.head.place.line >= 1);
    for (size_t j = 0; j < i; ++j) PHONG_FUZZ_CHECK(l.head.id != sm.lights[j].head.id);
    // In a clean parse a directional light has a direction and does not move. (After an error a
    // light whose POS/DIR line was unreadable is kept as a placeholder, direction 0, 0, 0.)
    if (!diags.hasErrors() && l.type == phong::LightType::Directional) {
      PHONG_FUZZ_CHECK(!(l.posDir == glm::vec3(0.0f)));
      PHONG_FUZZ_CHECK(l.motion == phong::Motion::None);
    }
  }
  return 0;
}
