#include "gpu/pixels.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

#include "formats/text.h"
#include "gpu/gl.h"

namespace phong {

Pixels readFramebuffer(int width, int height) {
  Pixels p;
  p.width = width;
  p.height = height;
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> bottomUp(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  p.rgba.resize(bottomUp.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(p.rgba.data() + static_cast<size_t>(y) * row,
                bottomUp.data() + static_cast<size_t>(height - 1 - y) * row, row);
  return p;
}

namespace {

bool hasPicture(const Pixels& pixels, std::string& error) {
  if (pixels.width > 0 && pixels.height > 0 &&
      pixels.rgba.size() ==
          static_cast<size_t>(pixels.width) * static_cast<size_t>(pixels.height) * 4)
    return true;
  error = "no picture to write";
  return false;
}

}  // namespace

bool writePng(const std::filesystem::path& path, const Pixels& pixels, std::string& error) {
  if (!hasPicture(pixels, error)) return false;
  if (stbi_write_png(path.string().c_str(), pixels.width, pixels.height, 4, pixels.rgba.data(),
                     pixels.width * 4) == 0) {
    error = "cannot write '" + path.string() + "'";
    return false;
  }
  return true;
}

std::optional<ImageFormat> imageFormatOf(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (iequals(ext, ".png")) return ImageFormat::Png;
  if (iequals(ext, ".jpg") || iequals(ext, ".jpeg")) return ImageFormat::Jpeg;
  return std::nullopt;
}

bool writeImage(const std::filesystem::path& path, const Pixels& pixels, std::string& error) {
  if (imageFormatOf(path) != ImageFormat::Jpeg) return writePng(path, pixels, error);
  if (!hasPicture(pixels, error)) return false;
  if (stbi_write_jpg(path.string().c_str(), pixels.width, pixels.height, 4, pixels.rgba.data(),
                     95) == 0) {
    error = "cannot write '" + path.string() + "'";
    return false;
  }
  return true;
}

Pixels readPng(const std::filesystem::path& path, std::string& error) {
  Pixels p;
  int channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &p.width, &p.height, &channels, 4);
  if (data == nullptr) {
    const char* why = stbi_failure_reason();
    error = "cannot read '" + path.string() + "'" + (why ? std::string(": ") + why : std::string());
    return {};
  }
  p.rgba.assign(data, data + static_cast<size_t>(p.width) * static_cast<size_t>(p.height) * 4);
  stbi_image_free(data);
  return p;
}

}  // namespace phong
