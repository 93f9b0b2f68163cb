// A newcomer's first commands: a folder where the SM file belongs (scene/scene_finder.h), -o by
// its extension, `phong` alone and --version.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_finder.h"
#include "support.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::readFile;
using test::runCommand;
using test::shellQuote;
using test::TempDir;
using test::writeFile;

// The default scene copied to `dir` (its parents made first).
void copyScene(const fs::path& dir) {
  fs::create_directories(dir.parent_path());
  test::copyDefaultScene(dir);
}

CommandResult phongIn(const fs::path& cwd, const std::string& args) {
  return runCommand("cd " + shellQuote(cwd.string()) + " && " + shellQuote(PHONG_BINARY) + " " + args);
}

TEST(FirstCommands, AFolderIsTheSceneInIt) {
  TempDir dir;
  copyScene(dir / "course" / "Resources");
  fs::create_directories(dir / "course" / "TrainingFramework");
  const CommandResult r = phongIn(dir.path(), "check --no-compile course");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.lineHas({"phong check: the scene in course/Resources: phong check course/Resources/SM.txt"}))
      << r.output;
  EXPECT_TRUE(r.has("ok: 0 errors")) << r.output;
  // The same for the others that take a scene.
  const CommandResult render = phongIn(dir.path(), "render course --size 64x48 -o out.png");
  EXPECT_EQ(render.exitCode, 0) << render.output;
  EXPECT_TRUE(fs::exists(dir / "out.png"));
}

TEST(FirstCommands, TheFolderItsPathsWereWrittenFromIsTheBase) {
  TempDir dir;
  const fs::path res = dir / "course" / "Resources";
  copyScene(res);
  // The meshes moved to a folder of their own, RM.txt's paths written from it.
  fs::rename(res / "models", dir / "course" / "Packet");
  std::string rm = readFile(res / "RM.txt");
  for (size_t at; (at = rm.find("models/")) != std::string::npos;) rm.erase(at, 7);
  writeFile(res / "RM.txt", rm);
  const std::vector<FoundScene> found = findScenes(dir / "course");
  ASSERT_EQ(found.size(), 1u);
  ASSERT_EQ(found[0].bases.size(), 1u);
  EXPECT_EQ(found[0].bases[0], dir / "course" / "Packet");
  EXPECT_TRUE(found[0].rm.empty());
  const CommandResult r = phongIn(dir.path(), "check --no-compile course");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.lineHas({"phong check course/Resources/SM.txt --base course/Packet"})) << r.output;
}

TEST(FirstCommands, SeveralScenesAreListedAndNoneIsAnError) {
  TempDir dir;
  copyScene(dir / "two" / "Resources");
  fs::copy_file(dir / "two" / "Resources" / "SM.txt", dir / "two" / "Resources" / "SM1.txt");
  fs::copy_file(dir / "two" / "Resources" / "RM.txt", dir / "two" / "Resources" / "RM1.txt");
  CommandResult r = phongIn(dir.path(), "render two -o x.png");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(r.has("two holds 2 scenes; name one:")) << r.output;
  EXPECT_TRUE(r.lineHas({"  phong render two/Resources/SM.txt"})) << r.output;
  EXPECT_TRUE(r.lineHas({"  phong render two/Resources/SM1.txt --rm two/Resources/RM1.txt"})) << r.output;
  fs::create_directories(dir / "empty" / "Models");
  r = phongIn(dir.path(), "check empty");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(r.has("empty is a folder with no SM file in it")) << r.output;
}

TEST(FirstCommands, SceneFilesAreNamedByAWord) {
  for (const char* yes : {"SM.txt", "sm.TXT", "SM1.txt", "_SM.txt", "scene_sm.txt", "SM-old.txt"})
    EXPECT_TRUE(isSceneFile(yes, "SM")) << yes;
  for (const char* no : {"SMALL.txt", "RM.txt", "SM.nfg", "asm.txt", "notes.txt"})
    EXPECT_FALSE(isSceneFile(no, "SM")) << no;
}

