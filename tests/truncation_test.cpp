// Every parser, given every prefix of a real file (of a long one, many) in a buffer of exactly
// that size (so that AddressSanitizer sees any read past its end), returns with diagnostics
// placed inside the text.
// The prefixes are also tried with their last byte made an opening quote, a string left open
// where the file ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/rm.h"
#include "formats/sm.h"
#include "formats/tga.h"
#include "support.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(PHONG_SOURCE_DIR) / "scenes";

int lineCount(std::string_view text) {
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Calls parse(view) on a heap copy of `text` holding nothing past its last byte.
template <class Parse>
void parseExact(std::string_view text, Parse parse) {
  auto copy = std::make_unique<char[]>(std::max<size_t>(text.size(), 1));
  std::copy(text.begin(), text.end(), copy.get());
  parse(std::string_view(copy.get(), text.size()));
}

// Where `text` is cut: at every byte; for a long file (the many lights scene's generated SM.txt)
// at every byte of its first 4 KB and at 512 places spread over the rest, as every cut of it
// would take minutes.
std::vector<size_t> cuts(size_t size) {
  constexpr size_t kEveryByte = 64 * 1024, kHead = 4096, kSpread = 512;
  std::vector<size_t> out;
  for (size_t n = 0; n <= std::min(size, size > kEveryByte ? kHead : size); ++n) out.push_back(n);
  if (size > kEveryByte)
    for (size_t i = 1; i <= kSpread; ++i) out.push_back(kHead + (size - kHead) * i / kSpread);
  return out;
}

template <class Parse>
void everyPrefix(const std::string& text, const std::string& file, Parse parse) {
  for (size_t n : cuts(text.size())) {
    std::string prefix = text.substr(0, n);
    for (bool openQuote : {false, true}) {
      if (openQuote && n == 0) continue;
      if (openQuote) prefix.back() = '"';
      Diagnostics diags;
      parseExact(prefix, [&](std::string_view view) { parse(view, file, diags); });
      for (const Diagnostic& d : diags.items())
        ASSERT_TRUE(d.line >= 0 && d.line <= lineCount(prefix))
            << file << " cut at byte " << n << (openQuote ? " with an open quote" : "")
            << ": diagnostic on line " << d.line << ": " << d.message;
    }
  }
}

// Every RM.txt and SM.txt under `root`; returns how many there were.
int everyPrefixOfSceneFiles(const fs::path& root) {
  int files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name == "RM.txt")
      everyPrefix(
          test::readFile(e.path()), e.path().string(),
          [](std::string_view t, const std::string& f, Diagnostics& d) { parseRm(t, f, d); });
    else if (name == "SM.txt")
      everyPrefix(
          test::readFile(e.path()), e.path().string(),
          [](std::string_view t, const std::string& f, Diagnostics& d) { parseSm(t, f, d); });
    else
      continue;
    ++files;
  }
  return files;
}

TEST(Truncation, EveryPrefixOfEveryBundledRmAndSm) {
  EXPECT_GE(everyPrefixOfSceneFiles(kScenes), 16);
}

TEST(Truncation, EveryPrefixOfEveryCorpusRmAndSm) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  EXPECT_GE(everyPrefixOfSceneFiles(PHONG_CORPUS_DIR), 8);
}

TEST(Truncation, EveryPrefixOfANfgMesh) {
  const fs::path nfg = kScenes / "tarea10" / "models" / "skybox.nfg";
  everyPrefix(test::readFile(nfg), nfg.string(),
              [](std::string_view t, const std::string& f, Diagnostics& d) { parseNfg(t, f, d); });
}

TEST(Truncation, EveryPrefixOfAnRleTga) {
  Image image;
  image.width = 7;
  image.height = 5;
  image.channels = 4;
  image.pixels.resize(7 * 5 * 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(i / 12);
  const fs::path file = fs::temp_directory_path() / "phong_truncation.tga";
  test::writeImage(file, image, true);
  const std::string bytes = test::readFile(file);
  fs::remove(file);
  for (size_t n = 0; n < bytes.size(); ++n) {
    Diagnostics diags;
    parseExact(std::string_view(bytes).substr(0, n), [&](std::string_view view) {
      parseTga(std::span(reinterpret_cast<const uint8_t*>(view.data()), view.size()), "t.tga",
               diags);
    });
    EXPECT_TRUE(diags.hasErrors()) << "a TGA cut at byte " << n << " of " << bytes.size();
  }
}

}  // namespace
}  // namespace phong
