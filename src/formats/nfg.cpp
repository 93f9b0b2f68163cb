#include "formats/nfg.h"
namespace phong {
NfgMesh parseNfg(std::string_view, std::string_view, Diagnostics&) { return {}; }
}