// Every corpus entry opened as a folder finds the scene its README names (or, holding several,
// lists it), and the scene found loads as the README's command loads it.
TEST(FirstCommands, EveryCorpusEntryAsAFolder) {
  REQUIRE_CORPUS("omyto__tbod");
  TempDir dir;
  const struct {
    const char* entry;
    const char* said;  // in the output
  } entries[] = {
      {"HyperdiXx__OPenGL", "phong check HyperdiXx__OPenGL/Resources/SM.txt"},
      {"Nhan1989__SimpleOpenGLESFramework", "phong check Nhan1989__SimpleOpenGLESFramework/Resources/SM.txt"},
      {"precision19__Game-GL", "phong check precision19__Game-GL/TrainingFramework/Managers/SM.txt"},
      {"precision19__Kien_3D_Training",
       "phong check precision19__Kien_3D_Training/Resources/SM.txt --base "
       "precision19__Kien_3D_Training/ResourcesPacket"},
      {"xinbat007__TrainingFramework", "phong check xinbat007__TrainingFramework/Resources/SM.txt"},
      {"omyto__tbod", "phong check omyto__tbod/Resources/_SM.txt --rm omyto__tbod/Resources/_RM.txt"},
      {"hungnguyenmanhGL__3DTrainingFramework",
       "phong check hungnguyenmanhGL__3DTrainingFramework/Resources/SM1.txt --rm "
       "hungnguyenmanhGL__3DTrainingFramework/Resources/RM1.txt"},
  };
  for (const auto& e : entries) {
    SCOPED_TRACE(e.entry);
    const CommandResult r = phongIn(PHONG_CORPUS_DIR, std::string("check --no-compile ") + e.entry);
    EXPECT_TRUE(r.has(e.said)) << r.output;
    if (r.has("scenes; name one")) continue;
    // Found, it loads as the README's command does: the same errors, or none.
    const size_t at = r.output.find(e.said);
    ASSERT_NE(at, std::string::npos);
    const CommandResult readme =
        phongIn(PHONG_CORPUS_DIR, "check --no-compile " + std::string(e.said).substr(12));
    EXPECT_EQ(r.exitCode, readme.exitCode) << r.output << readme.output;
    // Every command that takes a scene finds the same one.
    for (const std::string verb : {"render", "share"}) {
      const std::string more = verb == "render"
                                   ? " --size 32x24 -o " + shellQuote((dir / "x.png").string())
                                   : " --page /nonexistent.html -o " + shellQuote((dir / "x.html").string());
      const CommandResult v = phongIn(PHONG_CORPUS_DIR, verb + " " + e.entry + more);
      EXPECT_TRUE(v.has("phong " + verb + ": the scene in ")) << verb << "\n" << v.output;
      EXPECT_TRUE(v.has("phong " + verb + std::string(e.said).substr(11))) << verb << "\n" << v.output;
    }
  }
}

TEST(FirstCommands, OutputIsTheFormatItsNameSays) {
  TempDir dir;
  const CommandResult jpg = phongIn(dir.path(), "render --size 64x48 -o a.jpg");
  ASSERT_EQ(jpg.exitCode, 0) << jpg.output;
  EXPECT_EQ(readFile(dir / "a.jpg").substr(0, 3), "\xFF\xD8\xFF");
  const CommandResult jpeg = phongIn(dir.path(), "render --size 64x48 -o a.JPEG");
  ASSERT_EQ(jpeg.exitCode, 0) << jpeg.output;
  EXPECT_EQ(readFile(dir / "a.JPEG").substr(0, 3), "\xFF\xD8\xFF");
  const CommandResult png = phongIn(dir.path(), "render --size 64x48 -o a.png");
  ASSERT_EQ(png.exitCode, 0) << png.output;
  EXPECT_EQ(readFile(dir / "a.png").substr(1, 3), "PNG");
  const CommandResult bmp = phongIn(dir.path(), "render --size 64x48 -o a.bmp");
  EXPECT_EQ(bmp.exitCode, 1);
  EXPECT_TRUE(bmp.has("names no format phong writes: a picture is .png or .jpg")) << bmp.output;
  EXPECT_FALSE(fs::exists(dir / "a.bmp"));
}

TEST(FirstCommands, PhongAloneListsTheCommands) {
  const CommandResult r = runCommand(shellQuote(PHONG_BINARY));
  EXPECT_EQ(r.exitCode, 1);
  for (const char* cmd : {"check", "render", "view", "bench", "share", "set", "convert"})
    EXPECT_TRUE(r.lineHas({std::string("  ") + cmd + " "})) << cmd << "\n" << r.output;
  const CommandResult v = runCommand(shellQuote(PHONG_BINARY) + " --version");
  EXPECT_EQ(v.exitCode, 0);
  EXPECT_TRUE(v.has("phong 0.")) << v.output;
}

}  // namespace
}  // namespace phong
