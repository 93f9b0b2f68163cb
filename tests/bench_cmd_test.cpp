// `phong bench`: its report on the default scene, and the exit codes of bad scenes and options.
// No test here asserts a speed; only that each number is there, positive and consistent.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "support.h"

namespace {

namespace fs = std::filesystem;
using phong::test::CommandResult;
using phong::test::runCommand;
using phong::test::shellQuote;

CommandResult runBench(const std::string& args) {
  return runCommand("timeout -k 5 240 " + shellQuote(PHONG_BINARY) + " bench " + args);
}

// The numbers of the first line of `output` matching `pattern`, one per group; nothing when no
// line matches.
std::optional<std::vector<double>> numbers(const std::string& output, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(pattern))) return std::nullopt;
  std::vector<double> out;
  for (size_t i = 1; i < m.size(); ++i) out.push_back(std::stod(m[i].str()));
  return out;
}

const std::string kNum = "([0-9]+(?:\\.[0-9]+)?)";

TEST(BenchCommand, ReportsLoadRendererAndFrameTimesOfTheDefaultScene) {
  const CommandResult r = runBench("--frames 3 --size 96x72");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_TRUE(r.lineHas({"scene ", "tarea10", "SM.txt, 96x72, 3 frames at t = 0"})) << r.output;

  const auto load = numbers(r.output, "load: " + kNum + " ms \\(files read, parsed, resolved\\)");
  const auto renderer =
      numbers(r.output, "renderer: " + kNum + " ms \\(uploads, shader compiles\\)");
  const auto first =
      numbers(r.output, "first frame: " + kNum + " ms \\(the driver's compiles at first draw\\)");
  const auto frame = numbers(
      r.output, "frame: median " + kNum + " ms \\(" + kNum + " fps\\), fastest " + kNum + " ms");
  const auto unlit =
      numbers(r.output, "unlit baseline: median " + kNum + " ms; lit / unlit " + kNum + "x");
  ASSERT_TRUE(load && renderer && first && frame && unlit) << r.output;
  for (const auto* values : {&*load, &*renderer, &*first, &*frame, &*unlit})
    for (double v : *values) EXPECT_GT(v, 0.0) << r.output;

  const double median = (*frame)[0], fps = (*frame)[1], fastest = (*frame)[2];
  EXPECT_LE(fastest, median) << r.output;
  EXPECT_NEAR(fps, 1000.0 / median, 0.02 * fps) << "fps is 1000 / the median frame\n" << r.output;
  const double unlitMedian = (*unlit)[0], ratio = (*unlit)[1];
  EXPECT_NEAR(ratio, median / unlitMedian, 0.02 * ratio + 0.01)
      << "the ratio is the lit median over the unlit one\n"
      << r.output;
}

TEST(BenchCommand, NamesTheSceneSizeFramesAndMomentItWasAskedFor) {
  const fs::path sm = fs::path(PHONG_SOURCE_DIR) / "scenes/tarea10/SM.txt";
  const CommandResult r = runBench(shellQuote(sm.string()) + " --frames 1 --size 40x30 --time 1.5");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.lineHas({"scene " + sm.string() + ", 40x30, 1 frame at t = 1.5"})) << r.output;
}

TEST(BenchCommand, AMalformedSceneExits2WithItsDiagnostic) {
  const fs::path dir = fs::path(PHONG_SOURCE_DIR) / "tests/bad/02-sm-truncated";
  std::string expected = phong::test::readFile(dir / "expect.txt");
  while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
    expected.pop_back();
  ASSERT_FALSE(expected.empty());
  const CommandResult r = runCommand("cd " + shellQuote(dir.string()) + " && timeout -k 5 60 " +
                                     shellQuote(PHONG_BINARY) + " bench SM.txt --frames 1");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(r.has(expected)) << "expected '" << expected << "' in:\n" << r.output;
  EXPECT_TRUE(r.has("phong bench: the scene is not valid")) << r.output;
  EXPECT_FALSE(r.has("frame: median")) << r.output;
}

TEST(BenchCommand, BadOptionsExit1WithAMessage) {
  struct Case {
    std::string args, words;
  };
  for (const Case& c : std::vector<Case>{{"--frames 0", "bad --frames 0"},
                                         {"--frames -3", "bad --frames -3"},
                                         {"--frames many", "--frames"},
                                         {"--size 0x10", "bad --size '0x10'"},
                                         {"--size wide", "bad --size 'wide'"},
                                         {"--angles grad", "expected auto, deg or rad"}}) {
    SCOPED_TRACE(c.args);
    const CommandResult r = runBench(c.args);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(r.has(c.words)) << r.output;
    EXPECT_FALSE(r.has("frame: median")) << r.output;
  }
}

}  // namespace
