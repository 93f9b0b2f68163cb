#include "formats/diagnostics.h"

#include <algorithm>

namespace phong {

size_t Diagnostics::errorCount() const {
  return static_cast<size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Error;
  }));
}

size_t Diagnostics::warningCount() const {
  return static_cast<size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Warning;
  }));
}

std::string_view lineOf(std::string_view text, int line) {
  if (line < 1) return {};
  size_t pos = 0;
  for (int i = 1; i < line; ++i) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) return {};
    pos = nl + 1;
  }
  size_t end = text.find('\n', pos);
  std::string_view l = text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return l;
}

namespace {

// A garbage token quoted in a message stays readable: a run of more than 120 non-blank
// characters keeps its first 60, and bytes that are not printable become '?'.
std::string tidy(std::string_view m) {
  constexpr size_t kLongRun = 120, kKept = 60;
  std::string out;
  size_t i = 0;
  while (i < m.size()) {
    size_t j = m.find(' ', i);
    if (j == std::string_view::npos) j = m.size();
    std::string_view run = m.substr(i, j - i);
    if (run.size() > kLongRun) {
      const bool open = run.front() == '\'', close = run.back() == '\'';
      out += run.substr(0, kKept);
      out += "...";
      if (close) out += '\'';
      out += " (" + std::to_string(run.size() - open - close) + " characters)";
    } else {
      out += run;
    }
    if (j < m.size()) out += ' ';
    i = j + 1;
  }
  for (char& c : out)
    if ((c >= 0 && c < 32 && c != '\t') || c == 127) c = '?';
  return out;
}

}  // namespace

void SourceReporter::report(Severity s, int line, int col, int length, std::string message) {
  if (s == Severity::Error && tooManyErrors()) return;
  Diagnostic d;
  d.severity = s;
  d.file = file_;
  d.line = line;
  d.col = col;
  d.length = length;
  d.message = tidy(message);
  if (line > 0) {
    std::string_view src = lineOf(text_, line);
    // Binary garbage makes a useless excerpt: keep it printable. Long lines are cut to a window around the column, marked with "...".
    constexpr size_t kWidth = 120;
    size_t from = 0;
    if (src.size() > kWidth && col > 80) {
      from = std::min(static_cast<size_t>(col) - 60, src.size() - kWidth + 3);
    }
    d.caret = col - static_cast<int>(from) + (from ? 3 : 0);
    std::string clean = from ? "..." : "";
    for (char c : src.substr(from, kWidth)) clean += (c == '\t' || (c >= 32 && c < 127)) ? c : '?';
    if (src.size() > from + kWidth) clean += "...";
    d.excerpt = std::move(clean);
  }
  sink_.add(std::move(d));
  if (s == Severity::Error && tooManyErrors()) {
    Diagnostic stop;
    stop.severity = Severity::Note;
    stop.file = file_;
    stop.message = "too many errors: stopped after " + std::to_string(Diagnostics::kMaxErrors) +
                   "; fix these and check again";
    sink_.add(std::move(stop));
  }
}

void SourceReporter::error(int line, int col, int length, std::string message) {
  report(Severity::Error, line, col, length, std::move(message));
}
void SourceReporter::warning(int line, int col, int length, std::string message) {
  report(Severity::Warning, line, col, length, std::move(message));
}
void SourceReporter::note(int line, int col, int length, std::string message) {
  report(Severity::Note, line, col, length, std::move(message));
}

std::string format(const Diagnostic& d) {
  static constexpr const char* kNames[] = {"error", "warning", "note"};
  std::string out = d.file;
  if (d.line > 0) {
    out += ':' + std::to_string(d.line);
    if (d.col > 0) out += ':' + std::to_string(d.col);
  }
  out += ": ";
  out += kNames[static_cast<int>(d.severity)];
  out += ": " + d.message + '\n';
  if (d.line > 0 && !d.excerpt.empty()) {
    std::string num = std::to_string(d.line);
    out += ' ' + num + " | " + d.excerpt + '\n';
    if (d.caret > 0) {
      out += ' ' + std::string(num.size(), ' ') + " | ";
      for (int i = 1; i < d.caret && i <= static_cast<int>(d.excerpt.size()); ++i)
        out += d.excerpt[static_cast<size_t>(i - 1)] == '\t' ? '\t' : ' ';
      out += '^';
      // The underline stops at the end of the excerpt (a long line is cut to a window).
      const int room = static_cast<int>(d.excerpt.size()) - d.caret;
      const int tildes = std::min(d.length - 1, room);
      if (tildes > 0) out += std::string(static_cast<size_t>(tildes), '~');
      out += '\n';
    }
  }
  return out;
}

std::string format(const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds.items()) out += format(d);
  return out;
}

}  // namespace phong
