// EM.txt parser: the corpus's two files, one test per dialect feature of docs/FORMATS.md, and
// each malformed form at its line and column.
#include "formats/em.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "support.h"

namespace phong {
namespace {

struct Parsed {
  static constexpr const char* kFile = "EM.txt";
  EmFile em;
  Diagnostics diags;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.em = parseEm(text, Parsed::kFile, p.diags);
  return p;
}

using test::expectClean;
using test::expectError;
using test::expectOneWarning;

// "1c, 0, 2d": a pass's inputs as the file writes them.
std::string inputs(const EmPass& pass) {
  std::string out;
  for (const PassInput& in : pass.inputs) {
    if (!out.empty()) out += ", ";
    out += in.kind == InputKind::None
               ? "0"
               : std::to_string(in.fbo) + (in.kind == InputKind::Colour ? "c" : "d");
  }
  return out;
}

std::vector<float> data(const EmPass& pass) {
  std::vector<float> out;
  for (const NumberRef& n : pass.data) out.push_back(n.value);
  return out;
}

// The first error, or a diagnostic holding "none".
Diagnostic firstError(const Parsed& p) {
  for (const Diagnostic& d : p.diags.items())
    if (d.severity == Severity::Error) return d;
  Diagnostic none;
  none.message = "none";
  return none;
}

// Lines 1-8: one shader (ID 0) and two FBOs.
const std::string kHead = "#Shaders: 1\nID 0\nVSFile: a.vs\nFSFile: b.fs\n\n#FBO\nNoFBO 2\n\n";

// kHead and effect 0 with one pass, whose lines (from line 14 on) are `pass`.
std::string onePass(const std::string& pass) {
  return kHead + "#Effects: 1\nID 0\nName E\nNoPasses: 1\nPassID 0\n" + pass;
}

const std::string kPass = "PassName P\nShaderID 0\nTextures: 1c, 0, 0\nTarget: 0\nOtherData: 1.0\n";

const EmPass& onlyPass(const Parsed& p) {
  static const EmPass none;
  if (p.em.effects.size() != 1 || p.em.effects[0].passes.size() != 1) {
    ADD_FAILURE() << "expected one effect of one pass\n" << format(p.diags);
    return none;
  }
  return p.em.effects[0].passes[0];
}

std::string corpusFile(const std::string& entry) {
  return test::readFile(std::filesystem::path(PHONG_CORPUS_DIR) / entry / "Resources" / "EM.txt");
}

struct Bad {
  std::string text;
  int line, col;
  std::vector<std::string> words;
};

void expectBad(const Bad& b) {
  SCOPED_TRACE(b.text);
  Parsed p = parse(b.text);
  expectError(p, b.line, b.words);
  EXPECT_EQ(firstError(p).col, b.col) << format(p.diags);
  EXPECT_EQ(firstError(p).file, "EM.txt");
}

// ---- The corpus ----

TEST(EmCorpus, Nhan1989) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  Parsed p = parse(corpusFile("Nhan1989__SimpleOpenGLESFramework"));
  expectClean(p);
  ASSERT_EQ(p.em.shaders.size(), 5u);
  const char* fs[] = {"FSBW.fs", "FSBlur.fs", "FSPreBloom.fs", "FSPostBloom.fs", "ShadowMapFS.fs"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(p.em.shaders[i].head.id, i);
    EXPECT_EQ(p.em.shaders[i].vs.path, "../Resources/Shaders/VSEffect.vs");
    EXPECT_EQ(p.em.shaders[i].fs.path, std::string("../Resources/Shaders/") + fs[i]);
  }
  EXPECT_EQ(p.em.shaders[4].fs.place.line, 16);
  EXPECT_EQ(p.em.shaders[4].fs.place.col, 9);
  EXPECT_EQ(p.em.fboCount, 3);
  EXPECT_EQ(p.em.fboPlace.line, 19);
  ASSERT_EQ(p.em.effects.size(), 4u);
  const char* names[] = {"BW", "Blur", "Bloom", "DepthRender"};
  const size_t passes[] = {1, 1, 7, 1};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.em.effects[i].head.id, static_cast<int>(i));
    EXPECT_EQ(p.em.effects[i].name, names[i]);
    EXPECT_EQ(p.em.effects[i].passes.size(), passes[i]);
  }
  const EmEffect& bw = p.em.effects[0];
  EXPECT_EQ(bw.passes[0].name, "BW");
  EXPECT_EQ(bw.passes[0].shader, 0);
  EXPECT_EQ(inputs(bw.passes[0]), "1c, 0, 0");
  EXPECT_EQ(bw.passes[0].target, 0);
  EXPECT_EQ(data(bw.passes[0]), std::vector<float>{0.0f});

  const EmEffect& bloom = p.em.effects[2];
  const char* in[] = {"1c, 0, 0", "2c, 0, 0", "3c, 0, 0", "2c, 0, 0",
                      "3c, 0, 0", "2c, 0, 0", "1c, 3c, 0"};
  const int shader[] = {2, 1, 1, 1, 1, 1, 3};
  const int target[] = {2, 3, 2, 3, 2, 3, 0};
  const float value[] = {0.5f, 5.0f, 9.0f, 17.0f, 31.0f, 43.0f, 1.5f};
  for (size_t i = 0; i < 7; ++i) {
    SCOPED_TRACE(i);
    const EmPass& pass = bloom.passes[i];
    EXPECT_EQ(pass.id, static_cast<int>(i));
    EXPECT_EQ(pass.shader, shader[i]);
    EXPECT_EQ(inputs(pass), in[i]);
    EXPECT_EQ(pass.target, target[i]);
    EXPECT_EQ(data(pass), std::vector<float>{value[i]});
  }
  EXPECT_EQ(bloom.passes[0].name, "Prebloom");
  EXPECT_EQ(bloom.passes[6].name, "PostBloom");
  EXPECT_EQ(bloom.passes[6].shaderPlace.line, 81);
  EXPECT_EQ(bloom.passes[6].inputs[1].place.line, 82);
  EXPECT_EQ(bloom.passes[6].inputs[1].place.col, 18);
  const EmPass& depth = p.em.effects[3].passes[0];
  EXPECT_EQ(depth.shader, 4);
  EXPECT_EQ(inputs(depth), "3c, 0, 0");
}

