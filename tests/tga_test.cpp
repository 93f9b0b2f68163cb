#include "formats/tga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"

namespace phong {
namespace {

using Bytes = std::vector<uint8_t>;

// A picture with flat runs (for RLE run packets) and noise (for raw packets).
Image makeImage(int w, int h, int ch) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = ch;
  img.pixels.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(ch));
  uint32_t seed = 12345;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.pixels.data() +
                   (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) *
                       static_cast<size_t>(ch);
      seed = seed * 1664525u + 1013904223u;
      const bool flat = (x / 5) % 2 == 0;
      for (int c = 0; c < ch; ++c)
        p[c] =
            flat ? static_cast<uint8_t>(y * 7 + c * 50) : static_cast<uint8_t>(seed >> (8 + c * 5));
    }
  }
  return img;
}

// An 18-byte header; the fields not named are zero.
Bytes header(int type, int w, int h, int bpp, uint8_t descriptor = 0) {
  Bytes b(18, 0);
  b[2] = static_cast<uint8_t>(type);
  b[12] = static_cast<uint8_t>(w & 0xff);
  b[13] = static_cast<uint8_t>(w >> 8);
  b[14] = static_cast<uint8_t>(h & 0xff);
  b[15] = static_cast<uint8_t>(h >> 8);
  b[16] = static_cast<uint8_t>(bpp);
  b[17] = descriptor;
  return b;
}

void append(Bytes& b, std::initializer_list<int> values) {
  for (int v : values) b.push_back(static_cast<uint8_t>(v));
}

Image decode(const Bytes& b, Diagnostics& ds) { return parseTga(b, "t.tga", ds); }

// Decodes a file that must be rejected; returns its only error message.
std::string decodeError(const Bytes& b) {
  Diagnostics ds;
  Image img = decode(b, ds);
  EXPECT_TRUE(img.empty());
  EXPECT_EQ(img.width * img.height * img.channels, 0);
  EXPECT_EQ(ds.items().size(), 1u);
  EXPECT_EQ(ds.errorCount(), 1u);
  if (ds.items().empty()) return {};
  EXPECT_EQ(ds.items()[0].file, "t.tga");
  EXPECT_EQ(ds.items()[0].line, 0);
  return ds.items()[0].message;
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

Image decodeOk(const Bytes& b) {
  Diagnostics ds;
  Image img = decode(b, ds);
  EXPECT_TRUE(ds.items().empty()) << format(ds);
  return img;
}

void expectSame(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_TRUE(a.pixels == b.pixels);
}

void roundTrip(int w, int h, int ch, bool rle) {
  SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(ch) +
               (rle ? " rle" : " raw"));
  const Image src = makeImage(w, h, ch);
  const Bytes file = writeTga(src, rle);
  EXPECT_EQ(file[2], rle ? 10 : 2);
  expectSame(decodeOk(file), src);
}

// The TGA 2.0 footer: extension and developer offsets, then the signature.
void appendFooter(Bytes& b) {
  append(b, {0, 0, 0, 0, 0, 0, 0, 0});
  const char sig[] = "TRUEVISION-XFILE.";
  b.insert(b.end(), sig, sig + sizeof(sig));  // with its '\0'
}

TEST(Tga, RoundTrip24Uncompressed) { roundTrip(13, 7, 3, false); }
TEST(Tga, RoundTrip32Uncompressed) { roundTrip(13, 7, 4, false); }
TEST(Tga, RoundTrip24Rle) { roundTrip(13, 7, 3, true); }
TEST(Tga, RoundTrip32Rle) { roundTrip(13, 7, 4, true); }

TEST(Tga, RoundTripOddSizesAndLongRuns) {
  for (bool rle : {false, true}) {
    for (int ch : {3, 4}) {
      roundTrip(1, 1, ch, rle);
      roundTrip(1, 9, ch, rle);
      roundTrip(300, 3, ch, rle);  // runs longer than one 128-pixel packet
    }
  }
  // One colour: every packet is a full 128-pixel run.
  Image flat;
  flat.width = 256;
  flat.height = 4;
  flat.channels = 3;
  flat.pixels.assign(256 * 4 * 3, 77);
  expectSame(decodeOk(writeTga(flat, true)), flat);
}

TEST(Tga, LargeRleImage) {
  const Image src = makeImage(2048, 2048, 4);
  expectSame(decodeOk(writeTga(src, true)), src);
}

