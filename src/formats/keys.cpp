#include "formats/keys.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>

namespace phong {
namespace {

constexpr const char* kCountBefore[] = {"NO", "NUM", "NR", "NUMBER", "NUMBEROF", "COUNT"};
constexpr const char* kCountAfter[] = {"COUNT", "NUM", "NO", "NR", "NUMBER"};

// No key is longer: a longer word is no slip of one.
constexpr size_t kLongestKey = 64;

bool isLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

std::string plural(const std::string& w) {
  auto ends = [&](std::string_view s) { return w.ends_with(s); };
  if (ends("S") || ends("X") || ends("Z") || ends("CH") || ends("SH")) return w + "ES";
  if (w.size() > 1 && w.back() == 'Y' &&
      std::string_view("AEIOU").find(w[w.size() - 2]) == std::string_view::npos)
    return w.substr(0, w.size() - 1) + "IES";
  return w + "S";
}

// The ways one word of a spelling may be written, normalised.
std::vector<std::string> wordForms(std::string_view word) {
  bool many = false, optional = false;
  while (!word.empty() && (word.back() == '*' || word.back() == '?')) {
    (word.back() == '*' ? many : optional) = true;
    word.remove_suffix(1);
  }
  std::vector<std::string> forms{normalKey(word)};
  if (many) forms.push_back(plural(forms[0]));
  for (size_t i = 0, n = forms.size(); i < n; ++i)
    if (size_t at = forms[i].find("COLOR"); at != std::string::npos)
      forms.push_back(forms[i].substr(0, at) + "COLOUR" + forms[i].substr(at + 5));
  if (optional) forms.push_back("");
  return forms;
}

// Every concatenation of one form of each word, in order.
std::vector<std::string> joined(const std::vector<std::string>& words, std::string_view between) {
  std::vector<std::string> out{""};
  for (const std::string& w : words) {
    std::vector<std::string> next;
    for (const std::string& head : out)
      for (const std::string& form : wordForms(w))
        next.push_back(head.empty() || form.empty() ? head + form
                                                    : head + std::string(between) + form);
    out = std::move(next);
  }
  return out;
}

std::vector<std::string_view> split(std::string_view s, char by) {
  std::vector<std::string_view> out;
  for (size_t from = 0; from <= s.size();) {
    size_t to = s.find(by, from);
    if (to == std::string_view::npos) to = s.size();
    if (to > from) out.push_back(s.substr(from, to - from));
    from = to + 1;
  }
  return out;
}

// The spellings of `words`, where a '~' lets the words before and after it trade places.
std::vector<std::string> ordered(const std::vector<std::string>& words, std::string_view between) {
  const auto tilde = std::find(words.begin(), words.end(), "~");
  if (tilde == words.end()) return joined(words, between);
  std::vector<std::string> ab(words.begin(), tilde), ba(tilde + 1, words.end());
  ab.insert(ab.end(), tilde + 1, words.end());
  ba.insert(ba.end(), words.begin(), tilde);
  std::vector<std::string> out = joined(ab, between);
  for (std::string& s : joined(ba, between)) out.push_back(std::move(s));
  return out;
}

// One spelling of a pattern (no '|').
std::vector<std::string> spellingForms(std::string_view spelling, std::string_view between) {
  const bool count = !spelling.empty() && spelling[0] == '#';
  if (count) spelling.remove_prefix(1);
  std::vector<std::string> words;
  for (std::string_view w : split(spelling, ' ')) words.emplace_back(w);
  if (!count || words.empty()) return ordered(words, between);
  // A count word goes before the noun, singular or plural (NoPass, NumPasses), or after it:
  // COUNT after either (PassCount), the others only after the plural (PassesNo; PassNo is
  // the number of one pass, an ID).
  std::string& noun = words.back();
  while (noun.ends_with('*')) noun.pop_back();
  std::vector<std::string> plurals = words;
  plurals.back() = plural(normalKey(noun));
  const std::string b(between);
  std::vector<std::string> counted;
  for (const std::string& n : ordered(words, between)) {
    for (const char* c : kCountBefore) counted.push_back(c + b + n);
    counted.push_back(n + b + "COUNT");
  }
  for (const std::string& n : ordered(plurals, between)) {
    for (const char* c : kCountBefore) counted.push_back(c + b + n);
    for (const char* c : kCountAfter) counted.push_back(n + b + c);
  }
  return counted;
}

bool isSubsequence(std::string_view small, std::string_view big) {
  size_t i = 0;
  for (char c : big)
    if (i < small.size() && small[i] == c) ++i;
  return i == small.size();
}

// How many edits a key of `length` letters may be from a spelling and still be a slip of it.
size_t allowedEdits(size_t length) {
  return length <= 2 ? 0 : length <= 5 ? 1 : length <= 9 ? 2 : 3;
}

}  // namespace

std::string normalKey(std::string_view w) {
  if (w.size() > 1 && w.back() == ':') w.remove_suffix(1);
  std::string out;
  out.reserve(w.size());
  for (char c : w) {
    if (c == ' ' || c == '\t' || c == '_' || c == '-' || c == '/') continue;
    out += static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
  }
  return out;
}

std::vector<std::string> spellingsOf(std::string_view pattern, std::string_view between) {
  std::vector<std::string> out;
  for (std::string_view spelling : split(pattern, '|'))
    for (std::string& s : spellingForms(spelling, between))
      if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end())
        out.push_back(std::move(s));
  return out;
}

