// The keys of RM.txt, SM.txt and EM.txt and the words of their values, spelt by rules rather than
// listed (docs/FORMATS.md "Spelling"): case, separators and a colon do not count; a pattern says
// which words a key is made of and how they may vary.
//
// A pattern is one or more spellings separated by '|'. A spelling is words separated by blanks:
//   WORD*   singular or plural (TEXTURE* is TEXTURE or TEXTURES)
//   WORD?   may be left out (GL? REPEAT is REPEAT or GL_REPEAT)
//   A ~ B   the words before and after '~' in either order (DEPTH ~ TEXTURE*: TexturesDepth)
//   #NOUN   a count of NOUN: a count word (No, Num, Nr, Number, NumberOf, Count) before the
//           noun, singular or plural (NrPasses), or after it: Count (PassCount), or No, Num,
//           Nr, Number after the plural only (PassesNum; PassNo is one pass's number)
// and COLOR is COLOUR too, in every word.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "formats/text.h"

namespace phong {

// A key as the rules compare it: upper case, without blanks, '_', '-', '/' or a final ':'.
std::string normalKey(std::string_view written);
// Every normalised spelling `pattern` allows, with `between` between its words.
std::vector<std::string> spellingsOf(std::string_view pattern, std::string_view between = "");
// Edit distance with transpositions (optimal string alignment), or limit + 1 when it is more.
size_t editDistance(std::string_view a, std::string_view b, size_t limit);
// Whether a token could be a key: unquoted, a letter first, then letters, digits, '_', '-', '/'
// and at most a final ':'.
bool looksLikeKey(const Token& t);

// One row of a reader's tables as the spelling test sees it: the table, the row's canonical
// spelling and pattern, and whether it is a value's word (one token, no colon) or a key.
struct KeyPattern {
  std::string table;
  std::string name;
  const char* spellings;
  bool value = false;
};

// The spellings of a table's rows, each mapped to its row's index. Two rows that a spelling
// could both name are a conflict, kept in `conflicts` (the tables' test asserts there are none).
class SpellingIndex {
 public:
  void add(size_t row, std::string_view name, std::string_view patterns);
  std::optional<size_t> find(std::string_view written) const;
  // The longest run of up to four key-like tokens from `first` that spells a row; `last` is
  // its last token. A token ending in ':' ends the run.
  std::optional<size_t> match(const Line& line, size_t first, size_t& last) const;
  // The rows a misspelt key is close to, the closest first (ties kept, at most three): as a
  // prefix or an abbreviation of a spelling, or a few edits from one (keys.cpp: allowedEdits).
  std::vector<size_t> near(std::string_view written) const;
  const std::vector<std::string>& conflicts() const { return conflicts_; }

 private:
  std::unordered_map<std::string, size_t> rows_;
  std::vector<std::string> names_;  // by row, for conflict messages
  std::vector<std::pair<std::string, size_t>> all_;
  std::vector<std::string> conflicts_;
};

// A row's canonical spelling, as messages name it: its `writtenKeyword()` where it has one, else
// its `name`.
template <class Row>
std::string spelt(const Row& r) {
  if constexpr (requires { r.writtenKeyword(); })
    return r.writtenKeyword();
  else
    return r.name;
}

// A table of rows (anything with `spellings`, a pattern, and a canonical spelling: spelt).
template <class Row>
class KeyTable {
 public:
  explicit KeyTable(std::span<const Row> rows) : rows_(rows) {
    for (size_t i = 0; i < rows.size(); ++i) index_.add(i, spelt(rows[i]), rows[i].spellings);
  }

  std::span<const Row> rows() const { return rows_; }
  const Row* find(std::string_view written) const { return at(index_.find(written)); }
  const Row* find(const Token& t) const { return t.quoted ? nullptr : find(t.text); }
  const Row* match(const Line& line, size_t first, size_t& last) const {
    return at(index_.match(line, first, last));
  }
  std::vector<const Row*> near(std::string_view written) const {
    std::vector<const Row*> out;
    for (size_t i : index_.near(written)) out.push_back(&rows_[i]);
    return out;
  }
  const std::vector<std::string>& conflicts() const { return index_.conflicts(); }

 private:
  const Row* at(std::optional<size_t> i) const { return i ? &rows_[*i] : nullptr; }
  std::span<const Row> rows_;
  SpellingIndex index_;
};

// A table for reading: one whose rows conflict stops the program at its first use, saying why.
void requireNoConflicts(const std::vector<std::string>& conflicts, const char* table);
template <class Row>
const KeyTable<Row>& checkedTable(const KeyTable<Row>& table, const char* name) {
  requireNoConflicts(table.conflicts(), name);
  return table;
}

// The table of a constant array of rows, built at its first use and checked for conflicts then.
template <const auto& rows>
const auto& tableOf(const char* name) {
  using Row = std::remove_cvref_t<decltype(rows[0])>;
  static const KeyTable<Row> built{std::span<const Row>(rows)};
  return checkedTable(built, name);
}

// "did you mean 'X'?" for the rows `near` found, or "" when it found none.
template <class Row>
std::string didYouMean(const std::vector<const Row*>& near) {
  std::string out;
  for (size_t i = 0; i < near.size(); ++i)
    out += std::string(i == 0                 ? ""
                       : i + 1 == near.size() ? " or "
                                              : ", ") +
           "'" + spelt(*near[i]) + "'";
  return out.empty() ? out : "did you mean " + out + "?";
}

// `rows` as patterns of `table`.
template <class Row>
void addPatterns(std::vector<KeyPattern>& out, const std::string& table, std::span<const Row> rows,
                 bool value = false) {
  for (const Row& r : rows) out.push_back({table, spelt(r), r.spellings, value});
}

// "A, B or C": the names of `rows` for which `shown` is true.
template <class Row, class Shown>
std::string keyList(std::span<const Row> rows, Shown shown) {
  std::vector<std::string> names;
  for (const Row& r : rows)
    if (shown(r)) names.push_back(spelt(r));
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

// One enumerated word of a value: its meaning, its canonical spelling, its pattern.
struct WordRow {
  int value;
  const char* name;
  const char* spellings;
};

// The enumerated word `t` spells in `table`; with `numbered`, the word may be written as its
// place in the table (0 for the first), as course files write the light types.
std::optional<int> wordValue(const KeyTable<WordRow>& table, const Token& t, bool numbered);

}  // namespace phong