TEST(Tga, SwapsBgrToRgb) {
  Bytes b = header(2, 2, 1, 24);
  append(b, {1, 2, 3, 4, 5, 6});
  Image img = decodeOk(b);
  ASSERT_EQ(img.channels, 3);
  EXPECT_EQ(img.pixels, (Bytes{3, 2, 1, 6, 5, 4}));

  Bytes a = header(2, 1, 1, 32, 8);
  append(a, {10, 20, 30, 40});
  img = decodeOk(a);
  ASSERT_EQ(img.channels, 4);
  EXPECT_EQ(img.pixels, (Bytes{30, 20, 10, 40}));
}

TEST(Tga, RleRunAndRawPackets) {
  Bytes b = header(10, 5, 1, 24);
  append(b, {0x82, 1, 2, 3});           // run of 3
  append(b, {0x01, 4, 5, 6, 7, 8, 9});  // 2 raw pixels
  EXPECT_EQ(decodeOk(b).pixels, (Bytes{3, 2, 1, 3, 2, 1, 3, 2, 1, 6, 5, 4, 9, 8, 7}));
}

TEST(Tga, RlePacketsMayCrossRows) {
  Bytes b = header(10, 2, 2, 32, 8);
  append(b, {0x82, 1, 2, 3, 4});  // 3 pixels: row 0 and the start of row 1
  append(b, {0x00, 5, 6, 7, 8});
  EXPECT_EQ(decodeOk(b).pixels, (Bytes{3, 2, 1, 4, 3, 2, 1, 4, 3, 2, 1, 4, 7, 6, 5, 8}));
}

TEST(Tga, TopLeftOriginFlipsRows) {
  for (int type : {2, 10}) {
    SCOPED_TRACE(type);
    Bytes b = header(type, 1, 3, 24, 0x20);
    if (type == 2) {
      append(b, {1, 1, 1, 2, 2, 2, 3, 3, 3});  // top row first
    } else {
      append(b, {0x02, 1, 1, 1, 2, 2, 2, 3, 3, 3});
    }
    Image img = decodeOk(b);
    EXPECT_EQ(img.pixels, (Bytes{3, 3, 3, 2, 2, 2, 1, 1, 1}));
    EXPECT_EQ(img.at(0, 2)[0], 1);  // the file's first row is the top
  }
}

TEST(Tga, RightToLeftFlipsColumns) {
  Bytes b = header(2, 3, 2, 24, 0x10);
  append(b, {1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 5, 5, 5, 6, 6, 6});
  EXPECT_EQ(decodeOk(b).pixels, (Bytes{3, 3, 3, 2, 2, 2, 1, 1, 1, 6, 6, 6, 5, 5, 5, 4, 4, 4}));
}

TEST(Tga, BothFlipsTogether) {
  Bytes b = header(2, 2, 2, 24, 0x30);
  append(b, {1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4});  // top row right to left
  EXPECT_EQ(decodeOk(b).pixels, (Bytes{4, 4, 4, 3, 3, 3, 2, 2, 2, 1, 1, 1}));
}

TEST(Tga, IgnoresTga2FooterAndTrailingBytes) {
  for (bool rle : {false, true}) {
    const Image src = makeImage(9, 4, 3);
    Bytes withFooter = writeTga(src, rle);
    appendFooter(withFooter);
    expectSame(decodeOk(withFooter), src);
    Bytes withJunk = writeTga(src, rle);
    append(withJunk, {0xde, 0xad, 0xbe, 0xef, 0xff});
    expectSame(decodeOk(withJunk), src);
  }
}

TEST(Tga, SkipsImageIdField) {
  for (bool rle : {false, true}) {
    const Image src = makeImage(6, 5, 4);
    Bytes b = writeTga(src, rle);
    const std::string id = "made by a test";
    b[0] = static_cast<uint8_t>(id.size());
    b.insert(b.begin() + 18, id.begin(), id.end());
    expectSame(decodeOk(b), src);
  }
}