size_t editDistance(std::string_view a, std::string_view b, size_t limit) {
  const size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  if (n > kLongestKey || m > kLongestKey) return limit + 1;
  // Three rows of the table: i - 2, i - 1 and i.
  std::array<size_t, kLongestKey + 1> before{}, last{}, row{};
  for (size_t j = 0; j <= m; ++j) last[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    row[0] = i;
    size_t best = row[0];
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], before[j - 2] + 1);
      best = std::min(best, row[j]);
    }
    if (best > limit) return limit + 1;
    before = last;
    last = row;
  }
  return std::min(last[m], limit + 1);
}

bool looksLikeKey(const Token& t) {
  std::string_view s = t.text;
  if (t.quoted || s.empty() || !isLetter(s[0])) return false;
  if (s.size() > 1 && s.back() == ':') s.remove_suffix(1);
  return std::all_of(s.begin(), s.end(), [](char c) {
    return isLetter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '/';
  });
}

void SpellingIndex::add(size_t row, std::string_view name, std::string_view patterns) {
  if (names_.size() <= row) names_.resize(row + 1);
  names_[row] = std::string(name);
  for (const std::string& s : spellingsOf(patterns)) {
    auto [it, fresh] = rows_.emplace(s, row);
    if (!fresh && it->second != row)
      conflicts_.push_back("'" + s + "' spells both " + names_[it->second] + " and " +
                           std::string(name));
    if (fresh) all_.emplace_back(s, row);
  }
}

std::optional<size_t> SpellingIndex::find(std::string_view written) const {
  auto it = rows_.find(normalKey(written));
  if (it == rows_.end()) return std::nullopt;
  return it->second;
}

std::optional<size_t> SpellingIndex::match(const Line& line, size_t first, size_t& last) const {
  std::optional<size_t> found;
  std::string key;
  for (size_t k = first; k < line.tokens.size() && k < first + 4; ++k) {
    const Token& t = line.tokens[k];
    if (!looksLikeKey(t)) break;
    key += normalKey(t.text);
    if (auto it = rows_.find(key); it != rows_.end()) {
      found = it->second;
      last = k;
    }
    if (t.text.size() > 1 && t.text.back() == ':') break;
  }
  return found;
}

std::vector<size_t> SpellingIndex::near(std::string_view written) const {
  const std::string w = normalKey(written);
  if (w.empty()) return {};
  // The best score of each row, the lowest the closest.
  std::vector<std::pair<size_t, size_t>> scored;  // score, row
  for (const auto& entry : all_) {
    const std::string& s = entry.first;
    const size_t row = entry.second;
    // Neither a slip nor a shortening of s: too long for one, too short for the other.
    if (w.size() > s.size() + 3 || (w.size() + 3 < s.size() && w.size() * 2 < s.size())) continue;
    // A prefix scores 0; a slip, its edits; an abbreviation, the letters it leaves out.
    size_t score = SIZE_MAX;
    if (w.size() < s.size() && s.starts_with(w))
      score = 0;
    else if (const size_t d = editDistance(w, s, allowedEdits(std::max(w.size(), s.size())));
             d <= allowedEdits(std::max(w.size(), s.size())) && d < std::min(w.size(), s.size()))
      score = d;
    else if (w.size() >= 2 && w.size() < s.size() && w[0] == s[0] && w.size() * 2 >= s.size() &&
             isSubsequence(w, s))
      score = s.size() - w.size();
    if (score == SIZE_MAX) continue;
    auto same =
        std::find_if(scored.begin(), scored.end(), [&](auto& p) { return p.second == row; });
    if (same == scored.end())
      scored.emplace_back(score, row);
    else
      same->first = std::min(same->first, score);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](auto& a, auto& b) { return a.first < b.first; });
  std::vector<size_t> out;
  for (const auto& [score, row] : scored)
    if (score == scored[0].first && out.size() < 3) out.push_back(row);
  return out;
}

void requireNoConflicts(const std::vector<std::string>& conflicts, const char* table) {
  if (conflicts.empty()) return;
  for (const std::string& c : conflicts)
    std::fprintf(stderr, "phong: %s keys: %s\n", table, c.c_str());
  std::abort();
}

std::optional<int> wordValue(const KeyTable<WordRow>& table, const Token& t, bool numbered) {
  if (const WordRow* w = table.find(t)) return w->value;
  long long n = 0;
  if (numbered && !t.quoted && parseInteger(t.text, n) && n >= 0 &&
      n < static_cast<long long>(table.rows().size()))
    return table.rows()[static_cast<size_t>(n)].value;
  return std::nullopt;
}

}  // namespace phong
