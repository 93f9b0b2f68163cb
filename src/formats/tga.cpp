#include "formats/tga.h"

#include <algorithm>
#include <string>
#include <utility>

namespace phong {
namespace {

constexpr size_t kHeaderSize = 18;
constexpr int kTypeTrueColour = 2;
constexpr int kTypeRleTrueColour = 10;
constexpr uint8_t kRightToLeft = 0x10;
constexpr uint8_t kTopToBottom = 0x20;
// One RLE packet covers at most this many pixels.
constexpr uint64_t kMaxPacketPixels = 128;

const char* typeName(int type) {
  switch (type) {
    case 0:
      return "no image data";
    case 1:
      return "colour-mapped";
    case 3:
      return "greyscale";
    case 9:
      return "RLE colour-mapped";
    case 11:
      return "RLE greyscale";
    case 32:
      return "Huffman/delta compressed colour-mapped";
    case 33:
      return "Huffman/delta compressed colour-mapped, quadtree";
    default:
      return "unknown";
  }
}

int readU16(std::span<const uint8_t> b, size_t at) {
  return static_cast<int>(b[at]) | (static_cast<int>(b[at + 1]) << 8);
}

// BGR(A) on disk to RGB(A) in memory.
inline void copyPixel(const uint8_t* src, uint8_t* dst, size_t ch) {
  dst[0] = src[2];
  dst[1] = src[1];
  dst[2] = src[0];
  if (ch == 4) dst[3] = src[3];
}

void convertPixels(const uint8_t* src, uint8_t* dst, size_t count, size_t ch) {
  for (size_t i = 0; i < count; ++i, src += ch, dst += ch) copyPixel(src, dst, ch);
}

// Decodes RLE packets into `dst` (count pixels). Returns false after reporting an error.
bool decodeRle(std::span<const uint8_t> b, size_t pos, uint8_t* dst, size_t count, size_t ch,
               SourceReporter& r) {
  size_t done = 0;
  while (done < count) {
    if (pos >= b.size()) {
      r.error("truncated RLE data: file ends at byte " + std::to_string(pos) + " after " +
              std::to_string(done) + " of " + std::to_string(count) + " pixels");
      return false;
    }
    const size_t packetAt = pos;
    const uint8_t head = b[pos++];
    const size_t n = static_cast<size_t>(head & 0x7f) + 1;
    const bool run = (head & 0x80) != 0;
    if (n > count - done) {
      r.error("RLE packet at byte " + std::to_string(packetAt) + " runs " +
              std::to_string(n - (count - done)) + " pixels past the end of the image (" +
              std::to_string(count) + " pixels)");
      return false;
    }
    const size_t need = run ? ch : n * ch;
    if (need > b.size() - pos) {
      r.error("truncated RLE data: " + std::string(run ? "run" : "raw") + " packet at byte " +
              std::to_string(packetAt) + " needs " + std::to_string(need) +
              " bytes of pixels, file has " + std::to_string(b.size() - pos));
      return false;
    }
    if (run) {
      uint8_t px[4] = {};
      copyPixel(b.data() + pos, px, ch);
      for (size_t i = 0; i < n; ++i, dst += ch) std::copy(px, px + ch, dst);
    } else {
      convertPixels(b.data() + pos, dst, n, ch);
      dst += n * ch;
    }
    pos += need;
    done += n;
  }
  return true;
}

// Puts the image in bottom-up, left-to-right order.
void orient(Image& img, bool topToBottom, bool rightToLeft) {
  const size_t w = static_cast<size_t>(img.width);
  const size_t h = static_cast<size_t>(img.height);
  const size_t ch = static_cast<size_t>(img.channels);
  const size_t stride = w * ch;
  uint8_t* p = img.pixels.data();
  if (topToBottom) {
    for (size_t y = 0; y < h / 2; ++y)
      std::swap_ranges(p + y * stride, p + (y + 1) * stride, p + (h - 1 - y) * stride);
  }
  if (rightToLeft) {
    for (size_t y = 0; y < h; ++y) {
      uint8_t* row = p + y * stride;
      for (size_t x = 0; x < w / 2; ++x)
        std::swap_ranges(row + x * ch, row + (x + 1) * ch, row + (w - 1 - x) * ch);
    }
  }
}

}  // namespace

Image parseTga(std::span<const uint8_t> bytes, std::string_view file, Diagnostics& out) {
  SourceReporter r(out, std::string(file), {});
  const size_t size = bytes.size();
  if (size < kHeaderSize) {
    r.error("file is " + std::to_string(size) + " bytes, shorter than the 18-byte TGA header");
    return {};
  }
  const size_t idLength = bytes[0];
  const int colourMapType = bytes[1];
  const int type = bytes[2];
  const int colourMapLength = readU16(bytes, 5);
  const int colourMapEntryBits = bytes[7];
  const int width = readU16(bytes, 12);
  const int height = readU16(bytes, 14);
  const int bpp = bytes[16];
  const uint8_t descriptor = bytes[17];

  if (type != kTypeTrueColour && type != kTypeRleTrueColour) {
    r.error("unsupported TGA image type " + std::to_string(type) + " (" + typeName(type) +
            "); supported: 2 (true colour) and 10 (RLE true colour)");
    return {};
  }
  if (colourMapType != 0 && colourMapType != 1) {
    r.error("unsupported colour map type " + std::to_string(colourMapType) +
            "; expected 0 (none) or 1 (present)");
    return {};
  }
  if (bpp != 24 && bpp != 32) {
    r.error("unsupported pixel depth " + std::to_string(bpp) + " bits; supported: 24 and 32");
    return {};
  }
  for (auto [name, value] : {std::pair{"width", width}, std::pair{"height", height}}) {
    if (value < 1 || value > kMaxImageSide) {
      r.error("image " + std::string(name) + " " + std::to_string(value) +
              " is out of range; expected 1 to " + std::to_string(kMaxImageSide));
      return {};
    }
  }

  // Image ID, then the colour map (legal but unused with true colour): both skipped.
  size_t pos = kHeaderSize;
  if (idLength > size - pos) {
    r.error("image ID field of " + std::to_string(idLength) +
            " bytes at offset 18 runs past the end of the file (" + std::to_string(size) +
            " bytes)");
    return {};
  }
  pos += idLength;
  if (colourMapType == 1) {
    const size_t mapBytes =
        static_cast<size_t>(colourMapLength) * static_cast<size_t>((colourMapEntryBits + 7) / 8);
    if (mapBytes > size - pos) {
      r.error("colour map of " + std::to_string(colourMapLength) + " entries (" +
              std::to_string(mapBytes) + " bytes) at offset " + std::to_string(pos) +
              " runs past the end of the file (" + std::to_string(size) + " bytes)");
      return {};
    }
    pos += mapBytes;
  }

  const size_t ch = static_cast<size_t>(bpp / 8);
  const uint64_t count = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  const uint64_t imageBytes = count * ch;
  const uint64_t remaining = size - pos;
  const std::string dims = std::to_string(width) + "x" + std::to_string(height);
  // Size checks come before the allocation, so a lying header cannot allocate much.
  if (type == kTypeTrueColour) {
    if (imageBytes > remaining) {
      r.error("truncated pixel data: expected " + std::to_string(imageBytes) + " bytes (" + dims +
              " pixels, " + std::to_string(ch) + " bytes each) at offset " + std::to_string(pos) +
              ", file has " + std::to_string(remaining));
      return {};
    }
  } else {
    // Each packet is at least 1 + ch bytes and covers at most 128 pixels.
    const uint64_t minBytes = (count + kMaxPacketPixels - 1) / kMaxPacketPixels * (1 + ch);
    if (minBytes > remaining) {
      r.error("truncated RLE data: " + dims + " pixels need at least " + std::to_string(minBytes) +
              " bytes at offset " + std::to_string(pos) + ", file has " +
              std::to_string(remaining));
      return {};
    }
  }

  Image img;
  img.width = width;
  img.height = height;
  img.channels = static_cast<int>(ch);
  img.pixels.resize(static_cast<size_t>(imageBytes));
  if (type == kTypeTrueColour) {
    convertPixels(bytes.data() + pos, img.pixels.data(), static_cast<size_t>(count), ch);
  } else if (!decodeRle(bytes, pos, img.pixels.data(), static_cast<size_t>(count), ch, r)) {
    return {};
  }
  orient(img, (descriptor & kTopToBottom) != 0, (descriptor & kRightToLeft) != 0);
  return img;
}

}  // namespace phong
