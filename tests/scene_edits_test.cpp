// What the panel's Save writes (scene/scene_edits.h), and undo and redo over its edits.
#include "scene/scene_edits.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <glm/trigonometric.hpp>
#include <set>
#include <string>

#include "formats/sm_edit.h"
#include "support.h"

namespace fs = std::filesystem;

namespace {

class SaveEdits : public testing::Test {
 protected:
  SaveEdits() {
    phong::test::copyDefaultScene(dir_.path());
  }
  fs::path sm() const { return dir_ / "SM.txt"; }

  phong::Scene load() {
    phong::LoadOptions o;
    o.sm = sm();
    o.engineShaders = fs::path(PHONG_SOURCE_DIR) / "shaders";
    phong::Diagnostics d;
    std::optional<phong::Scene> s = phong::loadScene(o, d);
    if (!s) ADD_FAILURE() << phong::format(d);
    // A scene with none of tarea10's lights and objects fails the tests' own checks.
    return s ? std::move(*s) : phong::Scene{};
  }

  // Saves `now` over the file `saved` was read from; the file's text before.
  std::string save(const phong::Scene& saved, const phong::SceneValues& now) {
    const std::string before = phong::test::readFile(sm());
    phong::Diagnostics d;
    std::optional<std::string> after =
        phong::editSm(before, sm().string(),
                      phong::editsBetween(phong::valuesOf(saved), now, saved.anglesInDegrees), d);
    EXPECT_TRUE(after) << phong::format(d);
    if (after) phong::test::writeFile(sm(), *after);
    return before;
  }

  phong::test::TempDir dir_;
};

// The lines of `b` that `a` does not have (each line of `a` matched once).
int newLines(const std::string& a, const std::string& b) {
  auto lines = [](const std::string& t) {
    std::multiset<std::string> out;
    for (size_t i = 0; i <= t.size();) {
      const size_t e = std::min(t.find('\n', i), t.size());
      out.insert(t.substr(i, e - i));
      i = e + 1;
    }
    return out;
  };
  std::multiset<std::string> have = lines(a);
  int n = 0;
  for (const std::string& l : lines(b)) {
    auto at = have.find(l);
    if (at == have.end())
      ++n;
    else
      have.erase(at);
  }
  return n;
}

}  // namespace

