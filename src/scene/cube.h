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

// The mean luminance of rows [from, to) of `image` (rows as stored, 0 first).
double meanLuminanceOfRows(const Image& image, int from, int to);

// Whether six separate faces (+X, -X, +Y, -Y, +Z, -Z) look stored the other way up from the
// cube map rule: the four side faces darker, on the whole, in their first stored rows (drawn at
// the top: the sky) than in their last (the ground).
bool sideFacesLookUpsideDown(const std::array<Image, 6>& faces);

}  // namespace phong
