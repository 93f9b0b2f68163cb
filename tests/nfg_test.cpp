// NFG mesh parser: every dialect the grammar accepts, every error with its line, the corpus.
#include "formats/nfg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"

namespace phong {
namespace {

// docs/FORMATS.md's NFG quad: line 1 NrVertices, 2..5 vertices, 6 NrIndices, 7..8 triangles.
const std::string kQuad =
    "NrVertices: 4\n"
    "   0. pos:[-1.0, 0.0, 1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, "
    "1.0]; "
    "uv:[0.0, 0.0];\n"
    "   1. pos:[1.0, 0.0, 1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, 1.0]; "
    "uv:[1.0, 0.0];\n"
    "   2. pos:[1.0, 0.0, -1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, "
    "1.0]; "
    "uv:[1.0, 1.0];\n"
    "   3. pos:[-1.0, 0.0, -1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, "
    "1.0]; "
    "uv:[0.0, 1.0];\n"
    "NrIndices: 6\n"
    "   0.    0,    1,    2\n"
    "   1.    0,    2,    3\n";

struct Parsed {
  NfgMesh mesh;
  Diagnostics diags;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.mesh = parseNfg(text, "mesh.nfg", p.diags);
  return p;
}

std::string replaceAll(std::string s, std::string_view from, std::string_view to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string replaceOnce(std::string s, std::string_view from, std::string_view to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// "   i. pos:[...]; norm:[...]; ...;\n" with plausible values.
std::string vertexLine(size_t i) {
  const std::string n = std::to_string(i);
  return "   " + n + ". pos:[" + n +
         ".0, 0.5, -1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; " +
         "tgt:[0.0, 0.0, 1.0]; uv:[0.25, 0.75];\n";
}

// A mesh of `n` vertices (one per line) and the given triangle lines.
std::string meshText(size_t n, const std::vector<std::string>& triangles) {
  std::string s = "NrVertices: " + std::to_string(n) + "\n";
  for (size_t i = 0; i < n; ++i) s += vertexLine(i);
  s += "NrIndices: " + std::to_string(triangles.size() * 3) + "\n";
  for (size_t t = 0; t < triangles.size(); ++t)
    s += "   " + std::to_string(t) + ".    " + triangles[t] + "\n";
  return s;
}

void expectQuad(const Parsed& p) {
  ASSERT_FALSE(p.diags.hasErrors()) << format(p.diags);
  ASSERT_EQ(p.mesh.vertices.size(), 4u);
  EXPECT_EQ(p.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(p.mesh.vertices[0].pos, glm::vec3(-1.0f, 0.0f, 1.0f));
  EXPECT_EQ(p.mesh.vertices[2].pos, glm::vec3(1.0f, 0.0f, -1.0f));
  EXPECT_EQ(p.mesh.vertices[3].norm, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(p.mesh.vertices[3].binorm, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(p.mesh.vertices[3].tgt, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(p.mesh.vertices[1].uv, glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(p.mesh.vertices[3].uv, glm::vec2(0.0f, 1.0f));
}

// One error, no mesh, on `line`, its message holding every part of `words`.
void expectError(const Parsed& p, int line, const std::vector<std::string>& words) {
  EXPECT_TRUE(p.mesh.vertices.empty());
  EXPECT_TRUE(p.mesh.indices.empty());
  ASSERT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
  const Diagnostic& d =
      *std::find_if(p.diags.items().begin(), p.diags.items().end(),
                    [](const Diagnostic& x) { return x.severity == Severity::Error; });
  EXPECT_EQ(d.file, "mesh.nfg");
  EXPECT_EQ(d.line, line) << format(p.diags);
  EXPECT_GE(d.col, 1);
  for (const std::string& w : words)
    EXPECT_NE(d.message.find(w), std::string::npos) << "'" << w << "' not in: " << d.message;
}

const Diagnostic& firstError(const Parsed& p) {
  static const Diagnostic kNone;
  for (const Diagnostic& d : p.diags.items())
    if (d.severity == Severity::Error) return d;
  return kNone;
}

// ---- Accepted dialects ----

TEST(NfgGrammar, LoadsTheFormatsExample) { expectQuad(parse(kQuad)); }

TEST(NfgGrammar, CrlfLineEndings) { expectQuad(parse(replaceAll(kQuad, "\n", "\r\n"))); }

TEST(NfgGrammar, MixedLineEndings) {
  std::string s = kQuad;
  // CRLF on every other line, and a line of only a blank and a CR (as in Marine.nfg).
  for (size_t at = s.find('\n'), i = 0; at != std::string::npos; at = s.find('\n', at + 2), ++i)
    if (i % 2 == 0) s.insert(at, "\r");
  s = replaceOnce(s, "   1. pos", " \r\n   1. pos");
  expectQuad(parse(s));
}

TEST(NfgGrammar, RecordsShareALine) {
  std::string s = replaceAll(kQuad, ";\n   ", "; ");
  s = replaceOnce(s, "2\n   1.", "2   1.");
  expectQuad(parse(s));
  // Everything on one line.
  expectQuad(parse(replaceAll(kQuad, "\n", " ")));
}

TEST(NfgGrammar, ExtraBlanksEverywhere) {
  std::string s = replaceAll(kQuad, "\n", "\n\n \t\n");
  s = replaceAll(s, ", ", " \t,\t ");
  s = replaceAll(s, ":[", " : [ ");
  s = replaceAll(s, "];", " ] ;");
  s = replaceAll(s, ". ", " .\t");
  s = replaceOnce(s, "NrVertices: 4", "  \t NrVertices  :   4  ");
  expectQuad(parse("\n\n" + s + "\n\n   \t"));
}

TEST(NfgGrammar, NoFinalNewline) {
  std::string s = kQuad;
  s.pop_back();
  expectQuad(parse(s));
}

TEST(NfgGrammar, NumberForms) {
  std::string s = replaceOnce(kQuad, "pos:[-1.0, 0.0, 1.0]", "pos:[-1, .5, 1e-3]");
  s = replaceOnce(s, "uv:[1.0, 0.0]", "uv:[+1, -.25]");
  s = replaceOnce(s, "pos:[1.0, 0.0, -1.0]", "pos:[1E2, 5., -2.5e+1]");
  s = replaceOnce(s, "tgt:[0.0, 0.0, 1.0]; uv:[0.0, 1.0]", "tgt:[0, 0, 1]; uv:[1e-50, 00012]");
  const Parsed p = parse(s);
  ASSERT_FALSE(p.diags.hasErrors()) << format(p.diags);
  EXPECT_EQ(p.mesh.vertices[0].pos, glm::vec3(-1.0f, 0.5f, 1e-3f));
  EXPECT_EQ(p.mesh.vertices[1].uv, glm::vec2(1.0f, -0.25f));
  EXPECT_EQ(p.mesh.vertices[2].pos, glm::vec3(100.0f, 5.0f, -25.0f));
  EXPECT_EQ(p.mesh.vertices[3].tgt, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(p.mesh.vertices[3].uv, glm::vec2(0.0f, 12.0f));  // 1e-50 is below float: zero
}

TEST(NfgGrammar, SeparatorsAreCommasAndOrBlanks) {
  std::string s = replaceOnce(kQuad, "pos:[-1.0, 0.0, 1.0]", "pos:[-1.0 0.0\t1.0]");
  s = replaceOnce(s, "norm:[0.0, 1.0, 0.0]", "norm:[0.0,1.0,0.0]");
  s = replaceOnce(s, "0,    1,    2", "0 1 2");
  expectQuad(parse(s));
}

TEST(NfgGrammar, CaseInsensitiveKeywords) {
  std::string s = replaceOnce(kQuad, "NrVertices", "NRVERTICES");
  s = replaceOnce(s, "NrIndices", "nrindices");
  s = replaceAll(s, "pos:", "POS:");
  s = replaceAll(s, "norm:", "Norm:");
  s = replaceAll(s, "binorm:", "BiNorm:");
  s = replaceAll(s, "tgt:", "TGT:");
  s = replaceAll(s, "uv:", "UV:");
  expectQuad(parse(s));
}

TEST(NfgGrammar, MissingColonAfterCounts) {
  std::string s = replaceOnce(kQuad, "NrVertices: 4", "NrVertices 4");
  s = replaceOnce(s, "NrIndices: 6", "NrIndices\t6");
  expectQuad(parse(s));
}

TEST(NfgGrammar, LastSemicolonOfARecordMayBeMissing) {
  expectQuad(parse(replaceAll(kQuad, "];\n", "]\n")));
  // Even when the next record follows on the same line.
  expectQuad(parse(replaceAll(kQuad, "];\n   ", "] ")));
}

TEST(NfgGrammar, Comments) {
  std::string s = "// exported by hand\n" + kQuad;
  s = replaceOnce(s, "NrIndices: 6\n", "// the triangles\nNrIndices: 6 // two\n");
  s = replaceOnce(s, "uv:[1.0, 0.0];\n", "uv:[1.0, 0.0]; // second vertex\n  /==== top ====/\n");
  expectQuad(parse(s));
}

TEST(NfgGrammar, ByteOrderMark) { expectQuad(parse("\xEF\xBB\xBF" + kQuad)); }

TEST(NfgGrammar, EmptyMesh) {
  const Parsed p = parse("NrVertices: 0\nNrIndices: 0\n");
  EXPECT_FALSE(p.diags.hasErrors()) << format(p.diags);
  EXPECT_TRUE(p.mesh.vertices.empty());
}

TEST(NfgGrammar, ZeroNormalSkyBoxCube) {
  // As the course's SkyBox.nfg: 8 corners, all normals, binormals, tangents and uvs zero.
  std::string s = "NrVertices: 8\n";
  for (int i = 0; i < 8; ++i) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "   %d. pos:[%d.000000, %d.000000, %d.000000]; norm:[0.000000, 0.000000, 0.000000]; "
        "binorm:[0.000000, 0.000000, 0.000000]; tgt:[0.000000, 0.000000, 0.000000]; "
        "uv:[0.000000, 0.000000];\n",
        i, i & 1 ? -1 : 1, i & 2 ? -1 : 1, i & 4 ? -1 : 1);
    s += buf;
  }
  const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                            {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  s += "NrIndices: 36\n";
  for (int t = 0; t < 12; ++t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "  %2d.    %d,    %d,    %d\n", t, faces[t][0], faces[t][1],
                  faces[t][2]);
    s += buf;
  }
  const Parsed p = parse(s);
  ASSERT_FALSE(p.diags.hasErrors()) << format(p.diags);
  ASSERT_EQ(p.mesh.vertices.size(), 8u);
  ASSERT_EQ(p.mesh.indices.size(), 36u);
  EXPECT_EQ(p.mesh.vertices[7].pos, glm::vec3(-1.0f));
  for (const NfgVertex& v : p.mesh.vertices) {
    EXPECT_EQ(v.norm, glm::vec3(0.0f));
    EXPECT_EQ(v.uv, glm::vec2(0.0f));
  }
  EXPECT_EQ(p.mesh.indices[35], 3u);
}

TEST(NfgGrammar, RoundTripThroughWriteNfg) {
  // A 30 x 20 grid with values of every sign and size the writer's %f keeps to 1e-6.
  NfgMesh mesh;
  const int w = 30, h = 20;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      NfgVertex v;
      const float fx = float(x) / float(w - 1), fy = float(y) / float(h - 1);
      v.pos = glm::vec3(fx * 200.0f - 100.0f, std::sin(fx * 7.0f) * 3.5f, -fy * 42.25f);
      v.norm = glm::vec3(std::cos(fy), std::sin(fy), -0.125f);
      v.binorm = glm::vec3(1.0f, -0.0f, fx);
      v.tgt = glm::vec3(0.0f, fy, -1.0f);
      v.uv = glm::vec2(fx, 1.0f - fy);
      mesh.vertices.push_back(v);
    }
  }
  for (int y = 0; y + 1 < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) {
      const auto i = static_cast<uint32_t>(y * w + x), iw = static_cast<uint32_t>(w);
      mesh.indices.insert(mesh.indices.end(), {i, i + iw, i + 1, i + 1, i + iw, i + iw + 1});
    }
  }
  const Parsed p = parse(writeNfg(mesh));
  ASSERT_FALSE(p.diags.hasErrors()) << format(p.diags);
  ASSERT_EQ(p.mesh.vertices.size(), mesh.vertices.size());
  EXPECT_EQ(p.mesh.indices, mesh.indices);
  auto near3 = [](glm::vec3 a, glm::vec3 b) {
    return std::abs(a.x - b.x) < 1e-5f && std::abs(a.y - b.y) < 1e-5f &&
           std::abs(a.z - b.z) < 1e-5f;
  };
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const NfgVertex &a = mesh.vertices[i], &b = p.mesh.vertices[i];
    ASSERT_TRUE(near3(a.pos, b.pos) && near3(a.norm, b.norm) && near3(a.binorm, b.binorm) &&
                near3(a.tgt, b.tgt) && std::abs(a.uv.x - b.uv.x) < 1e-5f &&
                std::abs(a.uv.y - b.uv.y) < 1e-5f)
        << "vertex " << i;
  }
}

// ---- Errors: one, on the right line, with what was found and expected ----

TEST(NfgErrors, EmptyText) {
  expectError(parse(""), 0 + 1, {"expected 'NrVertices:'", "end of file"});
  expectError(parse(" \n\t\r\n"), 1, {"expected 'NrVertices:'", "end of file"});
}

TEST(NfgErrors, NoHeader) {
  const Parsed p = parse("\n\nVertices: 4\n");
  expectError(p, 3, {"expected 'NrVertices:'", "'Vertices:'"});
  EXPECT_EQ(firstError(p).col, 1);
}

TEST(NfgErrors, MissingFieldNamesItAndTheExpected) {
  std::string s = meshText(5, {"0, 1, 2"});
  s = replaceOnce(s,
                  "3. pos:[3.0, 0.5, -1.0]; norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; "
                  "tgt:[0.0, 0.0, 1.0]; ",
                  "3. pos:[3.0, 0.5, -1.0]; ");
  const Parsed p = parse(s);
  expectError(p, 5, {"expected 'norm:[' after pos of vertex 3, found 'uv:['"});
  EXPECT_EQ(firstError(p).col, 29);
  EXPECT_EQ(firstError(p).length, 4);
}

TEST(NfgErrors, FieldsOutOfOrder) {
  std::string s = replaceOnce(kQuad, "norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]",
                              "binorm:[1.0, 0.0, 0.0]; norm:[0.0, 1.0, 0.0]");
  expectError(parse(s), 2, {"expected 'norm:['", "after pos of vertex 0", "'binorm:['"});
  s = replaceOnce(kQuad, "3. pos:", "3. tgt:");
  expectError(parse(s), 5, {"expected 'pos:['", "vertex 3", "'tgt:['"});
}

TEST(NfgErrors, MissingSemicolonBetweenFields) {
  const std::string s = replaceOnce(kQuad, "1. pos:[1.0, 0.0, 1.0];", "1. pos:[1.0, 0.0, 1.0]");
  expectError(parse(s), 3, {"expected ';' after pos of vertex 1", "'norm:['"});
}

TEST(NfgErrors, MissingBracketOrColon) {
  expectError(parse(replaceOnce(kQuad, "2. pos:[", "2. pos [")), 4, {"expected 'pos:['", "'pos'"});
  expectError(parse(replaceOnce(kQuad, "2. pos:[1.0, 0.0, -1.0];", "2. pos:[1.0, 0.0, -1.0;")), 4,
              {"vertex 2", "expected ']' after pos z", "';'"});
}

TEST(NfgErrors, NotFiniteNumbers) {
  for (const char* bad : {"nan", "inf", "-inf", "infinity", "1e999", "-1e999", "1e99999999999"}) {
    const std::string s =
        replaceOnce(kQuad, "3. pos:[-1.0, 0.0", std::string("3. pos:[") + bad + ", 0.0");
    const Parsed p = parse(s);
    expectError(p, 5, {"vertex 3: pos x is not a finite number", bad});
    EXPECT_EQ(firstError(p).col, 12) << bad;
  }
  expectError(parse(replaceOnce(kQuad, "uv:[1.0, 1.0]", "uv:[1.0, NaN]")), 4,
              {"vertex 2: uv v is not a finite number"});
}

TEST(NfgErrors, NotANumber) {
  expectError(
      parse(replaceOnce(
          kQuad, "norm:[0.0, 1.0, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, 1.0]; uv:[1.0, 0.0]",
          "norm:[0.0, abc, 0.0]; binorm:[1.0, 0.0, 0.0]; tgt:[0.0, 0.0, 1.0]; uv:[1.0, 0.0]")),
      3, {"vertex 1", "expected a number for norm y", "'abc'"});
  expectError(parse(replaceOnce(kQuad, "[-1.0, 0.0, 1.0]", "[-1.0.5, 0.0, 1.0]")), 2,
              {"vertex 0: pos x is not a number", "'-1.0.5'"});
  expectError(parse(replaceOnce(kQuad, "[-1.0, 0.0, 1.0]", "[-1.0, +-2, 1.0]")), 2,
              {"expected a number for pos y", "'+-2'"});
  expectError(parse(replaceOnce(kQuad, "[-1.0, 0.0, 1.0]", "[-1.0,, 0.0, 1.0]")), 2,
              {"expected a number for pos y", "','"});
}

TEST(NfgErrors, WrongCountOfNumbers) {
  expectError(parse(replaceOnce(kQuad, "[-1.0, 0.0, 1.0]", "[-1.0, 0.0]")), 2,
              {"vertex 0: pos has 2 numbers, expected 3"});
  expectError(parse(replaceOnce(kQuad, "[-1.0, 0.0, 1.0]", "[-1.0, 0.0, 1.0, 1.0]")), 2,
              {"vertex 0: pos has more than 3 numbers"});
  expectError(parse(replaceOnce(kQuad, "uv:[0.0, 1.0]", "uv:[0.0, 1.0, 0.0]")), 5,
              {"vertex 3: uv has more than 2 numbers"});
}

// The course loaders skipped the record numbers: one warning per section, the records in order.
void expectNumberingWarning(const Parsed& p, int line, const std::string& words) {
  expectQuad(p);
  ASSERT_EQ(p.diags.warningCount(), 1u) << format(p.diags);
  const Diagnostic& d = p.diags.items()[0];
  EXPECT_EQ(d.line, line) << format(p.diags);
  EXPECT_EQ(d.col, 4);
  EXPECT_NE(d.message.find(words), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("records are read in file order"), std::string::npos) << d.message;
}

TEST(NfgNumbering, VertexNumberGapIsAWarning) {
  expectNumberingWarning(parse(replaceOnce(kQuad, "   2. pos", "   3. pos")), 4,
                         "vertex record numbered 3, expected 2");
}

TEST(NfgNumbering, VertexNumberRepeatIsAWarning) {
  expectNumberingWarning(parse(replaceOnce(kQuad, "   2. pos", "   1. pos")), 4,
                         "vertex record numbered 1, expected 2");
  expectNumberingWarning(parse(replaceOnce(kQuad, "   0. pos", "   1. pos")), 2,
                         "vertex record numbered 1, expected 0");
}

TEST(NfgNumbering, TrianglesNumberedFromTwoWarnOnce) {
  std::string s = replaceOnce(kQuad, "   0.    0,    1", "   2.    0,    1");
  s = replaceOnce(s, "   1.    0,    2", "   3.    0,    2");
  expectNumberingWarning(parse(s), 7, "triangle record numbered 2, expected 0");
}

TEST(NfgNumbering, VerticesAndTrianglesEachWarnOnce) {
  std::string s = replaceAll(kQuad, "   1. pos", "   7. pos");
  s = replaceOnce(s, "   3. pos", "   9. pos");
  s = replaceOnce(s, "   1.    0,    2", "   0.    0,    2");
  const Parsed p = parse(s);
  expectQuad(p);
  EXPECT_EQ(p.diags.warningCount(), 2u) << format(p.diags);
}

// A gap with a count that does not match is still the count's error, at the place it shows.
TEST(NfgNumbering, GapWithAShortCountIsTheCountsError) {
  std::string s = kQuad;
  const size_t from = s.find("   2. pos");
  s.erase(from, s.find("   3. pos") - from);
  const Parsed p = parse(s);
  ASSERT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
  EXPECT_EQ(p.diags.warningCount(), 1u) << format(p.diags);
  EXPECT_NE(firstError(p).message.find("NrVertices: 4 but 'NrIndices' follows after 3 vertex"),
            std::string::npos)
      << firstError(p).message;
  EXPECT_TRUE(p.mesh.vertices.empty());
}

TEST(NfgErrors, VertexRecordWithoutDot) {
  expectError(parse(replaceOnce(kQuad, "   2. pos", "   2 pos")), 4,
              {"expected '.' after vertex record number 2", "'pos:['"});
}

TEST(NfgErrors, NegativeCounts) {
  expectError(parse(replaceOnce(kQuad, "NrVertices: 4", "NrVertices: -4")), 1,
              {"NrVertices", "'-4'", "negative"});
  expectError(parse(replaceOnce(kQuad, "NrIndices: 6", "NrIndices: -6")), 6,
              {"NrIndices", "'-6'", "negative"});
}

TEST(NfgErrors, CountIsNotAnInteger) {
  expectError(parse(replaceOnce(kQuad, "NrVertices: 4", "NrVertices: 4.5")), 1,
              {"NrVertices", "'4.5'"});
  expectError(parse(replaceOnce(kQuad, "NrVertices: 4", "NrVertices: four")), 1,
              {"NrVertices", "'four'"});
  expectError(parse("NrVertices:"), 1, {"NrVertices", "end of file"});
}

TEST(NfgErrors, HugeVertexCountsNeitherAllocateNorHang) {
  for (const char* n : {"4000000000", "99999999999999999999", "18446744073709551615"}) {
    const Parsed p = parse(replaceOnce(kQuad.substr(0, kQuad.find("NrIndices")), "NrVertices: 4",
                                       std::string("NrVertices: ") + n));
    expectError(p, 5, {std::string("NrVertices: ") + n, "the file ends after 4 vertex records"});
  }
}

TEST(NfgErrors, HugeIndexCountNeitherAllocatesNorHangs) {
  const Parsed p = parse(replaceOnce(kQuad, "NrIndices: 6", "NrIndices: 300000000000000000000"));
  expectError(p, 8, {"NrIndices: 300000000000000000000", "the file ends after 2 triangles"});
}

TEST(NfgErrors, IndexCountNotAMultipleOfThree) {
  const Parsed p = parse(replaceOnce(kQuad, "NrIndices: 6", "NrIndices: 5"));
  expectError(p, 6, {"NrIndices: 5", "multiple of 3"});
  EXPECT_EQ(firstError(p).col, 12);
  expectError(parse(replaceOnce(kQuad, "NrIndices: 6", "NrIndices: 100000000000000000000")), 6,
              {"multiple of 3"});
}

TEST(NfgErrors, IndexOutOfRange) {
  const Parsed p = parse(meshText(240, {"0, 1, 2", "239, 240, 3"}));
  expectError(p, 244, {"index 240 out of range: the mesh has 240 vertices (0..239)"});
  EXPECT_EQ(firstError(p).col, 15);
  EXPECT_EQ(firstError(p).length, 3);
  expectError(parse("NrVertices: 0\nNrIndices: 3\n0. 0, 0, 0\n"), 3,
              {"index 0 out of range", "no vertices"});
  expectError(parse(meshText(3, {"0, 1, 99999999999999999999999"})), 6,
              {"index 99999999999999999999999 out of range"});
}

TEST(NfgErrors, BadIndices) {
  expectError(parse(replaceOnce(kQuad, "0,    2,    3", "0,    -2,    3")), 8,
              {"triangle 1: expected a vertex index", "'-2'"});
  expectError(parse(replaceOnce(kQuad, "0,    2,    3", "0,    2.5,    3")), 8,
              {"triangle 1: expected a vertex index", "'2.5'"});
  expectError(parse(replaceOnce(kQuad, "0,    2,    3", "0,    2")), 8,
              {"triangle 1: expected a vertex index", "end of file"});
}

TEST(NfgErrors, FewerVertexRecordsThanCountBeforeNrIndices) {
  const Parsed p = parse(replaceOnce(kQuad, "NrVertices: 4", "NrVertices: 6"));
  expectError(p, 6, {"NrVertices: 6", "after 4 vertex records", "NrIndices"});
  // A note points at the count.
  ASSERT_EQ(p.diags.items().size(), 2u);
  EXPECT_EQ(p.diags.items()[1].severity, Severity::Note);
  EXPECT_EQ(p.diags.items()[1].line, 1);
}

TEST(NfgErrors, FileEndsAfterFewerVertexRecords) {
  const std::string s = kQuad.substr(0, kQuad.find("   3. pos"));
  expectError(parse(s), 4, {"NrVertices: 4 but the file ends after 3 vertex records"});
}

TEST(NfgErrors, FileEndsInsideAVertexRecord) {
  const std::string s = kQuad.substr(0, kQuad.find("binorm", kQuad.find("   3. pos")));
  expectError(parse(s), 5,
              {"expected 'binorm:[' after norm of vertex 3, found end of file", "NrVertices: 4",
               "inside vertex record 3"});
}

TEST(NfgErrors, MoreVertexRecordsThanCount) {
  const Parsed p = parse(replaceOnce(kQuad, "NrVertices: 4", "NrVertices: 3"));
  expectError(p, 5,
              {"NrVertices: 3", "another vertex record",
               "expected 'NrIndices:' after 3 vertex records", "'3.'"});
}

TEST(NfgErrors, MissingNrIndicesSection) {
  const std::string s = kQuad.substr(0, kQuad.find("NrIndices"));
  const Parsed p = parse(s);
  expectError(p, 5, {"expected 'NrIndices:' after 4 vertex records, found end of file"});
  expectError(parse(s + "Indices: 6\n"), 6,
              {"expected 'NrIndices:' after 4 vertex records, found 'Indices:'"});
}

TEST(NfgErrors, FileEndsAfterFewerTriangles) {
  const std::string s = kQuad.substr(0, kQuad.find("   1.    0"));
  expectError(parse(s), 7, {"NrIndices: 6 but the file ends after 1 triangles (3 indices)"});
}

TEST(NfgErrors, MoreTrianglesThanCount) {
  expectError(parse(replaceOnce(kQuad, "NrIndices: 6", "NrIndices: 3")), 8,
              {"NrIndices: 3 (1 triangles)", "another triangle record", "'1.'"});
}

TEST(NfgErrors, GarbageAfterTheLastTriangle) {
  expectError(parse(kQuad + "\n  end\n"), 10, {"unexpected 'end' after the last triangle"});
  expectError(parse(kQuad + ";"), 9, {"unexpected ';'"});
}

TEST(NfgErrors, NulBytesAndBinaryGarbage) {
  std::string s = kQuad;
  s[s.find("0.0, 1.0, 0.0")] = '\0';
  expectError(parse(s), 2, {"vertex 0", "norm x", "byte 0x00"});
  s = kQuad;
  s.insert(s.find("NrIndices"), std::string("\x01\xff\0", 3));
  expectError(parse(s), 6, {"byte 0x01"});
  expectError(parse(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)), 1,
              {"expected 'NrVertices:'", "byte 0x89"});
}

TEST(NfgErrors, EveryTruncationIsAnErrorNeverACrash) {
  const size_t full = kQuad.find_last_not_of('\n') + 1;
  for (size_t n = 0; n < full; ++n) {
    const Parsed p = parse(std::string_view(kQuad).substr(0, n));
    ASSERT_EQ(p.diags.errorCount(), 1u) << "prefix of " << n << " bytes\n" << format(p.diags);
    ASSERT_TRUE(p.mesh.vertices.empty() && p.mesh.indices.empty());
    ASSERT_GE(firstError(p).line, 1);
  }
}

TEST(NfgErrors, RandomMutationsNeverCrash) {
  uint32_t seed = 12345;
  auto next = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  for (int round = 0; round < 3000; ++round) {
    std::string s = kQuad;
    // Replace, insert or delete a few bytes anywhere.
    for (uint32_t m = next() % 4 + 1; m > 0; --m) {
      const size_t at = next() % s.size();
      const auto byte = static_cast<char>(next());
      switch (next() % 3) {
        case 0:
          s[at] = byte;
          break;
        case 1:
          s.insert(at, 1, byte);
          break;
        default:
          s.erase(at, 1 + next() % 8);
          break;
      }
    }
    const Parsed p = parse(s);
    if (p.diags.hasErrors()) {
      ASSERT_EQ(p.diags.errorCount(), 1u);
      ASSERT_TRUE(p.mesh.vertices.empty() && p.mesh.indices.empty());
      ASSERT_GE(firstError(p).line, 1);
    } else {
      ASSERT_EQ(p.mesh.vertices.size(), 4u);
    }
  }
}

// ---- Real files ----

TEST(NfgCorpus, EveryMeshLoadsExceptTheHandMadeCube) {
  const std::filesystem::path root = PHONG_CORPUS_DIR;
  if (!std::filesystem::is_directory(root)) {
    std::printf("note: no corpus at %s\n", root.string().c_str());
    GTEST_SKIP() << "corpus missing: " << root;
  }
  int files = 0;
  bool sawCube = false;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".nfg") continue;
    ++files;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    const std::string rel = entry.path().lexically_relative(root).generic_string();
    Diagnostics diags;
    const NfgMesh mesh = parseNfg(text, rel, diags);
    if (rel == "HyperdiXx__OPenGL/Resources/Models/Cube.nfg") {
      sawCube = true;
      ASSERT_EQ(diags.errorCount(), 1u) << format(diags);
      const Diagnostic& d =
          *std::find_if(diags.items().begin(), diags.items().end(),
                        [](const Diagnostic& x) { return x.severity == Severity::Error; });
      EXPECT_NE(d.message.find("expected 'NrIndices:' after 36 vertex records, found end of file"),
                std::string::npos)
          << d.message;
      EXPECT_TRUE(mesh.vertices.empty());
      std::printf("rejected %s:\n%s", rel.c_str(), format(diags).c_str());
      continue;
    }
    EXPECT_FALSE(diags.hasErrors()) << format(diags);
    EXPECT_FALSE(mesh.vertices.empty()) << rel;
    EXPECT_EQ(mesh.indices.size() % 3, 0u) << rel;
    std::printf("loaded   %s: %zu vertices, %zu triangles\n", rel.c_str(), mesh.vertices.size(),
                mesh.indices.size() / 3);
  }
  EXPECT_TRUE(sawCube);
  EXPECT_GT(files, 1);
}

}  // namespace
}  // namespace phong
