// libFuzzer harness: TGA images.
#include <cstddef>
#include <cstdint>
#include <span>

#include "formats/tga.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  phong::Diagnostics diags;
  const phong::Image img = phong::parseTga(std::span<const uint8_t>(data, size), "image.tga", diags);
  phong::fuzz::checkDiagnostics(diags, "image.tga");

  if (diags.hasErrors()) {
    // On any error the image is empty.
    PHONG_FUZZ_CHECK(img.pixels.empty());
  } else {
    PHONG_FUZZ_CHECK(img.channels == 3 || img.channels == 4);
    PHONG_FUZZ_CHECK(img.width >= 1 && img.width <= phong::kMaxImageSide);
    PHONG_FUZZ_CHECK(img.height >= 1 && img.height <= phong::kMaxImageSide);
    PHONG_FUZZ_CHECK(img.pixels.size() == static_cast<size_t>(img.width) *
                                              static_cast<size_t>(img.height) *
                                              static_cast<size_t>(img.channels));
  }
  return 0;
}