TEST(EmCorpus, Omyto) {
  REQUIRE_CORPUS("omyto__tbod");
  Parsed p = parse(corpusFile("omyto__tbod"));
  expectClean(p);
  ASSERT_EQ(p.em.shaders.size(), 7u);
  const char* fs[] = {"FSBW.glsl",      "FSBlur.glsl", "FSPreBloom.glsl",     "FSPostBloom.glsl",
                      "FSDOFBlur.glsl", "FSDOF.glsl",  "FSEdgeDetection.glsl"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(p.em.shaders[i].vs.path, "VSEffect.glsl");
    EXPECT_EQ(p.em.shaders[i].fs.path, fs[i]);
  }
  EXPECT_EQ(p.em.fboCount, 3);
  ASSERT_EQ(p.em.effects.size(), 5u);
  const char* names[] = {"BW", "BLUR", "BLOOM", "DOF", "EdgleDitection"};
  const size_t passes[] = {1, 1, 7, 4, 1};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(p.em.effects[i].name, names[i]);
    EXPECT_EQ(p.em.effects[i].passes.size(), passes[i]);
  }
  EXPECT_EQ(data(p.em.effects[1].passes[0]), std::vector<float>{5.0f});
  const float bloom[] = {0.8f, 5.0f, 17.0f, 31.0f, 43.0f, 63.0f, 1.5f};
  for (size_t i = 0; i < 7; ++i)
    EXPECT_EQ(data(p.em.effects[2].passes[i]), std::vector<float>{bloom[i]});
  EXPECT_EQ(inputs(p.em.effects[2].passes[4]), "3c, 0, 0");

  const EmEffect& dof = p.em.effects[3];
  const char* in[] = {"1d, 1c, 0", "1d, 2c, 0", "1d, 3c, 0", "1c, 1d, 2c"};
  const int shader[] = {4, 4, 4, 5};
  const int target[] = {2, 3, 2, 0};
  const float step[] = {5.0f, 9.0f, 16.0f, 1.0f};
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    const EmPass& pass = dof.passes[i];
    EXPECT_EQ(pass.name, "Blur");
    EXPECT_EQ(pass.shader, shader[i]);
    EXPECT_EQ(inputs(pass), in[i]);
    EXPECT_EQ(pass.target, target[i]);
    EXPECT_EQ(data(pass), (std::vector<float>{step[i], 0.1f, 500.0f, 15.0f, 5.0f}));
  }
  // "OtherData: 5.0, 0.1, 500.0, 15.0, 5.0 //Step - Near - Far - Fade - Clarity"
  EXPECT_EQ(dof.passes[0].data[4].place.line, 103);
  EXPECT_EQ(dof.passes[0].data[4].place.col, 38);
  EXPECT_EQ(p.em.effects[4].passes[0].shader, 6);
}

