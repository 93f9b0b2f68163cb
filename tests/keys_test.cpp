// The spelling rules under every reader (formats/keys.h): for each row of each table, the
// spellings its pattern allows, written in every habit (case, separators, a colon), read to the
// same result as the canonical spelling; and a key that is really wrong is named with the nearest.
#include "formats/keys.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "formats/em.h"
#include "formats/rm.h"
#include "formats/sm.h"
#include "formats/sm_keywords.h"
#include "parse_dump.h"
#include "parsed.h"
#include "support.h"

namespace phong {
namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// ---- The rules ----

TEST(KeySpelling, CaseSeparatorsAndAColonDoNotCount) {
  for (const char* written : {"NoPasses", "NO_PASSES", "no passes:", "No-Passes", "nopasses"})
    EXPECT_EQ(normalKey(written), "NOPASSES") << written;
}

TEST(KeySpelling, ACountTakesEveryCountWordBeforeOrAfter) {
  const std::vector<std::string> s = spellingsOf("#PASS");
  for (const char* w :
       {"NOPASSES", "NRPASSES", "NUMPASSES", "NUMBEROFPASSES", "NUMBERPASSES", "COUNTPASSES",
        "PASSCOUNT", "PASSESCOUNT", "PASSESNUM", "PASSESNO", "PASSESNR", "NOPASS"})
    EXPECT_TRUE(has(s, w)) << w;
  // After the singular only Count counts: PassNo is one pass's number.
  for (const char* w : {"PASSNO", "PASSNUM", "PASSNR", "PASSES", "PASS"})
    EXPECT_FALSE(has(s, w)) << w;
}

TEST(KeySpelling, AQualifierGoesEitherSideInEitherSpellingOfColour) {
  const std::vector<std::string> s = spellingsOf("COLOR ~ TEXTURE*|DEPTH ~ TEXTURE*");
  for (const char* w : {"COLORTEXTURES", "COLOURTEXTURE", "TEXTURESCOLOR", "TEXTURECOLOUR",
                        "DEPTHTEXTURES", "TEXTURESDEPTH", "TEXTUREDEPTH"})
    EXPECT_TRUE(has(s, w)) << w;
  EXPECT_FALSE(has(s, "TEXTURES"));
}

TEST(KeySpelling, OptionalWordsAndPlurals) {
  EXPECT_EQ(spellingsOf("GL? REPEAT"), (std::vector<std::string>{"GLREPEAT", "REPEAT"}));
  EXPECT_EQ(spellingsOf("MATRIX*|BOX*|ENTRY*"),
            (std::vector<std::string>{"MATRIX", "MATRIXES", "BOX", "BOXES", "ENTRY", "ENTRIES"}));
  EXPECT_EQ(spellingsOf("VS FILE?", "_"), (std::vector<std::string>{"VS_FILE", "VS"}));
}

struct Row {
  const char* name;
  const char* spellings;
};

TEST(KeySpelling, AWordTwoRowsCouldClaimIsAConflict) {
  const Row rows[] = {{"NoTextures", "#TEXTURE"}, {"TextureCount", "TEXTURE COUNT"}};
  const KeyTable<Row> table{std::span<const Row>(rows)};
  ASSERT_FALSE(table.conflicts().empty());
  EXPECT_NE(table.conflicts()[0].find("'TEXTURECOUNT' spells both NoTextures and TextureCount"),
            std::string::npos)
      << table.conflicts()[0];
}

TEST(KeySpelling, EveryReaderTableIsFreeOfConflicts) {
  // Each table is checked where a reader builds it; building them all here runs every check.
  std::vector<KeyPattern> all = rmKeyPatterns();
  for (KeyPattern& p : emKeyPatterns()) all.push_back(p);
  for (KeyPattern& p : smKeyPatterns()) all.push_back(p);
  std::set<std::string> tables;
  for (const KeyPattern& p : all) tables.insert(p.table);
  for (const std::string& t : tables) {
    SpellingIndex index;
    size_t row = 0;
    for (const KeyPattern& p : all)
      if (p.table == t) index.add(row++, p.name, p.spellings);
    EXPECT_TRUE(index.conflicts().empty()) << t << ": " << index.conflicts()[0];
  }
}

TEST(KeySpelling, NearKeysByEditsPrefixesAndAbbreviations) {
  const Row rows[] = {
      {"Target", "TARGET"}, {"ID", "ID"}, {"ShaderID", "SHADER ID"}, {"PassName", "PASS NAME"}};
  const KeyTable<Row> table{std::span<const Row>(rows)};
  auto nearest = [&](const char* w) {
    std::vector<const Row*> n = table.near(w);
    return n.empty() ? std::string("-") : std::string(n[0]->name);
  };
  EXPECT_EQ(nearest("Taget:"), "Target");    // a letter left out
  EXPECT_EQ(nearest("Tagret"), "Target");    // two swapped
  EXPECT_EQ(nearest("I"), "ID");             // a prefix
  EXPECT_EQ(nearest("ShdrID"), "ShaderID");  // an abbreviation
  EXPECT_EQ(nearest("PssNme"), "PassName");
  EXPECT_EQ(nearest("WRAPMODE"), "-");
  EXPECT_EQ(didYouMean(table.near("Taget")), "did you mean 'Target'?");
}

// ---- Every row of every table, in every habit ----

// The ways a spelling (words joined by '_') may be written: each case habit, each separator and
// (for a key) with a colon.
std::vector<std::string> habits(const std::string& spelling, bool value) {
  std::vector<std::string> words;
  for (size_t from = 0; from <= spelling.size();) {
    size_t to = spelling.find('_', from);
    if (to == std::string::npos) to = spelling.size();
    words.push_back(spelling.substr(from, to - from));
    from = to + 1;
  }
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  auto camel = [&](std::string s) {
    s = lower(s);
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
  };
  std::vector<std::string> out;
  const std::vector<std::string> separators =
      value ? std::vector<std::string>{"", "_", "-"} : std::vector<std::string>{"", "_", "-", " "};
  for (const std::string& sep : separators)
    for (const std::function<std::string(std::string)>& casing :
         {std::function<std::string(std::string)>([](std::string s) { return s; }),
          std::function<std::string(std::string)>(lower),
          std::function<std::string(std::string)>(camel)}) {
      std::string w;
      for (size_t i = 0; i < words.size(); ++i) w += (i ? sep : "") + casing(words[i]);
      out.push_back(w);
      if (!value) out.push_back(w + ":");
    }
  return out;
}

// `text` with every whole-token `name` written as `as` (a token ends at a blank, a colon or the
// line's end).
std::string rewrite(const std::string& text, const std::string& name, const std::string& as,
                    int& count) {
  std::string out;
  count = 0;
  for (size_t at = 0; at < text.size();) {
    const size_t found = text.find(name, at);
    if (found == std::string::npos) {
      out += text.substr(at);
      break;
    }
    const size_t end = found + name.size();
    const bool starts = found == 0 || text[found - 1] == ' ' || text[found - 1] == '\n';
    const bool ends =
        end == text.size() || std::string(" :\n").find(text[end]) != std::string::npos;
    out += text.substr(at, found - at) + (starts && ends ? as : name);
    count += starts && ends;
    at = end;
  }
  return out;
}

// A dump without columns and excerpts, which move with a key's length.
std::string withoutColumns(const std::string& dump) {
  static const std::regex place(R"((\d+):\d+\+\d+)");
  static const std::regex excerpt(R"(\n[^\n]*\.(excerpt|caret|underline) = [^\n]*)");
  return std::regex_replace(std::regex_replace(dump, excerpt, ""), place, "$1");
}

using Reader = std::function<std::string(const std::string& text, size_t& errors)>;

template <class File, class Parse>
Reader reader(const char* key, Parse parse) {
  return [key, parse](const std::string& text, size_t& errors) {
    Diagnostics diags;
    File file = parse(text, "T.txt", diags);
    errors = diags.errorCount() + diags.warningCount();
    test::Dump d;
    d.put("diag", diags.items());
    d.put(key, file);
    return withoutColumns(d.out);
  };
}

// Every row of `patterns` must be spelt canonically in the fixture of its table (a clean file);
// each of its spellings in each habit must read as the canonical one does.
void expectEverySpellingReads(const std::vector<KeyPattern>& patterns,
                              const std::function<std::string(const std::string&)>& fixtureOf,
                              const Reader& read) {
  size_t problems = 0, tried = 0;
  for (const KeyPattern& p : patterns) {
    const std::string fixture = fixtureOf(p.table);
    const std::string canonical = read(fixture, problems);
    ASSERT_EQ(problems, 0u) << p.table << ":\n" << canonical;
    const bool section = p.name[0] == '#';
    const std::string name = p.name;
    std::set<std::string> seen;
    for (const std::string& spelling : spellingsOf(p.spellings, "_")) {
      for (const std::string& habit : habits(spelling, p.value)) {
        const std::string as = (section ? "#" : "") + habit;
        if (as == name || !seen.insert(as).second) continue;
        int count = 0;
        const std::string text = rewrite(fixture, name, as, count);
        ASSERT_GT(count, 0) << p.table << " row " << name << " is not in the fixture";
        size_t errors = 0;
        const std::string got = read(text, errors);
        ++tried;
        if (got != canonical && ++problems <= 5)
          ADD_FAILURE() << p.table << " row " << name << " written '" << as
                        << "' reads otherwise:\n"
                        << got;
      }
    }
  }
  EXPECT_EQ(problems, 0u);
  EXPECT_GT(tried, patterns.size());
}

// Every RM.txt key spelt canonically, once at least, where it is valid.
const char* const kRmFixture = R"(#Models 3
ID 0
FILE a.nfg
HEIGHTMAP "h.raw"
ID 1
TERRAIN_FILE g.nfg
h.raw
ID 2 FILE t.raw
SCALE 0.5
OFFSET -2

#2D Textures 5
ID 0
FILE a.tga
TILING REPEAT
FILTER LINEAR_MIPMAP_LINEAR LINEAR
ID 1
FILE b.tga GL_CLAMP_TO_EDGE
MINFILTER NEAREST_MIPMAP_NEAREST
MAGFILTER NEAREST
ID 2 FILE c.tga
WRAP MIRROR
FILTER LINEAR_MIPMAP_NEAREST NEAREST
ID 3
FILE d.tga
GL_MIRRORED_REPEAT
MINFILTER NEAREST_MIPMAP_LINEAR
ID 4
FILE e.tga
GL_REPEAT
WRAP CLAMP

#Cube Textures 2
ID 0
RIGHT r.tga
LEFT l.tga
TOP t.tga
BOTTOM b.tga
FRONT f.tga
BACK k.tga
TILING CLAMP
ID 1
FILE cross.tga
COMPONENT 1.tga
COMPONENT 2.tga
COMPONENT 3.tga
COMPONENT 4.tga
COMPONENT 5.tga
COMPONENT 6.tga

#Shaders 2
ID 0
VS a.vs
FS a.fs
STATES 8
STATE CULLING
STATE DEPTH_TEST
STATE BLEND
STATE ALPHA
STATE ALPHA_TEST
GL_CULL_FACE 1
GL_DEPTH_TEST 1
GL_BLEND 1 GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA
UNIFORM u_time TIME
ATTRIBUTE a_pos POSITION
ID 1 VS b.vs FS b.fs

#Height Maps 1
ID 0
FILE h.raw

#Terrain 1
ID 0
FILE t.nfg

#Terrain2DTextures 1
ID 0
FILE t.tga

#TerrainShaders 1
ID 0
VS t.vs
FS t.fs

#Skybox 1
ID 0
FILE s.nfg

#CubeMapShaders 1
ID 0
VS s.vs
FS s.fs

#Fire 1
ID 0
FILE f.nfg

#FireTextures 1
ID 0
FILE f.tga

#FireShaders 1
ID 0
VS f.vs
FS f.fs
)";

