// TGA images: types 2 (true colour) and 10 (RLE true colour), 24 or 32 bits per pixel.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"

namespace phong {

// Pixels are RGB or RGBA, rows bottom-up (row 0 is the bottom of the picture), as OpenGL wants.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;  // 3 or 4
  std::vector<uint8_t> pixels;

  bool empty() const { return pixels.empty(); }
  const uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                               static_cast<size_t>(channels);
  }
};

// Largest side accepted: a header claiming more is corrupt, not a picture.
inline constexpr int kMaxImageSide = 16384;

// Decodes a TGA file. On any error the image returned is empty and `out` says why.
Image parseTga(std::span<const uint8_t> bytes, std::string_view file, Diagnostics& out);

}  // namespace phong
