// NFG mesh parser: one pass of a hand-rolled scanner over the whole text, treated as a token
// stream. No allocation per token; line and column are computed only when an error is reported.
#include "formats/nfg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>

#include "formats/numbers.h"

namespace phong {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool isDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }
bool isAlpha(char c) { return static_cast<unsigned char>((c | 0x20) - 'a') < 26; }
bool isPrintable(char c) { return c >= 32 && c < 127; }

// A whole number as written: its value (saturated at the maximum) and its text.
struct Integer {
  uint64_t value = 0;
  bool saturated = false;
  std::string_view text;
};

struct Field {
  std::string_view name;  // lower case
  int count;              // numbers between the brackets
};
constexpr Field kFields[] = {{"pos", 3}, {"norm", 3}, {"binorm", 3}, {"tgt", 3}, {"uv", 2}};
constexpr int kFieldCount = 5;
constexpr const char* kAxes[] = {"x", "y", "z"};
constexpr const char* kUvAxes[] = {"u", "v"};

// The shortest vertex record ("0.pos:[0,0,0];norm:[0,0,0];...") is longer than this: a count
// larger than the text could hold is never reserved for.
constexpr size_t kMinVertexBytes = 40;

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, Diagnostics& out)
      : begin_(text.data()),
        p_(text.data()),
        end_(text.data() + text.size()),
        text_(text),
        file_(file),
        out_(out) {}

  bool parse(NfgMesh& mesh);

 private:
  enum class Section { Header, Vertices, Indices };

  // Scanning.
  const char* skipBlank(const char* q) const;
  bool commentAt(const char* q) const;
  bool keywordAt(const char* q, std::string_view lower) const;
  Integer readInteger();
  int readFloat(float& v);
  bool fieldAt(const Field& f);

  // Grammar.
  bool parseCount(std::string_view keyword, const char* noun, Integer& n);
  bool parseVertex(size_t k, NfgVertex& v);
  bool parseNumbers(size_t k, int field, float* out);
  bool parseTriangle(size_t t, uint32_t vertexCount, uint32_t* out);

  // Reporting.
  std::string found(const char* q) const;
  int tokenLength(const char* q) const;
  const char* endOfText() const;
  void place(const char* q, int& line, int& col) const;
  bool fail(const char* at, std::string message);
  // What is missing after the token that ends at `lastEnd`: reported at the token found, or,
  // when that is on a later line, just past `lastEnd`, as clang does.
  bool failAfter(const char* lastEnd, std::string message);
  void note(const char* at, int length, std::string message);
  void warnNumbering(const char* at, const Integer& id, const char* noun, size_t expected,
                     bool& warned);

  const char* begin_;
  const char* p_;
  const char* end_;
  std::string_view text_;
  std::string_view file_;
  Diagnostics& out_;

  // Context for errors at the end of the text.
  Section section_ = Section::Header;
  size_t record_ = 0;
  Integer vertexCount_;
  Integer indexCount_;
  bool vertexNumberingWarned_ = false;
  bool triangleNumberingWarned_ = false;
};

// ---- Scanning ----

// A `//` comment, or a line whose first non-blank character is `/`.
bool Parser::commentAt(const char* q) const {
  if (q + 1 < end_ && q[1] == '/') return true;
  const char* b = q;
  while (b > begin_ && (b[-1] == ' ' || b[-1] == '\t')) --b;
  return b == begin_ || b[-1] == '\n' || b[-1] == '\r';
}

const char* Parser::skipBlank(const char* q) const {
  while (q < end_) {
    const char c = *q;
    if (isBlank(c)) {
      ++q;
    } else if (c == '/' && commentAt(q)) {
      const void* nl = std::memchr(q, '\n', static_cast<size_t>(end_ - q));
      q = nl ? static_cast<const char*>(nl) + 1 : end_;
    } else {
      break;
    }
  }
  return q;
}

// A word equal to `lower` in any case, not followed by another letter.
bool Parser::keywordAt(const char* q, std::string_view lower) const {
  if (static_cast<size_t>(end_ - q) < lower.size()) return false;
  for (size_t i = 0; i < lower.size(); ++i)
    if ((q[i] | 0x20) != lower[i]) return false;
  q += lower.size();
  return q == end_ || !isAlpha(*q);
}