TEST(KeySpelling, EveryRmRowReadsInEveryHabit) {
  expectEverySpellingReads(
      rmKeyPatterns(), [](const std::string&) { return kRmFixture; },
      reader<RmFile>("rm", parseRm));
}

// Every EM.txt key spelt canonically, once at least, where it is valid.
const char* const kEmFixture = R"(#Shaders 1
ID 0
VSFile a.vs
FSFile a.fs
UNIFORM u_step TIME
ATTRIBUTE a_pos POSITION

#FBO
NoFBO 2

#Effects 1
ID 0
Name Blur
NoPasses 2
PassID 0
PassName One
ShaderID 0
Textures 0 0 0
DepthTextures 0 0 0
Target 1
OtherData 0.5
PassID 1
PassName Two
ShaderID 0
Textures 1 0 0
DepthTextures 0 1 0
Target 0
NoOtherData 2
OtherData 1 2
)";

TEST(KeySpelling, EveryEmRowReadsInEveryHabit) {
  expectEverySpellingReads(
      emKeyPatterns(), [](const std::string&) { return kEmFixture; },
      reader<EmFile>("em", parseEm));
}

// SM.txt's records share spellings (TYPE, POSITION, SPEED), each with its own rows: a fixture
// per table, each row spelt canonically in it.
std::string smFixture(const std::string& table) {
  if (table == "SM.txt section")
    return "#Objects 1\nID 0\nMODEL 0\nSHADER 0\n#Terrain 1\nID 1\nMODEL 0\nSHADER 0\n"
           "#Skybox 1\nID 2\nMODEL 0\nSHADER 0\n#Fire 1\nID 3\nMODEL 0\nSHADER 0\n"
           "#LIGHTS 1\nID 0\nPOS/DIR 0 1 0\nTYPE POINT\nCOLOR 1 1 1\n#CAMERA\nID 0\nNEAR 0.1\n"
           "#FOG\nFOG_START 1\n";
  if (table == "SM.txt object")
    return "#Objects 1\nID 0\nMODEL 0\nNUM_TEXTURES 1\nTEXTURE 0\nNUM_CUBE_TEXTURES 1\n"
           "CUBETEX 0\nSHADER 0\nNUM_LIGHTS 1\nLIGHT 0\nNUM_SPECIFIC_PARAMETER 5\n"
           "SPECULAR_POWER 20\nREFLECTIVITY 0.5\nREFRACTION_INDEX 1.5\nFIRE_DMAX 0.1\n"
           "HEIGHT_SCALE 2\nPOSITION 1 2 3\nROTATION 0 1 0\nSCALE 1 1 1\nTILING_FACTOR 2\n"
           "VISIBLE 1\nAMBIENT_WEIGHT 0.5\nCAST_SHADOW 1\nRECEIVE_SHADOW 0\nTYPE rock\n"
           "HEIGHTMAP 0\nFOG_COLOR 1 1 1\nFOG_START 5\nFOG_RANGE 10\n";
  if (table == "SM.txt camera")
    return "#CAMERA\nPOSITION 0 1 5\nTARGET 0 0 0\nUP 0 1 0\nNEAR 0.1\nFAR 100\nFOV 0.8\n"
           "ASPECT 1.5\nSPEED 10\nSPEED_ROT 1\n";
  if (table == "SM.txt ambient") return "#LIGHTS\nAMBIENTCOLOR 0.2 0.2 0.2\nAMBIENTWEIGHT 0.5\n";
  if (table == "SM.txt fog") return "#FOG\nFOG_COLOR 0.5 0.5 0.5\nFOG_START 1\nFOG_RANGE 20\n";
  // The lights, and the words of their values.
  return "#LIGHTS\nLIGHTSCOUNT 3\nID 0\nPOS/DIR 0 -1 0\nTYPE DIRECTIONAL\nCOLOR 1 1 1\n"
         "SPECULAR_COLOR 1 1 1\nID 1\nPOS/DIR 0 2 0\nTYPE POINT\nCOLOR 1 0 0\nMOVING CIRCLE\n"
         "RADIUS 2\nSPEED 30\nRANGE 10\nSHADOW ON\nSHADOW_SIZE 512\nSHADOW_SOFTNESS 2\n"
         "OBJECT 0\nID 2\nPOS/DIR 0 3 0\nTYPE SPOT\nCOLOR 0 1 0\nMOVING NONE\n"
         "SPOT_DIRECTION 0 -1 0\nSPOT_ANGLE 10 20\nSHADOW OFF\n";
}