// ---- Dialects ----

TEST(EmDialect, TheCourseForm) {
  Parsed p = parse(onePass(kPass));
  expectClean(p);
  const EmPass& pass = onlyPass(p);
  EXPECT_EQ(p.em.effects[0].name, "E");
  EXPECT_EQ(p.em.effects[0].namePlace.line, 11);
  EXPECT_EQ(pass.name, "P");
  EXPECT_EQ(pass.place.line, 13);
  EXPECT_EQ(pass.shader, 0);
  EXPECT_EQ(pass.shaderPlace.line, 15);
  EXPECT_EQ(inputs(pass), "1c, 0, 0");
  EXPECT_EQ(pass.inputs[0].place.line, 16);
  EXPECT_EQ(pass.inputs[0].place.col, 11);
  EXPECT_EQ(pass.target, 0);
  EXPECT_EQ(pass.targetPlace.line, 17);
  EXPECT_EQ(data(pass), std::vector<float>{1.0f});
  ASSERT_NE(findEmShader(p.em, 0), nullptr);
  EXPECT_EQ(findEmShader(p.em, 0)->fs.path, "b.fs");
  EXPECT_EQ(findEmShader(p.em, 1), nullptr);
}

TEST(EmDialect, KeysWithOrWithoutColonInAnyCase) {
  Parsed p = parse(
      "#shaders 1\nid 0\nvsfile a.vs\nFSFILE: b.fs\n#fbo\nnofbo: 2\n#EFFECTS 1\nid 0\n"
      "NAME: e\nnopasses 1\npassid: 0\npassname p\nshaderid: 0\ntextures 1C 0 2D\n"
      "target : 0\notherdata 1 2\n");
  expectClean(p);
  EXPECT_EQ(p.em.fboCount, 2);
  const EmPass& pass = onlyPass(p);
  EXPECT_EQ(p.em.effects[0].name, "e");
  EXPECT_EQ(inputs(pass), "1c, 0, 2d");
  EXPECT_EQ(data(pass), (std::vector<float>{1.0f, 2.0f}));
}

TEST(EmDialect, VsFsKeysAndQuotedPathsWithBackslashes) {
  Parsed p = parse(
      "#Shaders: 2\nID 0\nVS \"..\\Shaders\\My Effect.vs\"\nFS ..\\Shaders\\bw.fs\n"
      "ID 1 VS a.vs FS b.fs\n");
  expectClean(p);
  ASSERT_EQ(p.em.shaders.size(), 2u);
  EXPECT_EQ(p.em.shaders[0].vs.path, "..\\Shaders\\My Effect.vs");
  EXPECT_EQ(p.em.shaders[0].vs.place.col, 4);
  EXPECT_EQ(p.em.shaders[0].fs.path, "..\\Shaders\\bw.fs");
  EXPECT_EQ(p.em.shaders[1].vs.path, "a.vs");
  EXPECT_EQ(p.em.shaders[1].fs.path, "b.fs");
}

TEST(EmDialect, UniformLinesAreKept) {
  Parsed p = parse(
      "#Shaders: 1\nID 0 blur\nVSFile: a.vs\nFSFile: b.fs\nUNIFORM u_step BLUR_STEP\n"
      "uniform: u_tex TEXTURE 0\n");
  expectClean(p);
  ASSERT_EQ(p.em.shaders.size(), 1u);
  EXPECT_EQ(p.em.shaders[0].head.label, "blur");
  ASSERT_EQ(p.em.shaders[0].bindings.size(), 2u);
  EXPECT_EQ(p.em.shaders[0].bindings[0].name, "u_step");
  EXPECT_EQ(p.em.shaders[0].bindings[0].meaning, "BLUR_STEP");
  EXPECT_EQ(p.em.shaders[0].bindings[0].namePlace.line, 5);
  EXPECT_EQ(p.em.shaders[0].bindings[1].meaning, "TEXTURE 0");
  EXPECT_FALSE(p.em.shaders[0].bindings[1].attribute);
}

TEST(EmDialect, FboCountInTheHeader) {
  for (const std::string fbo :
       {"#FBO: 3\n", "#FBO 3\n", "#FBO: 3\nNoFBO 3\n", "#FBO\nNoFBO: 3\n", "#FBOs\nNOFBOS 3\n"}) {
    SCOPED_TRACE(fbo);
    Parsed p = parse(fbo + "#Shaders: 0\n");
    expectClean(p);
    EXPECT_EQ(p.em.fboCount, 3);
    EXPECT_EQ(p.em.fboPlace.line, fbo.starts_with("#FBO\n") || fbo.starts_with("#FBOs") ? 2 : 1);
  }
}