TEST(Tga, SkipsColourMapOfTrueColourImage) {
  // entry bits -> bytes per entry: 24 -> 3, 15 -> 2, 32 -> 4.
  for (auto [bits, entryBytes] : {std::pair{24, 3}, std::pair{15, 2}, std::pair{32, 4}}) {
    SCOPED_TRACE(bits);
    const Image src = makeImage(4, 3, 3);
    Bytes b = writeTga(src, false);
    b[0] = 2;  // an ID too: the map comes after it
    b[1] = 1;
    b[3] = 1;  // first entry index: only where the map starts in the palette
    b[5] = 5;  // 5 entries
    b[7] = static_cast<uint8_t>(bits);
    b.insert(b.begin() + 18, static_cast<size_t>(2 + 5 * entryBytes), uint8_t{0xaa});
    expectSame(decodeOk(b), src);
  }
}

TEST(TgaErrors, ShorterThanHeader) {
  EXPECT_CONTAINS(decodeError({}), "file is 0 bytes, shorter than the 18-byte TGA header");
  Bytes b = header(2, 1, 1, 24);
  b.pop_back();
  EXPECT_CONTAINS(decodeError(b), "file is 17 bytes, shorter than the 18-byte TGA header");
}

TEST(TgaErrors, UnsupportedImageTypes) {
  const std::pair<int, const char*> cases[] = {
      {0, "(no image data)"},           {1, "(colour-mapped)"},  {3, "(greyscale)"},
      {9, "(RLE colour-mapped)"},       {11, "(RLE greyscale)"}, {32, "compressed colour-mapped"},
      {33, "compressed colour-mapped"}, {7, "(unknown)"},        {255, "(unknown)"}};
  for (auto [type, name] : cases) {
    SCOPED_TRACE(type);
    Bytes b = header(type, 1, 1, type == 3 || type == 11 ? 8 : 24);
    append(b, {0, 0, 0, 0});
    const std::string msg = decodeError(b);
    EXPECT_CONTAINS(msg, "unsupported TGA image type " + std::to_string(type) + " ");
    EXPECT_CONTAINS(msg, name);
    EXPECT_CONTAINS(msg, "supported: 2 (true colour) and 10 (RLE true colour)");
  }
  EXPECT_EQ(decodeError(header(1, 1, 1, 8)),
            "unsupported TGA image type 1 (colour-mapped); supported: 2 (true colour) and 10 "
            "(RLE true colour)");
}

TEST(TgaErrors, UnsupportedColourMapType) {
  Bytes b = header(2, 1, 1, 24);
  b[1] = 2;
  append(b, {0, 0, 0});
  EXPECT_CONTAINS(decodeError(b),
                  "unsupported colour map type 2; expected 0 (none) or 1 (present)");
}

TEST(TgaErrors, UnsupportedPixelDepths) {
  for (int bpp : {0, 8, 15, 16, 48}) {
    for (int type : {2, 10}) {
      Bytes b = header(type, 1, 1, bpp);
      append(b, {0, 0, 0, 0, 0, 0, 0, 0});
      EXPECT_EQ(decodeError(b),
                "unsupported pixel depth " + std::to_string(bpp) + " bits; supported: 24 and 32");
    }
  }
}

TEST(TgaErrors, SizeOutOfRange) {
  EXPECT_CONTAINS(decodeError(header(2, 0, 4, 24)),
                  "image width 0 is out of range; expected 1 to 16384");
  EXPECT_CONTAINS(decodeError(header(10, 4, 0, 24)),
                  "image height 0 is out of range; expected 1 to 16384");
  EXPECT_CONTAINS(decodeError(header(2, 16385, 1, 24)), "image width 16385 is out of range");
  EXPECT_CONTAINS(decodeError(header(10, 1, 65535, 32)), "image height 65535 is out of range");
}

TEST(TgaErrors, ImageIdPastEnd) {
  Bytes b = header(2, 1, 1, 24);
  b[0] = 10;
  append(b, {1, 2, 3});
  EXPECT_CONTAINS(
      decodeError(b),
      "image ID field of 10 bytes at offset 18 runs past the end of the file (21 bytes)");
}

TEST(TgaErrors, ColourMapPastEnd) {
  Bytes b = header(2, 1, 1, 24);
  b[1] = 1;
  b[5] = 0;
  b[6] = 1;  // 256 entries
  b[7] = 24;
  append(b, {1, 2, 3});
  EXPECT_CONTAINS(
      decodeError(b),
      "colour map of 256 entries (768 bytes) at offset 18 runs past the end of the file "
      "(21 bytes)");
}

