#include "formats/text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "formats/numbers.h"

namespace phong {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

std::vector<Line> tokenize(std::string_view text, SourceReporter& report) {
  std::vector<Line> lines;
  size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    ++number;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;

    if (number == 1 && (raw.starts_with("\xFF\xFE") || raw.starts_with("\xFE\xFF"))) {
      report.error(1, 1, 2,
                   "found a UTF-16 byte order mark: this file is UTF-16 text, expected ASCII or "
                   "UTF-8 (save it as UTF-8)");
      return {};
    }
    if (size_t nul = raw.find('\0'); nul != std::string_view::npos) {
      report.error(number, static_cast<int>(nul) + 1, 1,
                   "found a NUL byte: this is binary data, expected a text file");
      return {};
    }
    // Other control bytes never occur in these text files either; a DOS end-of-file mark
    // (Ctrl-Z) as the very last byte is tolerated.
    for (size_t k = 0; k < raw.size(); ++k) {
      const auto b = static_cast<unsigned char>(raw[k]);
      if ((b >= 32 && b != 127) || isBlank(raw[k])) continue;
      if (b == 0x1A && pos >= text.size() && k + 1 == raw.size()) continue;
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(b));
      report.error(number, static_cast<int>(k) + 1, 1,
                   "found control byte " + std::string(hex) +
                       ": this is binary data, expected a text file");
      return {};
    }
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    Line line{number, raw, {}, {}};
    size_t i = number == 1 && raw.starts_with("\xEF\xBB\xBF") ? 3 : 0;  // UTF-8 byte order mark
    while (i < raw.size()) {
      char c = raw[i];
      if (isBlank(c) || c == ',') {
        ++i;
        continue;
      }
      if (c == '/' && (line.tokens.empty() || (i + 1 < raw.size() && raw[i + 1] == '/'))) {
        std::string_view rest = raw.substr(i);
        size_t from = rest.find_first_not_of("/ \t");
        size_t to = rest.find_last_not_of(" \t");
        if (from != std::string_view::npos) line.comment = rest.substr(from, to - from + 1);
        break;
      }
      if (c == '"') {
        size_t close = raw.find('"', i + 1);
        if (close == std::string_view::npos) {
          report.error(number, static_cast<int>(i) + 1, static_cast<int>(raw.size() - i),
                       "unterminated quoted string: expected a closing '\"' on this line");
          // Read the rest of the line as the string, so the record is not also reported as
          // lacking it.
          line.tokens.push_back({raw.substr(i + 1), static_cast<int>(i) + 1, true});
          break;
        }
        line.tokens.push_back({raw.substr(i + 1, close - i - 1), static_cast<int>(i) + 1, true});
        i = close + 1;
        continue;
      }
      size_t start = i;
      while (i < raw.size() && !isBlank(raw[i]) && raw[i] != ',' &&
             !(raw[i] == '/' && i + 1 < raw.size() && raw[i + 1] == '/'))
        ++i;
      line.tokens.push_back({raw.substr(start, i - start), static_cast<int>(start) + 1, false});
    }
    if (!line.tokens.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

int Line::endCol() const {
  if (tokens.empty()) return 1;
  return tokens.back().col + tokens.back().width();
}

std::string_view Line::span(size_t first, size_t last) const {
  size_t from = static_cast<size_t>(tokens[first].col - 1);
  size_t to = static_cast<size_t>(tokens[last].col - 1 + tokens[last].width());
  return raw.substr(from, to - from);
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'a' && x <= 'z') x = static_cast<char>(x - 32);
    if (y >= 'a' && y <= 'z') y = static_cast<char>(y - 32);
    if (x != y) return false;
  }
  return true;
}

std::string keywordOf(const Token& t) {
  std::string k = upper(t.text);
  if (k.size() > 1 && k.back() == ':') k.pop_back();
  return k;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 32);
  return out;
}

NumberStatus parseDouble(std::string_view s, double& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return NumberStatus::NotANumber;
  // from_chars reads "nan" and "inf" as numbers; the formats never mean them.
  char first = s[0] == '-' ? (s.size() > 1 ? s[1] : '\0') : s[0];
  if (!(first == '.' || (first >= '0' && first <= '9'))) return NumberStatus::NotANumber;
  double v = 0;
  auto [ptr, ec] = numberFromChars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size()) return NumberStatus::NotANumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::NotFinite;
  if (ec != std::errc() || !std::isfinite(v)) return NumberStatus::NotANumber;
  out = v;
  return NumberStatus::Ok;
}

bool parseInteger(std::string_view s, long long& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool isHeader(const Line& line) {
  return !line.tokens.empty() && !line.tokens[0].quoted && line.tokens[0].text.starts_with('#');
}

std::optional<SectionHeader> parseHeader(const Line& line, SourceReporter& report) {
  SectionHeader h;
  std::vector<Token> words = line.tokens;
  words[0].text.remove_prefix(1);
  words[0].col += 1;
  // The count is what follows a colon, or a bare integer at the end.
  const Token* countTok = nullptr;
  std::string name, shown;  // shown keeps the blanks between words, for messages
  auto add = [&](std::string_view w) {
    if (w.empty()) return;
    name += w;
    shown += (shown.empty() ? "" : " ") + std::string(w);
  };
  for (size_t i = 0; i < words.size(); ++i) {
    std::string_view w = words[i].text;
    if (size_t colon = w.find(':'); colon != std::string_view::npos) {
      add(w.substr(0, colon));
      std::string_view rest = w.substr(colon + 1);
      if (!rest.empty()) {
        words[i].text = rest;
        words[i].col += static_cast<int>(colon) + 1;
        countTok = &words[i];
        if (i + 1 < words.size()) {
          report.error(line.number, words[i + 1].col, words[i + 1].width(),
                       "unexpected '" + std::string(words[i + 1].text) + "' after the section count");
          return std::nullopt;
        }
      } else if (i + 1 < words.size()) {
        countTok = &words[i + 1];
        if (i + 2 < words.size()) {
          report.error(line.number, words[i + 2].col, words[i + 2].width(),
                       "unexpected '" + std::string(words[i + 2].text) + "' after the section count");
          return std::nullopt;
        }
      }
      break;
    }
    long long dummy;
    if (i > 0 && i + 1 == words.size() && parseInteger(w, dummy)) {
      countTok = &words[i];
      break;
    }
    add(w);
  }
  h.name = upper(name);
  h.spelled = "#" + shown;
  if (h.name.empty()) {
    report.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                 "expected a section name after '#'");
    return std::nullopt;
  }
  if (countTok) {
    long long n = 0;
    if (!parseInteger(countTok->text, n) || n < 0) {
      report.error(line.number, countTok->col, countTok->width(),
                   "expected a non-negative record count after " + h.spelled + ", found '" +
                       std::string(countTok->text) + "'");
      return std::nullopt;
    }
    h.count = n;
    h.countCol = countTok->col;
  }
  return h;
}

std::string joinIds(const std::vector<int>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + std::to_string(ids[i]);
  return ids.empty() ? "none" : out;
}

}  // namespace phong