TEST(EmDialect, CommentAndSeparatorLinesAnywhere) {
  Parsed p = parse(
      "==== post effects ====\n// shaders\n#Shaders: 1\n----------\nID 0 // bw\nVSFile: a.vs // "
      "the quad\n/ FSFile: x.fs\nFSFile: b.fs\n****\n#FBO\n=====\nNoFBO 2\n#Effects: 1\n~~~~\n"
      "ID 0\nName E\n----\nNoPasses: 1\n-- pass 0 --\nPassID 0\nShaderID 0 // bw\n"
      "Textures: 1c, 0, 0 // the scene\nTarget: 0\n"
      "OtherData: 5.0, 0.1, 500.0, 15.0, 5.0 //Step - Near - Far - Fade - Clarity\n========\n");
  expectClean(p);
  ASSERT_EQ(p.em.shaders.size(), 1u);
  EXPECT_EQ(p.em.shaders[0].head.label, "bw");
  EXPECT_EQ(p.em.shaders[0].vs.path, "a.vs");
  EXPECT_EQ(p.em.shaders[0].fs.path, "b.fs");
  const EmPass& pass = onlyPass(p);
  EXPECT_EQ(inputs(pass), "1c, 0, 0");
  EXPECT_EQ(data(pass), (std::vector<float>{5.0f, 0.1f, 500.0f, 15.0f, 5.0f}));
}

TEST(EmDialect, NamesRunToTheEndOfTheLine) {
  Parsed p =
      parse(onePass("PassName Depth Texture View\nShaderID 0\nTextures: 1c 0 0\nTarget: 0\n"));
  expectClean(p);
  EXPECT_EQ(onlyPass(p).name, "Depth Texture View");
}

TEST(EmDialect, RecordsOnOneLine) {
  Parsed p = parse(kHead +
                   "#Effects: 1\nID 0 Name E\nNoPasses: 1\n"
                   "PassID 0 ShaderID 0 Textures: 1c, 2d, 0 Target: 0 OtherData: 1, 2\n");
  expectClean(p);
  EXPECT_EQ(p.em.effects[0].name, "E");
  EXPECT_EQ(inputs(onlyPass(p)), "1c, 2d, 0");
  EXPECT_EQ(data(onlyPass(p)), (std::vector<float>{1.0f, 2.0f}));
  expectBad({kHead + "#Effects: 1\nID 0\nPassID 0 ShaderID 0 Textures: 1c, 2x, 0 Target: 0\n",
             11,
             35,
             {"after TEXTURES", "found '2x'"}});
}

TEST(EmDialect, APassWithoutPassName) {
  Parsed p = parse(onePass("ShaderID 0\nTextures: 1c, 0, 0\nTarget: 0\n"));
  expectClean(p);
  const EmPass& pass = onlyPass(p);
  EXPECT_EQ(pass.name, "");
  EXPECT_TRUE(pass.data.empty());
}

TEST(EmDialect, APassIdWithALabel) {
  Parsed p = parse(kHead + "#Effects: 1\nID 0\nName E\nNoPasses: 2\nPassID 0 Pre bloom\n" + kPass +
                   "PassID 1 // the blur\n" + kPass);
  expectClean(p);
  ASSERT_EQ(p.em.effects.size(), 1u);
  ASSERT_EQ(p.em.effects[0].passes.size(), 2u);
  EXPECT_EQ(p.em.effects[0].passes[0].label, "Pre bloom");
  EXPECT_EQ(p.em.effects[0].passes[1].label, "the blur");
  EXPECT_EQ(p.em.effects[0].passes[1].id, 1);
}

TEST(EmDialect, PassIdsMayRepeatWithAWarning) {
  Parsed p = parse(kHead + "#Effects: 2\nID 0\nNoPasses: 2\nPassID 0\n" + kPass + "PassID 0\n" +
                   kPass + "ID 1\nNoPasses: 1\nPassID 0\n" + kPass);
  expectOneWarning(p, 18, {"pass ID 0 repeats in effect 0", "first at line 12", "order written"});
  ASSERT_EQ(p.em.effects.size(), 2u);
  EXPECT_EQ(p.em.effects[0].passes.size(), 2u);
  EXPECT_EQ(p.em.effects[0].passes[1].place.line, 18);
}

