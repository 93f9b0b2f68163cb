#include "formats/numbers.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <type_traits>

namespace phong {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; }

bool startsWithWord(const char* p, const char* last, const char* word) {
  for (; *word; ++p, ++word)
    if (p == last || lower(*p) != *word) return false;
  return true;
}

// The end of the longest prefix from_chars accepts, or nullptr; `nonzero`: a digit other than 0.
const char* matchNumber(const char* first, const char* last, bool& nonzero, bool& special) {
  const char* p = first;
  nonzero = special = false;
  if (p != last && *p == '-') ++p;
  if (startsWithWord(p, last, "inf")) {
    special = true;
    return startsWithWord(p, last, "infinity") ? p + 8 : p + 3;
  }
  if (startsWithWord(p, last, "nan")) {
    special = true;
    p += 3;
    // "nan(chars)": letters, digits and '_' between the parentheses, or just "nan".
    if (p != last && *p == '(') {
      const char* q = p + 1;
      while (q != last && (isDigit(*q) || (lower(*q) >= 'a' && lower(*q) <= 'z') || *q == '_')) ++q;
      if (q != last && *q == ')') return q + 1;
    }
    return p;
  }
  int digits = 0;
  for (; p != last && isDigit(*p); ++p, ++digits) nonzero |= *p != '0';
  if (p != last && *p == '.')
    for (++p; p != last && isDigit(*p); ++p, ++digits) nonzero |= *p != '0';
  if (digits == 0) return nullptr;
  // An exponent counts only when digits follow it.
  if (p != last && lower(*p) == 'e') {
    const char* q = p + 1;
    if (q != last && (*q == '+' || *q == '-')) ++q;
    if (q != last && isDigit(*q)) {
      while (q != last && isDigit(*q)) ++q;
      p = q;
    }
  }
  return p;
}

template <typename T>
std::from_chars_result fromCharsPortable(const char* first, const char* last, T& v) {
  bool nonzero = false, special = false;
  const char* end = matchNumber(first, last, nonzero, special);
  if (!end) return {first, std::errc::invalid_argument};
  // strtod wants a NUL-terminated string: a copy of the match alone.
  std::string copy(first, end);
  errno = 0;
  char* stop = nullptr;
  T r;
  if constexpr (std::is_same_v<T, float>)
    r = std::strtof(copy.c_str(), &stop);
  else
    r = std::strtod(copy.c_str(), &stop);
  if (stop != copy.c_str() + copy.size()) return {first, std::errc::invalid_argument};
  if (!special && (std::isinf(r) || (r == 0 && nonzero)))
    return {end, std::errc::result_out_of_range};
  v = r;
  return {end, std::errc()};
}

}  // namespace

std::from_chars_result numberFromCharsPortable(const char* first, const char* last, double& v) {
  return fromCharsPortable(first, last, v);
}
std::from_chars_result numberFromCharsPortable(const char* first, const char* last, float& v) {
  return fromCharsPortable(first, last, v);
}

std::string shortestNumberPortable(float v) {
  if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  const std::string sign = std::signbit(v) ? "-" : "";
  if (v == 0) return sign + "0";
  // The fewest significant digits that read back as v.
  char buf[32];
  for (int precision = 1; precision <= 9; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*e", precision - 1, static_cast<double>(std::fabs(v)));
    if (std::strtof(buf, nullptr) == std::fabs(v)) break;
  }
  // buf is "d.ddde[+-]XX": the digits without the point, and the exponent.
  std::string digits;
  const char* p = buf;
  for (; *p != 'e'; ++p)
    if (*p != '.') digits += *p;
  const int exponent = std::atoi(p + 1);
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const int n = static_cast<int>(digits.size());

  std::string scientific = digits.substr(0, 1);
  if (n > 1) scientific += "." + digits.substr(1);
  const int e = exponent < 0 ? -exponent : exponent;
  scientific += std::string(exponent < 0 ? "e-" : "e+") + (e < 10 ? "0" : "") + std::to_string(e);

  std::string fixed;
  if (exponent < 0) {
    fixed = "0." + std::string(static_cast<size_t>(-exponent - 1), '0') + digits;
  } else if (n <= exponent + 1) {
    // A whole number is written exactly, as to_chars does: 1104846389248, not 1104846400000.
    char whole[48];  // FLT_MAX has 39 digits
    std::snprintf(whole, sizeof whole, "%.0f", static_cast<double>(std::fabs(v)));
    fixed = whole;
  } else {
    fixed = digits.substr(0, static_cast<size_t>(exponent + 1)) + "." +
            digits.substr(static_cast<size_t>(exponent + 1));
  }
  return sign + (fixed.size() <= scientific.size() ? fixed : scientific);
}

#if defined(__cpp_lib_to_chars)
std::string shortestNumber(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
#else
std::string shortestNumber(float v) { return shortestNumberPortable(v); }
#endif

}  // namespace phong
