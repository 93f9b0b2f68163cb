// libFuzzer harness: RM.txt resource lists.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "formats/rm.h"
#include "fuzz_common.h"

namespace {

// Every record kept has a place, and IDs are unique within a (kind, purpose) list.
template <class Desc>
void checkList(const std::vector<Desc>& list) {
  for (size_t i = 0; i < list.size(); ++i) {
    PHONG_FUZZ_CHECK(list[i].head.place.line >= 1);
    for (size_t j = 0; j < i; ++j)
      PHONG_FUZZ_CHECK(list[i].head.id != list[j].head.id ||
                       list[i].head.purpose != list[j].head.purpose);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  phong::Diagnostics diags;
  const phong::RmFile rm = phong::parseRm(text, "RM.txt", diags);
  phong::fuzz::checkDiagnostics(diags, "RM.txt");

  checkList(rm.models);
  checkList(rm.textures);
  checkList(rm.cubeTextures);
  checkList(rm.shaders);
  checkList(rm.heightMaps);
  // A cube is one image (or folder) or six faces, never anything in between.
  for (const auto& c : rm.cubeTextures)
    PHONG_FUZZ_CHECK(c.files.size() == (c.layout == phong::CubeLayout::Single ? 1u : 6u));
  return 0;
}
