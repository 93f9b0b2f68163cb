#include "formats/tga.h"
namespace phong {
Image parseTga(std::span<const uint8_t>, std::string_view, Diagnostics&) { return {}; }
}