TEST(EmDialect, ColourAndDepthOnTwoLines) {
  const std::vector<std::pair<std::string, std::string>> forms = {
      {"Textures: 1, 0, 0\nDepthTextures: 0, 1, 0\n", "1c, 1d, 0"},
      {"ColorTextures: 1c 0 2\nDepths: 0 1 0\n", "1c, 1d, 2c"},
      {"ColourTextures: 0, 0, 0\nDepthTextures: 2 0 1d\n", "2d, 0, 1d"},
      {"DepthTextures: 1, 0, 0\n", "1d, 0, 0"},
      {"Depths: 1d, 0, 0\nTextures: 1d, 2, 0\n", "1d, 2c, 0"},  // the same input twice
  };
  for (const auto& [lines, expected] : forms) {
    SCOPED_TRACE(lines);
    Parsed p = parse(onePass("ShaderID 0\n" + lines + "Target: 0\n"));
    expectClean(p);
    EXPECT_EQ(inputs(onlyPass(p)), expected);
  }
}

TEST(EmDialect, AUnitWithColourAndDepthMovesTheDepthToTheFirstFreeUnit) {
  Parsed p = parse(onePass("ShaderID 0\nTextures: 1, 2, 0\nDepthTextures: 1, 0, 0\nTarget: 0\n"));
  expectOneWarning(p, 16,
                   {"unit 0", "1c on the Textures line (line 15)", "1d on the DepthTextures line",
                    "1d is read at unit 2, the first free one"});
  EXPECT_EQ(inputs(onlyPass(p)), "1c, 2c, 1d");
  EXPECT_EQ(p.diags.items()[0].col, 16);
}

TEST(EmDialect, AUnitWithColourAndDepthDropsTheDepthWhenNoUnitIsFree) {
  Parsed p = parse(onePass("ShaderID 0\nTextures: 1, 2, 2\nDepths: 0, 1, 0\nTarget: 0\n"));
  expectOneWarning(p, 16, {"unit 1", "2c", "1d", "dropped: all three units are taken"});
  EXPECT_EQ(inputs(onlyPass(p)), "1c, 2c, 2c");
}

TEST(EmDialect, OtherDataAsACountAndOneNumberALine) {
  Parsed p =
      parse(onePass("ShaderID 0\nTextures: 1c 0 0\nTarget: 0\nOtherData: 3\n0.5\n1.0\n"
                    "  2e1\n"));
  expectClean(p);
  EXPECT_EQ(data(onlyPass(p)), (std::vector<float>{0.5f, 1.0f, 20.0f}));
  EXPECT_EQ(onlyPass(p).data[2].place.line, 20);
  EXPECT_EQ(onlyPass(p).data[2].place.col, 3);
}

TEST(EmDialect, OtherDataWithOneIntegerAndNoNumberLinesIsThatValue) {
  Parsed p = parse(onePass("ShaderID 0\nTextures: 1c 0 0\nTarget: 0\nOtherData: 31\n"));
  expectClean(p);
  EXPECT_EQ(data(onlyPass(p)), std::vector<float>{31.0f});
}

TEST(EmDialect, NotesAfterTheLastEffect) {
  Parsed p = parse(onePass(kPass) + "\nThese effects came with lesson 7.\nBloom: 7 passes\n");
  expectOneWarning(p, 20, {"text after the last of the 1 records of #Effects", "ignored"});
  EXPECT_EQ(onlyPass(p).name, "P");
}

TEST(EmDialect, CrlfLineEndings) {
  std::string text = onePass(kPass);
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  Parsed p = parse(crlf);
  expectClean(p);
  EXPECT_EQ(onlyPass(p).name, "P");
  EXPECT_EQ(inputs(onlyPass(p)), "1c, 0, 0");
  EXPECT_EQ(data(onlyPass(p)), std::vector<float>{1.0f});
  EXPECT_EQ(p.em.shaders[0].fs.path, "b.fs");
}

TEST(EmDialect, SectionsInAnyOrder) {
  Parsed p = parse("#Effects: 1\nID 3\nNoPasses: 1\nPassID 0\n" + kPass +
                   "#FBO\nNoFBO 1\n#Shaders: 1\nID 0\nVS a.vs\nFS b.fs\n");
  expectClean(p);
  EXPECT_EQ(p.em.effects[0].head.id, 3);
  EXPECT_EQ(p.em.fboCount, 1);
}