TEST_F(SaveEdits, WritesWhatChangedAndReadsBackAsEdited) {
  const phong::Scene saved = load();
  ASSERT_EQ(saved.lights.size(), 3u);
  ASSERT_GE(saved.objects.size(), 4u);
  phong::SceneValues now = phong::valuesOf(saved);
  now.lights[1].color = now.lights[1].specularColor = glm::vec3(1.0f, 0.5f, 0.0f);  // linked
  now.lights[2].range = 2.5f;
  now.objects[2].position.y = 1.75f;
  now.objects[3].specularPower = 64.0f;
  now.ambientWeight = 0.35f;
  const std::string before = save(saved, now);
  const std::string after = phong::test::readFile(sm());
  // Five values, and the count of the parameter block SPECULAR_POWER joins.
  EXPECT_EQ(newLines(before, after), 6) << after;
  EXPECT_EQ(newLines(after, before), 5) << after;
  EXPECT_EQ(after.find("SPECULAR_COLOR"), std::string::npos);  // it follows COLOR unwritten

  const phong::Scene again = load();
  ASSERT_EQ(again.lights.size(), 3u);
  EXPECT_EQ(again.lights[1].color, glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(again.lights[1].specularColor, glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(again.lights[2].range, 2.5f);
  EXPECT_EQ(again.objects[2].position, now.objects[2].position);
  EXPECT_EQ(again.objects[3].specularPower, 64.0f);
  EXPECT_EQ(again.ambientWeight, 0.35f);
  EXPECT_TRUE(phong::editsBetween(phong::valuesOf(again), now, again.anglesInDegrees).empty());
}

TEST_F(SaveEdits, NothingChangedWritesNothing) {
  const phong::Scene saved = load();
  EXPECT_TRUE(phong::editsBetween(phong::valuesOf(saved), phong::valuesOf(saved), false).empty());
}

TEST_F(SaveEdits, RotationInDegreesKeepsTheComponentsNotTouched) {
  std::string text = phong::test::readFile(sm());
  const std::string from = "ROTATION 0.0, 0.0, 0.0";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "ROTATION 0, 33.3, 271");  // read as degrees
  phong::test::writeFile(sm(), text);
  const phong::Scene saved = load();
  ASSERT_TRUE(saved.anglesInDegrees);
  phong::SceneValues now = phong::valuesOf(saved);
  size_t k = 0;
  while (k < now.objects.size() && saved.objects[k].rotation.z == 0.0f) ++k;
  ASSERT_LT(k, now.objects.size());
  now.objects[k].rotation.x = glm::radians(15.0f);
  save(saved, now);
  EXPECT_NE(phong::test::readFile(sm()).find("ROTATION 15, 33.3, 271"), std::string::npos)
      << phong::test::readFile(sm()).substr(0, 1200);
}

TEST_F(SaveEdits, NoRangeTakesTheLineAwayAndOwnSpecularIsWritten) {
  const phong::Scene saved = load();
  ASSERT_EQ(saved.lights.size(), 3u);
  ASSERT_GT(saved.lights[1].range, 0.0f);
  phong::SceneValues now = phong::valuesOf(saved);
  now.lights[1].range = 0.0f;
  now.lights[0].specularColor = glm::vec3(0.25f);
  save(saved, now);
  const phong::Scene again = load();
  ASSERT_EQ(again.lights.size(), 3u);
  EXPECT_EQ(again.lights[1].range, 0.0f);
  EXPECT_EQ(again.lights[0].specularColor, glm::vec3(0.25f));
  EXPECT_EQ(again.lights[0].color, saved.lights[0].color);
}

// The panel's shadow switches: on writes a line, back to the default takes it away again.
TEST_F(SaveEdits, ShadowSwitchesWriteALineAndOffTakesItAway) {
  const std::string original = phong::test::readFile(sm());
  const phong::Scene saved = load();
  ASSERT_EQ(saved.lights.size(), 3u);
  ASSERT_GE(saved.objects.size(), 4u);
  EXPECT_FALSE(saved.lights[0].shadow);
  EXPECT_TRUE(saved.objects[1].castShadow && saved.objects[1].receiveShadow);
  phong::SceneValues now = phong::valuesOf(saved);
  now.lights[0].shadow = true;
  now.lights[0].shadowSize = 2048;
  now.lights[0].shadowSoftness = 3.0f;
  now.objects[1].castShadow = false;
  now.objects[3].receiveShadow = false;
  save(saved, now);
  const std::string written = phong::test::readFile(sm());
  EXPECT_EQ(newLines(original, written), 5) << written;
  EXPECT_EQ(newLines(written, original), 0) << written;
  EXPECT_NE(written.find("COLOR 0.7, 0.66, 0.58\nSHADOW ON\nSHADOW_SIZE 2048\nSHADOW_SOFTNESS 3\n"),
            std::string::npos)
      << written;
  const phong::Scene again = load();
  EXPECT_TRUE(again.lights[0].shadow);
  EXPECT_EQ(again.lights[0].shadowSize, 2048);
  EXPECT_EQ(again.lights[0].shadowSoftness, 3.0f);
  EXPECT_FALSE(again.objects[1].castShadow);
  EXPECT_TRUE(again.objects[1].receiveShadow);
  EXPECT_FALSE(again.objects[3].receiveShadow);
  EXPECT_TRUE(phong::editsBetween(phong::valuesOf(again), now, again.anglesInDegrees).empty());
  // Back to the defaults (softness 1 is written: it is a value): the lines go.
  phong::SceneValues back = phong::valuesOf(again);
  back.lights[0].shadow = false;
  back.lights[0].shadowSize = 0;
  back.objects[1].castShadow = true;
  back.objects[3].receiveShadow = true;
  save(again, back);
  EXPECT_EQ(phong::test::readFile(sm()),
            phong::test::replacedOnce(original, "COLOR 0.7, 0.66, 0.58\n",
                                      "COLOR 0.7, 0.66, 0.58\nSHADOW_SOFTNESS 3\n"));
}

TEST(EditHistory, UndoAndRedoStepThroughWholeEdits) {
  phong::SceneValues v;
  phong::EditHistory h;
  EXPECT_FALSE(h.undo(v));
  v.ambientWeight = 0.1f;
  h.record(v);
  v.ambientWeight = 0.2f;
  h.record(v);
  v.ambientWeight = 0.3f;
  ASSERT_TRUE(h.undo(v));
  EXPECT_EQ(v.ambientWeight, 0.2f);
  ASSERT_TRUE(h.undo(v));
  EXPECT_EQ(v.ambientWeight, 0.1f);
  EXPECT_FALSE(h.undo(v));
  ASSERT_TRUE(h.redo(v));
  EXPECT_EQ(v.ambientWeight, 0.2f);
  // A new edit forgets what could be redone.
  h.record(v);
  v.ambientWeight = 0.9f;
  EXPECT_FALSE(h.redo(v));
  ASSERT_TRUE(h.undo(v));
  EXPECT_EQ(v.ambientWeight, 0.2f);
  ASSERT_TRUE(h.redo(v));
  EXPECT_EQ(v.ambientWeight, 0.9f);
}
