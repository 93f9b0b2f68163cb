// The section reader under RM.txt and SM.txt (sections.h), with a reader of its own: headers,
// records, counts, and the lines that belong to neither.
#include "formats/sections.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace phong {
namespace {

struct ListInfo {
  const char* name;
  const char* spellings;
  Purpose purpose;
};

constexpr ListInfo kLists[] = {{"#Items", "ITEM*", Purpose::General},
                               {"#SkyItems", "SKY ITEM*", Purpose::Skybox}};
const KeyTable<ListInfo> kListTable{std::span<const ListInfo>(kLists)};

struct Item {
  RecordHead head;
  int words = 0;  // WORD lines
};

// Sections of items: "ID n label", then WORD lines; anything else is unknown.
class ItemReader : public SectionReader {
 public:
  ItemReader(std::string_view text, Diagnostics& out)
      : SectionReader(text, "T.txt", out, "#Items: 1") {}

  std::vector<Item> items;
  std::vector<std::string> opened;  // each section's header, as spelt
  int ended = 0;                    // sections ended
  std::vector<int> lines;           // the lines sectionLine was given

 private:
  void startSection(const Line& line) override {
    list_ = open(line, kListTable, "T.txt", "#Items or #SkyItems");
    if (list_) opened.push_back(header().spelled);
  }

  void sectionLine(const Line& line) override {
    lines.push_back(line.number);
    if (iequals(line.tokens[0].text, "ID")) {
      endRecord();
      Args args(line, 0, report_);
      std::optional<RecordHead> head = startRecord(line, args, list_->purpose);
      if (!head) return;
      current_.emplace();
      current_->head = *head;
      current_->head.label = labelOf(line, args.position());
      return;
    }
    if (!current_) {
      needRecord(line, "an item");
      return;
    }
    if (iequals(line.tokens[0].text, "WORD")) {
      ++current_->words;
      return;
    }
    if (iequals(line.tokens[0].text, "COUNT") && line.tokens.size() > 1) {
      recount(std::stoll(std::string(line.tokens[1].text)),
              {line.number, line.tokens[1].col, line.tokens[1].width()}, "COUNT");
      return;
    }
    const Place at{line.number, line.tokens[0].col, line.tokens[0].width()};
    if (notes(at)) return;
    report_.error(at.line, at.col, at.length, "unknown");
  }

  void endSection() override {
    endRecord();
    checkCount(records(), ": ", " (items)");
    ++ended;
  }

  void endRecord() {
    if (!current_) return;
    if (newId(items, current_->head, "duplicate item " + std::to_string(current_->head.id)))
      items.push_back(*current_);
    current_.reset();
  }

  const ListInfo* list_ = nullptr;
  std::optional<Item> current_;
};

struct Read {
  std::vector<Item> items;
  std::vector<std::string> opened;
  int ended = 0;
  std::vector<int> lines;
  Diagnostics diags;
};

Read read(std::string_view text) {
  Read r;
  ItemReader reader(text, r.diags);
  reader.read();
  r.items = reader.items;
  r.opened = reader.opened;
  r.ended = reader.ended;
  r.lines = reader.lines;
  return r;
}

// Every diagnostic as "line:col+length severity: message".
std::vector<std::string> messages(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Diagnostic& x : d.items())
    out.push_back(std::to_string(x.line) + ":" + std::to_string(x.col) + "+" +
                  std::to_string(x.length) + " " +
                  (x.severity == Severity::Error     ? "error"
                   : x.severity == Severity::Warning ? "warning"
                                                     : "note") +
                  ": " + x.message);
  return out;
}

TEST(SectionReader, RecordsInSections) {
  const Read r = read(
      "#Items: 2\nID 0 first one\nWORD\nWORD\n// a comment\nID 1 // second\n"
      "#SkyItems\nID 0\nWORD\n");
  EXPECT_TRUE(messages(r.diags).empty()) << format(r.diags);
  EXPECT_EQ(r.opened, (std::vector<std::string>{"#Items", "#SkyItems"}));
  EXPECT_EQ(r.ended, 2);                                     // before #SkyItems, and at the end
  EXPECT_EQ(r.lines, (std::vector<int>{2, 3, 4, 6, 8, 9}));  // no headers, no comments
  ASSERT_EQ(r.items.size(), 3u);
  EXPECT_EQ(r.items[0].head.label, "first one");
  EXPECT_EQ(r.items[0].words, 2);
  EXPECT_EQ(r.items[0].head.place.line, 2);
  EXPECT_EQ(r.items[0].head.place.col, 1);
  EXPECT_EQ(r.items[0].head.place.length, 14);  // the whole ID line
  EXPECT_EQ(r.items[1].head.label, "second");   // the comment, when nothing follows the ID
  EXPECT_EQ(r.items[2].head.purpose, Purpose::Skybox);
  EXPECT_EQ(r.items[2].head.id, 0);  // the same ID as item 0, in another list
}

