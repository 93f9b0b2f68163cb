#include "formats/sections.h"

namespace phong {

SectionReader::SectionReader(std::string_view text, std::string_view file, Diagnostics& out,
                             std::string example)
    : report_(out, std::string(file), text), text_(text), example_(std::move(example)) {}

void SectionReader::read() {
  readLines(text_, report_, [this](const Line& line) {
    if (ignored(line)) return;
    afterABreak_ = line.number > lastLine_ + 1;
    lastLine_ = line.number;
    if (isHeader(line)) {
      close();
      startSection(line);
      return;
    }
    if (skipping_ || inNotes_) return;
    if (!open_) {
      if (!reportedNoSection_)
        report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                      "expected a section header such as '" + example_ + "' before '" +
                          std::string(line.tokens[0].text) + "'");
      reportedNoSection_ = true;
      return;
    }
    sectionLine(line);
  });
  close();
}

void SectionReader::close() {
  if (open_) endSection();
  open_ = false;
  skipRecord_ = false;
  inNotes_ = false;
}

std::optional<RecordHead> SectionReader::startRecord(const Line& line, Args& args,
                                                     Purpose purpose) {
  ++records_;  // a record, even when its ID is malformed: the count check stays quiet
  std::optional<IdRef> id = args.id();
  skipRecord_ = !id;
  if (!id) return std::nullopt;
  RecordHead head;
  head.id = id->id;
  head.place = {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
  head.purpose = purpose;
  return head;
}

bool SectionReader::unknownKey(const Args& args, std::string_view noun, std::string_view where,
                               std::string_view expected, const std::string& hint) {
  const Place at = args.keywordPlace();
  const std::string written(args.keyword().text);
  if (hint.empty() && looksLikeKey(args.keyword())) {
    report_.warning(at.line, at.col, at.length,
                    "unknown " + std::string(noun) + " '" + written + "' in " + std::string(where) +
                        ", close to none phong reads (" + std::string(expected) +
                        "): skipped with its values, as a key of the program the file was "
                        "written for");
    return true;
  }
  report_.error(at.line, at.col, at.length,
                "unknown " + std::string(noun) + " '" + written + "' in " + std::string(where) +
                    ": expected " + std::string(expected) + (hint.empty() ? "" : "; " + hint));
  return false;
}

std::string SectionReader::labelOf(const Line& line, size_t first) {
  return std::string(first < line.tokens.size() ? line.span(first, line.tokens.size() - 1)
                                                : line.comment);
}

void SectionReader::needRecord(const Line& line, std::string_view what) {
  if (!skipRecord_)
    report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                  "expected 'ID n' to start " + std::string(what) + " in " + header_.spelled +
                      ", found '" + std::string(line.tokens[0].text) + "'");
  skipRecord_ = true;
}

bool SectionReader::notes(const Place& at) {
  if (!afterABreak_ || !header_.count || records_ != *header_.count || records_ == 0) return false;
  inNotes_ = true;
  report_.warning(at.line, at.col, at.length,
                  "text after the last of the " + std::to_string(*header_.count) + " records of " +
                      header_.spelled +
                      ", past a blank line (not a record line): ignored up to the next section "
                      "header, as the original reader stopped after its count");
  return true;
}

void SectionReader::checkCount(long long found, std::string_view separator, std::string_view more) {
  if (!open_ || !header_.count || *header_.count == found) return;
  const std::string count = std::to_string(*header_.count);
  report_.error(countLine_, header_.countCol, static_cast<int>(count.size()),
                header_.spelled + std::string(separator) + count + " but " + std::to_string(found) +
                    " record(s) follow" + std::string(more));
}

void SectionReader::recount(long long count, const Place& at, std::string spelled) {
  header_.count = count;
  header_.countCol = at.col;
  header_.spelled = std::move(spelled);
  countLine_ = at.line;
}

}  // namespace phong
