// Running the phong binary (or any shell command) from a test.
#pragma once

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace phong::test {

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

}  // namespace phong::test