Integer Parser::readInteger() {
  Integer n;
  const char* s = p_;
  constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
  while (p_ < end_ && isDigit(*p_)) {
    const auto d = static_cast<uint64_t>(*p_ - '0');
    if (n.value > (kMax - d) / 10) n.saturated = true;
    if (!n.saturated) n.value = n.value * 10 + d;
    ++p_;
  }
  if (n.saturated) n.value = kMax;
  n.text = std::string_view(s, static_cast<size_t>(p_ - s));
  return n;
}

// 0: a finite number; 1: not a number; 2: not finite (nan, inf, overflow).
int Parser::readFloat(float& v) {
  const char* s = p_;
  // from_chars takes no leading '+'.
  if (s < end_ && *s == '+') {
    ++s;
    if (s == end_ || !(isDigit(*s) || *s == '.')) return 1;
  }
  auto [ptr, ec] = numberFromChars(s, end_, v);
  if (ec == std::errc::invalid_argument) return 1;
  if (ec == std::errc::result_out_of_range) {
    // Too small for a float is zero (or a denormal); too large is infinite.
    p_ = ptr;
    double d = 0.0;
    auto [dptr, dec] = numberFromChars(s, ptr, d);
    if (dec == std::errc() && dptr == ptr) {
      if (std::fabs(d) > double(std::numeric_limits<float>::max())) return 2;
      v = static_cast<float>(d);
    } else {
      const char* e = std::find_if(s, ptr, [](char c) { return (c | 0x20) == 'e'; });
      if (e == ptr || e + 1 == ptr || e[1] != '-') return 2;
      v = *s == '-' ? -0.0f : 0.0f;
    }
    return 0;
  }
  p_ = ptr;
  return std::isfinite(v) ? 0 : 2;
}

// `name:[` in any case, blanks allowed between the parts; on success p_ is past the '['.
bool Parser::fieldAt(const Field& f) {
  if (!keywordAt(p_, f.name)) return false;
  const char* q = skipBlank(p_ + f.name.size());
  if (q == end_ || *q != ':') return false;
  q = skipBlank(q + 1);
  if (q == end_ || *q != '[') return false;
  p_ = q + 1;
  return true;
}

// ---- Grammar ----

// "NrVertices: n" / "NrIndices: m": the keyword in any case, an optional colon, a whole number.
bool Parser::parseCount(std::string_view keyword, const char* noun, Integer& n) {
  const char* kw = p_;
  p_ = skipBlank(p_ + keyword.size());
  if (p_ < end_ && *p_ == ':') p_ = skipBlank(p_ + 1);
  const std::string shown(kw, keyword.size());
  const char* at = p_;
  if (p_ < end_ && *p_ == '-' && p_ + 1 < end_ && isDigit(p_[1]))
    return fail(
        at, shown + ": " + found(at) + " is negative: expected a non-negative number of " + noun);
  if (p_ == end_ || !isDigit(*p_))
    return fail(at, "expected the number of " + std::string(noun) + " after '" + shown +
                        ":', found " + found(at));
  n = readInteger();
  if (p_ < end_ && !isBlank(*p_) && *p_ != '/')
    return fail(at, "expected the number of " + std::string(noun) +
                        " (a non-negative integer) after '" + shown + ":', found " + found(at));
  return true;
}

bool Parser::parseVertex(size_t k, NfgVertex& v) {
  const char* at = p_;
  if (!isDigit(*p_))
    return fail(at, "expected vertex record " + std::to_string(k) + " ('" + std::to_string(k) +
                        ". pos:[...') after " + std::to_string(k) + " vertex records, found " +
                        found(at));
  const Integer id = readInteger();
  if (id.saturated || id.value != k) warnNumbering(at, id, "vertex", k, vertexNumberingWarned_);
  p_ = skipBlank(p_);
  if (p_ == end_ || *p_ != '.')
    return fail(p_, "expected '.' after vertex record number " + std::to_string(k) + ", found " +
                        found(p_));
  ++p_;
  float values[kFieldCount][3];
  for (int f = 0; f < kFieldCount; ++f) {
    const char* lastEnd = p_;  // just past the record's last token so far
    p_ = skipBlank(p_);
    if (!fieldAt(kFields[f])) {
      const std::string after =
          f == 0 ? "'" + std::to_string(k) + ".'" : std::string(kFields[f - 1].name);
      return failAfter(lastEnd, "expected '" + std::string(kFields[f].name) + ":[' after " + after +
                                    " of vertex " + std::to_string(k));
    }
    if (!parseNumbers(k, f, values[f])) return false;
    const char* fieldEnd = p_;
    p_ = skipBlank(p_);
    if (p_ < end_ && *p_ == ';') {
      ++p_;
    } else if (f + 1 < kFieldCount) {
      // Only the record's last ';' may be left out.
      return failAfter(fieldEnd, "expected ';' after " + std::string(kFields[f].name) +
                                     " of vertex " + std::to_string(k));
    }
  }
  v.pos = glm::vec3(values[0][0], values[0][1], values[0][2]);
  v.norm = glm::vec3(values[1][0], values[1][1], values[1][2]);
  v.binorm = glm::vec3(values[2][0], values[2][1], values[2][2]);
  v.tgt = glm::vec3(values[3][0], values[3][1], values[3][2]);
  v.uv = glm::vec2(values[4][0], values[4][1]);
  return true;
}

