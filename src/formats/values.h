// The value a key takes, as its row in a reader's table describes it (kind, how many numbers,
// range, enumerated words): the RM, SM and EM readers read values through readValue, their
// messages say what was expected from the row, and the SM writer checks an edit against it.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec4.hpp>

#include "formats/keys.h"
#include "formats/record.h"

namespace phong {

enum class ValueKind {
  Numbers,  // minCount..maxCount numbers
  Integer,  // a whole number
  Count,    // how many lines or records follow: a whole number, 0 or more
  Id,       // a record's ID
  Word,     // one of a table's enumerated words, or with `numbered` its place in the table
  Path,     // a file path: quoted, or the rest of the line up to the next key
  Text,     // the rest of the line as written
  None,     // the key alone (GL_REPEAT standing as a statement)
  Own,      // read by the reader's own function (a list of bindings, inputs, states)
};

// The numbers a value may take: [low, high], or (low, high] with lowOpen.
struct Range {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double low = -kNone, high = kNone;
  bool lowOpen = false;

  static constexpr Range above(double low) { return {low, kNone, true}; }
  static constexpr Range from(double low, double high = kNone) { return {low, high, false}; }
  constexpr bool any() const { return low == -kNone && high == kNone; }
  constexpr bool contains(double v) const {
    return (lowOpen ? v > low : v >= low) && v <= high;
  }
  // As messages end "expected <what><text>": " greater than 0", " from 0 to 1", " (0 or more)".
  std::string text() const;
};

struct ValueSpec {
  ValueKind kind = ValueKind::Numbers;
  const char* what = "a number";  // for messages: "a distance", "x, y, z"
  int minCount = 1, maxCount = 1;
  Range range{};
  const KeyTable<WordRow>& (*words)() = nullptr;  // Word: its table
  bool numbered = false;                          // Word: may be written as its place
};

// OFF and ON, or 0 and 1: every on/off value of the three files.
const KeyTable<WordRow>& switchWords();

namespace value {
constexpr ValueSpec numbers(int min, int max, const char* what) {
  return {ValueKind::Numbers, what, min, max};
}
constexpr ValueSpec number(const char* what, Range range = {}) {
  return {ValueKind::Numbers, what, 1, 1, range};
}
constexpr ValueSpec vec3(const char* what = "x, y, z") { return numbers(3, 3, what); }
constexpr ValueSpec color() { return numbers(3, 4, "r, g, b[, a]"); }
constexpr ValueSpec integer(const char* what, Range range = {}) {
  return {ValueKind::Integer, what, 1, 1, range};
}
constexpr ValueSpec count(const char* what = "a count") {
  return {ValueKind::Count, what, 1, 1, Range::from(0)};
}
constexpr ValueSpec id(const char* what = "an ID") { return {ValueKind::Id, what}; }
constexpr ValueSpec words(const KeyTable<WordRow>& (*table)(), const char* what,
                          bool numbered = false) {
  return {ValueKind::Word, what, 1, 1, {}, table, numbered};
}
constexpr ValueSpec onOff() { return words(switchWords, "an on/off switch", true); }
constexpr ValueSpec path(const char* what) { return {ValueKind::Path, what}; }
constexpr ValueSpec text(const char* what) { return {ValueKind::Text, what}; }
constexpr ValueSpec none() { return {ValueKind::None, "nothing"}; }
constexpr ValueSpec own(const char* what) { return {ValueKind::Own, what}; }
}  // namespace value

// A value as read: `numbers` (components not written keep the fallback), `integer` (Integer,
// Count, and a Word's meaning), `id`, or `text` (Path, Text); `at` where it was written and
// `written` its first token as written.
struct Value {
  glm::vec4 numbers{};
  long long integer = 0;
  IdRef id;
  std::string text;
  Place at;
  std::string written;

  float number() const { return numbers[0]; }
};

// "a light type (DIRECTIONAL, POINT or SPOT)": what a spec expects, its words listed.
std::string expectedValue(const ValueSpec& spec);
// Whether `written` is a value `spec` accepts, as the writer checks a single edited value.
bool acceptsValue(const ValueSpec& spec, std::string_view written);

struct ReadOptions {
  glm::vec4 fallback{};                 // Numbers: components not written
  bool toEnd = true;                    // the value ends the line (checked before its range)
  std::function<bool(size_t)> stopsAt;  // Path: whether token k starts another statement
};

// Reads the value `spec` describes after the keyword of `args`, spelt `keyword` in messages.
// What is missing, malformed, out of range or not one of the words is reported, at the value,
// and gives nothing.
std::optional<Value> readValue(Args& args, const ValueSpec& spec, std::string_view keyword,
                               const ReadOptions& options = {});

}  // namespace phong
