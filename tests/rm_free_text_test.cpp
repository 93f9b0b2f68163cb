// Free text after the last counted record of an RM section (xinbat007's RM.txt lines 337-349,
// notes after the 14th model), past a blank line: one warning at its first line, and ignored up
// to the next header.
#include <gtest/gtest.h>

#include <string>

#include "formats/rm.h"
#include "parsed.h"
#include "support.h"

namespace phong {
namespace {
using test::expectError;
using test::expectOneWarning;

using Parsed = test::ParsedRm;
Parsed parse(const std::string& text) { return test::parseRmText(text); }

const std::string kModels =
    "#Models: 2\nID 0\nFILE \"a.nfg\"\nHEIGHTMAP \"\"\nID 1\nFILE \"b.nfg\"\nHEIGHTMAP \"\"\n";

TEST(RmFreeText, NotesAfterTheCountedRecordsAreIgnoredWithOneWarning) {
  Parsed p = parse(kModels +
                   "\n\n-----------------\nHEIGHTMAP \"../Resources/Models/heightmap.raw\"\n"
                   "ID 9\n===========\nMin filters:\nNEAREST_MIPMAP_NEAREST          \n");
  expectOneWarning(p, 10, {"text after the last of the 2 records of #Models", "ignored"});
  ASSERT_EQ(p.rm.models.size(), 2u);
  EXPECT_FALSE(p.rm.models[1].heightMap);
}

TEST(RmFreeText, TheNextSectionIsReadAgain) {
  Parsed p =
      parse(kModels + "// notes\nnotes about the models\n#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\n");
  expectOneWarning(p, 9, {"text after the last of the 2 records"});
  EXPECT_EQ(p.rm.shaders.size(), 1u);
}

TEST(RmFreeText, WithoutACountAnUnknownKeywordStaysAnError) {
  Parsed p = parse("#Models\nID 0\nFILE a.nfg\n-----------------\n");
  expectError(p, 4, {"unknown keyword '-----------------' in a model record"});
}

TEST(RmFreeText, WithoutABreakItIsAnUnknownKeywordOfTheLastRecord) {
  // A typo in the last record is no note.
  Parsed p = parse("#Models: 1\nID 0\nFILE a.nfg\nFIEL b.nfg\n");
  expectError(p, 4, {"unknown keyword 'FIEL' in a model record"});
}

TEST(RmFreeText, ARecordKeywordAfterTheCountIsStillTheLastRecords) {
  // A record line of the last record is no note: FILE again is reported.
  Parsed p = parse("#Models: 1\nID 0\nFILE a.nfg\nFILE b.nfg\n");
  expectError(p, 4, {"second FILE line"});
}

}  // namespace
}  // namespace phong
