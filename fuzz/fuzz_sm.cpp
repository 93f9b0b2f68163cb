// libFuzzer harness: SM.txt scenes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/sm.h"
#include "formats/sm_edit.h"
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

  // The writer on the same text: an edit of each kind of record, and its value read back.
  std::vector<phong::SmEdit> edits;
  for (const char* key : {"camera.FAR=77", "fog.START=2", "ambient.WEIGHT=0.5"}) {
    std::string error;
    edits.push_back(*phong::parseSmEdit(key, error));
  }
  if (!sm.lights.empty()) {
    phong::SmEdit e;
    e.record = phong::SmRecord::Light;
    e.id = sm.lights[0].head.id;
    e.field = "COLOR";
    e.value = "0.5, 0.25, *";
    e.spelled = "light COLOR";
    edits.push_back(e);
  }
  phong::Diagnostics editDiags;
  if (const std::optional<std::string> edited = phong::editSm(text, "SM.txt", edits, editDiags)) {
    phong::Diagnostics again;
    const phong::SmFile back = phong::parseSm(*edited, "SM.txt", again);
    PHONG_FUZZ_CHECK(again.errorCount() <= diags.errorCount());
    if (!diags.hasErrors()) {
      PHONG_FUZZ_CHECK(!back.cameras.empty() && back.cameras[0].farPlane == 77.0f);
      PHONG_FUZZ_CHECK(back.fog && back.fog->start == 2.0f);
      PHONG_FUZZ_CHECK(back.ambientWeight == 0.5f);
    }
  }
  return 0;
}