TEST(KeySpelling, EverySmRowReadsInEveryHabit) {
  expectEverySpellingReads(smKeyPatterns(), smFixture, reader<SmFile>("sm", parseSm));
}

TEST(KeySpelling, EveryRowsCanonicalSpellingIsOneOfItsSpellings) {
  std::vector<KeyPattern> all = rmKeyPatterns();
  for (KeyPattern& p : emKeyPatterns()) all.push_back(p);
  for (KeyPattern& p : smKeyPatterns()) all.push_back(p);
  for (const KeyPattern& p : all) {
    const std::string name = normalKey(p.name[0] == '#' ? p.name.substr(1) : p.name);
    EXPECT_TRUE(has(spellingsOf(p.spellings), name)) << p.table << ": " << p.name;
  }
}

// ---- What is not a key ----

TEST(UnknownKeys, OneCloseToAKeyIsAnErrorThatNamesIt) {
  test::ParsedRm p = test::parseRmText("#Models: 1\nID 0\nFIEL a.nfg\n");
  test::expectError(p, 3, {"unknown keyword 'FIEL' in a model record", "did you mean 'FILE'?"});
}

TEST(UnknownKeys, AKeyOfAnotherRecordIsAnError) {
  test::ParsedRm p = test::parseRmText("#Models: 1\nID 0\nFILE a.nfg\nVS a.vs\n");
  test::expectError(p, 4,
                    {"unknown keyword 'VS' in a model record", "a keyword of shader records"});
}

