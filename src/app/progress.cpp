#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace phong {

namespace {

constexpr int kBarWidth = 24;
constexpr double kRedrawSeconds = 0.1;

std::string duration(double seconds) {
  char text[32];
  if (seconds < 60)
    std::snprintf(text, sizeof text, "%.0f s", std::ceil(seconds));
  else
    std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(seconds) / 60,
                  static_cast<int>(seconds) % 60);
  return text;
}

}  // namespace

ProgressStyle progressStyleFor(FILE* out, bool quiet) {
  if (quiet) return ProgressStyle::Quiet;
  return isatty(fileno(out)) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

Progress::Progress(ProgressStyle style, int total, FILE* out, std::string unit,
                   std::function<std::string(int)> line)
    : style_(style), total_(total), out_(out), unit_(std::move(unit)), line_(std::move(line)) {}

std::string Progress::barText(int done, int total, double seconds, const std::string& unit) {
  const double fraction = total > 0 ? std::clamp(double(done) / total, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar = "[" + std::string(static_cast<size_t>(filled), '#') +
                    std::string(static_cast<size_t>(kBarWidth - filled), '.') + "]";
  char text[160];
  if (done > 0 && seconds > 0) {
    const double rate = done / seconds;
    std::snprintf(text, sizeof text, "%s %d/%d %s, %.1f %s/s, %s left", bar.c_str(), done, total,
                  unit.c_str(), rate, unit.c_str(), duration((total - done) / rate).c_str());
  } else {
    std::snprintf(text, sizeof text, "%s %d/%d %s", bar.c_str(), done, total, unit.c_str());
  }
  return text;
}

void Progress::drawBar(bool force) {
  const Clock::time_point now = Clock::now();
  if (!force && drawn_ && now - lastDraw_ < std::chrono::duration<double>(kRedrawSeconds)) return;
  lastDraw_ = now;
  drawn_ = true;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  // \r back to the line's start, \33[K clears what a longer line left.
  std::fprintf(out_, "\r%s\33[K", barText(done_, total_, seconds, unit_).c_str());
  std::fflush(out_);
}

void Progress::done(int index) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (style_ == ProgressStyle::Bar) {
    drawBar(done_ == total_);
  } else if (style_ == ProgressStyle::Lines && line_) {
    waiting_.insert(index);
    for (auto it = waiting_.begin(); it != waiting_.end() && *it == nextLine_;
         it = waiting_.erase(it), ++nextLine_)
      std::fprintf(out_, "%s\n", line_(*it).c_str());
    std::fflush(out_);
  }
}

void Progress::finish(bool keep) {
  std::lock_guard lock(mutex_);
  if (style_ != ProgressStyle::Bar || !drawn_) return;
  if (keep) {
    drawBar(true);
    std::fputs("\n", out_);
  } else {
    std::fputs("\r\33[K", out_);
  }
  std::fflush(out_);
}

}  // namespace phong
