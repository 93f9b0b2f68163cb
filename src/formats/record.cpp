#include "formats/record.h"

#include <cfloat>
#include <climits>
#include <cmath>

namespace phong {

void Args::missing(const char* what) {
  std::string found = atEnd() ? "end of line" : "'" + std::string(peek()->text) + "'";
  int col = atEnd() ? line_.endCol() : peek()->col;
  report_.error(line_.number, col, atEnd() ? 1 : peek()->width(),
                "expected " + std::string(what) + " after " + upper(keyword_.text) + ", found " +
                    found);
}

std::optional<std::string_view> Args::word(const char* what) {
  if (atEnd()) {
    missing(what);
    return std::nullopt;
  }
  return line_.tokens[next_++].text;
}

std::optional<long long> Args::integer(const char* what) {
  long long v = 0;
  if (atEnd() || !parseInteger(peek()->text, v)) {
    missing(what);
    return std::nullopt;
  }
  ++next_;
  return v;
}

std::optional<IdRef> Args::id(const char* what) {
  if (atEnd()) {
    missing(what);
    return std::nullopt;
  }
  const Token& t = *peek();
  long long v = 0;
  if (!parseInteger(t.text, v) || v < 0 || v > INT_MAX) {
    report_.error(line_.number, t.col, t.width(),
                  "expected " + std::string(what) + " (an integer from 0 to 2147483647) after " +
                      upper(keyword_.text) + ", found '" + std::string(t.text) + "'");
    return std::nullopt;
  }
  ++next_;
  return IdRef{static_cast<int>(v), placeOf(t)};
}

std::optional<float> Args::number(const char* what) {
  if (atEnd()) {
    missing(what);
    return std::nullopt;
  }
  const Token& t = *peek();
  double v = 0;
  NumberStatus s = parseDouble(t.text, v);
  if (s == NumberStatus::Ok && std::fabs(v) > double(FLT_MAX)) s = NumberStatus::NotFinite;
  if (s != NumberStatus::Ok) {
    std::string why = s == NumberStatus::NotFinite || iequals(t.text, "nan") ||
                              iequals(t.text, "inf") || iequals(t.text, "-inf") ||
                              iequals(t.text, "infinity")
                          ? "a finite number"
                          : "a number";
    report_.error(line_.number, t.col, t.width(),
                  "expected " + std::string(what) + " (" + why + ") after " + upper(keyword_.text) +
                      ", found '" + std::string(t.text) + "'");
    return std::nullopt;
  }
  ++next_;
  return static_cast<float>(v);
}

std::optional<glm::vec4> Args::vector(int min, int max, const char* what, glm::vec4 fallback) {
  glm::vec4 out = fallback;
  int n = 0;
  while (n < max && !atEnd()) {
    double v = 0;
    if (parseDouble(peek()->text, v) != NumberStatus::Ok && n >= min) break;
    std::optional<float> f = number(what);
    if (!f) return std::nullopt;
    out[n++] = *f;
  }
  if (n < min) {
    std::string found = std::to_string(n);
    report_.error(line_.number, atEnd() ? line_.endCol() : peek()->col, 1,
                  "expected " + std::to_string(min) + (max > min ? " to " + std::to_string(max) : "") +
                      " numbers (" + what + ") after " + upper(keyword_.text) + ", found " + found);
    return std::nullopt;
  }
  return out;
}

bool Args::end() {
  if (atEnd()) return true;
  const Token& t = *peek();
  report_.error(line_.number, t.col, line_.endCol() - t.col,
                "unexpected '" + std::string(t.text) + "' after " + upper(keyword_.text) +
                    ": expected the end of the line");
  return false;
}

}  // namespace phong
