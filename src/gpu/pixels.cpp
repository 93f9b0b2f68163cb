#include "gpu/pixels.h"

#include <stb_image.h>
#include <spng.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstring>
#include <memory>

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

bool writeFastPng(const std::filesystem::path& path, const Pixels& pixels, std::string& error) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.string().c_str(), "wb"), std::fclose);
  if (!file) {
    error = "cannot write '" + path.string() + "'";
    return false;
  }
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(pixels.width);
  ihdr.height = static_cast<uint32_t>(pixels.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int r = ctx ? 0 : SPNG_EMEM;
  if (r == 0) r = spng_set_png_file(ctx.get(), file.get());
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
  if (r == 0) r = spng_set_ihdr(ctx.get(), &ihdr);
  if (r == 0)
    r = spng_encode_image(ctx.get(), pixels.rgba.data(), pixels.rgba.size(), SPNG_FMT_PNG,
                          SPNG_ENCODE_FINALIZE);
  const bool closed = std::fclose(file.release()) == 0;
  if (r != 0 || !closed) {
    error = "cannot write '" + path.string() + "'" +
            (r != 0 ? std::string(": ") + spng_strerror(r) : std::string());
    return false;
  }
  return true;
}

}  // namespace

bool writePng(const std::filesystem::path& path, const Pixels& pixels, std::string& error,
              PngCompression compression) {
  if (pixels.width <= 0 || pixels.height <= 0 ||
      pixels.rgba.size() !=
          static_cast<size_t>(pixels.width) * static_cast<size_t>(pixels.height) * 4) {
    error = "no picture to write";
    return false;
  }
  if (compression == PngCompression::Fast) return writeFastPng(path, pixels, error);
  if (stbi_write_png(path.string().c_str(), pixels.width, pixels.height, 4, pixels.rgba.data(),
                     pixels.width * 4) == 0) {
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
