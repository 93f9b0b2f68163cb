// #include in shader files: expansion, the search, once per stage, and every malformed case.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "formats/diagnostics.h"
#include "scene/shader_source.h"
#include "support.h"

namespace phong {
namespace {
namespace fs = std::filesystem;

using test::TempDir;
using test::writeFile;

struct Expanded {
  std::optional<std::string> text;
  SourceMap map;
  Diagnostics diags;
  std::string messages() const { return format(diags); }
};

Expanded expand(const fs::path& file, const fs::path& engine = {}) {
  Expanded e;
  e.text = expandIncludes(file, test::readFile(file), engine, e.map, e.diags);
  return e;
}

// Line `line` of the expanded text was written at `file`:`at`.
::testing::AssertionResult cameFrom(const Expanded& e, int line, const fs::path& file, int at) {
  const SourcePlace p = placeOf("own", *e.text, e.map, line);
  if (p.path == file.string() && p.line == at) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "line " << line << " came from " << p.path << ":"
                                       << p.line << ", expected " << file << ":" << at;
}

TEST(ShaderInclude, NoIncludeLeavesTheTextAsItIs) {
  TempDir dir;
  const std::string text = "#version 300 es\r\nvoid main() {}\r\n// #include \"x\"";
  writeFile(dir / "a.fs", text);
  const Expanded e = expand(dir / "a.fs");
  ASSERT_TRUE(e.text) << e.messages();
  EXPECT_EQ(*e.text, text);
  EXPECT_TRUE(e.map.lines.empty());
  const SourcePlace p = placeOf("a.fs", *e.text, e.map, 2);
  EXPECT_EQ(p.path, "a.fs");
  EXPECT_EQ(p.line, 2);
}

TEST(ShaderInclude, NestedFilesAreFoundBesideTheirIncluder) {
  TempDir dir;
  writeFile(dir / "a.fs", "#version 300 es\n#include \"lib/b.glsl\"\nvoid main() {}\n");
  writeFile(dir / "lib" / "b.glsl", "float b;\n  #  include <c.glsl>  // beside b\nfloat b2;\n");
  writeFile(dir / "lib" / "c.glsl", "float c;");  // no final newline
  const Expanded e = expand(dir / "a.fs");
  ASSERT_TRUE(e.text) << e.messages();
  EXPECT_EQ(*e.text, "#version 300 es\nfloat b;\nfloat c;\nfloat b2;\nvoid main() {}\n");
  EXPECT_TRUE(e.diags.items().empty()) << e.messages();
  EXPECT_TRUE(cameFrom(e, 1, dir / "a.fs", 1));
  EXPECT_TRUE(cameFrom(e, 2, dir / "lib" / "b.glsl", 1));
  EXPECT_TRUE(cameFrom(e, 3, dir / "lib" / "c.glsl", 1));
  EXPECT_TRUE(cameFrom(e, 4, dir / "lib" / "b.glsl", 3));
  EXPECT_TRUE(cameFrom(e, 5, dir / "a.fs", 3));
  // Each place's text is that file's own, for the excerpt under a message.
  EXPECT_EQ(lineOf(placeOf("own", *e.text, e.map, 4).text, 3), "float b2;");
}

TEST(ShaderInclude, TheEngineShadersFolderIsSearchedSecond) {
  TempDir dir;
  writeFile(dir / "engine" / "common.glsl", "float engine;\n");
  writeFile(dir / "engine" / "mine.glsl", "float engineCopy;\n");
  writeFile(dir / "scene" / "mine.glsl", "float mine;\n");
  writeFile(dir / "scene" / "a.fs", "#include \"common.glsl\"\n#include \"mine.glsl\"\n");
  const Expanded e = expand(dir / "scene" / "a.fs", dir / "engine");
  ASSERT_TRUE(e.text) << e.messages();
  EXPECT_EQ(*e.text, "float engine;\nfloat mine;\n");
}

TEST(ShaderInclude, AFileIsIncludedOncePerStage) {
  TempDir dir;
  writeFile(dir / "a.fs", "#include \"b.glsl\"\n#include \"c.glsl\"\n#include \"./b.glsl\"\nend\n");
  writeFile(dir / "b.glsl", "b\n");
  writeFile(dir / "c.glsl", "#include \"b.glsl\"\nc\n");
  const Expanded e = expand(dir / "a.fs");
  ASSERT_TRUE(e.text) << e.messages();
  EXPECT_EQ(*e.text, "b\nc\nend\n");
}

TEST(ShaderInclude, CommentsAndOtherDirectivesAreLeftAlone) {
  TempDir dir;
  const std::string text =
      "/* a comment\n#include \"missing.glsl\"\n*/\n"
      "// #include \"missing.glsl\"\n"
      "#included_not\n#define include 1\nfloat x; // #include \"missing.glsl\"\n";
  writeFile(dir / "a.fs", text);
  const Expanded e = expand(dir / "a.fs");
  ASSERT_TRUE(e.text) << e.messages();
  EXPECT_EQ(*e.text, text);
}

TEST(ShaderInclude, AMissingFileNamesEveryPlaceTried) {
  TempDir dir;
  writeFile(dir / "s" / "a.fs", "float x;\n#include \"lights.glsl\"\n");
  const Expanded e = expand(dir / "s" / "a.fs", dir / "engine");
  EXPECT_FALSE(e.text);
  ASSERT_EQ(e.diags.errorCount(), 1u) << e.messages();
  const Diagnostic& d = e.diags.items().front();
  EXPECT_EQ(d.file, (dir / "s" / "a.fs").string());
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.col, 10);
  EXPECT_EQ(d.message, "cannot find the included file \"lights.glsl\"");
  ASSERT_EQ(e.diags.items().size(), 2u) << e.messages();
  const std::string& looked = e.diags.items()[1].message;
  const size_t beside = looked.find((dir / "s" / "lights.glsl").string());
  const size_t engine = looked.find((dir / "engine" / "lights.glsl").string());
  EXPECT_NE(beside, std::string::npos) << looked;
  EXPECT_NE(engine, std::string::npos) << looked;
  EXPECT_LT(beside, engine) << looked;
}

TEST(ShaderInclude, MalformedDirectivesSayWhatWasExpected) {
  TempDir dir;
  struct Case {
    const char* line;
    int col;
    const char* message;
  };
  const Case cases[] = {
      {"#include", 9, "expected a file name in quotes after #include, found the end of the line"},
      {"#include lights.glsl", 10, "expected a file name in quotes after #include, found 'lights"},
      {"#include \"lights.glsl", 10, "expected a file name in quotes"},
      {"#include \"\"", 10, "expected a file name in quotes"},
      {"#include \"b.glsl\" x", 19,
       "expected the end of the line after #include \"b.glsl\", found 'x'"},
  };
  writeFile(dir / "b.glsl", "b\n");
  for (const Case& c : cases) {
    writeFile(dir / "a.fs", std::string("float x;\n") + c.line + "\n");
    const Expanded e = expand(dir / "a.fs");
    EXPECT_FALSE(e.text) << c.line;
    ASSERT_EQ(e.diags.errorCount(), 1u) << c.line << "\n" << e.messages();
    const Diagnostic& d = e.diags.items().front();
    EXPECT_EQ(d.line, 2) << c.line;
    EXPECT_EQ(d.col, c.col) << c.line;
    EXPECT_NE(d.message.find(c.message), std::string::npos) << c.line << "\n" << d.message;
  }
}

TEST(ShaderInclude, AFileThatIncludesItselfIsAnError) {
  TempDir dir;
  writeFile(dir / "a.fs", "#include \"a.fs\"\n");
  Expanded e = expand(dir / "a.fs");
  EXPECT_FALSE(e.text);
  EXPECT_NE(e.messages().find("a.fs:1:10: error: \"a.fs\" includes itself"), std::string::npos)
      << e.messages();

  writeFile(dir / "b.fs", "#include \"c.glsl\"\n");
  writeFile(dir / "c.glsl", "float c;\n#include \"d.glsl\"\n");
  writeFile(dir / "d.glsl", "#include \"c.glsl\"\n");
  e = expand(dir / "b.fs");
  EXPECT_FALSE(e.text);
  EXPECT_NE(e.messages().find("d.glsl:1:10: error: \"c.glsl\" includes itself"), std::string::npos)
      << e.messages();
}

TEST(ShaderInclude, BinaryDataIsAnError) {
  TempDir dir;
  test::writeBytes(dir / "b.glsl", {0x89, 'P', 'N', 'G', 0, 0x1a});
  writeFile(dir / "a.fs", "#include \"b.glsl\"\n");
  const Expanded e = expand(dir / "a.fs");
  EXPECT_FALSE(e.text);
  EXPECT_NE(e.messages().find("a.fs:1:10: error: the included file"), std::string::npos)
      << e.messages();
  EXPECT_NE(e.messages().find("holds binary data"), std::string::npos) << e.messages();
}

}  // namespace
}  // namespace phong