TEST(UnknownKeys, OneFarFromEveryKeyIsTheAuthorsOwnAndSkipped) {
  test::ParsedRm p =
      test::parseRmText("#2D Textures: 1\nID 0\nFILE a.tga\nTEXWRAPMODE 3\nTILING CLAMP\n");
  test::expectOneWarning(p, 4, {"unknown keyword 'TEXWRAPMODE'", "skipped"});
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].sampler.wrap, Wrap::Clamp);
}

TEST(UnknownKeys, BareNumberStatesReadAsNoStates) {
  test::ParsedRm p = test::parseRmText("#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 2\n3\n7\n");
  test::expectOneWarning(p, 5, {"STATES 2", "2 bare number(s)", "read as no states"});
  ASSERT_EQ(p.rm.shaders.size(), 1u);
  EXPECT_FALSE(p.rm.shaders[0].statesListed);
}

TEST(UnknownKeys, EmKeysOfTheCourseFolders) {
  // A pass count under another count word, inputs under keys that put Textures first, and an
  // OtherData count under a key of its own.
  test::ParsedEm p = test::parseEmText(
      "#Shaders: 1\nID 0\nVSFile: a.vs\nFSFile: a.fs\n#FBO\nNoFBO 1\n#Effects: 1\nID 0\n"
      "Name: Blur\nNrPasses: 1\nPassID 0\nPassName P\nShaderID 0\nTexturesColor: 1 0 0\n"
      "TexturesDepth: 0 1 0\nTarget: 0\nNoOtherData: 2\nOtherData: 0.5\nOtherData: 2\n");
  test::expectClean(p);
  ASSERT_EQ(p.em.effects.size(), 1u);
  ASSERT_EQ(p.em.effects[0].passes.size(), 1u);
  const EmPass& pass = p.em.effects[0].passes[0];
  ASSERT_EQ(pass.data.size(), 2u);
  EXPECT_EQ(pass.data[1].value, 2.0f);
  EXPECT_EQ(pass.inputs[0].kind, InputKind::Colour);
  EXPECT_EQ(pass.inputs[1].kind, InputKind::Depth);
}

TEST(UnknownKeys, AnOtherDataCountThatDisagreesIsAnError) {
  test::ParsedEm p = test::parseEmText(
      "#Shaders: 1\nID 0\nVSFile: a.vs\nFSFile: a.fs\n#FBO\nNoFBO 1\n#Effects: 1\nID 0\n"
      "Name: Blur\nNoPasses: 1\nPassID 0\nPassName P\nShaderID 0\nTextures: 1 0 0\n"
      "Target: 0\nOtherDataCount: 3\nOtherData: 0.5 1\n");
  test::expectError(p, 16, {"OtherDataCount 3 but 2 OtherData number(s) follow"});
}

}  // namespace
}  // namespace phong
