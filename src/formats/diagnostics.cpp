#include "formats/diagnostics.h"

#include <algorithm>
#include <cstdio>

namespace phong {

std::string_view lineOf(std::string_view text, int line) {
  if (line < 1) return {};
  size_t pos = 0;
  for (int i = 1; i < line; ++i) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) return {};
    pos = nl + 1;
  }
  size_t end = text.find('\n', pos);
  std::string_view l =
      text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return l;
}

namespace {

// The length of the well-formed UTF-8 sequence of two or more bytes at text[i], or 0.
size_t utf8Sequence(std::string_view text, size_t i) {
  const auto at = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = at(i);
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (b >= 0xC2 && b <= 0xDF)
    n = 2;
  else if (b >= 0xE0 && b <= 0xEF)
    n = 3, lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
  else if (b >= 0xF0 && b <= 0xF4)
    n = 4, lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
  if (n == 0 || i + n > text.size()) return 0;
  if (at(i + 1) < lo || at(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (at(i + k) < 0x80 || at(i + k) > 0xBF) return 0;
  return n;
}

// Writes text[i...] to `out` as a terminal shows it (see Diagnostic::excerpt) and returns the
// number of source bytes taken; `columns` receives the screen columns written.
size_t showOne(std::string_view text, size_t i, std::string& out, int& columns) {
  const char c = text[i];
  if (c == '\t' || (c >= 32 && c < 127)) {
    out += c;
    columns = 1;
    return 1;
  }
  if (size_t n = utf8Sequence(text, i)) {
    out.append(text.substr(i, n));
    columns = 1;
    return n;
  }
  char hex[8];
  std::snprintf(hex, sizeof hex, "<%02X>", static_cast<unsigned>(static_cast<unsigned char>(c)));
  out += hex;
  columns = 4;
  return 1;
}

std::string shown(std::string_view text) {
  std::string out;
  int columns = 0;
  for (size_t i = 0; i < text.size();) i += showOne(text, i, out, columns);
  return out;
}

// A garbage token quoted in a message stays readable: a run of more than 120 non-blank
// characters keeps its first 60, and bytes that are not printable text are shown as <A5>.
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
  return shown(out);
}

}  // namespace

std::string_view SourceReporter::sourceLine(int line) {
  if (line < walkedLine_) walkedLine_ = 1, walkedStart_ = 0;
  for (; walkedLine_ < line; ++walkedLine_) {
    const size_t nl = text_.find('\n', walkedStart_);
    if (nl == std::string_view::npos) return {};
    walkedStart_ = nl + 1;
  }
  return lineOf(text_.substr(walkedStart_), 1);
}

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
    std::string_view src = sourceLine(line);
    // Binary garbage makes a useless excerpt: keep it printable. Long lines are cut to a window
    // around the column, marked with "...".
    constexpr size_t kWidth = 120;
    size_t from = 0;
    if (src.size() > kWidth && col > 80) {
      from = std::min(static_cast<size_t>(col) - 60, src.size() - kWidth + 3);
    }
    std::string clean = from ? "..." : "";
    const size_t first = static_cast<size_t>(std::max(col, 1) - 1);  // the caret's source byte
    const size_t last = first + static_cast<size_t>(std::max(length, 1));
    const size_t stop = std::min(src.size(), from + kWidth);
    int underline = 0;
    for (size_t i = from; i < stop;) {
      const size_t at = clean.size();
      int columns = 0;
      const size_t taken = showOne(src.substr(0, stop), i, clean, columns);
      if (d.caret == 0 && first >= i && first < i + taken) d.caret = static_cast<int>(at) + 1;
      if (i + taken > first && i < last) underline += columns;
      i += taken;
    }
    // Past the text (a missing item at the end of the line): just after it.
    if (d.caret == 0)
      d.caret = static_cast<int>(clean.size() + 1 + (first > stop ? first - stop : 0));
    if (col <= 0) d.caret = 0;
    d.underline = std::max(underline, 1);
    if (src.size() > stop) clean += "...";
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
      // One blank per screen column: a UTF-8 sequence's later bytes take none.
      auto screen = [](unsigned char c) { return (c & 0xC0) != 0x80; };
      const size_t caretAt = static_cast<size_t>(d.caret - 1);
      for (size_t i = 0; i < caretAt && i < d.excerpt.size(); ++i) {
        const char c = d.excerpt[i];
        if (c == '\t')
          out += '\t';
        else if (screen(static_cast<unsigned char>(c)))
          out += ' ';
      }
      out += '^';
      // The underline stops at the end of the excerpt (a long line is cut to a window).
      int room = -1;
      for (size_t i = caretAt; i < d.excerpt.size(); ++i)
        room += screen(static_cast<unsigned char>(d.excerpt[i])) ? 1 : 0;
      const int tildes = std::min((d.underline > 0 ? d.underline : d.length) - 1, room);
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