// ---- Malformed forms, each at its line and column ----

std::string withPass(const std::string& from, const std::string& to) {
  return onePass(test::replacedOnce(kPass, from, to));
}

TEST(EmErrors, AShaderIdNoShaderHas) {
  expectBad(
      {withPass("ShaderID 0", "ShaderID 7"),
       15,
       10,
       {"ShaderID 7", "pass 0 (P) of effect 0 (E)", "names no shader", "shader IDs defined: 0"}});
}

TEST(EmErrors, AnFboPastNoFbo) {
  expectBad({withPass("1c, 0, 0", "1c, 0, 3d"), 16, 18, {"FBO 3 is past NoFBO 2", "1 to 2"}});
  expectBad({withPass("Target: 0", "Target: 3"), 17, 9, {"Target: FBO 3 is past NoFBO 2"}});
  Parsed p = parse(withPass("1c, 0, 0", "1c, 0, 3d"));
  EXPECT_EQ(inputs(onlyPass(p)), "1c, 0, 0");  // what was reported is none
  // No #FBO at all.
  expectBad(
      {"#Shaders: 1\nID 0\nVS a.vs\nFS b.fs\n#Effects: 1\nID 0\nNoPasses: 1\nPassID 0\n"
       "ShaderID 0\nTextures: 1c 0 0\nTarget: 0\n",
       10,
       11,
       {"FBO 1 does not exist", "no FBO count", "NoFBO n"}});
  expectBad({withPass("1c, 0, 0", "1c, 0, 17c"), 16, 18, {"FBO 17 is out of range", "16"}});
  expectBad({withPass("1c, 0, 0", "99999999999999999999999c, 0, 0"), 16, 11, {"out of range"}});
}

TEST(EmErrors, APassThatReadsTheFboItWrites) {
  const std::string text =
      withPass("Textures: 1c, 0, 0\nTarget: 0", "Textures: 2c, 1d, 0\nTarget: 1");
  expectBad({text,
             16,
             15,
             {"pass 0 (P) of effect 0 (E) reads FBO 1 (1d)", "which it writes", "Target: 1"}});
  Parsed p = parse(text);
  ASSERT_EQ(p.diags.items().size(), 2u) << format(p.diags);
  EXPECT_EQ(p.diags.items()[1].severity, Severity::Note);
  EXPECT_EQ(p.diags.items()[1].line, 17);
}

TEST(EmErrors, AWordWhereANumberBelongs) {
  expectBad({withPass("ShaderID 0", "ShaderID bw"),
             15,
             10,
             {"expected a shader ID", "after SHADERID", "found 'bw'"}});
  expectBad({withPass("Target: 0", "Target: screen"),
             17,
             9,
             {"expected a target (0 is the screen, 1 and up an FBO) from 0 to 16", "after TARGET",
              "found 'screen'"}});
  expectBad({withPass("OtherData: 1.0", "OtherData: 1.0, step"),
             18,
             17,
             {"expected an effect parameter (a number)", "found 'step'"}});
  expectBad({withPass("OtherData: 1.0", "OtherData: nan"), 18, 12, {"a finite number"}});
  expectBad({test::replacedOnce(onePass(kPass), "NoPasses: 1", "NoPasses: one"),
             12,
             11,
             {"expected the number of passes", "found 'one'"}});
  expectBad({test::replacedOnce(onePass(kPass), "NoFBO 2", "NoFBO two"),
             7,
             7,
             {"expected the number of FBOs", "after NOFBO", "found 'two'"}});
  Parsed badId = parse(kHead + "#Effects: 1\nID 0\nNoPasses: 1\nPassID x\n" + kPass);
  expectError(badId, 12, {"expected a pass ID", "found 'x'"});
  EXPECT_EQ(badId.diags.items().size(), 1u) << format(badId.diags);  // its lines are skipped
}

TEST(EmErrors, AMalformedInputToken) {
  expectBad({withPass("1c, 0, 0", "1c, 0x, 0"),
             16,
             15,
             {"expected Nc, Nd or 0", "after TEXTURES", "found '0x'"}});
  expectBad({withPass("1c, 0, 0", "1c, 0, c"), 16, 18, {"expected Nc, Nd or 0", "found 'c'"}});
  expectBad({withPass("1c, 0, 0", "0c, 0, 0"), 16, 11, {"found '0c'", "FBO 0 is the screen"}});
  expectBad({withPass("1c, 0, 0", "\"1c\", 0, 0"), 16, 11, {"found '1c'"}});
  expectBad({withPass("1c, 0, 0", "1c, 0"), 16, 16, {"expected 3 inputs", "found 2"}});
  expectBad({withPass("1c, 0, 0", "1c, 0, 0, 0, 0"), 16, 21, {"expected 3 inputs", "found 5"}});
}

