// The lexical rules shared by RM.txt and SM.txt: lines, tokens, comments, numbers, headers.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "formats/diagnostics.h"

namespace phong {

struct Token {
  std::string_view text;  // without quotes
  int col = 0;            // 1-based column of the first character
  bool quoted = false;
  int width() const { return static_cast<int>(text.size()) + (quoted ? 2 : 0); }
};

// A line that holds something: blank lines and comment lines are dropped.
struct Line {
  int number = 0;
  std::string_view raw;       // the whole line, without its line ending
  std::vector<Token> tokens;  // split on blanks and commas; "//" ends the line
  std::string_view comment;   // the text after "//", trimmed
  int endCol() const;         // the column just past the last token
  // The text from token `first` to the end of token `last`, as written (blanks and commas kept).
  std::string_view span(size_t first, size_t last) const;
};

// Splits text into lines of tokens. Reports binary data (NUL and control bytes, UTF-16) and
// unterminated quotes; skips a UTF-8 byte order mark.
std::vector<Line> tokenize(std::string_view text, SourceReporter& report);

bool iequals(std::string_view a, std::string_view b);
// A keyword as written, upper case, without a trailing colon ("LightsCount:" -> LIGHTSCOUNT).
std::string keywordOf(const Token& t);
std::string upper(std::string_view s);

// Strict numbers: "-1", "0.5", ".5", "1e-3", "+2". NaN, infinities and overflow are refused.
enum class NumberStatus { Ok, NotANumber, NotFinite };
NumberStatus parseDouble(std::string_view s, double& out);
// An integer that fits in long long; "3.0" is not one.
bool parseInteger(std::string_view s, long long& out);

// "#2D Textures: 10" -> name "2DTEXTURES", count 10. The name is upper case without blanks.
struct SectionHeader {
  std::string name;
  std::string spelled;  // as written, for messages
  std::optional<long long> count;
  int countCol = 0;
};
// Returns nothing (and reports) when the count is present but not a non-negative integer.
std::optional<SectionHeader> parseHeader(const Line& line, SourceReporter& report);
bool isHeader(const Line& line);

// Calls onLine(line) for each line of `text`, as tokenize splits it, until the error limit.
template <class OnLine>
void readLines(std::string_view text, SourceReporter& report, OnLine onLine) {
  for (const Line& line : tokenize(text, report)) {
    if (report.tooManyErrors()) break;
    onLine(line);
  }
}

// Joins "a, b" for notes such as "light IDs defined: 0, 1, 2".
std::string joinIds(const std::vector<int>& ids);

}  // namespace phong
