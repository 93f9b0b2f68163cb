// Floating-point text in and out, as std::from_chars and std::to_chars do it, in every build:
// where the standard library lacks them for floats (libc++ 13, the web build's) the same results
// come from strtod/strtof and snprintf.
#pragma once

#include <charconv>
#include <string>

namespace phong {

// std::from_chars(first, last, v) with chars_format::general: an optional '-', digits with an
// optional point and exponent, or inf/infinity/nan; no blanks, no '+', no hex. Out of range
// (overflow, or a nonzero value read as zero) leaves v as it was.
inline std::from_chars_result numberFromChars(const char* first, const char* last, double& v);
inline std::from_chars_result numberFromChars(const char* first, const char* last, float& v);

// The shortest text that reads back as v, as std::to_chars(first, last, v) writes it ("0.5",
// "1e+10", "1200000"): fixed or scientific, whichever is shorter, fixed on a tie.
std::string shortestNumber(float v);

// The strtod and snprintf paths, built everywhere so that native tests compare them with the
// standard library's.
std::from_chars_result numberFromCharsPortable(const char* first, const char* last, double& v);
std::from_chars_result numberFromCharsPortable(const char* first, const char* last, float& v);
std::string shortestNumberPortable(float v);

// libstdc++ and newer libc++ have them (inline: the NFG scanner calls this per number); libc++ 13
// declares them deleted.
#if defined(__cpp_lib_to_chars)
inline std::from_chars_result numberFromChars(const char* first, const char* last, double& v) {
  return std::from_chars(first, last, v);
}
inline std::from_chars_result numberFromChars(const char* first, const char* last, float& v) {
  return std::from_chars(first, last, v);
}
#else
inline std::from_chars_result numberFromChars(const char* first, const char* last, double& v) {
  return numberFromCharsPortable(first, last, v);
}
inline std::from_chars_result numberFromChars(const char* first, const char* last, float& v) {
  return numberFromCharsPortable(first, last, v);
}
#endif

}  // namespace phong
