// The catalogue of malformed inputs, tests/bad/NN-name/: `phong check SM.txt` run inside each
// folder must exit with status 2 (bad input: no crash, no sanitizer report), print expect.txt's
// first line as its first error, print every "+ " line of expect.txt somewhere, and finish fast.
// A folder may hold args.txt: extra arguments for the command line (e.g. --rm missing.txt).
#include <gtest/gtest.h>

#include "support.h"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr double kMaxSeconds = 20.0;
constexpr size_t kMinCases = 45;

fs::path catalogue() { return fs::path(PHONG_SOURCE_DIR) / "tests" / "bad"; }

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(catalogue(), ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory()) names.push_back(it->path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

using phong::test::shellQuote;

phong::test::CommandResult runCheck(const fs::path& dir, const std::string& extraArgs) {
  // `timeout` kills a real hang well after the limit the test asserts, so the suite ends.
  return phong::test::runCommand("cd " + shellQuote(dir.string()) + " && timeout -k 5 60 " +
                                 shellQuote(PHONG_BINARY) + " check SM.txt " + extraArgs);
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class Bad : public testing::TestWithParam<std::string> {};

TEST_P(Bad, RejectedWithTheExpectedError) {
  const fs::path dir = catalogue() / GetParam();
  ASSERT_TRUE(fs::is_regular_file(dir / "expect.txt")) << dir << " has no expect.txt";
  const std::vector<std::string> expect = linesOf(readText(dir / "expect.txt"));
  ASSERT_FALSE(expect.empty()) << dir / "expect.txt" << " is empty";

  std::string extra;
  if (fs::is_regular_file(dir / "args.txt"))
    for (const std::string& line : linesOf(readText(dir / "args.txt"))) extra += line + " ";

  const phong::test::CommandResult r = runCheck(dir, extra);
  SCOPED_TRACE("phong check SM.txt " + extra + "in " + dir.string() + ":\n" + r.output);
  ASSERT_NE(r.exitCode, -1) << "could not run " << PHONG_BINARY;
  ASSERT_FALSE(r.signalled) << "killed by signal " << r.exitCode - 128;
  EXPECT_EQ(r.exitCode, 2) << "expected exit status 2 (bad input)";
  EXPECT_LT(r.seconds, kMaxSeconds) << "took " << r.seconds << " s";
  EXPECT_EQ(r.output.find("Sanitizer"), std::string::npos);
  EXPECT_EQ(r.output.find("runtime error:"), std::string::npos);

  std::string firstError;
  for (const std::string& line : linesOf(r.output))
    if (line.find(": error: ") != std::string::npos) {
      firstError = line;
      break;
    }
  EXPECT_EQ(firstError, expect[0]);
  for (size_t i = 1; i < expect.size(); ++i) {
    if (expect[i].empty()) continue;
    ASSERT_TRUE(expect[i].starts_with("+ ")) << "expect.txt line " << i + 1 << ": " << expect[i];
    EXPECT_NE(r.output.find(expect[i].substr(2)), std::string::npos)
        << "missing from the output: " << expect[i].substr(2);
  }
}

INSTANTIATE_TEST_SUITE_P(, Bad, testing::ValuesIn(caseNames()), testName);

TEST(BadCatalogue, HasAtLeast45Cases) {
  const std::vector<std::string> names = caseNames();
  EXPECT_GE(names.size(), kMinCases) << "cases in " << catalogue();
  for (const std::string& n : names)
    EXPECT_TRUE(fs::is_regular_file(catalogue() / n / "expect.txt")) << n << " has no expect.txt";
}

}  // namespace