// The numbers of one field after its '[', separated by commas and/or blanks, then ']'.
bool Parser::parseNumbers(size_t k, int field, float* out) {
  const Field& f = kFields[field];
  const char* const* axes = f.count == 2 ? kUvAxes : kAxes;
  auto vertex = [k] { return "vertex " + std::to_string(k) + ": "; };
  for (int i = 0; i < f.count; ++i) {
    p_ = skipBlank(p_);
    if (i > 0 && p_ < end_ && *p_ == ',') p_ = skipBlank(p_ + 1);
    const char* at = p_;
    if (p_ < end_ && *p_ == ']')
      return fail(at, vertex() + std::string(f.name) + " has " + std::to_string(i) +
                          " numbers, expected " + std::to_string(f.count));
    const int r = readFloat(out[i]);
    if (r == 1)
      return fail(at, vertex() + "expected a number for " + std::string(f.name) + " " + axes[i] +
                          ", found " + found(at));
    // A number run on into letters, digits or signs ("1.0.5", "1e", "2x") is one bad token.
    if (p_ < end_ &&
        (isAlpha(*p_) || isDigit(*p_) || *p_ == '.' || *p_ == '+' || *p_ == '-' || *p_ == '_'))
      return fail(at, vertex() + std::string(f.name) + " " + axes[i] + " is not a number, found " +
                          found(at));
    if (r == 2)
      return fail(at, vertex() + std::string(f.name) + " " + axes[i] +
                          " is not a finite number, found " + found(at));
  }
  p_ = skipBlank(p_);
  if (p_ < end_ && *p_ == ']') {
    ++p_;
    return true;
  }
  if (p_ < end_ && (*p_ == ',' || isDigit(*p_) || *p_ == '-' || *p_ == '+' || *p_ == '.'))
    return fail(p_, vertex() + std::string(f.name) + " has more than " + std::to_string(f.count) +
                        " numbers");
  return fail(p_, vertex() + "expected ']' after " + std::string(f.name) + " " + axes[f.count - 1] +
                      ", found " + found(p_));
}

bool Parser::parseTriangle(size_t t, uint32_t vertexCount, uint32_t* out) {
  const char* at = p_;
  auto ts = [t] { return std::to_string(t); };
  if (!isDigit(*p_))
    return fail(at, "expected triangle record " + ts() + " ('" + ts() + ". a, b, c') after " +
                        ts() + " triangle records, found " + found(at));
  const Integer id = readInteger();
  if (id.saturated || id.value != t) warnNumbering(at, id, "triangle", t, triangleNumberingWarned_);
  p_ = skipBlank(p_);
  if (p_ == end_ || *p_ != '.')
    return fail(p_, "expected '.' after triangle record number " + ts() + ", found " + found(p_));
  ++p_;
  for (int i = 0; i < 3; ++i) {
    p_ = skipBlank(p_);
    if (i > 0 && p_ < end_ && *p_ == ',') p_ = skipBlank(p_ + 1);
    const char* ia = p_;
    if (p_ == end_ || !isDigit(*p_))
      return fail(ia, "triangle " + ts() + ": expected a vertex index, found " + found(ia));
    const Integer n = readInteger();
    if (p_ < end_ && !isBlank(*p_) && *p_ != ',' && *p_ != '/')
      return fail(ia, "triangle " + ts() + ": expected a vertex index, found " + found(ia));
    if (n.value >= vertexCount) {
      const std::string range = vertexCount == 0
                                    ? "the mesh has no vertices"
                                    : "the mesh has " + std::to_string(vertexCount) +
                                          " vertices (0.." + std::to_string(vertexCount - 1) + ")";
      return fail(ia, "index " + std::string(n.text) + " out of range: " + range);
    }
    out[i] = static_cast<uint32_t>(n.value);
  }
  return true;
}

