// tinygltf as phong builds it: no image decoding (images are not used) and no file access of its
// own (gltf.cpp hands it the buffers). Include this, not <tiny_gltf.h>, so every file agrees.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>
