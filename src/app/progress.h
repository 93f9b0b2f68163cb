// Progress of long work: an updating line on a terminal, a plain line per item on a pipe or file.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <set>
#include <string>

namespace phong {

enum class ProgressStyle {
  Bar,    // one line redrawn in place: done / total, per second, time left
  Lines,  // a plain line per item, in order
  Quiet,  // nothing
};

// Bar on a terminal, Lines elsewhere, Quiet when asked.
ProgressStyle progressStyleFor(FILE* out, bool quiet);

class Progress {
 public:
  // `line(i)` is item i's plain line (without its newline), for Lines; `unit` names the items.
  Progress(ProgressStyle style, int total, FILE* out, std::string unit,
           std::function<std::string(int)> line = {});

  // Item `index` is done; callable from any thread. Lines come out in index order.
  void done(int index);
  // Ends the bar's line, left as it stands (`keep`) or cleared for what is printed next.
  void finish(bool keep = true);

  // The bar's text after `done` of `total` in `seconds`, for tests.
  static std::string barText(int done, int total, double seconds, const std::string& unit);

 private:
  using Clock = std::chrono::steady_clock;
  void drawBar(bool force);

  ProgressStyle style_;
  int total_;
  FILE* out_;
  std::string unit_;
  std::function<std::string(int)> line_;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now(), lastDraw_{};
  int done_ = 0, nextLine_ = 0;
  std::set<int> waiting_;  // items done before those in front of them
  bool drawn_ = false;
};

}  // namespace phong