TEST(EmErrors, AMissingShaderFile) {
  expectBad({"#Shaders: 1\nID 0\nVSFile: a.vs\n",
             2,
             1,
             {"shader 0 has no FSFile line", "expected FSFile path"}});
  expectBad({"#Shaders: 1\nID 4\nFSFile: a.fs\n", 2, 1, {"shader 4 has no VSFile line"}});
  expectBad({"#Shaders: 1\nID 0\nVSFile:\nFSFile: b.fs\n",
             3,
             8,
             {"expected a vertex shader path", "found end of line"}});
  // A pass naming that shader is not reported again.
  Parsed p = parse(test::replacedOnce(onePass(kPass), "FSFile: b.fs\n", ""));
  EXPECT_EQ(p.diags.errorCount(), 1u) << format(p.diags);
}

TEST(EmErrors, DuplicateIds) {
  expectBad({"#Shaders: 2\nID 0\nVS a.vs\nFS b.fs\nID 0\nVS c.vs\nFS d.fs\n",
             5,
             1,
             {"duplicate shader ID 0 in #Shaders"}});
  Parsed p = parse(kHead + "#Effects: 2\nID 0\nNoPasses: 1\nPassID 0\n" + kPass +
                   "ID 0\nNoPasses: 1\nPassID 0\n" + kPass);
  expectError(p, 18, {"duplicate effect ID 0 in #Effects"});
  EXPECT_EQ(p.em.effects.size(), 1u);
}

TEST(EmErrors, EveryCountIsChecked) {
  expectBad(
      {"#Shaders: 2\nID 0\nVS a.vs\nFS b.fs\n", 1, 11, {"#Shaders: 2 but 1 record(s) follow"}});
  expectBad({test::replacedOnce(onePass(kPass), "#Effects: 1", "#Effects: 3"),
             9,
             11,
             {"#Effects: 3 but 1 record(s) follow"}});
  expectBad({test::replacedOnce(onePass(kPass), "NoPasses: 1", "NoPasses: 2"),
             12,
             11,
             {"NoPasses: 2 but 1 pass(es) follow in effect 0 (E)"}});
  expectBad({withPass("OtherData: 1.0", "OtherData: 3\n1.0\n2.0"),
             18,
             12,
             {"OtherData: 3 but 2 number(s) follow in pass 0 (P)"}});
  expectBad({withPass("OtherData: 1.0", "OtherData: 1\n1.0\n2.0"),
             18,
             12,
             {"OtherData: 1 but 2 number(s) follow"}});
  expectBad({"#FBO: 2\nNoFBO 3\n", 2, 7, {"NoFBO 3: a second FBO count", "the first says 2"}});
}

TEST(EmErrors, AHugeCount) {
  expectBad({test::replacedOnce(onePass(kPass), "#Effects: 1", "#Effects: 99999999999"),
             9,
             11,
             {"#Effects: 99999999999 but 1 record(s) follow"}});
  expectBad({test::replacedOnce(onePass(kPass), "NoPasses: 1", "NoPasses: 9223372036854775807"),
             12,
             11,
             {"NoPasses: 9223372036854775807 but 1 pass(es) follow"}});
  expectBad({test::replacedOnce(onePass(kPass), "NoPasses: 1", "NoPasses: 99999999999999999999"),
             12,
             11,
             {"expected the number of passes"}});
  expectBad({"#FBO\nNoFBO 4000000000\n", 2, 7, {"NoFBO 4000000000 is out of range", "0 to 16"}});
  expectBad({"#Shaders: 99999999999999999999\n", 1, 11, {"expected a non-negative record count"}});
  expectBad({withPass("OtherData: 1.0", "OtherData: 99999999999\n1.0"),
             18,
             12,
             {"OtherData: 99999999999 but 1 number(s) follow"}});
}

