// The conformance corpus rendered: each loadable entry through `phong render --stats`, run as
// corpus/README.md says, and every object must show pixels, or be listed below with the reason
// it is legitimately hidden from the author's camera.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>

#include "support.h"

namespace {
namespace fs = std::filesystem;

struct ObjectLine {
  long pixels = -1;
  std::string rest;  // after "N pixels": the share, or why there are none
  std::string line;
};

// `phong render <args> --stats` from the entry's folder; the stats lines by object id.
std::map<int, ObjectLine> renderStats(const std::string& entry, const std::string& args,
                                      const fs::path& png, std::string& output, int& exitCode) {
  const fs::path dir = fs::path(PHONG_CORPUS_DIR) / entry;
  const phong::test::CommandResult r =
      phong::test::runCommand("cd " + phong::test::shellQuote(dir.string()) + " && " +
                              phong::test::shellQuote(PHONG_BINARY) + " render " + args + " -o " +
                              phong::test::shellQuote(png.string()) + " --stats");
  output = r.output;
  exitCode = r.exitCode;
  static const std::regex objectLine(R"(^  object (?:[A-Za-z_]+ )?(\d+)\b.*\): (\d+) pixels(.*)$)");
  std::map<int, ObjectLine> out;
  for (size_t from = 0; from < output.size();) {
    size_t end = output.find('\n', from);
    if (end == std::string::npos) end = output.size();
    const std::string line = output.substr(from, end - from);
    from = end + 1;
    std::smatch m;
    if (std::regex_match(line, m, objectLine)) out[std::stoi(m[1])] = {std::stol(m[2]), m[3], line};
  }
  return out;
}

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() /
         ("phong_corpus_render_" + std::to_string(::getpid()) + "_" + name);
}

// An object hidden from the author's camera, and why (what the original program showed).
struct Hidden {
  const char* reason;  // as --stats words it
  const char* why;
};

// Renders `entry` and checks each of `objects` objects: pixels > 0, or hidden as `hidden` says.
void expectObjects(const std::string& entry, const std::string& args, int objects,
                   const std::map<int, Hidden>& hidden = {}) {
  const fs::path png = tempPath(entry + ".png");
  std::string output;
  int exitCode = -1;
  const std::map<int, ObjectLine> stats = renderStats(entry, args, png, output, exitCode);
  ASSERT_EQ(exitCode, 0) << output;
  EXPECT_TRUE(fs::file_size(png) > 0) << output;
  EXPECT_EQ(static_cast<int>(stats.size()), objects) << output;
  for (const auto& [id, s] : stats) {
    auto h = hidden.find(id);
    if (h == hidden.end()) {
      EXPECT_GT(s.pixels, 0) << entry << ": object " << id << " shows nothing: " << s.line;
      continue;
    }
    std::printf("note: %s object %d is hidden from the author's camera: %s\n", entry.c_str(), id,
                h->second.why);
    EXPECT_EQ(s.pixels, 0) << entry << ": object " << id << " was expected hidden ("
                           << h->second.why << "): " << s.line;
    EXPECT_NE(s.rest.find(h->second.reason), std::string::npos)
        << entry << ": object " << id << " expected '" << h->second.reason << "': " << s.line;
  }
  std::error_code ec;
  fs::remove(png, ec);
}

TEST(CorpusRender, Precision19GameGL) {
  REQUIRE_CORPUS("precision19__Game-GL");
  expectObjects("precision19__Game-GL",
                "TrainingFramework/Managers/SM.txt --rm TrainingFramework/Managers/RM.txt", 5);
}

TEST(CorpusRender, Precision19Kien3DTraining) {
  REQUIRE_CORPUS("precision19__Kien_3D_Training");
  expectObjects("precision19__Kien_3D_Training",
                "Resources/SM.txt --rm Resources/RM.txt --base ResourcesPacket", 4);
}

// SM.txt's `POS 0.0 0.7 0.7` (with no TARGET, so the camera looks at the default target
// (0, 1, 0), up and away) shows only the sky and the terrain's edge. The original program never
// read POS: its camera stood at (0, 0.1, 0.5) looking along -Z.
constexpr const char* kNhanCamera =
    "SM.txt's camera (POS 0.0 0.7 0.7, no TARGET) looks up past it; the original program ignored "
    "POS and looked along -Z from (0, 0.1, 0.5)";

TEST(CorpusRender, Nhan1989SimpleOpenGLESFramework) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  const Hidden outside{"outside the view", kNhanCamera};
  expectObjects("Nhan1989__SimpleOpenGLESFramework", "Resources/SM.txt --rm Resources/RM.txt", 7,
                {{0, outside}, {2, outside}, {3, outside}, {5, outside}, {6, outside}});
}

TEST(CorpusRender, Nhan1989FromTheOriginalProgramsCamera) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  // The entry's SM.txt with the camera the original program used (SM.txt holds ids, no paths).
  const fs::path entry = fs::path(PHONG_CORPUS_DIR) / "Nhan1989__SimpleOpenGLESFramework";
  std::ifstream in(entry / "Resources/SM.txt", std::ios::binary);
  std::string sm{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string pos = "POS 0.0 0.7 0.7";
  ASSERT_NE(sm.find(pos), std::string::npos) << "the entry's camera line changed";
  sm.replace(sm.find(pos), pos.size(), "POS 0.0 0.1 0.5\nTARGET 0.0 0.1 -0.5");
  const fs::path copy = tempPath("nhan_SM.txt");
  std::ofstream(copy, std::ios::binary) << sm;
  expectObjects(
      "Nhan1989__SimpleOpenGLESFramework",
      phong::test::shellQuote(copy.string()) + " --rm Resources/RM.txt", 7,
      {{2,
        {"outside the view",
         "the fire (x = -0.3, scale 0.004) lies past the left edge of the original camera's view "
         "at t = 0"}}});
  std::error_code ec;
  fs::remove(copy, ec);
}

}  // namespace
