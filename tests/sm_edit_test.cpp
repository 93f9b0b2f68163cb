// The SM.txt writer (formats/sm_edit.h): only the values that change, in the file's own style.
#include "formats/sm_edit.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#if !defined(__EMSCRIPTEN__)
#include <linux/fs.h>
#include <sys/ioctl.h>
#endif

#include <filesystem>
#include <string>
#include <vector>

#include "formats/sm.h"
#include "support.h"

namespace fs = std::filesystem;
using phong::Diagnostics;

namespace {

struct Edited {
  std::optional<std::string> text;
  Diagnostics diags;
};

Edited edit(const std::string& text, const std::vector<std::string>& keys) {
  std::vector<phong::SmEdit> edits;
  for (const std::string& k : keys) {
    std::string error;
    std::optional<phong::SmEdit> e = phong::parseSmEdit(k, error);
    EXPECT_TRUE(e) << error;
    if (e) edits.push_back(*e);
  }
  Edited out;
  out.text = phong::editSm(text, "SM.txt", edits, out.diags);
  return out;
}

phong::SmFile parse(const std::string& text) {
  Diagnostics d;
  phong::SmFile sm = phong::parseSm(text, "SM.txt", d);
  EXPECT_EQ(d.errorCount(), 0u) << phong::format(d);
  return sm;
}

using phong::test::replacedOnce;

// A course dialect file: CRLF, tabs, a comment, a 4-component colour, mixed-case keywords in
// #LIGHTS, and no final newline.
const std::string kCourse =
    "// a scene\r\n"
    "#Objects: 1\r\n"
    "ID 0\r\n"
    "MODEL 0\r\n"
    "TEXTURES 1\r\n"
    "TEXTURE 0\r\n"
    "SHADER 0\r\n"
    "LIGHTS 1\r\n"
    "LIGHT 0\r\n"
    "POSITION 0.0, 0.0, 0.0\r\n"
    "ROTATION 0.0, 0.0, 0.0   // radians\r\n"
    "SCALE\t1.0,\t1.0,\t1.0\r\n"
    "\r\n"
    "#LIGHTS\r\n"
    "AmbientColor 1.0, 1.0, 1.0, 1.0\r\n"
    "AmbientWeight 0.2\r\n"
    "LightsCount: 1\r\n"
    "\r\n"
    "ID 0\r\n"
    "POS/DIR 0.0, -1.0, 0.0\r\n"
    "TYPE DIRECTIONAL\r\n"
    "COLOR 1.0, 0.5, 0.0, 1.0\r\n"
    "MOVING NONE\r\n"
    "RADIUS 0\r\n"
    "SPEED 0\r\n"
    "\r\n"
    "#CAMERA\r\n"
    "NEAR 0.1\r\n"
    "FAR 500\r\n"
    "FOV 1.0\r\n"
    "SPEED_ROT 1";

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  size_t from = 0;
  while (from <= text.size()) {
    const size_t nl = text.find('\n', from);
    out.push_back(text.substr(from, nl == std::string::npos ? nl : nl - from));
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  return out;
}

// `after` is `before` with one line changed, or with one line added.
testing::AssertionResult oneLineChanged(const std::string& before, const std::string& after) {
  const std::vector<std::string> a = linesOf(before), b = linesOf(after);
  if (a.size() == b.size()) {
    int differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
    if (differ == 1) return testing::AssertionSuccess();
    return testing::AssertionFailure() << differ << " lines differ";
  }
  if (b.size() == a.size() + 1)
    for (size_t k = 0; k < b.size(); ++k) {
      std::vector<std::string> c = b;
      c.erase(c.begin() + static_cast<long>(k));
      if (c == a) return testing::AssertionSuccess();
    }
  return testing::AssertionFailure() << a.size() << " lines became " << b.size();
}

}  // namespace

