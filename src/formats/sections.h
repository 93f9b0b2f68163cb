// The skeleton RM.txt and SM.txt share: "#Name: n" header lines open sections, "ID n" lines start
// their records, and a header's count is checked against the records that follow.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/keys.h"
#include "formats/record.h"
#include "formats/rm.h"
#include "formats/text.h"

namespace phong {

class SectionReader {
 public:
  // Reads the text. Each header line goes to startSection, which opens its section with open();
  // each line of an open section goes to sectionLine; endSection ends each open section, at the
  // next header or at the end. Lines before any section are reported (once); those of a section
  // that did not open, and the notes past a section's records (notes()), are skipped.
  void read();

 protected:
  // `example`: the header that the message about lines before any section suggests
  // ("#Models: 1").
  SectionReader(std::string_view text, std::string_view file, Diagnostics& out,
                std::string example);
  virtual ~SectionReader() = default;

  virtual void startSection(const Line& header) = 0;
  virtual void sectionLine(const Line& line) = 0;
  virtual void endSection() = 0;
  // Lines the format skips wherever they stand, as if blank (EM.txt's "----" separators).
  virtual bool ignored(const Line&) const { return false; }

  // The row of `sections` that a header line names by the spelling rules (keys.h), its section
  // now open; nothing when the header is malformed or names no section, both reported
  // ("unknown <fileName> section '#X': expected <expected>", and "did you mean" a close one),
  // and its lines are skipped.
  template <class Info>
  const Info* open(const Line& header, const KeyTable<Info>& sections, std::string_view fileName,
                   std::string_view expected);

  // An "ID n" line, `args` at its ID keyword: the record's ID, place and `purpose` (its label is
  // the caller's: labelOf). It counts as a record even when its ID is malformed, which is
  // reported: then nothing, and its lines are skipped quietly (needRecord).
  std::optional<RecordHead> startRecord(const Line& line, Args& args, Purpose purpose);
  // A statement whose key, at `args`, no row of its record reads. With `hint` (a "did you mean"
  // naming close keys) or a word no key could be: an error, "unknown <noun> 'X' in <where>:
  // expected <expected>; <hint>", and false. Otherwise a key of the author's own program: a
  // warning saying it is skipped, and true (the caller skips its values).
  bool unknownKey(const Args& args, std::string_view noun, std::string_view where,
                  std::string_view expected, const std::string& hint);
  // The label after an ID: the line from token `first` on as written, else its comment.
  static std::string labelOf(const Line& line, size_t first);
  // A line outside any record: "expected 'ID n' to start <what> in #X, found '...'", reported
  // once until the next ID line.
  void needRecord(const Line& line, std::string_view what);
  // For a line that is no record line, at `at`: past the last of the records the header counts
  // and after a blank line, the author's notes, which the original readers, stopping after the
  // count, never read: warns, skips the rest of the section and returns true.
  bool notes(const Place& at);
  // Reports a header count that `found` records do not match: "#Name<separator>3 but 2
  // record(s) follow<more>".
  void checkCount(long long found, std::string_view separator, std::string_view more = {});
  // The count a line of the section gives in place of the header's (LIGHTSCOUNT 2), at `at`,
  // spelt `spelled` in messages.
  void recount(long long count, const Place& at, std::string spelled);
  // Whether `head`'s ID is new to `list` (within its purpose); if not, reports `duplicate` at it
  // with a note at the first.
  template <class Desc>
  bool newId(const std::vector<Desc>& list, const RecordHead& head, const std::string& duplicate);

  const SectionHeader& header() const { return header_; }
  long long records() const { return records_; }

  SourceReporter report_;

 private:
  void close();

  std::string_view text_;
  std::string example_;
  SectionHeader header_;
  int countLine_ = 0;  // where header_.count was given
  long long records_ = 0;
  bool open_ = false;
  bool skipping_ = false;    // the lines of a section that did not open
  bool skipRecord_ = false;  // the lines of a record whose ID was malformed
  bool inNotes_ = false;     // past the counted records, in the author's notes
  bool reportedNoSection_ = false;
  bool afterABreak_ = false;  // the line being read follows blank or comment lines
  int lastLine_ = 0;          // the number of the last line that held something
};

template <class Info>
const Info* SectionReader::open(const Line& line, const KeyTable<Info>& sections,
                                std::string_view fileName, std::string_view expected) {
  std::optional<SectionHeader> h = parseHeader(line, report_);
  const Info* found = nullptr;
  if (h) {
    found = sections.find(h->name);
    if (!found) {
      const std::string hint = didYouMean(sections.near(h->name));
      report_.error(line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col,
                    "unknown " + std::string(fileName) + " section '" + h->spelled +
                        "': expected " + std::string(expected) + (hint.empty() ? "" : "; " + hint));
    }
  }
  skipping_ = !found;
  if (!found) return nullptr;
  header_ = std::move(*h);
  countLine_ = line.number;
  records_ = 0;
  open_ = true;
  return found;
}

template <class Desc>
bool SectionReader::newId(const std::vector<Desc>& list, const RecordHead& head,
                          const std::string& duplicate) {
  for (const Desc& d : list)
    if (d.head.id == head.id && d.head.purpose == head.purpose) {
      report_.error(head.place.line, head.place.col, 2, duplicate);
      report_.note(d.head.place.line, d.head.place.col, 2,
                   "ID " + std::to_string(head.id) + " was first defined here");
      return false;
    }
  return true;
}

}  // namespace phong
