// Progress of render --frames and bench: an updating bar on a terminal (a pseudo-terminal here),
// a plain line per frame on a pipe, nothing with --quiet.
#include "app/progress.h"

#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

#include "support.h"

namespace {

using phong::test::CommandResult;
using phong::test::runCommand;
using phong::test::shellQuote;
using phong::test::TempDir;

// `phong args` with its stdout and stderr on a pseudo-terminal; what it wrote there.
CommandResult runOnTerminal(const std::vector<std::string>& args) {
  CommandResult r;
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) {
    r.output = "forkpty failed";
    return r;
  }
  if (pid == 0) {
    std::vector<char*> argv;
    std::string binary = PHONG_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    alarm(120);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  char buf[4096];
  while (true) {
    const ssize_t n = read(master, buf, sizeof buf);
    if (n > 0)
      r.output.append(buf, static_cast<size_t>(n));
    else if (n < 0 && errno == EINTR)
      continue;
    else
      break;  // EIO once the child has closed its side
  }
  close(master);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

TEST(Progress, BarShowsDoneRateAndTimeLeft) {
  EXPECT_EQ(phong::Progress::barText(0, 10, 0.0, "frames"),
            "[........................] 0/10 frames");
  EXPECT_EQ(phong::Progress::barText(5, 10, 2.0, "frames"),
            "[############............] 5/10 frames, 2.5 frames/s, 2 s left");
  EXPECT_EQ(phong::Progress::barText(60, 300, 30.0, "frames"),
            "[####....................] 60/300 frames, 2.0 frames/s, 2 min 00 s left");
}

TEST(Progress, RenderOnATerminalDrawsOneUpdatingLine) {
  TempDir dir;
  const CommandResult r = runOnTerminal(
      {"render", "--frames", "0:0.5:0.1", "--size", "64x48", "-o", (dir / "f_%02d.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\r["), std::string::npos) << "redrawn in place\n" << r.output;
  EXPECT_NE(r.output.find("6/6 frames, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" frames/s, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" left"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("frame 0/6"), std::string::npos) << "no plain lines on a terminal\n"
                                                           << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "f_05.png"));
}

TEST(Progress, RenderOnAPipeWritesAPlainLinePerFrameInOrder) {
  TempDir dir;
  const std::string out = (dir / "clip.mp4").string();
  const CommandResult r = runCommand(
      shellQuote(PHONG_BINARY) + " render --frames 0:0.5:0.1 --size 64x48 -o " + shellQuote(out));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  std::string expected;
  for (int i = 0; i < 6; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "frame %d/6 t=%.2f -> ", i, 0.1 * i);
    expected += line + out + "\n";
  }
  EXPECT_EQ(r.output, expected);
}

TEST(Progress, QuietPrintsNothing) {
  TempDir dir;
  const CommandResult r = runOnTerminal({"render", "--frames", "0:0.2:0.1", "--size", "64x48",
                                         "--quiet", "-o", (dir / "clip.gif").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, "");
  const CommandResult piped =
      runCommand(shellQuote(PHONG_BINARY) + " render --frames 0:0.2:0.1 --size 64x48 --quiet -o " +
                 shellQuote((dir / "f%d.png").string()));
  ASSERT_EQ(piped.exitCode, 0) << piped.output;
  EXPECT_EQ(piped.output, "");
}

TEST(Progress, BenchShowsTheBarOnATerminalOnly) {
  const CommandResult tty = runOnTerminal({"bench", "--frames", "3", "--size", "48x36"});
  ASSERT_EQ(tty.exitCode, 0) << tty.output;
  EXPECT_NE(tty.output.find("6/6 frames, "), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find(" left"), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find("lit / unlit"), std::string::npos) << tty.output;
  const CommandResult piped =
      runCommand(shellQuote(PHONG_BINARY) + " bench --frames 3 --size 48x36");
  ASSERT_EQ(piped.exitCode, 0) << piped.output;
  EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
  EXPECT_EQ(piped.output.find("frames/s"), std::string::npos) << piped.output;
  const CommandResult quiet =
      runOnTerminal({"bench", "--frames", "3", "--size", "48x36", "--quiet"});
  ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("frames/s"), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("lit / unlit"), std::string::npos) << quiet.output;
}

}  // namespace
