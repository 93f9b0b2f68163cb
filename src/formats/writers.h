// Writers for the project's own assets, benchmarks and tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/nfg.h"
#include "formats/tga.h"

namespace phong {

std::string writeNfg(const NfgMesh& mesh);
// Wavefront OBJ with v, vt, vn and f lines: the same mesh for comparing loaders.
std::string writeObj(const NfgMesh& mesh);
// A type 2 (or type 10 when `rle`) TGA, bottom-up rows, BGR(A) on disk.
std::vector<uint8_t> writeTga(const Image& image, bool rle = false);

}  // namespace phong