TEST(TgaErrors, TruncatedPixelData) {
  Bytes b = writeTga(makeImage(4, 3, 3), false);
  b.pop_back();
  EXPECT_CONTAINS(decodeError(b),
                  "truncated pixel data: expected 36 bytes (4x3 pixels, 3 bytes each) at offset "
                  "18, file has 35");
  // A huge header over a tiny file fails before allocating anything.
  Bytes huge = header(2, kMaxImageSide, kMaxImageSide, 32);
  append(huge, {1, 2, 3, 4});
  EXPECT_CONTAINS(decodeError(huge), "truncated pixel data: expected 1073741824 bytes");
  // The offset counts the ID field.
  Bytes id = header(2, 2, 2, 32);
  id[0] = 3;
  append(id, {0, 0, 0, 1, 2, 3});
  EXPECT_CONTAINS(decodeError(id),
                  "expected 16 bytes (2x2 pixels, 4 bytes each) at offset 21, file has 3");
}

TEST(TgaErrors, RleDataTooShortForHeader) {
  // 16384^2 pixels need at least 2 Mi packets: a 30-byte file is not that image.
  Bytes b = header(10, kMaxImageSide, kMaxImageSide, 32);
  append(b, {0xff, 1, 2, 3, 4, 0xff, 1, 2, 3, 4, 0xff, 1});
  EXPECT_CONTAINS(decodeError(b),
                  "truncated RLE data: 16384x16384 pixels need at least 10485760 bytes at offset "
                  "18, file has 12");
}

TEST(TgaErrors, RleEndsInsidePacket) {
  Bytes raw = header(10, 4, 1, 24);
  append(raw, {0x03, 1, 2, 3, 4, 5, 6, 7});  // raw packet of 4 needs 12 bytes
  EXPECT_CONTAINS(decodeError(raw),
                  "truncated RLE data: raw packet at byte 18 needs 12 bytes of pixels, file has 7");
  Bytes run = header(10, 4, 1, 32);
  append(run, {0x80, 1, 2, 3, 4, 0x82, 1, 2});
  EXPECT_CONTAINS(decodeError(run),
                  "truncated RLE data: run packet at byte 23 needs 4 bytes of pixels, file has 2");
}

TEST(TgaErrors, RleEndsBetweenPackets) {
  Bytes b = header(10, 4, 1, 24);
  append(b, {0x81, 1, 2, 3, 0x00, 4, 5, 6});
  EXPECT_CONTAINS(decodeError(b), "truncated RLE data: file ends at byte 26 after 3 of 4 pixels");
  // The same cut in a real file.
  Bytes w = writeTga(makeImage(20, 20, 3), true);
  w.resize(w.size() - 1);
  EXPECT_CONTAINS(decodeError(w), "truncated RLE data");
}

TEST(TgaErrors, RlePacketPastEndOfImage) {
  Bytes b = header(10, 2, 1, 24);
  append(b, {0x83, 1, 2, 3});  // run of 4 into a 2-pixel image
  EXPECT_CONTAINS(decodeError(b),
                  "RLE packet at byte 18 runs 2 pixels past the end of the image (2 pixels)");
  Bytes raw = header(10, 3, 1, 24);
  append(raw, {0x80, 1, 2, 3, 0x02, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  EXPECT_CONTAINS(decodeError(raw),
                  "RLE packet at byte 22 runs 1 pixels past the end of the image");
}

TEST(TgaCorpus, EveryFileDecodes) {
  namespace fs = std::filesystem;
  const fs::path root = PHONG_CORPUS_DIR;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    std::cout << "note: no corpus at " << root << "\n";
    GTEST_SKIP() << "corpus folder missing: " << root;
  }
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".tga") continue;
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path(), std::ios::binary);
    const Bytes bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    Diagnostics ds;
    const Image img = parseTga(bytes, entry.path().string(), ds);
    EXPECT_FALSE(ds.hasErrors()) << format(ds);
    EXPECT_FALSE(img.empty());
    EXPECT_TRUE(img.channels == 3 || img.channels == 4);
    EXPECT_EQ(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) *
                  static_cast<size_t>(img.channels),
              img.pixels.size());
    ++files;
  }
  std::cout << "decoded " << files << " corpus TGA files\n";
  if (files == 0) GTEST_SKIP() << "no .tga files under " << root;
}

}  // namespace
}  // namespace phong