TEST(SmEdit, ChangesOnlyTheComponentsThatDiffer) {
  Edited e = edit(kCourse, {"light.0.COLOR=1,0.25,0"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text,
            replacedOnce(kCourse, "COLOR 1.0, 0.5, 0.0, 1.0", "COLOR 1.0, 0.25, 0.0, 1.0"));
  EXPECT_EQ(parse(*e.text).lights[0].color, glm::vec4(1.0f, 0.25f, 0.0f, 1.0f));
}

TEST(SmEdit, KeepsTabsCommentsAndTheMissingFinalNewline) {
  Edited e =
      edit(kCourse, {"object.0.SCALE=2,1,1", "object.0.rotation=0,1.5,0", "camera.SPEED_ROT=2"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  std::string want = replacedOnce(kCourse, "SCALE\t1.0,", "SCALE\t2,");
  want = replacedOnce(want, "ROTATION 0.0, 0.0, 0.0   // radians",
                      "ROTATION 0.0, 1.5, 0.0   // radians");
  want = replacedOnce(want, "SPEED_ROT 1", "SPEED_ROT 2");
  EXPECT_EQ(*e.text, want);
}

TEST(SmEdit, EqualValuesLeaveTheBytes) {
  // The same numbers written otherwise, the type by its number, a 3-component colour on a
  // 4-component line.
  Edited e = edit(kCourse, {"light.0.COLOR=1,0.5,0", "light.0.TYPE=0", "light.0.moving=0",
                            "object.0.POSITION=0,0,0", "ambient.WEIGHT=0.20", "camera.FAR=5e2"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, kCourse);
}

TEST(SmEdit, LeavesTheNotesAfterASectionsCountAlone) {
  // Past a blank line after the count's last record the reader ignores the rest of the section:
  // its FOG_START is no fog, so the edit adds one rather than changing the ignored line.
  const std::string text =
      "#Cameras: 1\nID 0\nPOSITION 0 1 5\nTARGET 0 0 0\nUP 0 1 0\nFOVY 1.0\nNEAR 0.1\n"
      "FAR 500\n\nnotes: a terrain\nID 3\nFOG_START 10.0\n";
  Edited e = edit(text, {"fog.START=2"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_NE(e.text->find("FOG_START 10.0\n"), std::string::npos) << *e.text;
  Diagnostics d;
  const phong::SmFile back = phong::parseSm(*e.text, "SM.txt", d);
  ASSERT_TRUE(back.fog) << *e.text;
  EXPECT_EQ(back.fog->start, 2.0f);
}

TEST(SmEdit, InsertsAMissingFieldInTheRecordsStyle) {
  Edited e = edit(kCourse, {"light.0.SPECULAR_COLOR=0.5,0.5,0.5", "light.0.RANGE=5"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, replacedOnce(kCourse, "SPEED 0\r\n",
                                  "SPEED 0\r\nSPECULAR_COLOR 0.5, 0.5, 0.5\r\nRANGE 5\r\n"));
  const phong::SmFile sm = parse(*e.text);
  EXPECT_EQ(sm.lights[0].specularColor, glm::vec3(0.5f));
  EXPECT_EQ(sm.lights[0].range, 5.0f);
}

TEST(SmEdit, ShadowFieldsInsertedReplacedAndRefused) {
  Edited e =
      edit(kCourse, {"light.0.SHADOW=ON", "light.0.SHADOW_SIZE=2048", "light.0.SHADOW_SOFTNESS=0.5",
                     "object.0.CAST_SHADOW=0", "object.0.receive_shadow=OFF"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  const std::string on = replacedOnce(
      replacedOnce(kCourse, "SPEED 0\r\n",
                   "SPEED 0\r\nSHADOW ON\r\nSHADOW_SIZE 2048\r\nSHADOW_SOFTNESS 0.5\r\n"),
      "SCALE\t1.0,\t1.0,\t1.0\r\n",
      "SCALE\t1.0,\t1.0,\t1.0\r\nCAST_SHADOW 0\r\nRECEIVE_SHADOW OFF\r\n");
  EXPECT_EQ(*e.text, on);
  const phong::SmFile sm = parse(*e.text);
  EXPECT_TRUE(sm.lights[0].shadow);
  EXPECT_EQ(sm.lights[0].shadowSize, 2048);
  EXPECT_EQ(sm.lights[0].shadowSoftness, 0.5f);
  EXPECT_FALSE(sm.objects[0].castShadow);
  EXPECT_FALSE(sm.objects[0].receiveShadow);
  // A value of the same meaning keeps its bytes; another replaces only the value.
  Edited same = edit(on, {"light.0.SHADOW=1", "object.0.CAST_SHADOW=off"});
  ASSERT_TRUE(same.text) << phong::format(same.diags);
  EXPECT_EQ(*same.text, on);
  Edited off = edit(on, {"light.0.SHADOW=off", "light.0.SHADOW_SIZE=64", "object.0.CAST_SHADOW=1"});
  ASSERT_TRUE(off.text) << phong::format(off.diags);
  EXPECT_EQ(*off.text, replacedOnce(replacedOnce(replacedOnce(on, "SHADOW ON", "SHADOW off"),
                                                 "SHADOW_SIZE 2048", "SHADOW_SIZE 64"),
                                    "CAST_SHADOW 0", "CAST_SHADOW 1"));
  auto failsWith = [&](const std::string& key, const std::vector<std::string>& words) {
    Edited bad = edit(kCourse, {key});
    EXPECT_FALSE(bad.text) << key;
    const std::string message = phong::format(bad.diags);
    for (const std::string& w : words)
      EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' not in: " << message;
  };
  failsWith("light.0.SHADOW=maybe", {"light SHADOW expects an on/off switch (OFF or ON, or 0, 1), found 'maybe'"});
  failsWith("object.0.CAST_SHADOW=2", {"object CAST_SHADOW expects an on/off switch (OFF or ON, or 0, 1), found '2'"});
  // These read back as errors.
  failsWith("light.0.SHADOW_SIZE=100", {"SHADOW_SIZE 100 is not a power of two from 64 to 4096"});
  failsWith("light.0.SHADOW_SIZE=0", {"SHADOW_SIZE expects a power of two from 64 to 4096, found '0'"});
  failsWith("light.0.SHADOW_SOFTNESS=-1", {"SHADOW_SOFTNESS expects a radius in texels from 0 to 8, found '-1'"});
  failsWith("light.0.SHADOW_SOFTNESS=8.01", {"SHADOW_SOFTNESS expects a radius in texels from 0 to 8, found '8.01'"});
}

TEST(SmEdit, InsertsAtTheEndOfAFileWithoutAFinalNewline) {
  Edited e = edit(kCourse, {"camera.POSITION=0,2,8", "fog.START=10", "fog.RANGE=90"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, kCourse + "\r\nPOSITION 0, 2, 8\r\n\r\n#FOG\r\nFOG_START 10\r\nFOG_RANGE 90");
  const phong::SmFile sm = parse(*e.text);
  EXPECT_EQ(sm.cameras[0].position, glm::vec3(0.0f, 2.0f, 8.0f));
  ASSERT_TRUE(sm.fog);
  EXPECT_EQ(sm.fog->start, 10.0f);
  EXPECT_EQ(sm.fog->range, 90.0f);
}

TEST(SmEdit, AmbientLinesInTheFilesSpelling) {
  const std::string noWeight = replacedOnce(kCourse, "AmbientWeight 0.2\r\n", "");
  Edited e = edit(noWeight, {"ambient.WEIGHT=0.3", "ambient.color=0.5,0.5,0.5"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, replacedOnce(noWeight, "AmbientColor 1.0, 1.0, 1.0, 1.0\r\n",
                                  "AmbientColor 0.5, 0.5, 0.5, 1.0\r\nAmbientWeight 0.3\r\n"));
  EXPECT_FLOAT_EQ(parse(*e.text).ambientWeight, 0.3f);
}

TEST(SmEdit, LowerCaseKeywordsAndSpaceSeparators) {
  const std::string text =
      "#objects\n"
      "id 3\n"
      "  model 0\n"
      "  shader 0\n"
      "  position 1 2 3\n";
  Edited e = edit(text, {"object.3.SCALE=2,2,2", "object.3.POSITION=1,2,4"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, "#objects\nid 3\n  model 0\n  shader 0\n  position 1 2 4\n  scale 2 2 2\n");
}

TEST(SmEdit, AParameterJoinsItsCountedBlock) {
  const std::string text =
      "#Objects: 1\n"
      "ID 0\n"
      "MODEL 0\n"
      "SHADER 0\n"
      "NUM_SPECIFIC_PARAMETER 1\n"
      "REFLECTIVITY 0.5\n"
      "POSITION 0, 0, 0\n";
  Edited e = edit(text, {"object.0.SPECULAR_POWER=32"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, replacedOnce(replacedOnce(text, "PARAMETER 1", "PARAMETER 2"),
                                  "REFLECTIVITY 0.5\n", "REFLECTIVITY 0.5\nSPECULAR_POWER 32\n"));
  EXPECT_EQ(parse(*e.text).objects[0].specularPower(), 32.0f);
}

TEST(SmEdit, ALaterEditOfAFieldWins) {
  Edited e = edit(kCourse, {"light.0.RADIUS=3", "light.0.RADIUS=4"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, replacedOnce(kCourse, "RADIUS 0", "RADIUS 4"));
}

TEST(SmEdit, BadEditsSayWhatExists) {
  auto failsWith = [](const std::vector<std::string>& keys, const std::vector<std::string>& words) {
    Edited e = edit(kCourse, keys);
    EXPECT_FALSE(e.text) << keys[0];
    const std::string message = phong::format(e.diags);
    for (const std::string& w : words)
      EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' not in: " << message;
  };
  failsWith({"light.7.COLOR=1,1,1"}, {"no light with ID 7", "light IDs: 0"});
  failsWith({"object.0.COLOUR=1,1,1"}, {"no field 'COLOUR'", "POSITION", "SPECULAR_POWER"});
  failsWith({"object.0.POSITION=1,2"}, {"object POSITION takes 3 values", "given 2"});
  failsWith({"light.0.RANGE=far"}, {"expects a distance", "'far'"});
  failsWith({"light.0.TYPE=LASER"}, {"DIRECTIONAL, POINT or SPOT", "'LASER'"});
  failsWith({"light.0.SPOT_ANGLE=40,20"}, {"0 <= inner <= outer"});  // reads back as an error
}

TEST(SmEdit, MalformedKeysAreRefused) {
  for (const char* bad : {"light.1.COLOR", "light.x.COLOR=1", "lamp.1.COLOR=1",
                          "camera.1.POSITION=1,2,3", "light.1.COLOR=", "light.1=1", "=1"}) {
    std::string error;
    EXPECT_FALSE(phong::parseSmEdit(bad, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
}

// One edit per kind of record on every SM.txt of the bundled scenes and the corpus: one line
// changes (or is added), and the value reads back.
TEST(SmEdit, RoundTripOnEveryBundledAndCorpusScene) {
  std::vector<fs::path> files;
  for (const fs::path& root : {fs::path(PHONG_SOURCE_DIR) / "scenes", fs::path(PHONG_CORPUS_DIR)})
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      const std::string name = phong::upper(entry.path().filename().string());
      if (entry.is_regular_file() && name.starts_with("SM") && name.ends_with(".TXT"))
        files.push_back(entry.path());
    }
  ASSERT_GE(files.size(), 15u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = phong::test::readFile(file);
    Diagnostics d;
    const phong::SmFile sm = phong::parseSm(text, file.string(), d);
    auto check = [&](const std::string& key, auto readBack) {
      SCOPED_TRACE(key);
      Edited e = edit(text, {key});
      ASSERT_TRUE(e.text) << phong::format(e.diags);
      EXPECT_TRUE(oneLineChanged(text, *e.text));
      Diagnostics again;
      readBack(phong::parseSm(*e.text, file.string(), again));
      EXPECT_EQ(again.errorCount(), d.errorCount()) << phong::format(again);
    };
    int edits = 0;
    if (!sm.lights.empty()) {
      const std::string id = std::to_string(sm.lights[0].head.id);
      check("light." + id + ".COLOR=0.25,0.5,0.75", [](const phong::SmFile& s) {
        EXPECT_EQ(glm::vec3(s.lights[0].color), glm::vec3(0.25f, 0.5f, 0.75f));
      });
      check("light." + id + ".RANGE=7.5",
            [](const phong::SmFile& s) { EXPECT_EQ(s.lights[0].range, 7.5f); });
      // The other way from what the scene has (a gallery scene's lights have SHADOW ON).
      const bool shadow = !sm.lights[0].shadow;
      check("light." + id + ".SHADOW=" + (shadow ? "ON" : "OFF"),
            [&](const phong::SmFile& s) { EXPECT_EQ(s.lights[0].shadow, shadow); });
      check("ambient.WEIGHT=0.125",
            [](const phong::SmFile& s) { EXPECT_EQ(s.ambientWeight, 0.125f); });
      ++edits;
    }
    for (size_t k = 0; k < sm.objects.size(); ++k) {
      const int id = sm.objects[k].head.id;
      if (std::count_if(sm.objects.begin(), sm.objects.end(),
                        [&](const phong::ObjectDesc& o) { return o.head.id == id; }) > 1)
        continue;
      check("object." + std::to_string(id) + ".POSITION=1.5,-2.5,3.25",
            [&](const phong::SmFile& s) {
              EXPECT_EQ(s.objects[k].position, glm::vec3(1.5f, -2.5f, 3.25f));
            });
      check("object." + std::to_string(id) + ".SCALE=2,3,4",
            [&](const phong::SmFile& s) { EXPECT_EQ(s.objects[k].scale, glm::vec3(2, 3, 4)); });
      const bool casts = !sm.objects[k].castShadow;
      check("object." + std::to_string(id) + ".CAST_SHADOW=" + (casts ? "1" : "0"),
            [&](const phong::SmFile& s) { EXPECT_EQ(s.objects[k].castShadow, casts); });
      ++edits;
      break;
    }
    if (!sm.cameras.empty())
      check("camera.TARGET=0.5,1.5,-2", [](const phong::SmFile& s) {
        EXPECT_EQ(s.cameras[0].target, glm::vec3(0.5f, 1.5f, -2.0f));
      });
    if (sm.fog)
      check("fog.START=3.5", [](const phong::SmFile& s) {
        ASSERT_TRUE(s.fog);
        EXPECT_EQ(s.fog->start, 3.5f);
      });
    EXPECT_GT(edits, 0);
    // A value as it stands: the same bytes.
    if (!sm.lights.empty()) {
      const glm::vec4 c = sm.lights[0].color;
      Edited same = edit(text, {"light." + std::to_string(sm.lights[0].head.id) +
                                ".COLOR=" + phong::smNumber(c.r) + "," + phong::smNumber(c.g) +
                                "," + phong::smNumber(c.b)});
      ASSERT_TRUE(same.text) << phong::format(same.diags);
      EXPECT_EQ(*same.text, text);
    }
  }
}

// A value `spec` takes: its first word, or numbers at the low end of its range.
static std::string validValue(const phong::ValueSpec& spec) {
  using phong::ValueKind;
  switch (spec.kind) {
    case ValueKind::Word:
      return spec.words().rows()[0].name;
    case ValueKind::Text:
      return "label";
    case ValueKind::Id:
      return "1";
    default:
      break;
  }
  const phong::Range& r = spec.range;
  const double low = r.any() ? 1 : r.lowOpen ? r.low + (r.high == r.kNone ? 1 : (r.high - r.low) / 2)
                                             : r.low;
  if (spec.kind != ValueKind::Numbers) return std::to_string(static_cast<long long>(low));
  std::string out;
  for (int k = 0; k < spec.minCount; ++k) out += (k ? ", " : "") + std::to_string(low + k);
  return out;
}

// Every keyword the writer knows for a field is one the reader takes in that record.
TEST(SmEdit, EveryFieldKeywordIsRead) {
  for (const phong::SmRecord r :
       {phong::SmRecord::Object, phong::SmRecord::Light, phong::SmRecord::Camera,
        phong::SmRecord::Ambient, phong::SmRecord::Fog})
    for (const phong::SmField& f : phong::smFields(r))
      for (const std::string& keyword : phong::spellingsOf(f.spellings, "_")) {
        SCOPED_TRACE(keyword);
        const std::string value = validValue(f.value);
        const std::string line = std::string(keyword) + " " + value + "\n";
        std::string text;
        switch (r) {
          case phong::SmRecord::Object:
            text =
                "#Objects\nID 0\nMODEL 0\nSHADER 0\n" +
                (std::string(keyword) == "MODEL" || std::string(keyword) == "SHADER" ? std::string()
                                                                                     : line);
            break;
          case phong::SmRecord::Light:
            text = "#LIGHTS\nID 0\n" + line +
                   (f.name == std::string("TYPE") ? "" : "TYPE POINT\n") +
                   (f.name == std::string("POS/DIR") ? "" : "POS/DIR 0, 1, 0\n") +
                   (f.name == std::string("COLOR") ? "" : "COLOR 1, 1, 1\n");
            break;
          case phong::SmRecord::Camera:
            text = "#CAMERA\n" + line;
            break;
          case phong::SmRecord::Ambient:
            text = "#LIGHTS\n" + line;
            break;
          case phong::SmRecord::Fog:
            text = "#FOG\n" + line;
            break;
        }
        Diagnostics d;
        phong::parseSm(text, "SM.txt", d);
        EXPECT_EQ(d.errorCount(), 0u) << text << phong::format(d);
      }
}

// Not in the web build: node's file access has no immutable flag, and root writes anywhere.
#if !defined(__EMSCRIPTEN__)
TEST(SmEdit, AReadOnlyFolderLeavesTheFileWhole) {
  phong::test::TempDir dir;
  const fs::path file = dir / "SM.txt";
  phong::test::writeFile(file, kCourse);
  // Read-only even for root: not writable, and immutable where the file system has the flag.
  ::chmod(dir.path().c_str(), 0555);
  int flags = 0;
  const int fd = ::open(dir.path().c_str(), O_RDONLY | O_DIRECTORY);
  bool immutable = false;
  if (fd >= 0 && ::geteuid() == 0 && ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0) {
    flags |= FS_IMMUTABLE_FL;
    immutable = ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  }
  std::string error;
  const bool written = phong::replaceFile(file, "changed", error);
  if (immutable) {
    flags &= ~FS_IMMUTABLE_FL;
    ::ioctl(fd, FS_IOC_SETFLAGS, &flags);
  }
  if (fd >= 0) ::close(fd);
  ::chmod(dir.path().c_str(), 0755);
  ASSERT_TRUE(::geteuid() != 0 || immutable) << "could not make a folder read-only for root";
  EXPECT_FALSE(written);
  EXPECT_NE(error.find("SM.txt"), std::string::npos) << error;
  EXPECT_EQ(phong::test::readFile(file), kCourse);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}
#endif

TEST(SmEdit, ReplaceFileKeepsNothingButTheNewFile) {
  phong::test::TempDir dir;
  const fs::path file = dir / "SM.txt";
  phong::test::writeFile(file, kCourse);
  ::chmod(file.c_str(), 0640);
  std::string error;
  ASSERT_TRUE(phong::replaceFile(file, "new text", error)) << error;
  EXPECT_EQ(phong::test::readFile(file), "new text");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(SmEdit, StarKeepsAComponentAsWritten) {
  Edited e = edit(kCourse, {"object.0.ROTATION=*,0.5,*"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  EXPECT_EQ(*e.text, replacedOnce(kCourse, "ROTATION 0.0, 0.0, 0.0", "ROTATION 0.0, 0.5, 0.0"));
  // Nothing to keep on a line that is not there.
  EXPECT_FALSE(edit(kCourse, {"light.0.SPOT_DIRECTION=*,-1,*"}).text);
}

TEST(SmEdit, TheProgramsOwnEdits) {
  const std::string text =
      "#Objects\nID 0\nMODEL 0\nSHADER 0\n\n#Skybox\nID 0\nMODEL 1\nSHADER 1\n"
      "#LIGHTS\nID 2\nTYPE POINT\nPOS/DIR 0, 1, 0\nCOLOR 1, 1, 1\nRANGE 4\n";
  auto make = [](phong::SmRecord r, int id, const char* field, const char* value) {
    phong::SmEdit e;
    e.record = r;
    e.id = id;
    e.field = field;
    e.value = value;
    e.spelled = field;
    return e;
  };
  // IDs repeat across object sections: the section says which.
  phong::SmEdit sky = make(phong::SmRecord::Object, 0, "SCALE", "50, 50, 50");
  Diagnostics d;
  EXPECT_FALSE(phong::editSm(text, "SM.txt", std::vector{sky}, d));
  EXPECT_NE(phong::format(d).find("is in both #Objects (line 2) and #Skybox (line 7)"),
            std::string::npos)
      << phong::format(d);
  sky.purpose = phong::Purpose::Skybox;
  // The same field of the other object 0 is another edit.
  phong::SmEdit ground = sky;
  ground.purpose = phong::Purpose::General;
  ground.value = "2, 2, 2";
  phong::SmEdit noRange = make(phong::SmRecord::Light, 2, "RANGE", "");
  noRange.remove = true;
  phong::SmEdit follows = make(phong::SmRecord::Light, 2, "SPECULAR_COLOR", "0.5, 0.5, 0.5");
  follows.onlyWhereWritten = true;
  std::optional<std::string> out =
      phong::editSm(text, "SM.txt", std::vector{ground, sky, noRange, follows}, d);
  ASSERT_TRUE(out) << phong::format(d);
  EXPECT_EQ(*out, replacedOnce(
                      replacedOnce(replacedOnce(text, "SHADER 1\n", "SHADER 1\nSCALE 50, 50, 50\n"),
                                   "SHADER 0\n", "SHADER 0\nSCALE 2, 2, 2\n"),
                      "RANGE 4\n", ""));
}

// #Cameras with ID records, camera speeds in two words, fog lines without #FOG among them.
TEST(SmEdit, CamerasByIdTwoWordSpeedsAndHeaderlessFog) {
  const std::string text =
      "#Cameras: 2\n"
      "ID 0\n"
      "POSITION 0, 1, 5\n"
      "MOVING SPEED 10\n"
      "ROTATING SPEED 1\n"
      "ID 1\n"
      "POSITION 9, 9, 9\n"
      "\n"
      "FOG_START 10.0\n"
      "FOG_LENGTH 200.0\n";
  Edited e = edit(text, {"camera.SPEED=4", "camera.SPEED_ROT=0.5", "camera.POSITION=0,2,5",
                         "fog.RANGE=150", "fog.COLOR=0.5,0.5,0.5"});
  ASSERT_TRUE(e.text) << phong::format(e.diags);
  std::string want = replacedOnce(text, "MOVING SPEED 10", "MOVING SPEED 4");
  want = replacedOnce(want, "ROTATING SPEED 1", "ROTATING SPEED 0.5");
  want = replacedOnce(want, "POSITION 0, 1, 5", "POSITION 0, 2, 5");
  want = replacedOnce(want, "FOG_LENGTH 200.0\n", "FOG_LENGTH 150\nFOG_COLOR 0.5, 0.5, 0.5\n");
  EXPECT_EQ(*e.text, want);
  Diagnostics d;
  const phong::SmFile sm = phong::parseSm(*e.text, "SM.txt", d);
  ASSERT_EQ(sm.cameras.size(), 2u);
  EXPECT_EQ(sm.cameras[0].speed, 4.0f);
  EXPECT_EQ(sm.cameras[1].position, glm::vec3(9.0f));
  ASSERT_TRUE(sm.fog);
  EXPECT_EQ(sm.fog->range, 150.0f);
  EXPECT_EQ(sm.fog->color, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}