TEST(SectionReader, LinesBeforeAnySectionAreReportedOnce) {
  const Read r = read("WORD\n  other\n#Items\nID 0\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{
                "1:1+4 error: expected a section header such as '#Items: 1' before 'WORD'"}));
  EXPECT_EQ(r.items.size(), 1u);
}

TEST(SectionReader, AnUnknownSectionIsSkippedToTheNextHeader) {
  const Read r = read("#Items\nID 0\n#Bogus: 1\nID 5\nWORD\n#Items: 1\nID 1\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{
                "3:1+9 error: unknown T.txt section '#Bogus': expected #Items or #SkyItems"}));
  EXPECT_EQ(r.lines, (std::vector<int>{2, 7}));
  EXPECT_EQ(r.ended, 2);  // the sections that opened
  ASSERT_EQ(r.items.size(), 2u);
  EXPECT_EQ(r.items[1].head.id, 1);
}

TEST(SectionReader, AMalformedHeaderIsReportedAndSkipped) {
  const Read r = read("#Items: many\nID 0\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{"1:9+4 error: expected a non-negative record count after "
                                      "#Items, found 'many'"}));
  EXPECT_TRUE(r.lines.empty());
}

TEST(SectionReader, TheHeadersCountIsCheckedAtItsCount) {
  const Read r = read("#Items: 3\nID 0\nID 1\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{"1:9+1 error: #Items: 3 but 2 record(s) follow (items)"}));
  // A count given in the section instead, at its own place and spelling.
  const Read again = read("#Items: 3\nID 0\nCOUNT 12\n");
  EXPECT_EQ(messages(again.diags),
            (std::vector<std::string>{"3:7+2 error: COUNT: 12 but 1 record(s) follow (items)"}));
}

TEST(SectionReader, AMalformedIdCountsAndItsLinesAreSkippedQuietly) {
  const Read r = read("#Items: 2\nID x\nWORD\nWORD\nID 1\nWORD\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{"2:4+1 error: expected an ID (an integer from 0 to "
                                      "2147483647) after ID, found 'x'"}));
  ASSERT_EQ(r.items.size(), 1u);
  EXPECT_EQ(r.items[0].words, 1);
}

TEST(SectionReader, ALineBeforeTheFirstRecordIsReportedOnce) {
  const Read r = read("#Items\nWORD\nWORD\nID 0\n#SkyItems: 0\nWORD\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{
                "2:1+4 error: expected 'ID n' to start an item in #Items, found 'WORD'",
                "6:1+4 error: expected 'ID n' to start an item in #SkyItems, found 'WORD'"}));
}

TEST(SectionReader, NotesPastTheCountedRecordsAfterABlankLine) {
  const Read r = read("#Items: 1\nID 0\nWORD\n\nThese are notes.\nWORD\nmore\n#Items\nID 1\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{
                "5:1+5 warning: text after the last of the 1 records of #Items, past a blank line "
                "(not a record line): ignored up to the next section header, as the original "
                "reader stopped after its count"}));
  EXPECT_EQ(r.lines, (std::vector<int>{2, 3, 5, 9}));
  ASSERT_EQ(r.items.size(), 2u);
  EXPECT_EQ(r.items[0].words, 1);
}

TEST(SectionReader, NoNotesWithoutABreakOrBeforeTheCount) {
  // Straight after a record line, or with records still to come: an unknown line.
  const Read r =
      read("#Items: 1\nID 0\nnotes\n#Items: 2\nID 1\n\nnotes\nID 2\n#Items\nID 3\n\nx\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{"3:1+5 error: unknown", "7:1+5 error: unknown",
                                      "12:1+1 error: unknown"}));
}

TEST(SectionReader, DuplicateIdsInOneList) {
  const Read r = read("#Items\nID 4\nID 4 again\n");
  EXPECT_EQ(messages(r.diags),
            (std::vector<std::string>{"3:1+2 error: duplicate item 4",
                                      "2:1+2 note: ID 4 was first defined here"}));
  EXPECT_EQ(r.items.size(), 1u);
}

}  // namespace
}  // namespace phong
