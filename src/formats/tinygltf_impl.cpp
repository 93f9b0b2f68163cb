// tinygltf's implementation, compiled here so that the sanitizers and the fuzzer see inside it.
// Its writers use std::ofstream even with TINYGLTF_NO_FS, without including <fstream>.
#include <fstream>

#define TINYGLTF_IMPLEMENTATION
#include "formats/tinygltf_config.h"
