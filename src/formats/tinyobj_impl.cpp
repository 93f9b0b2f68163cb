// tinyobjloader's implementation, compiled here (so sanitizers and the fuzzer see inside it).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
