// A key's value as its row describes it (formats/values.h): each kind read, its range and words
// checked, with a message at the value; the writer's check agrees with the reader's.
#include "formats/values.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/sm_keywords.h"

namespace phong {
namespace {

// Reads the value after the first token of `text` as `spec` says.
struct Read {
  Diagnostics diags;
  std::optional<Value> value;
  Read(const std::string& text, const ValueSpec& spec) {
    SourceReporter report(diags, "T.txt", text);
    const std::vector<Line> lines = tokenize(text, report);
    Args args(lines.at(0), 0, report);
    value = readValue(args, spec, keywordOf(lines[0].tokens[0]));
  }
  std::string message() const {
    return diags.items().empty() ? std::string() : diags.items()[0].message;
  }
  int col() const { return diags.items().empty() ? 0 : diags.items()[0].col; }
};

TEST(Values, RangesSayWhatTheyAllow) {
  EXPECT_EQ(Range::above(0).text(), " greater than 0");
  EXPECT_EQ(Range::from(0, 1).text(), " from 0 to 1");
  EXPECT_EQ(Range::from(0).text(), " (0 or more)");
  EXPECT_EQ(Range{}.text(), "");
  EXPECT_FALSE(Range::above(0).contains(0));
  EXPECT_TRUE(Range::above(0).contains(1e-6));
  EXPECT_TRUE(Range::from(0, 8).contains(8));
  EXPECT_FALSE(Range::from(0, 8).contains(8.01));
}

TEST(Values, ANumberOutOfItsRangeIsAnErrorAtTheValue) {
  Read ok("NEAR 0.5", value::number("a distance", Range::above(0)));
  ASSERT_TRUE(ok.value);
  EXPECT_FLOAT_EQ(ok.value->number(), 0.5f);
  Read zero("NEAR   0", value::number("a distance", Range::above(0)));
  EXPECT_FALSE(zero.value);
  EXPECT_EQ(zero.message(), "NEAR 0 is out of range: expected a distance greater than 0");
  EXPECT_EQ(zero.col(), 8);
  Read word("NEAR far", value::number("a distance", Range::above(0)));
  EXPECT_EQ(word.message(),
            "expected a distance greater than 0 (a number) after NEAR, found 'far'");
}

TEST(Values, TheLineEndsAfterTheValueBeforeItsRangeCounts) {
  Read more("WEIGHT 2 3", value::number("a weight", Range::from(0, 1)));
  EXPECT_FALSE(more.value);
  EXPECT_EQ(more.message(), "unexpected '3' after WEIGHT: expected the end of the line");
}

TEST(Values, NumbersTakeBetweenMinAndMaxAndKeepTheFallback) {
  Read three("COLOR 0.5, 0.25, 1", value::color());
  ASSERT_TRUE(three.value);
  EXPECT_EQ(three.value->numbers, glm::vec4(0.5f, 0.25f, 1.0f, 0.0f));
  Read two("COLOR 0.5, 0.25", value::color());
  EXPECT_FALSE(two.value);
  EXPECT_NE(two.message().find("expected 3 to 4 numbers (r, g, b[, a]) after COLOR"),
            std::string::npos)
      << two.message();
}

TEST(Values, CountsAndIdsAreWholeNumbersFromZero) {
  Read count("NUM_TEXTURES -1", value::count());
  EXPECT_EQ(count.message(), "NUM_TEXTURES -1 is out of range: expected a count (0 or more)");
  Read id("MODEL 1.5", value::id("a model ID"));
  EXPECT_NE(id.message().find("expected a model ID (an integer from 0"), std::string::npos);
  Read good("MODEL 7", value::id("a model ID"));
  ASSERT_TRUE(good.value);
  EXPECT_EQ(good.value->id.id, 7);
  EXPECT_EQ(good.value->at.col, 7);
}

TEST(Values, AnOnOffValueIsAWordOrItsNumber) {
  for (const char* on : {"ON", "on", "1", "On"}) {
    Read r(std::string("SHADOW ") + on, value::onOff());
    ASSERT_TRUE(r.value) << on << r.message();
    EXPECT_EQ(r.value->integer, 1) << on;
  }
  Read off("VISIBLE 0", value::onOff());
  ASSERT_TRUE(off.value);
  EXPECT_EQ(off.value->integer, 0);
  Read two("VISIBLE 2", value::onOff());
  EXPECT_EQ(two.message(),
            "unknown on/off switch '2' after VISIBLE: expected OFF or ON (or 0, 1)");
  Read none("VISIBLE", value::onOff());
  EXPECT_EQ(none.message(),
            "expected an on/off switch (OFF or ON, or 0, 1) after VISIBLE, found end of line");
}

TEST(Values, APathRunsToTheNextStatementOrIsQuoted) {
  const std::string text = "FILE My Models/a b.nfg TILING REPEAT";
  Diagnostics d;
  SourceReporter report(d, "RM.txt", text);
  const std::vector<Line> lines = tokenize(text, report);
  Args args(lines[0], 0, report);
  ReadOptions options;
  options.stopsAt = [&](size_t k) { return lines[0].tokens[k].text == "TILING"; };
  std::optional<Value> v = readValue(args, value::path("a file path"), "FILE", options);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->text, "My Models/a b.nfg");
  EXPECT_EQ(args.peek()->text, "TILING");
  Read quoted("FILE \"a b.nfg\"", value::path("a file path"));
  ASSERT_TRUE(quoted.value);
  EXPECT_EQ(quoted.value->text, "a b.nfg");
}

// What the writer accepts for a field is what the reader reads without an error.
TEST(Values, TheWriterAcceptsWhatTheReaderReads) {
  for (SmRecord r :
       {SmRecord::Object, SmRecord::Light, SmRecord::Camera, SmRecord::Ambient, SmRecord::Fog})
    for (const SmField& f : smFields(r)) {
      if (f.value.maxCount != 1 || f.value.kind == ValueKind::Text) continue;
      for (const char* v : {"-1", "0", "0.5", "1", "2", "8", "64", "100", "4096", "ON", "x"}) {
        Read read(std::string(f.name) + " " + v, f.value);
        EXPECT_EQ(acceptsValue(f.value, v), read.value.has_value())
            << f.name << " " << v << ": " << read.message();
      }
    }
}

}  // namespace
}  // namespace phong
