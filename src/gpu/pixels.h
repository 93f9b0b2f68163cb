// A frame read back from the GPU, and writing it as a PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phong {

// RGBA8, rows top first (row 0 is the top of the picture, as in a PNG; GL's rows are bottom-up).
struct Pixels {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;

  const uint8_t* at(int x, int y) const {
    return rgba.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  }
};

// Reads the bound framebuffer's width x height pixels (bottom-left origin) into top-first rows.
Pixels readFramebuffer(int width, int height);

// Writes an 8-bit RGBA PNG. On failure `error` says why.
bool writePng(const std::filesystem::path& path, const Pixels& pixels, std::string& error);

// The picture formats a file name asks for by its extension (any case): .png, .jpg or .jpeg.
enum class ImageFormat { Png, Jpeg };
std::optional<ImageFormat> imageFormatOf(const std::filesystem::path& path);
// Writes `pixels` in the format `path` names (a PNG when it names none; JPEG at quality 95,
// without alpha). On failure `error` says why.
bool writeImage(const std::filesystem::path& path, const Pixels& pixels, std::string& error);
// Reads a PNG as RGBA8 (for golden images and tests). On failure the result is empty and `error`
// says why.
Pixels readPng(const std::filesystem::path& path, std::string& error);

}  // namespace phong
