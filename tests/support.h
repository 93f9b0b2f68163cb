// Helpers shared by the tests: running a command, files in a temporary folder, parser checks.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"

namespace phong::test {

// ---- Running the phong binary (or any shell command) ------------------------------------

struct CommandResult {
  int exitCode = -1;  // the exit status, or 128 + the signal that ended it; -1: could not run
  bool signalled = false;
  std::string output;  // stdout and stderr together
  double seconds = 0;

  bool has(const std::string& s) const { return output.find(s) != std::string::npos; }
  // One line of the output holding every one of `words`.
  bool lineHas(const std::vector<std::string>& words) const {
    for (size_t from = 0; from < output.size();) {
      size_t end = output.find('\n', from);
      if (end == std::string::npos) end = output.size();
      const std::string_view line(output.data() + from, end - from);
      bool all = true;
      for (const std::string& w : words) all &= line.find(w) != std::string_view::npos;
      if (all) return true;
      from = end + 1;
    }
    return false;
  }
};

inline std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) {
    r.output = "popen failed for: " + command;
    return r;
  }
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.signalled = WIFSIGNALED(status);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (r.signalled ? WTERMSIG(status) : 0);
  return r;
}

// `phong <args>` run from the corpus entry's own folder.
inline CommandResult runPhongInCorpus(const std::string& entry, const std::string& args) {
  const std::filesystem::path dir = std::filesystem::path(PHONG_CORPUS_DIR) / entry;
  return runCommand("cd " + shellQuote(dir.string()) + " && " + shellQuote(PHONG_BINARY) + " " +
                    args);
}

// A standalone clone has no corpus: skip, unless this is CI, where a missing corpus is a failure.
// A corpus without one of its entries is broken: a failure.
#define REQUIRE_CORPUS(entry)                                                                 \
  do {                                                                                        \
    const std::filesystem::path corpus_(PHONG_CORPUS_DIR);                                    \
    if (!std::filesystem::is_directory(corpus_)) {                                            \
      if (std::getenv("CI")) FAIL() << "CI is set but the corpus is missing: " << corpus_;    \
      std::printf("note: no corpus at %s (a standalone clone): skipping\n", corpus_.c_str()); \
      GTEST_SKIP() << "no corpus at " << corpus_;                                             \
    }                                                                                         \
    ASSERT_TRUE(std::filesystem::is_directory(corpus_ / (entry)))                             \
        << "corpus entry missing: " << (entry);                                               \
  } while (false)

// ---- Files ------------------------------------------------------------------------------

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

inline void writeImage(const std::filesystem::path& path, const Image& image, bool rle = false) {
  writeBytes(path, writeTga(image, rle));
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `text` with `from`, which must be there once, replaced by `to`.
inline std::string replacedOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The default scene (scenes/tarea10) copied into `dir`; its SM.txt's text.
inline std::string copyDefaultScene(const std::filesystem::path& dir) {
  std::filesystem::copy(std::filesystem::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10", dir,
                        std::filesystem::copy_options::recursive);
  return readFile(dir / "SM.txt");
}

// A folder of its own per test (ctest runs tests in parallel processes), removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    static int made = 0;  // a test may hold more than one
    path_ = std::filesystem::temp_directory_path() /
            ("phong_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(made++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

 private:
  std::filesystem::path path_;
};

// ---- Parser checks ----------------------------------------------------------------------
// For a parse result `p` with `p.diags` and the file name it was parsed as, `Parsed::kFile`.

// No errors and no warnings.
template <class Parsed>
void expectClean(const Parsed& p) {
  EXPECT_EQ(p.diags.errorCount(), 0u) << format(p.diags);
  EXPECT_EQ(p.diags.warningCount(), 0u) << format(p.diags);
}

// No errors and exactly one warning, on `line`, holding every one of `words`.
template <class Parsed>
void expectOneWarning(const Parsed& p, int line, const std::vector<std::string>& words) {
  EXPECT_EQ(p.diags.errorCount(), 0u) << format(p.diags);
  ASSERT_EQ(p.diags.warningCount(), 1u) << format(p.diags);
  for (const Diagnostic& d : p.diags.items()) {
    if (d.severity != Severity::Warning) continue;
    EXPECT_EQ(d.file, Parsed::kFile);
    EXPECT_EQ(d.line, line) << format(d);
    for (const std::string& w : words)
      EXPECT_NE(d.message.find(w), std::string::npos) << "'" << w << "' not in: " << d.message;
  }
}

// At least one error, the first on `line`, holding every one of `words`.
template <class Parsed>
void expectError(const Parsed& p, int line, const std::vector<std::string>& words) {
  ASSERT_GE(p.diags.errorCount(), 1u) << format(p.diags);
  for (const Diagnostic& d : p.diags.items()) {
    if (d.severity != Severity::Error) continue;
    EXPECT_EQ(d.line, line) << format(d);
    for (const std::string& w : words)
      EXPECT_NE(d.message.find(w), std::string::npos) << "'" << w << "' not in: " << d.message;
    return;
  }
}

}  // namespace phong::test
