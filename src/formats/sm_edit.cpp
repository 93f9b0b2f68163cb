#include "formats/sm_edit.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include "formats/numbers.h"
#include "formats/sm.h"
#include "formats/text.h"

namespace phong {
namespace {

// Where one field's line is: its values start at token `value`.
struct Site {
  size_t line = 0;
  size_t value = 1;
};

// One record of the file and where its fields are.
struct Record {
  SmRecord kind;
  int id = 0;
  Purpose purpose = Purpose::General;
  std::string section;  // its header as written
  size_t head = 0;      // the ID line (or the header of a camera or fog without one)
  size_t last = 0;      // its last line the reader takes as its own
  std::map<const SmField*, Site> fields;
  std::optional<Site> parameterCount;  // NUM_SPECIFIC_PARAMETER
  std::optional<size_t> lastParameter;
};

// The file's records, read as the reader reads them (sm.cpp): sections by their headers,
// records from their ID lines, and the fields each takes.
class Index {
 public:
  explicit Index(std::string_view text) {
    Diagnostics ignored;
    SourceReporter report(ignored, "", text);
    lines_ = tokenize(text, report);
    SmSection section = SmSection::None;
    Purpose purpose = Purpose::General;
    std::string spelled;
    int current = -1;
    // As the reader (formats/sections.h): past a blank line after the last of the records a
    // section's count gives, an unknown keyword starts notes, ignored up to the next header.
    std::optional<long long> count;
    long long recordLines = 0;
    bool inNotes = false;
    for (size_t i = 0; i < lines_.size(); ++i) {
      const Line& line = lines_[i];
      const bool afterABreak = i > 0 && line.number > lines_[i - 1].number + 1;
      if (isHeader(line)) {
        std::optional<SectionHeader> h = parseHeader(line, report);
        section = h ? smSectionOf(h->name, &purpose) : SmSection::None;
        spelled = h ? h->spelled : "";
        count = h ? h->count : std::nullopt;
        recordLines = 0;
        inNotes = false;
        current = -1;
        if (section == SmSection::Lights && !lightsHeader) lightsHeader = i;
        if (section == SmSection::Camera && normalKey(h->name) == "CAMERA" &&
            !find(SmRecord::Camera))
          current = open(SmRecord::Camera, 0, spelled, i);
        if (section == SmSection::Fog && !find(SmRecord::Fog))
          current = open(SmRecord::Fog, 0, spelled, i);
        continue;
      }
      if (inNotes) continue;
      size_t last = 0;
      const std::string kw = smKeywordOf(smRecordIn(section), line, last);
      const size_t value = last + 1;
      if (kw == "ID") ++recordLines;
      if (kw != "ID" && afterABreak && count && recordLines == *count && recordLines > 0 &&
          !knownIn(section, kw)) {
        inNotes = true;
        continue;
      }
      if (kw == "ID" && section != SmSection::Fog && section != SmSection::None) {
        current = -1;
        long long id = 0;
        if (line.tokens.size() < 2 || !parseInteger(line.tokens[1].text, id) || id < 0 ||
            id > 1'000'000'000)
          continue;
        if (section == SmSection::Objects) {
          current = open(SmRecord::Object, static_cast<int>(id), spelled, i);
          records.back().purpose = purpose;
        } else if (section == SmSection::Lights)
          current = open(SmRecord::Light, static_cast<int>(id), spelled, i);
        else if (const Record* camera = find(SmRecord::Camera); !camera)
          current = open(SmRecord::Camera, static_cast<int>(id), spelled, i);
        else if (camera->head + 1 == i && isHeader(lines_[camera->head]))
          current = static_cast<int>(camera - records.data());  // #CAMERA, then its ID
        continue;
      }
      if (section == SmSection::Lights) {
        if (const SmField* f = findSmField(SmRecord::Ambient, kw, false)) {
          const Record* a = find(SmRecord::Ambient);
          add(a ? static_cast<int>(a - records.data()) : open(SmRecord::Ambient, 0, spelled, i), f,
              i, value);
          continue;
        }
      }
      if (section == SmSection::Lights || section == SmSection::Camera)
        if (const SmField* f = findHeaderlessFog(kw)) {
          const Record* fog = find(SmRecord::Fog);
          add(fog ? static_cast<int>(fog - records.data()) : open(SmRecord::Fog, 0, spelled, i), f,
              i, value);
          continue;
        }
      if (current < 0) continue;
      Record& r = records[static_cast<size_t>(current)];
      const SmField* f = findSmKeyword(r.kind, kw);
      if (!f) continue;
      if (f->key == SmKey::ParameterCount) {
        if (!r.parameterCount) r.parameterCount = Site{i, 1};
        r.last = i;
      } else if (f->edited()) {
        add(current, f, i, value);
      } else if (r.kind == SmRecord::Object) {
        r.last = i;  // its counts and lists, which keep it going
      }
    }
  }

  // Whether the reader takes keyword `kw` in `section` (else, past the count, it starts notes).
  static bool knownIn(SmSection section, const std::string& kw) {
    switch (section) {
      case SmSection::Objects:
        return findSmKeyword(SmRecord::Object, kw) != nullptr;
      case SmSection::Lights:
        return findSmKeyword(SmRecord::Light, kw) || findSmField(SmRecord::Ambient, kw, false) ||
               findHeaderlessFog(kw);
      case SmSection::Camera:
        return findSmKeyword(SmRecord::Camera, kw) || findHeaderlessFog(kw);
      case SmSection::Fog:
        return findSmKeyword(SmRecord::Fog, kw) != nullptr;
      case SmSection::None:
        return true;
    }
    return true;
  }

  const std::vector<Line>& lines() const { return lines_; }
  std::vector<Record> records;
  std::optional<size_t> lightsHeader;

  const Record* find(SmRecord kind) const {
    for (const Record& r : records)
      if (r.kind == kind) return &r;
    return nullptr;
  }

 private:
  int open(SmRecord kind, int id, const std::string& section, size_t line) {
    records.push_back({kind, id, Purpose::General, section, line, line, {}, {}, {}});
    return static_cast<int>(records.size()) - 1;
  }

  void add(int record, const SmField* f, size_t line, size_t value) {
    Record& r = records[static_cast<size_t>(record)];
    r.fields.try_emplace(f, Site{line, value});  // the reader takes the first
    r.last = std::max(r.last, line);
    if (f->parameter) r.lastParameter = line;
  }

  std::vector<Line> lines_;
};

bool sameValue(const ValueSpec& spec, std::string_view written, std::string_view wanted) {
  switch (spec.kind) {
    case ValueKind::Numbers: {
      double a = 0, b = 0;
      return parseDouble(written, a) == NumberStatus::Ok &&
             parseDouble(wanted, b) == NumberStatus::Ok &&
             static_cast<float>(a) == static_cast<float>(b);
    }
    case ValueKind::Integer:
    case ValueKind::Count:
    case ValueKind::Id: {
      long long a = 0, b = 0;
      return parseInteger(written, a) && parseInteger(wanted, b) && a == b;
    }
    case ValueKind::Word: {
      const auto meaning = [&](std::string_view w) {
        return wordValue(spec.words(), Token{w}, spec.numbered).value_or(-1);
      };
      return meaning(written) == meaning(wanted);
    }
    default:
      return written == wanted;
  }
}

std::vector<std::string> splitValues(std::string_view v) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < v.size()) {
    while (i < v.size() && (v[i] == ',' || v[i] == ' ' || v[i] == '\t')) ++i;
    size_t start = i;
    while (i < v.size() && v[i] != ',' && v[i] != ' ' && v[i] != '\t') ++i;
    if (i > start) out.emplace_back(v.substr(start, i - start));
  }
  return out;
}

std::string fieldNames(SmRecord r) {
  std::string out;
  for (const SmField& f : smFields(r)) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

// The file's own ways: its line ending, what stands between two numbers of a line.
struct Style {
  std::string eol = "\n";
  std::string separator = ", ";
};

Style styleOf(std::string_view text, const std::vector<Line>& lines) {
  Style s;
  if (size_t nl = text.find('\n'); nl != std::string_view::npos && nl > 0 && text[nl - 1] == '\r')
    s.eol = "\r\n";
  for (const Line& l : lines) {
    double a = 0, b = 0;
    if (l.tokens.size() >= 3 && parseDouble(l.tokens[1].text, a) == NumberStatus::Ok &&
        parseDouble(l.tokens[2].text, b) == NumberStatus::Ok) {
      const size_t from = static_cast<size_t>(l.tokens[1].col - 1 + l.tokens[1].width());
      s.separator =
          std::string(l.raw.substr(from, static_cast<size_t>(l.tokens[2].col - 1) - from));
      break;
    }
  }
  return s;
}

struct Change {
  size_t offset = 0, length = 0;
  std::string text;
  size_t order = 0;  // among insertions at one offset, the earlier comes first
};

class Editor {
 public:
  Editor(std::string_view text, std::string_view file, Diagnostics& out)
      : text_(text),
        report_(out, std::string(file), text),
        index_(text),
        style_(styleOf(text, index_.lines())) {}

  bool apply(std::span<const SmEdit> edits) {
    // A later edit of a field replaces an earlier one; the others keep their order.
    std::vector<const SmEdit*> kept;
    std::vector<const SmField*> fields;
    bool ok = true;
    for (const SmEdit& e : edits) {
      const SmField* f = findSmField(e.record, e.field, true);
      if (!f) {
        report_.error("'" + e.spelled + "': a " + std::string(smRecordName(e.record)) +
                      " has no field '" + e.field + "': expected " + fieldNames(e.record));
        ok = false;
        continue;
      }
      for (size_t k = 0; k < kept.size(); ++k)
        if (fields[k] == f && kept[k]->record == e.record && kept[k]->id == e.id &&
            kept[k]->purpose == e.purpose) {
          kept.erase(kept.begin() + static_cast<long>(k));
          fields.erase(fields.begin() + static_cast<long>(k));
          break;
        }
      kept.push_back(&e);
      fields.push_back(f);
    }
    for (size_t k = 0; k < kept.size(); ++k) ok = edit(*kept[k], *fields[k]) && ok;
    return ok;
  }

  std::string result() const {
    std::vector<Change> changes = changes_;
    for (size_t k = 0; k < changes.size(); ++k) changes[k].order = k;
    // From the end, so that each offset still holds; of two at one offset the later first.
    std::sort(changes.begin(), changes.end(), [](const Change& a, const Change& b) {
      return a.offset != b.offset ? a.offset > b.offset : a.order > b.order;
    });
    std::string out(text_);
    for (const Change& c : changes) out.replace(c.offset, c.length, c.text);
    return out;
  }

 private:
  bool fail(const SmEdit& e, const std::string& why) {
    report_.error("'" + e.spelled + "': " + why);
    return false;
  }

  bool edit(const SmEdit& e, const SmField& f) {
    if (e.remove) {
      const Record* r = record(e);
      if (r)
        if (auto at = r->fields.find(&f); at != r->fields.end()) removeLine(at->second.line);
      return r || (e.record != SmRecord::Object && e.record != SmRecord::Light);
    }
    std::vector<std::string> values;
    const ValueSpec& spec = f.value;
    if (spec.kind == ValueKind::Text) {
      const size_t from = e.value.find_first_not_of(" \t"), to = e.value.find_last_not_of(" \t");
      if (from != std::string::npos) values.push_back(e.value.substr(from, to - from + 1));
    } else {
      values = splitValues(e.value);
    }
    const std::string field = std::string(smRecordName(e.record)) + " " + f.name;
    const int n = static_cast<int>(values.size());
    const std::string expected = expectedValue(spec);
    if (n < spec.minCount || n > spec.maxCount) {
      const std::string counts = spec.minCount == spec.maxCount
                                     ? std::to_string(spec.minCount)
                                     : std::to_string(spec.minCount) + " to " +
                                           std::to_string(spec.maxCount);
      return fail(e, field + " takes " + counts + " value" + (spec.maxCount > 1 ? "s" : "") +
                         " (" + expected + "), given " + std::to_string(n));
    }
    for (const std::string& v : values) {
      if (v == "*" && spec.kind == ValueKind::Numbers) continue;
      if (!acceptsValue(spec, v)) return fail(e, field + " expects " + expected + ", found '" + v + "'");
    }

    const Record* r = record(e);
    if (!r && (e.record == SmRecord::Object || e.record == SmRecord::Light)) return false;
    if (r)
      if (auto at = r->fields.find(&f); at != r->fields.end()) {
        replace(f, at->second, values);
        return true;
      }
    if (e.onlyWhereWritten) return true;
    if (std::find(values.begin(), values.end(), "*") != values.end())
      return fail(
          e, field + ": '*' keeps a value the line has, but the record has no " + f.name + " line");
    if (r)
      insert(*r, f, values);
    else
      addSection(e.record, f, values);
    return true;
  }

  // The record an edit names; nothing (reported) when the file has no such object or light, or
  // two of them.
  const Record* record(const SmEdit& e) {
    if (e.record != SmRecord::Object && e.record != SmRecord::Light) return index_.find(e.record);
    std::vector<const Record*> found;
    std::vector<int> ids;
    for (const Record& r : index_.records)
      if (r.kind == e.record && (!e.purpose || r.purpose == *e.purpose)) {
        ids.push_back(r.id);
        if (r.id == e.id) found.push_back(&r);
      }
    const std::string what = smRecordName(e.record);
    if (found.size() == 1) return found[0];
    if (found.empty()) {
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      fail(e, "no " + what + " with ID " + std::to_string(e.id) + " in the file: " + what +
                  " IDs: " + joinIds(ids));
    } else {
      fail(e, what + " ID " + std::to_string(e.id) + " is in both " + found[0]->section +
                  " (line " + std::to_string(index_.lines()[found[0]->head].number) + ") and " +
                  found[1]->section + " (line " +
                  std::to_string(index_.lines()[found[1]->head].number) +
                  "): edit the file by hand");
    }
    return nullptr;
  }

  size_t offsetOf(const Line& l, const Token& t) const {
    return static_cast<size_t>(l.raw.data() - text_.data()) + static_cast<size_t>(t.col - 1);
  }

  void replace(const SmField& f, const Site& site, const std::vector<std::string>& values) {
    const Line& l = index_.lines()[site.line];
    const size_t written = l.tokens.size() - std::min(site.value, l.tokens.size());
    if (f.value.kind == ValueKind::Text) {
      const std::string_view old =
          written ? l.span(site.value, l.tokens.size() - 1) : std::string_view();
      if (old == values[0]) return;
      const size_t at = written ? offsetOf(l, l.tokens[site.value])
                                : offsetOf(l, l.tokens.back()) + l.tokens.back().text.size();
      changes_.push_back({at, old.size(), (written ? "" : " ") + values[0]});
      return;
    }
    for (size_t k = 0; k < values.size(); ++k) {
      if (values[k] == "*") continue;
      if (k < written) {
        const Token& t = l.tokens[site.value + k];
        if (!sameValue(f.value, t.text, values[k]))
          changes_.push_back({offsetOf(l, t), static_cast<size_t>(t.width()), values[k]});
        continue;
      }
      // More components than the line gives: after its last, as its others are separated.
      const Token& last = l.tokens.back();
      std::string separator = style_.separator;
      if (written >= 2) {
        const Token& before = l.tokens[l.tokens.size() - 2];
        const size_t from = static_cast<size_t>(before.col - 1 + before.width());
        separator = std::string(l.raw.substr(from, static_cast<size_t>(last.col - 1) - from));
      } else if (written == 0) {
        separator = " ";
      }
      changes_.push_back(
          {offsetOf(l, last) + static_cast<size_t>(last.width()), 0, separator + values[k]});
    }
  }

  // A new line for `f`, indented as `like` and, when that is a field's line, with its keyword
  // spelt in the same case and with the same colon.
  std::string newLine(const SmField& f, const std::vector<std::string>& values,
                      const Line& like) const {
    std::string keyword = f.writtenKeyword();
    const std::string_view kw = like.tokens[0].text;
    if (!isHeader(like) && keywordOf(like.tokens[0]) != "ID") {
      const bool hasUpper =
          std::any_of(kw.begin(), kw.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
      const bool hasLower =
          std::any_of(kw.begin(), kw.end(), [](char c) { return c >= 'a' && c <= 'z'; });
      if (hasLower && !hasUpper)
        for (char& c : keyword) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
      else if (hasLower && f.mixedCase)
        keyword = f.mixedCase;
      if (kw.size() > 1 && kw.back() == ':') keyword += ':';
    }
    return std::string(like.raw.substr(0, static_cast<size_t>(like.tokens[0].col - 1))) +
           fieldText(keyword, values);
  }

  // "KEYWORD v1, v2, v3" with the file's separator between the values.
  std::string fieldText(const std::string& keyword, const std::vector<std::string>& values) const {
    std::string text = keyword;
    for (size_t k = 0; k < values.size(); ++k) text += (k ? style_.separator : " ") + values[k];
    return text;
  }

  // The offset just past line `l` and its '\r', before its '\n' (or at the end of the text).
  size_t endOf(const Line& l) const {
    size_t end = static_cast<size_t>(l.raw.data() - text_.data()) + l.raw.size();
    if (end < text_.size() && text_[end] == '\r') ++end;
    return end;
  }

  // Takes line `index` away with its line ending.
  void removeLine(size_t index) {
    const Line& l = index_.lines()[index];
    const size_t start = static_cast<size_t>(l.raw.data() - text_.data());
    size_t end = endOf(l);
    if (end < text_.size()) ++end;  // its '\n'
    changes_.push_back({start, end - start, ""});
  }

  // Inserts `lines` (each without its ending) after line `after`.
  void insertAfter(size_t after, const std::string& lines) {
    const size_t end = endOf(index_.lines()[after]);
    if (end < text_.size()) {  // its '\n'
      changes_.push_back({end + 1, 0, lines + style_.eol});
    } else {  // the last line, maybe without an ending: the file keeps ending as it did
      changes_.push_back({end, 0, style_.eol + lines});
    }
  }

  void insert(const Record& r, const SmField& f, const std::vector<std::string>& values) {
    const std::vector<Line>& lines = index_.lines();
    // A parameter goes into its object's NUM_SPECIFIC_PARAMETER block, which counts it.
    size_t after = r.last;
    if (f.parameter && r.parameterCount) {
      after = r.lastParameter.value_or(r.parameterCount->line);
      const Line& countLine = lines[r.parameterCount->line];
      long long count = 0;
      if (countLine.tokens.size() > 1 && parseInteger(countLine.tokens[1].text, count))
        changes_.push_back({offsetOf(countLine, countLine.tokens[1]),
                            static_cast<size_t>(countLine.tokens[1].width()),
                            std::to_string(count + 1)});
    }
    insertAfter(after, newLine(f, values, lines[after]));
  }

  // A camera, ambient light or fog the file does not have: a section of its own at the end (or
  // the ambient lines after the #LIGHTS header).
  void addSection(SmRecord kind, const SmField& f, const std::vector<std::string>& values) {
    const std::string line = fieldText(f.writtenKeyword(), values);
    if (kind == SmRecord::Ambient && index_.lightsHeader) {
      insertAfter(*index_.lightsHeader, line);
      return;
    }
    const char* header = kind == SmRecord::Camera ? "#CAMERA"
                         : kind == SmRecord::Fog  ? "#FOG"
                                                  : "#LIGHTS";
    std::string& section = sections_[header];
    if (section.empty()) section = header;
    section += style_.eol + line;
  }

 public:
  // The sections addSection made, at the end of the file.
  void appendSections() {
    for (const auto& [header, body] : sections_) {
      const bool endsWithLine = text_.empty() || text_.back() == '\n';
      changes_.push_back(
          {text_.size(), 0,
           endsWithLine ? style_.eol + body + style_.eol : style_.eol + style_.eol + body});
    }
  }

 private:
  std::string_view text_;
  SourceReporter report_;
  Index index_;
  Style style_;
  std::vector<Change> changes_;
  std::map<std::string, std::string> sections_;
};

}  // namespace

std::optional<SmEdit> parseSmEdit(std::string_view text, std::string& error) {
  const size_t eq = text.find('=');
  const char* form =
      "expected KEY=VALUE with KEY object.ID.FIELD, light.ID.FIELD, camera.FIELD, "
      "ambient.COLOR, ambient.WEIGHT or fog.COLOR|START|RANGE";
  auto bad = [&](const std::string& why) {
    error = "'" + std::string(text) + "': " + why;
    return std::nullopt;
  };
  if (eq == std::string_view::npos) return bad(form);
  const std::string_view key = text.substr(0, eq), value = text.substr(eq + 1);
  if (value.find_first_not_of(" \t,") == std::string_view::npos) return bad("no value after '='");
  std::vector<std::string_view> parts;
  for (size_t from = 0;;) {
    const size_t dot = key.find('.', from);
    parts.push_back(key.substr(from, dot == std::string_view::npos ? dot : dot - from));
    if (dot == std::string_view::npos) break;
    from = dot + 1;
  }
  SmEdit e;
  e.value = std::string(value);
  e.spelled = std::string(text);
  const std::string record = upper(parts[0]);
  const bool withId = record == "OBJECT" || record == "LIGHT";
  if (record == "OBJECT")
    e.record = SmRecord::Object;
  else if (record == "LIGHT")
    e.record = SmRecord::Light;
  else if (record == "CAMERA")
    e.record = SmRecord::Camera;
  else if (record == "AMBIENT")
    e.record = SmRecord::Ambient;
  else if (record == "FOG")
    e.record = SmRecord::Fog;
  else
    return bad(form);
  if (parts.size() != (withId ? 3u : 2u) || parts.back().empty()) return bad(form);
  if (withId) {
    long long id = 0;
    if (!parseInteger(parts[1], id) || id < 0 || id > 1'000'000'000)
      return bad("'" + std::string(parts[1]) + "' is not an ID: expected " + std::string(parts[0]) +
                 ".ID.FIELD with ID a whole number");
    e.id = static_cast<int>(id);
  }
  e.field = std::string(parts.back());
  return e;
}

std::string smNumber(float v) { return shortestNumber(v); }

std::optional<std::string> editSm(std::string_view text, std::string_view file,
                                  std::span<const SmEdit> edits, Diagnostics& out) {
  Editor editor(text, file, out);
  if (!editor.apply(edits)) return std::nullopt;
  editor.appendSections();
  std::string edited = editor.result();
  Diagnostics before, after;
  parseSm(text, file, before);
  parseSm(edited, file, after);
  if (after.errorCount() > before.errorCount()) {
    for (const Diagnostic& d : after.items()) out.add(d);
    return std::nullopt;
  }
  return edited;
}

bool replaceFile(const std::filesystem::path& path, std::string_view contents, std::string& error) {
  namespace fs = std::filesystem;
  const fs::path temp = path.parent_path() / ("." + path.filename().string() + ".phong-" +
                                              std::to_string(::getpid()) + ".tmp");
  {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    if (!f) {
      error = "cannot write " + temp.string() + " (to replace " + path.string() + ")";
      return false;
    }
    f.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    f.close();
    if (!f) {
      error = "cannot write " + temp.string() + " (to replace " + path.string() + ")";
      std::error_code ignored;
      fs::remove(temp, ignored);
      return false;
    }
  }
  std::error_code ec;
  const fs::perms perms = fs::status(path, ec).permissions();
  if (!ec) fs::permissions(temp, perms, ec);
  fs::rename(temp, path, ec);
  if (ec) {
    error = "cannot replace " + path.string() + ": " + ec.message();
    std::error_code ignored;
    fs::remove(temp, ignored);
    return false;
  }
  return true;
}

}  // namespace phong
