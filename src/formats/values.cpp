#include "formats/values.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace phong {
namespace {

std::string numberText(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// "light type" of "a light type".
std::string_view noun(std::string_view what) {
  for (std::string_view article : {"a ", "an ", "the "})
    if (what.starts_with(article)) return what.substr(article.size());
  return what;
}

std::string wordList(const ValueSpec& spec) {
  return keyList(spec.words().rows(), [](const WordRow&) { return true; });
}

// " (or 0, 1, 2)": the places a numbered word may be written as.
std::string places(const ValueSpec& spec) {
  std::string out;
  for (size_t i = 0; i < spec.words().rows().size(); ++i)
    out += (i ? ", " : " (or ") + std::to_string(i);
  return out + ")";
}

constexpr WordRow kSwitches[] = {{0, "OFF", "OFF"}, {1, "ON", "ON"}};

}  // namespace

const KeyTable<WordRow>& switchWords() { return tableOf<kSwitches>("on/off switch"); }

std::string Range::text() const {
  if (any()) return "";
  if (high == kNone)
    return lowOpen ? " greater than " + numberText(low) : " (" + numberText(low) + " or more)";
  if (low == -kNone) return " up to " + numberText(high);
  return " from " + numberText(low) + " to " + numberText(high);
}

std::string expectedValue(const ValueSpec& spec) {
  if (spec.kind == ValueKind::Word)
    return std::string(spec.what) + " (" + wordList(spec) +
           (spec.numbered ? ", or " + places(spec).substr(5) : ")");
  return spec.what + spec.range.text();
}

bool acceptsValue(const ValueSpec& spec, std::string_view written) {
  double d = 0;
  long long i = 0;
  switch (spec.kind) {
    case ValueKind::Numbers:
      return parseDouble(written, d) == NumberStatus::Ok && std::fabs(d) <= double(FLT_MAX) &&
             (spec.maxCount > 1 || spec.range.contains(d));
    case ValueKind::Integer:
    case ValueKind::Count:
      return parseInteger(written, i) && spec.range.contains(static_cast<double>(i));
    case ValueKind::Id:
      return parseInteger(written, i) && i >= 0 && i <= INT32_MAX;
    case ValueKind::Word:
      return wordValue(spec.words(), Token{written}, spec.numbered).has_value();
    case ValueKind::Path:
    case ValueKind::Text:
    case ValueKind::None:
    case ValueKind::Own:
      return true;
  }
  return false;
}

std::optional<Value> readValue(Args& args, const ValueSpec& spec, std::string_view keyword,
                               const ReadOptions& options) {
  const std::string expected = expectedValue(spec);
  const Token* first = args.peek();
  Value v;
  if (first) {
    v.at = args.placeOf(*first);
    v.written = std::string(first->text);
  }
  SourceReporter& report = args.report();
  switch (spec.kind) {
    case ValueKind::Numbers: {
      if (spec.maxCount == 1) {
        std::optional<float> n = args.number(expected.c_str());
        if (!n) return std::nullopt;
        v.numbers = options.fallback;
        v.numbers[0] = *n;
      } else {
        std::optional<glm::vec4> n =
            args.vector(spec.minCount, spec.maxCount, expected.c_str(), options.fallback);
        if (!n) return std::nullopt;
        v.numbers = *n;
      }
      break;
    }
    case ValueKind::Integer:
    case ValueKind::Count: {
      std::optional<long long> n = args.integer(expected.c_str());
      if (!n) return std::nullopt;
      v.integer = *n;
      break;
    }
    case ValueKind::Id: {
      std::optional<IdRef> id = args.id(expected.c_str());
      if (!id) return std::nullopt;
      v.id = *id;
      v.integer = id->id;
      break;
    }
    case ValueKind::Word: {
      if (!args.word(expected.c_str())) return std::nullopt;
      std::optional<int> meaning = wordValue(spec.words(), *first, spec.numbered);
      if (!meaning) {
        report.error(v.at.line, v.at.col, v.at.length,
                     "unknown " + std::string(noun(spec.what)) + " '" + v.written + "' after " +
                         std::string(keyword) + ": expected " + wordList(spec) + (spec.numbered ? places(spec) : ""));
        return std::nullopt;
      }
      v.integer = *meaning;
      break;
    }
    case ValueKind::Path: {
      const auto never = [](size_t) { return false; };
      std::optional<std::string> p =
          options.stopsAt ? args.path(expected.c_str(), options.stopsAt)
                          : args.path(expected.c_str(), never);
      if (!p) return std::nullopt;
      v.text = std::move(*p);
      return v;
    }
    case ValueKind::Text: {
      if (!first) {
        args.missing(expected.c_str());
        return std::nullopt;
      }
      const Line& line = args.line();
      v.text = std::string(line.span(args.position(), line.tokens.size() - 1));
      args.skipToEnd();
      return v;
    }
    case ValueKind::None:
      break;
    case ValueKind::Own:
      return v;
  }
  if (options.toEnd && !args.end()) return std::nullopt;
  const double checked = spec.kind == ValueKind::Numbers ? double(v.numbers[0])
                                                         : static_cast<double>(v.integer);
  if (spec.maxCount == 1 && !spec.range.contains(checked)) {
    report.error(v.at.line, v.at.col, v.at.length,
                 std::string(keyword) + " " + v.written + " is out of range: expected " +
                     expected);
    return std::nullopt;
  }
  return v;
}

}  // namespace phong