bool Parser::parse(NfgMesh& mesh) {
  if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;  // UTF-8 BOM
  p_ = skipBlank(p_);
  if (!keywordAt(p_, "nrvertices"))
    return fail(p_, "expected 'NrVertices:' at the start of the mesh, found " + found(p_));
  const char* vertexKeyword = p_;
  if (!parseCount("nrvertices", "vertices", vertexCount_)) return false;
  const std::string nv = "NrVertices: " + std::string(vertexCount_.text);
  const int nvLength =
      static_cast<int>(vertexCount_.text.data() + vertexCount_.text.size() - vertexKeyword);

  mesh.vertices.reserve(
      static_cast<size_t>(std::min<uint64_t>(vertexCount_.value, text_.size() / kMinVertexBytes)));
  size_t k = 0;
  for (;; ++k) {
    p_ = skipBlank(p_);
    if (k == vertexCount_.value) break;
    record_ = k;
    if (p_ == end_) {
      fail(p_, nv + " but the file ends after " + std::to_string(k) + " vertex records");
      note(vertexKeyword, nvLength, "the vertex count is given here");
      return false;
    }
    if (keywordAt(p_, "nrindices")) {
      fail(p_, nv + " but 'NrIndices' follows after " + std::to_string(k) + " vertex records");
      note(vertexKeyword, nvLength, "the vertex count is given here");
      return false;
    }
    section_ = Section::Vertices;
    mesh.vertices.emplace_back();
    if (!parseVertex(k, mesh.vertices.back())) return false;
    section_ = Section::Header;
  }
  if (k > std::numeric_limits<uint32_t>::max())
    return fail(p_, nv + " is more vertices than 32-bit indices can address");
  const auto vertexCount = static_cast<uint32_t>(k);

  section_ = Section::Header;
  const std::string after = " after " + std::to_string(k) + " vertex records";
  if (!keywordAt(p_, "nrindices")) {
    if (p_ < end_ && isDigit(*p_)) {
      fail(p_, nv + " but another vertex record follows: expected 'NrIndices:'" + after +
                   ", found " + found(p_));
      note(vertexKeyword, nvLength, "the vertex count is given here");
      return false;
    }
    return fail(p_, "expected 'NrIndices:'" + after + ", found " + found(p_));
  }
  const char* indexKeyword = p_;
  if (!parseCount("nrindices", "indices", indexCount_)) return false;
  const std::string ni = "NrIndices: " + std::string(indexCount_.text);
  const int niLength =
      static_cast<int>(indexCount_.text.data() + indexCount_.text.size() - indexKeyword);
  unsigned mod3 = 0;  // exact even when the value saturated
  for (char c : indexCount_.text) mod3 = (mod3 + static_cast<unsigned>(c - '0')) % 3;
  if (mod3 != 0)
    return fail(indexCount_.text.data(),
                ni + " is not a multiple of 3 (three indices per triangle)");

  const uint64_t triangles = indexCount_.value / 3;
  const auto remaining = static_cast<size_t>(end_ - p_);
  mesh.indices.reserve(static_cast<size_t>(std::min<uint64_t>(indexCount_.value, remaining / 2)));
  size_t t = 0;
  for (;; ++t) {
    p_ = skipBlank(p_);
    if (t == triangles) break;
    record_ = t;
    if (p_ == end_) {
      fail(p_, ni + " but the file ends after " + std::to_string(t) + " triangles (" +
                   std::to_string(3 * t) + " indices)");
      note(indexKeyword, niLength, "the index count is given here");
      return false;
    }
    uint32_t tri[3];
    section_ = Section::Indices;
    if (!parseTriangle(t, vertexCount, tri)) return false;
    section_ = Section::Header;
    mesh.indices.insert(mesh.indices.end(), tri, tri + 3);
  }
  if (p_ != end_) {
    if (isDigit(*p_)) {
      fail(p_, ni + " (" + std::to_string(t) +
                   " triangles) but another triangle record follows, found " + found(p_));
      note(indexKeyword, niLength, "the index count is given here");
      return false;
    }
    return fail(p_, "unexpected " + found(p_) + " after the last triangle");
  }
  return true;
}

