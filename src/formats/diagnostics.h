// Compiler-style diagnostics: "file:line:col: error: message", the source line and a caret.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace phong {

enum class Severity { Error, Warning, Note };

// One message about one place. line 0 means "the file as a whole"; col 0 means "the whole line".
struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;
  int line = 0;
  int col = 0;
  int length = 1;  // characters the caret underlines
  std::string message;
  // The source line (or a window of a long one), without its line ending, as a terminal shows
  // it: bytes that are neither printable ASCII, a tab nor part of well-formed UTF-8 are written
  // as clang writes them, <A5>.
  std::string excerpt;
  int caret = 0;      // 1-based byte of the excerpt where `col` starts (0: no caret)
  int underline = 0;  // columns the caret and its tildes cover on screen (0: `length`)
};

// Every message of a load, in the order found.
class Diagnostics {
 public:
  void add(Diagnostic d) {
    errors_ += d.severity == Severity::Error;
    warnings_ += d.severity == Severity::Warning;
    items_.push_back(std::move(d));
  }
  const std::vector<Diagnostic>& items() const { return items_; }
  size_t errorCount() const { return errors_; }
  size_t warningCount() const { return warnings_; }
  bool hasErrors() const { return errorCount() > 0; }
  // Messages at or past this many are dropped: a garbage file stays readable.
  static constexpr size_t kMaxErrors = 50;

 private:
  std::vector<Diagnostic> items_;
  size_t errors_ = 0, warnings_ = 0;
};

// Reports against one text file, filling in its name and source lines.
class SourceReporter {
 public:
  SourceReporter(Diagnostics& sink, std::string file, std::string_view text)
      : sink_(sink), file_(std::move(file)), text_(text) {}

  void error(int line, int col, int length, std::string message);
  void warning(int line, int col, int length, std::string message);
  void note(int line, int col, int length, std::string message);
  // Without a place: about the file as a whole.
  void error(std::string message) { error(0, 0, 0, std::move(message)); }
  void warning(std::string message) { warning(0, 0, 0, std::move(message)); }
  void note(std::string message) { note(0, 0, 0, std::move(message)); }

  const std::string& file() const { return file_; }
  Diagnostics& sink() { return sink_; }
  bool tooManyErrors() const { return sink_.errorCount() >= Diagnostics::kMaxErrors; }

 private:
  void report(Severity s, int line, int col, int length, std::string message);
  // lineOf, walking on from the line asked for last (messages mostly come in line order).
  std::string_view sourceLine(int line);
  Diagnostics& sink_;
  std::string file_;
  std::string_view text_;
  int walkedLine_ = 1;  // the line starting at walkedStart_
  size_t walkedStart_ = 0;
};

// The text of line `line` (1-based), without its line ending; empty when out of range.
std::string_view lineOf(std::string_view text, int line);

// "file:line:col: error: message\n  14 | source\n     |    ^~~\n"
std::string format(const Diagnostic& d);
std::string format(const Diagnostics& ds);

}  // namespace phong
