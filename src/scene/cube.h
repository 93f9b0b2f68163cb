// Cube maps from a 4x3 cross image.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "formats/tga.h"

namespace phong {

// Splits a cross (4 x 3 square cells, rows bottom-up as loaded) into +X, -X, +Y, -Y, +Z, -Z.
// Nothing, and `why`, when the image is not 4:3 with square cells.
std::optional<std::array<Image, 6>> splitCross(const Image& cross, std::string& why);

double meanLuminance(const Image& image);

}  // namespace phong
