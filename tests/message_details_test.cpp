// Smaller points of the messages (issue 8, item 5): a path looked for is listed once; a missing
// NFG field is reported just past the line that lacks it; bytes that are not UTF-8 are shown in
// excerpts as clang shows them, <A5>.
#include <gtest/gtest.h>

#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "load_support.h"

namespace phong {
namespace {
using test::TempDir;
using test::writeFile;

// ---- "looked for" lists ----

TEST(MessageDetails, EachPlaceLookedForIsListedOnce) {
  TempDir dir;
  // --base Work gives Work/../Resources/x.tga, the RM folder Resources/../Resources/x.tga:
  // one place.
  const auto res = dir / "Resources";
  test::writeBasics(res);
  writeFile(res / "RM.txt",
            "#Models: 1\nID 0\nFILE m.nfg\n#2D Textures: 1\nID 0\nFILE ../Resources/x.tga\n"
            "#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(res / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nTEXTURE 0\nSHADER 0\n");
  test::LoadResult l = test::loadDir(res, {dir / "Work"});
  EXPECT_FALSE(l.scene);
  std::string note;
  for (const Diagnostic& d : l.diags.items())
    if (d.severity == Severity::Note && d.message.starts_with("looked for")) note = d.message;
  ASSERT_FALSE(note.empty()) << l.text();
  const std::string place = (res / "x.tga").lexically_normal().string();
  const size_t at = note.find(place);
  ASSERT_NE(at, std::string::npos) << note;
  EXPECT_EQ(note.find(place, at + 1), std::string::npos) << "listed twice: " << note;
}

// ---- NFG: a missing field ----

Diagnostics parseNfgText(const std::string& text) {
  Diagnostics d;
  parseNfg(text, "m.nfg", d);
  return d;
}

const std::string kVertex0 =
    "   0. pos:[0.0, 0.0, 0.0]; norm:[0.0, 0.0, 1.0]; binorm:[0.0, 1.0, 0.0]; "
    "tgt:[1.0, 0.0, 0.0]; uv:[0.0, 0.0];\n";
// 88 characters: the ';' after tgt ends at column 88.
const std::string kVertex1NoUv =
    "   1. pos:[1.0, 0.0, 0.0]; norm:[0.0, 0.0, 1.0]; binorm:[0.0, 1.0, 0.0]; "
    "tgt:[1.0, 0.0, 0.0];\n";

TEST(MessageDetails, AFieldMissingAtTheEndOfALineIsReportedThere) {
  const Diagnostics d = parseNfgText("NrVertices: 3\n" + kVertex0 + kVertex1NoUv + kVertex0 +
                                     "NrIndices: 3\n   0. 0, 1, 2\n");
  ASSERT_EQ(d.errorCount(), 1u) << format(d);
  const Diagnostic& e = d.items().front();
  EXPECT_EQ(e.line, 3) << format(e);
  EXPECT_EQ(e.col, static_cast<int>(kVertex1NoUv.size()))  // just past the last ';'
      << format(e);
  EXPECT_NE(e.message.find("expected 'uv:[' after tgt of vertex 1, found the end of the line"),
            std::string::npos)
      << e.message;
  EXPECT_NE(e.message.find("the next line starts with '0.'"), std::string::npos) << e.message;
}

TEST(MessageDetails, AMissingSemicolonAtTheEndOfALineIsReportedThere) {
  const std::string noSemicolon = "   1. pos:[1.0, 0.0, 0.0]\n";
  const Diagnostics d =
      parseNfgText("NrVertices: 2\n" + kVertex0 + noSemicolon + "   norm:[0.0, 0.0, 1.0];\n");
  ASSERT_EQ(d.errorCount(), 1u) << format(d);
  const Diagnostic& e = d.items().front();
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.col, static_cast<int>(noSemicolon.size()));
  EXPECT_NE(e.message.find("expected ';' after pos of vertex 1, found the end of the line"),
            std::string::npos)
      << e.message;
}

TEST(MessageDetails, AFieldMissingMidLineIsReportedAtWhatIsThere) {
  const Diagnostics d = parseNfgText(
      "NrVertices: 1\n   0. pos:[0.0, 0.0, 0.0]; norm:[0.0, 0.0, 1.0]; uv:[0.0, 0.0];\n");
  ASSERT_EQ(d.errorCount(), 1u);
  const Diagnostic& e = d.items().front();
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.col, 50);
  EXPECT_NE(e.message.find("expected 'binorm:[' after norm of vertex 0, found 'uv:['"),
            std::string::npos)
      << e.message;
}

// ---- Excerpts of bytes that are not UTF-8 ----

Diagnostic reportAt(std::string_view text, int line, int col, int length) {
  Diagnostics sink;
  SourceReporter r(sink, "f.txt", text);
  r.error(line, col, length, "something");
  return sink.items().front();
}

TEST(MessageDetails, BytesThatAreNotUtf8AreShownAsHex) {
  const Diagnostic d = reportAt("ID \xA5\xA5 x\n", 1, 4, 2);
  EXPECT_EQ(d.excerpt, "ID <A5><A5> x");
  EXPECT_EQ(format(d), "f.txt:1:4: error: something\n 1 | ID <A5><A5> x\n   |    ^~~~~~~~\n");
}

TEST(MessageDetails, WellFormedUtf8IsKeptAndTakesOneColumn) {
  // "é" is two bytes, one column on screen: the caret under 'x' moves one blank past it.
  const Diagnostic d = reportAt("FILE caf\xC3\xA9 x\n", 1, 12, 1);
  EXPECT_EQ(d.excerpt, "FILE caf\xC3\xA9 x");
  EXPECT_EQ(format(d), "f.txt:1:12: error: something\n 1 | FILE caf\xC3\xA9 x\n   | " +
                           std::string(10, ' ') + "^\n");
}

TEST(MessageDetails, ATruncatedOrOverlongSequenceIsNotUtf8) {
  EXPECT_EQ(reportAt("a\xC3 b\n", 1, 1, 1).excerpt, "a<C3> b");
  EXPECT_EQ(reportAt("a\xC0\xAF b\n", 1, 1, 1).excerpt, "a<C0><AF> b");          // overlong '/'
  EXPECT_EQ(reportAt("a\xED\xA0\x80 b\n", 1, 1, 1).excerpt, "a<ED><A0><80> b");  // a surrogate
}

TEST(MessageDetails, TheMessageShowsTheBytesTheSameWay) {
  Diagnostics sink;
  SourceReporter r(sink, "f.txt", "x\n");
  r.error(1, 1, 1, "unknown keyword '\xA5'");
  EXPECT_EQ(sink.items().front().message, "unknown keyword '<A5>'");
}

TEST(MessageDetails, ACaretPastTheEndOfTheLine) {
  const Diagnostic d = reportAt("FOV\n", 1, 4, 1);
  EXPECT_EQ(format(d), "f.txt:1:4: error: something\n 1 | FOV\n   |    ^\n");
}

}  // namespace
}  // namespace phong