TEST(EmErrors, MissingPassLines) {
  expectBad(
      {withPass("ShaderID 0\n", ""), 13, 1, {"pass 0 (P) of effect 0 (E) has no ShaderID line"}});
  expectBad({withPass("Target: 0\n", ""), 13, 1, {"has no Target line", "Target: 0 (the screen)"}});
  expectBad({kHead + "#Effects: 1\nID 0\nName E\nShaderID 0\n",
             12,
             1,
             {"expected 'PassID n' to start a pass of effect 0 (E)", "found 'ShaderID'"}});
  expectBad(
      {kHead + "#Effects: 1\nID 0\nName E\nNoPasses: 0\n", 10, 1, {"effect 0 (E) has no passes"}});
  expectBad({withPass("Target: 0", "Target: 0\nTarget: 1"),
             18,
             1,
             {"a second TARGET line in pass 0 (P) of effect 0 (E)"}});
}

TEST(EmErrors, UnknownKeysAndSections) {
  expectBad({withPass("Target: 0", "Taget: 0"),
             17,
             1,
             {"unknown key 'Taget:' in an effect record", "Target", "did you mean 'Target'?"}});
  expectBad({"#Shaders: 1\nID 0\nVSFile: a.vs\nFSFile: b.fs\nName: X\n",
             5,
             1,
             {"unknown key 'Name:' in an EM shader record", "VSFile", "a key of #Effects"}});
  expectBad({"#FBO\nFBOs 3\n", 2, 1, {"unknown key 'FBOs' in #FBO: expected NoFBO n"}});
  expectBad({"#FBO\n\n#Effects: 0\n", 1, 1, {"#FBO gives no FBO count", "NoFBO n"}});
  expectBad(
      {"#Passes: 1\n", 1, 1, {"unknown EM.txt section '#Passes'", "#Shaders, #FBO or #Effects"}});
  expectBad({"NoFBO 3\n", 1, 1, {"expected a section header such as '#Shaders: 1'"}});
}

TEST(EmErrors, AKeyOfTheAuthorsOwnProgramIsSkipped) {
  Parsed p = parse("#Shaders: 1\nID 0\nVSFile: a.vs\nFSFile: b.fs\nSTATES 1\n");
  ASSERT_EQ(p.diags.errorCount(), 0u) << format(p.diags);
  ASSERT_EQ(p.diags.warningCount(), 1u) << format(p.diags);
  EXPECT_NE(p.diags.items()[0].message.find("unknown key 'STATES' in an EM shader record, close "
                                            "to none phong reads"),
            std::string::npos)
      << format(p.diags);
  EXPECT_EQ(p.em.shaders.size(), 1u);
}

// ---- Garbage ----

TEST(EmGarbage, EveryTruncationOfTheCorpusFiles) {
  REQUIRE_CORPUS("omyto__tbod");
  for (const std::string entry : {"Nhan1989__SimpleOpenGLESFramework", "omyto__tbod"}) {
    const std::string text = corpusFile(entry);
    ASSERT_FALSE(text.empty());
    for (size_t n = 0; n < text.size(); ++n) {
      Parsed p = parse(text.substr(0, n));
      for (const EmEffect& e : p.em.effects)
        for (const EmPass& pass : e.passes) {
          EXPECT_LE(pass.target, p.em.fboCount);
          for (const PassInput& in : pass.inputs)
            if (in.kind != InputKind::None) {
              EXPECT_GE(in.fbo, 1);
              EXPECT_LE(in.fbo, p.em.fboCount);
            }
        }
    }
  }
  // Cut inside the bloom's last pass: its Target is missing, and #Effects counts one too many.
  const std::string text = corpusFile("Nhan1989__SimpleOpenGLESFramework");
  Parsed p = parse(text.substr(0, text.find("   Target: 0\n   OtherData: 1.5")));
  expectError(p, 79, {"pass 6 (PostBloom) of effect 2 (Bloom) has no Target line"});
  bool counted = false;
  for (const Diagnostic& d : p.diags.items())
    counted |= d.line == 21 && d.message.find("#Effects: 4 but 3 record(s)") != std::string::npos;
  EXPECT_TRUE(counted) << format(p.diags);
}

TEST(EmGarbage, BinaryDataIsAnErrorNotACrash) {
  Parsed nul = parse(std::string("#Shaders: 1\nID 0\0\x01\x02", 17));
  expectError(nul, 2, {"binary data"});
  std::string bytes;
  unsigned state = 12345;
  for (int i = 0; i < 4096; ++i) {
    state = state * 1103515245u + 12345u;
    bytes += static_cast<char>(state >> 16);
  }
  Parsed p = parse(bytes);
  EXPECT_TRUE(p.diags.hasErrors());
  Parsed empty = parse("");
  expectClean(empty);
  EXPECT_TRUE(empty.em.effects.empty());
}

}  // namespace
}  // namespace phong
