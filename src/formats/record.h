// Reading the arguments of one "KEYWORD args..." statement, with precise messages.
#pragma once

#include <optional>
#include <string>

#include <glm/vec4.hpp>

#include "formats/text.h"

namespace phong {

// Where something was written, for messages that point back at it.
struct Place {
  int line = 0;
  int col = 0;
  int length = 1;
};

struct IdRef {
  int id = 0;
  Place place;
};

// Reads the arguments after the keyword of one line: tokens[keyword], or tokens[first..last]
// for a key written in several words ("no passes: 2").
class Args {
 public:
  Args(const Line& line, size_t keyword, SourceReporter& report)
      : Args(line, keyword, keyword, report) {}
  Args(const Line& line, size_t first, size_t last, SourceReporter& report)
      : line_(line),
        keyword_(first == last ? line.tokens[first]
                               : Token{line.span(first, last), line.tokens[first].col, false}),
        next_(last + 1),
        report_(report) {}

  bool atEnd() const { return next_ >= line_.tokens.size(); }
  size_t position() const { return next_; }
  const Token* peek() const { return atEnd() ? nullptr : &line_.tokens[next_]; }
  const Token& keyword() const { return keyword_; }
  const Line& line() const { return line_; }
  SourceReporter& report() const { return report_; }
  Place placeOf(const Token& t) const { return {line_.number, t.col, t.width()}; }
  Place keywordPlace() const { return placeOf(keyword_); }

  // Each reports and returns nothing when the argument is missing or malformed.
  std::optional<std::string_view> word(const char* what);
  std::optional<long long> integer(const char* what);
  std::optional<IdRef> id(const char* what = "an ID");
  std::optional<float> number(const char* what);
  // min..max numbers (components beyond those given keep `fallback`'s).
  std::optional<glm::vec4> vector(int min, int max, const char* what, glm::vec4 fallback = {});
  // The rest of the line as written (a path that may hold blanks), or up to the token k for
  // which `stop(k)` is true.
  template <class Stop>
  std::optional<std::string> path(const char* what, Stop stop);
  // Reports anything left on the line.
  bool end();
  void skipToEnd() { next_ = line_.tokens.size(); }

  void missing(const char* what);

 private:
  const Line& line_;
  Token keyword_;
  size_t next_;
  SourceReporter& report_;
};

template <class Stop>
std::optional<std::string> Args::path(const char* what, Stop stop) {
  if (atEnd()) {
    missing(what);
    return std::nullopt;
  }
  const Token& first = line_.tokens[next_];
  if (first.quoted) {
    ++next_;
    return std::string(first.text);
  }
  size_t last = next_;
  while (last + 1 < line_.tokens.size() && !line_.tokens[last + 1].quoted && !stop(last + 1))
    ++last;
  std::string_view text = line_.span(next_, last);
  next_ = last + 1;
  return std::string(text);
}

}  // namespace phong
