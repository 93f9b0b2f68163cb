// The table of SM.txt's keywords (sm_keywords.h): the reader stores each spelling where its entry
// says, no spelling means two things, and the writer edits exactly the table's fields.
#include "formats/sm_keywords.h"

#include <gtest/gtest.h>

#include <cctype>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/sm.h"
#include "formats/text.h"

namespace phong {
namespace {

constexpr SmRecord kRecords[] = {SmRecord::Object, SmRecord::Light, SmRecord::Camera,
                                 SmRecord::Ambient, SmRecord::Fog};

// A line of one keyword in a test, and what the reader must make of it.
struct Probe {
  std::string values = {};                         // after the keyword
  std::function<bool(const SmFile&)> stored = {};  // the values are where the entry says
  // A count that does not match: an error holding this, with the spelling before it.
  std::string error = {};
  std::string after = {};  // lines after it
};

bool is(glm::vec3 v, float x, float y, float z) { return v == glm::vec3(x, y, z); }

// The file has one of what `list` holds, and `test` is true of it.
template <class Desc>
std::function<bool(const SmFile&)> one(std::vector<Desc> SmFile::*list,
                                       std::function<bool(const Desc&)> test) {
  return [list, test](const SmFile& s) { return (s.*list).size() == 1 && test((s.*list)[0]); };
}

std::vector<int> ids(const std::vector<IdRef>& refs) {
  std::vector<int> out;
  for (const IdRef& r : refs) out.push_back(r.id);
  return out;
}

Probe objectProbe(const SmField& f) {
  using K = SmKey;
  auto in = [](std::function<bool(const ObjectDesc&)> test) { return one(&SmFile::objects, test); };
  if (f.parameter)
    return {"0.5", in([name = std::string(f.name)](const ObjectDesc& o) {
              return o.parameters.size() == 1 && o.parameters.count(name) &&
                     o.parameters.at(name) == 0.5f;
            })};
  switch (f.key) {
    case K::Model:
      return {"7", in([](const ObjectDesc& o) { return o.model->id == 7; })};
    case K::Shader:
      return {"8", in([](const ObjectDesc& o) { return o.shader->id == 8; })};
    case K::HeightMap:
      return {"9", in([](const ObjectDesc& o) { return o.heightMap && o.heightMap->id == 9; })};
    case K::Position:
      return {"1, 2, 3", in([](const ObjectDesc& o) { return is(o.position, 1, 2, 3); })};
    case K::Rotation:
      return {"0.5, 0.25, 2",
              in([](const ObjectDesc& o) { return is(o.rotation, 0.5f, 0.25f, 2); })};
    case K::Scale:
      return {"4, 5, 6", in([](const ObjectDesc& o) { return is(o.scale, 4, 5, 6); })};
    case K::Tiling:
      return {"3.5", in([](const ObjectDesc& o) { return o.tiling == 3.5f; })};
    case K::Visible:
      return {"0", in([](const ObjectDesc& o) { return !o.visible; })};
    case K::AmbientWeight:
      return {"0.25", in([](const ObjectDesc& o) { return o.ambientWeight == 0.25f; })};
    case K::CastShadow:
      return {"0", in([](const ObjectDesc& o) { return !o.castShadow && o.receiveShadow; })};
    case K::ReceiveShadow:
      return {"OFF", in([](const ObjectDesc& o) { return o.castShadow && !o.receiveShadow; })};
    case K::Label:
      return {"rock pile", in([](const ObjectDesc& o) { return o.type == "rock pile"; })};
    case K::FogColor:
      return {"0.5, 0.25, 1", in([](const ObjectDesc& o) {
                return o.fog && o.fog->color == glm::vec4(0.5f, 0.25f, 1, 1);
              })};
    case K::FogStart:
      return {"4", in([](const ObjectDesc& o) { return o.fog && o.fog->start == 4; })};
    case K::FogRange:
      return {"6", in([](const ObjectDesc& o) { return o.fog && o.fog->range == 6; })};
    case K::TextureCount:
      return {"2", in([](const ObjectDesc& o) { return o.textures.empty(); }),
              " 2 but 0 TEXTURE line(s) follow in object 0"};
    case K::Texture:
      return {"3", in([](const ObjectDesc& o) { return ids(o.textures) == std::vector{3}; })};
    case K::CubeCount:  // one cube and no CUBETEX line: the cube is implied
      return {"1", in([](const ObjectDesc& o) { return o.impliedCube.has_value(); })};
    case K::Cube:
      return {"4", in([](const ObjectDesc& o) { return ids(o.cubeTextures) == std::vector{4}; })};
    case K::LightCount:
      return {"2", in([](const ObjectDesc& o) { return o.lights.empty(); }),
              " 2 but 0 LIGHT line(s) follow in object 0"};
    case K::Light:
      return {"5", in([](const ObjectDesc& o) { return ids(o.lights) == std::vector{5}; })};
    case K::ParameterCount:  // the block's lines are parameters, known or not
      return {"1", in([](const ObjectDesc& o) { return o.parameters.at("GLOSS") == 2; }), "",
              "GLOSS 2\n"};
    default:
      return {};
  }
}

Probe lightProbe(const SmField& f) {
  using K = SmKey;
  auto in = [](std::function<bool(const LightDesc&)> test) { return one(&SmFile::lights, test); };
  switch (f.key) {
    case K::PosDir:
      return {"1, 2, 3", in([](const LightDesc& l) { return is(l.posDir, 1, 2, 3); })};
    case K::LightType:
      return {"SPOT", in([](const LightDesc& l) { return l.type == LightType::Spot; })};
    case K::Color:
      return {"0.5, 0.25, 1",
              in([](const LightDesc& l) { return l.color == glm::vec4(0.5f, 0.25f, 1, 1); })};
    case K::SpecularColor:
      return {"0.5, 0.25, 1", in([](const LightDesc& l) {
                return l.specularColor && is(*l.specularColor, 0.5f, 0.25f, 1);
              })};
    case K::Motion:
      return {"CIRCLE", in([](const LightDesc& l) { return l.motion == Motion::Circle; })};
    case K::Radius:
      return {"3", in([](const LightDesc& l) { return l.radius == 3; })};
    case K::Speed:
      return {"45", in([](const LightDesc& l) { return l.speed == 45; })};
    case K::SpotDirection:
      return {"0, 0, -1", in([](const LightDesc& l) { return is(l.spotDirection, 0, 0, -1); })};
    case K::SpotAngle:
      return {"10, 20",
              in([](const LightDesc& l) { return l.spotInner == 10 && l.spotOuter == 20; })};
    case K::Range:
      return {"7", in([](const LightDesc& l) { return l.range == 7.0f; })};
    case K::Shadow:
      return {"on", in([](const LightDesc& l) { return l.shadow; })};
    case K::ShadowSize:
      return {"512", in([](const LightDesc& l) { return l.shadowSize == 512 && !l.shadow; })};
    case K::ShadowSoftness:
      return {"2.5", in([](const LightDesc& l) { return l.shadowSoftness == 2.5f; })};
    case K::Object:
      return {"3", in([](const LightDesc& l) { return l.object == 3; })};
    case K::LightsCount:  // the section's count, in place of the header's
      return {"2", in([](const LightDesc&) { return true; }), " 2 but 1 record(s) follow (IDs 0)"};
    default:
      return {};
  }
}

Probe cameraProbe(const SmField& f) {
  using K = SmKey;
  auto in = [](std::function<bool(const CameraDesc&)> test) { return one(&SmFile::cameras, test); };
  switch (f.key) {
    case K::Position:
      return {"1, 2, 3", in([](const CameraDesc& c) { return is(c.position, 1, 2, 3); })};
    case K::Target:
      return {"4, 5, 6", in([](const CameraDesc& c) { return is(c.target, 4, 5, 6); })};
    case K::Up:
      return {"0, 0, 1", in([](const CameraDesc& c) { return is(c.up, 0, 0, 1); })};
    case K::Near:
      return {"0.5", in([](const CameraDesc& c) { return c.nearPlane == 0.5f; })};
    case K::Far:
      return {"900", in([](const CameraDesc& c) { return c.farPlane == 900; })};
    case K::Fov:
      return {"1.5", in([](const CameraDesc& c) { return c.fovY == 1.5f; })};
    case K::Aspect:
      return {"2", in([](const CameraDesc& c) { return c.aspect == 2.0f; })};
    case K::Speed:
      return {"7", in([](const CameraDesc& c) { return c.speed == 7; })};
    case K::TurnSpeed:
      return {"3", in([](const CameraDesc& c) { return c.rotationSpeed == 3; })};
    default:
      return {};
  }
}

Probe ambientProbe(const SmField& f) {
  switch (f.key) {
    case SmKey::AmbientColor:
      return {"0.5, 0.25, 1", [](const SmFile& s) { return is(s.ambientColor, 0.5f, 0.25f, 1); }};
    case SmKey::AmbientWeight:
      return {"0.25", [](const SmFile& s) { return s.ambientWeight == 0.25f; }};
    default:
      return {};
  }
}

Probe fogProbe(const SmField& f) {
  switch (f.key) {
    case SmKey::FogColor:
      return {"0.5, 0.25, 1", [](const SmFile& s) {
                return s.fog && s.fog->color == glm::vec4(0.5f, 0.25f, 1, 1);
              }};
    case SmKey::FogStart:
      return {"4", [](const SmFile& s) { return s.fog && s.fog->start == 4; }};
    case SmKey::FogRange:
      return {"6", [](const SmFile& s) { return s.fog && s.fog->range == 6; }};
    default:
      return {};
  }
}

Probe probe(SmRecord record, const SmField& f) {
  switch (record) {
    case SmRecord::Object:
      return objectProbe(f);
    case SmRecord::Light:
      return lightProbe(f);
    case SmRecord::Camera:
      return cameraProbe(f);
    case SmRecord::Ambient:
      return ambientProbe(f);
    case SmRecord::Fog:
      return fogProbe(f);
  }
  return {};
}

// A scene whose only line of interest is `line`, in a record of `record` with its required
// lines (but for the one `f` gives).
std::string sceneWith(SmRecord record, const SmField& f, const std::string& line) {
  auto unless = [&](SmKey key, const char* required) {
    return f.key == key ? std::string() : std::string(required);
  };
  switch (record) {
    case SmRecord::Object:
      return "#Objects\nID 0\n" + unless(SmKey::Model, "MODEL 1\n") +
             unless(SmKey::Shader, "SHADER 2\n") + line;
    case SmRecord::Light:
      return "#LIGHTS\nID 0\n" + unless(SmKey::LightType, "TYPE POINT\n") +
             unless(SmKey::PosDir, "POS/DIR 0, 1, 0\n") + unless(SmKey::Color, "COLOR 1, 1, 1\n") +
             line;
    case SmRecord::Camera:
      return "#CAMERA\n" + line;
    case SmRecord::Ambient:
      return "#LIGHTS\n" + line;
    case SmRecord::Fog:
      return "#FOG\n" + line;
  }
  return line;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

TEST(SmKeywords, EverySpellingIsReadIntoTheFieldItNames) {
  int checked = 0;
  for (SmRecord record : kRecords)
    for (const SmField& f : smKeywords(record)) {
      const Probe p = probe(record, f);
      if (!p.stored) {
        ADD_FAILURE() << "no probe for " << smRecordName(record) << " keyword " << f.name;
        continue;
      }
      for (const std::string& keyword : spellingsOf(f.spellings, "_"))
        for (const std::string& spelled : {keyword, lower(keyword)}) {
          const std::string text = sceneWith(record, f, spelled + " " + p.values + "\n" + p.after);
          SCOPED_TRACE(text);
          Diagnostics d;
          const SmFile sm = parseSm(text, "SM.txt", d);
          EXPECT_TRUE(p.stored(sm)) << format(d);
          if (p.error.empty()) {
            EXPECT_EQ(d.errorCount(), 0u) << format(d);
          } else {
            ASSERT_EQ(d.errorCount(), 1u) << format(d);
            // As written (LIGHTSCOUNT) or in upper case (an object's counts).
            for (const Diagnostic& e : d.items()) {
              if (e.severity != Severity::Error) continue;
              EXPECT_NE(upper(e.message).find(upper(spelled + p.error)), std::string::npos)
                  << e.message;
            }
          }
          ++checked;
        }
    }
  EXPECT_GT(checked, 100);
}

// A second line of a keyword given once is an error that names it; of the others, the later
// line's value is kept.
TEST(SmKeywords, KeywordsGivenOnceRefuseASecondLine) {
  for (SmRecord record : {SmRecord::Object, SmRecord::Light})
    for (const SmField& f : smKeywords(record)) {
      if (f.use == SmUse::List || f.use == SmUse::Count) continue;
      // Counts of 0, so that no block of parameters takes the second line as one.
      const std::string values = f.use == SmUse::CountOnce ? "0" : probe(record, f).values;
      const std::string line = std::string(f.writtenKeyword()) + " " + values + "\n";
      const std::string text = sceneWith(record, f, line + line);
      SCOPED_TRACE(text);
      Diagnostics d;
      parseSm(text, "SM.txt", d);
      const bool refused =
          d.errorCount() > 0 && d.items()[0].message.find("a second " + std::string(f.name) +
                                                          " line in ") != std::string::npos;
      EXPECT_EQ(refused, f.once()) << format(d);
    }
}

TEST(SmKeywords, NoSpellingIsListedTwiceWhereALineCouldMeanBoth) {
  auto spellings = [](SmRecord r) {
    std::vector<std::string> out;
    for (const SmField& f : smKeywords(r))
      for (const std::string& k : spellingsOf(f.spellings)) out.push_back(k);
    return out;
  };
  for (SmRecord record : kRecords) {
    std::set<std::string> seen;
    std::set<std::string> names;
    for (const std::string& k : spellings(record))
      EXPECT_TRUE(seen.insert(k).second) << k << " twice in " << smRecordName(record);
    for (const SmField& f : smKeywords(record))
      EXPECT_TRUE(names.insert(f.name).second) << f.name << " names two keywords";
  }
  // #LIGHTS reads its lights' keywords and the ambient light's; #CAMERA and #LIGHTS read fog
  // lines too.
  for (const std::string& k : spellings(SmRecord::Ambient))
    EXPECT_EQ(findSmKeyword(SmRecord::Light, k), nullptr) << k;
  for (const std::string& k : spellings(SmRecord::Fog))
    if (findHeaderlessFog(k)) {
      EXPECT_EQ(findSmKeyword(SmRecord::Light, k), nullptr) << k;
      EXPECT_EQ(findSmKeyword(SmRecord::Ambient, k), nullptr) << k;
      EXPECT_EQ(findSmKeyword(SmRecord::Camera, k), nullptr) << k;
    }
}

TEST(SmKeywords, TheWritersFieldsAreTheTablesFields) {
  for (SmRecord record : kRecords) {
    SCOPED_TRACE(smRecordName(record));
    std::vector<const SmField*> edited;
    for (const SmField& f : smKeywords(record))
      if (f.edited()) edited.push_back(&f);
    std::vector<const SmField*> fields;
    for (const SmField& f : smFields(record)) fields.push_back(&f);
    EXPECT_EQ(fields, edited);
    EXPECT_FALSE(fields.empty());
    for (const SmField& f : smKeywords(record)) {
      EXPECT_EQ(findSmField(record, f.name, true), f.edited() ? &f : nullptr) << f.name;
      for (const std::string& k : spellingsOf(f.spellings, "_")) {
        EXPECT_EQ(findSmKeyword(record, k), &f) << k;
        EXPECT_EQ(findSmField(record, lower(k), false), f.edited() ? &f : nullptr) << k;
        EXPECT_EQ(findSmField(record, k, true), f.edited() ? &f : nullptr) << k;
      }
    }
  }
}

TEST(SmKeywords, TwoWordSpellingsAreALinesFirstTwoWords) {
  Diagnostics d;
  SourceReporter report(d, "SM.txt", "");
  const std::vector<Line> lines =
      tokenize("MOVING SPEED 10\nrotating speed 2\nMOVING 3\nSPEED 4\nMOVING: SPEED 5\n", report);
  ASSERT_EQ(lines.size(), 5u);
  size_t last = 9;
  EXPECT_EQ(smKeywordOf(SmRecord::Camera, lines[0], last), "SPEED");
  EXPECT_EQ(last, 1u);
  EXPECT_EQ(smKeywordOf(SmRecord::Camera, lines[1], last), "SPEED_ROT");
  EXPECT_EQ(last, 1u);
  EXPECT_EQ(smKeywordOf(SmRecord::Camera, lines[2], last), "MOVING");
  EXPECT_EQ(last, 0u);
  EXPECT_EQ(smKeywordOf(SmRecord::Camera, lines[3], last), "SPEED");
  EXPECT_EQ(last, 0u);
  // A colon ends a keyword: "MOVING:" is one.
  EXPECT_EQ(smKeywordOf(SmRecord::Camera, lines[4], last), "MOVING");
  EXPECT_EQ(last, 0u);
  // Only where the record's table has such a spelling.
  EXPECT_EQ(smKeywordOf(SmRecord::Light, lines[0], last), "MOVING");
  EXPECT_EQ(last, 0u);
  EXPECT_EQ(findSmField(SmRecord::Camera, "MOVING SPEED", true),
            findSmField(SmRecord::Camera, "SPEED", true));
}

TEST(SmKeywords, HeaderlessFogIsTheFogsFogSpellings) {
  std::vector<std::string> found;
  for (const SmField& f : smKeywords(SmRecord::Fog))
    for (const std::string& k : spellingsOf(f.spellings, "_"))
      if (findHeaderlessFog(k) == &f) found.push_back(k);
  EXPECT_EQ(found, (std::vector<std::string>{"FOG_COLOR", "FOG_COLOUR", "FOG_START", "FOG_RANGE",
                                             "FOG_LENGTH"}));
  EXPECT_EQ(findHeaderlessFog("START"), nullptr);
  EXPECT_EQ(findHeaderlessFog("fog_start"), findSmKeyword(SmRecord::Fog, "START"));
  Diagnostics d;
  const SmFile sm = parseSm("#CAMERA\nFOG_LENGTH 8\n", "SM.txt", d);
  ASSERT_TRUE(sm.fog);
  EXPECT_EQ(sm.fog->range, 8);
  EXPECT_EQ(d.errorCount(), 0u) << format(d);
}

// An unknown keyword's message suggests only keywords its record has.
TEST(SmKeywords, HintsNameOnlyTheRecordsKeywords) {
  for (SmRecord record : {SmRecord::Object, SmRecord::Light, SmRecord::Camera, SmRecord::Fog}) {
    std::string hint = smKeywordHint(record);
    SCOPED_TRACE(hint);
    for (size_t at; (at = hint.find(" or ")) != std::string::npos;) hint.replace(at, 4, ", ");
    int words = 0;
    for (size_t from = 0; from <= hint.size();) {
      size_t comma = hint.find(", ", from);
      if (comma == std::string::npos) comma = hint.size();
      const std::string word = hint.substr(from, comma - from);
      EXPECT_NE(findSmKeyword(record, word), nullptr) << word;
      ++words;
      from = comma + 2;
    }
    EXPECT_GE(words, 3);
  }
}

// The specific parameters are the table's: each is known in a NUM_SPECIFIC_PARAMETER block, and
// the warning about an unknown one lists them all.
TEST(SmKeywords, SpecificParametersAreTheTables) {
  std::string block;
  int n = 0;
  for (const SmField& f : smKeywords(SmRecord::Object))
    if (f.parameter) {
      block += std::string(f.name) + " 2\n";
      ++n;
    }
  ASSERT_GE(n, 5);
  Diagnostics d;
  const SmFile sm = parseSm("#Objects\nID 0\nMODEL 0\nSHADER 0\nNUM_SPECIFIC_PARAMETER " +
                                std::to_string(n + 1) + "\n" + block + "SHINE 3\n",
                            "SM.txt", d);
  ASSERT_EQ(sm.objects.size(), 1u);
  EXPECT_EQ(sm.objects[0].parameters.size(), static_cast<size_t>(n + 1));
  EXPECT_EQ(d.errorCount(), 0u) << format(d);
  ASSERT_EQ(d.warningCount(), 1u) << format(d);
  for (const SmField& f : smKeywords(SmRecord::Object))
    if (f.parameter) {
      EXPECT_NE(d.items()[0].message.find(f.name), std::string::npos) << f.name;
    }
}

}  // namespace
}  // namespace phong
