// A course folder written in its author's own habits loads and renders as the bundled scene it
// copies: the default scene's RM.txt and SM.txt rewritten with mixed-case keys and colons,
// underscored section names, lower-case values, a key of the author's own program, and a STATES
// block of bare numbers.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gpu/pixels.h"
#include "support.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> tokensOf(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool isWord(const std::string& t) {
  if (t.empty() || !std::isalpha(static_cast<unsigned char>(t[0]))) return false;
  for (char c : t)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/') return false;
  return true;
}

// "NUM_TEXTURES" -> "NumTextures:"
std::string camelWithColon(const std::string& key) {
  std::string out;
  bool start = true;
  for (char c : key) {
    if (c == '_') {
      start = true;
      continue;
    }
    out += static_cast<char>(start ? std::toupper(static_cast<unsigned char>(c))
                                   : std::tolower(static_cast<unsigned char>(c)));
    start = false;
  }
  return out + ":";
}

std::string lowerWithHyphens(std::string word) {
  for (char& c : word)
    c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word;
}

// One line of RM.txt or SM.txt in the other habits; `after` gets lines to add after it.
std::string inOtherHabits(const std::string& line, std::vector<std::string>& after) {
  std::vector<std::string> t = tokensOf(line);
  if (t.empty() || t[0].starts_with("//")) return line;
  if (t[0][0] == '#') {  // "#2D Textures: 4" -> "#2d_textures: 4"
    std::string header;
    for (const std::string& w : t)
      header += (header.empty()                                   ? ""
                 : std::isdigit(static_cast<unsigned char>(w[0])) ? " "
                                                                  : "_") +
                lowerWithHyphens(w);
    for (char& c : header)
      if (c == '-') c = '_';
    return header;
  }
  if (!isWord(t[0])) return line;
  const std::string key = t[0];
  std::string out = camelWithColon(key);
  for (size_t i = 1; i < t.size(); ++i)
    out += " " + (isWord(t[i]) && key != "TYPE" ? lowerWithHyphens(t[i]) : t[i]);
  if (key == "TILING") after.push_back("TexWrapMode 0");
  return out;
}

std::string rewrite(const fs::path& file, bool rm) {
  std::ifstream in(file);
  std::string out, line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (size_t i = 0; i < lines.size(); ++i) {
    // STATES 1 + STATE DEPTH_TEST, what a record without states gets: as a code of the
    // author's program.
    if (rm && lines[i] == "STATES 1" && i + 1 < lines.size() &&
        lines[i + 1] == "STATE DEPTH_TEST") {
      out += "STATES 1\n2\n";
      ++i;
      continue;
    }
    std::vector<std::string> after;
    out += inOtherHabits(lines[i], after) + "\n";
    for (const std::string& a : after) out += a + "\n";
  }
  return out;
}

Pixels render(const fs::path& sm, const fs::path& png) {
  const test::CommandResult r =
      test::runCommand(std::string(PHONG_BINARY) + " render " + test::shellQuote(sm.string()) +
                       " --time 1 -o " + test::shellQuote(png.string()));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::string error;
  Pixels px = readPng(png, error);
  EXPECT_TRUE(error.empty()) << error;
  return px;
}

TEST(SpellingHabits, AFolderInItsAuthorsHabitsRendersAsTheSceneItCopies) {
  test::TempDir dir;
  const fs::path scene = fs::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10";
  const fs::path copy = dir / "habits";
  fs::copy(scene, copy, fs::copy_options::recursive);
  const std::string rm = rewrite(scene / "RM.txt", true), sm = rewrite(scene / "SM.txt", false);
  ASSERT_NE(rm.find("#2d_textures: 4\nId: 0\nFile: textures/ground.tga\nTiling: repeat\n"
                    "TexWrapMode 0\nFilter: linear-mipmap-linear linear\n"),
            std::string::npos)
      << rm;
  ASSERT_NE(rm.find("STATES 1\n2\n"), std::string::npos) << rm;
  ASSERT_NE(sm.find("NumTextures: 1\n"), std::string::npos) << sm;
  std::ofstream(copy / "RM.txt") << rm;
  std::ofstream(copy / "SM.txt") << sm;

  const test::CommandResult check = test::runCommand(std::string(PHONG_BINARY) + " check " +
                                                     test::shellQuote((copy / "SM.txt").string()));
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_TRUE(check.lineHas({"warning: unknown keyword 'TexWrapMode'", "skipped"})) << check.output;
  EXPECT_TRUE(check.lineHas({"warning: STATES 1", "1 bare number(s)", "read as no states"}))
      << check.output;

  const Pixels want = render(scene / "SM.txt", dir / "want.png");
  const Pixels got = render(copy / "SM.txt", dir / "got.png");
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  EXPECT_TRUE(got.rgba == want.rgba) << "the rewritten folder draws another picture";
}

}  // namespace
}  // namespace phong