// ---- Reporting ----

// A token as quoted in messages: a word up to a separator, one punctuation mark, or one byte.
int Parser::tokenLength(const char* q) const {
  if (q >= end_ || !isPrintable(*q)) return 1;
  if (*q == ',' || *q == ';' || *q == ']' || *q == '[') return 1;
  const char* e = q;
  while (e < end_ && e - q < 24) {
    const char c = *e;
    if (isBlank(c) || !isPrintable(c) || c == ',' || c == ';' || c == ']') break;
    ++e;
    if (c == '[') break;
  }
  return static_cast<int>(e - q);
}

std::string Parser::found(const char* q) const {
  if (q >= end_) return "end of file";
  if (!isPrintable(*q)) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02X",
                  static_cast<unsigned>(static_cast<unsigned char>(*q)));
    return buf;
  }
  // Built by appends: g++ 12 -O3 warns falsely (-Wrestrict) on "'" + std::string.
  std::string s(1, '\'');
  s.append(q, static_cast<size_t>(tokenLength(q)));
  s += '\'';
  return s;
}

// Errors at the end of the text point just past its last token, on a line that has text.
const char* Parser::endOfText() const {
  const char* q = end_;
  while (q > begin_ && isBlank(q[-1])) --q;
  return q;
}

void Parser::place(const char* q, int& line, int& col) const {
  line = 1 + static_cast<int>(std::count(begin_, q, '\n'));
  const char* ls = q;
  while (ls > begin_ && ls[-1] != '\n') --ls;
  col = 1 + static_cast<int>(q - ls);
}

bool Parser::fail(const char* at, std::string message) {
  if (at >= end_) {
    at = endOfText();
    if (section_ == Section::Vertices)
      message += " (NrVertices: " + std::string(vertexCount_.text) +
                 ", the file ends inside vertex record " + std::to_string(record_) + ")";
    else if (section_ == Section::Indices)
      message += " (NrIndices: " + std::string(indexCount_.text) +
                 ", the file ends inside triangle record " + std::to_string(record_) + ")";
  }
  int line = 0, col = 0;
  place(at, line, col);
  SourceReporter r(out_, std::string(file_), text_);
  r.error(line, col, at < end_ ? tokenLength(at) : 1, std::move(message));
  return false;
}

bool Parser::failAfter(const char* lastEnd, std::string message) {
  const char* next = skipBlank(lastEnd);
  // The end of the text keeps fail()'s own message (where the file ends, in which record).
  if (next >= end_ || std::find(lastEnd, next, '\n') == next)
    return fail(next, std::move(message) + ", found " + found(next));
  message += ", found the end of the line (the next line starts with " + found(next) + ")";
  int line = 0, col = 0;
  place(lastEnd, line, col);
  SourceReporter r(out_, std::string(file_), text_);
  r.error(line, col, 1, std::move(message));
  return false;
}

void Parser::note(const char* at, int length, std::string message) {
  int line = 0, col = 0;
  place(at, line, col);
  SourceReporter r(out_, std::string(file_), text_);
  r.note(line, col, length, std::move(message));
}

// The course loaders skipped the record numbers: a misnumbered record is read in file order, and
// the counts decide where each section ends. Said once per section.
void Parser::warnNumbering(const char* at, const Integer& id, const char* noun, size_t expected,
                           bool& warned) {
  if (warned) return;
  warned = true;
  int line = 0, col = 0;
  place(at, line, col);
  SourceReporter r(out_, std::string(file_), text_);
  r.warning(line, col, static_cast<int>(id.text.size()),
            std::string(noun) + " record numbered " + std::string(id.text) + ", expected " +
                std::to_string(expected) + ": record numbers are ignored, records are read in " +
                "file order (further misnumbered " + noun + " records are not reported)");
}

}  // namespace

NfgMesh parseNfg(std::string_view text, std::string_view file, Diagnostics& out) {
  NfgMesh mesh;
  Parser parser(text, file, out);
  if (!parser.parse(mesh)) return {};
  return mesh;
}

}  // namespace phong
