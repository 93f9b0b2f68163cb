// Free text after the last counted record of an SM section, past a blank line: one warning at
// its first line, and ignored up to the next header (as rm_free_text_test.cpp for RM.txt).
#include <gtest/gtest.h>

#include <string>

#include "formats/sm.h"
#include "parsed.h"
#include "support.h"

namespace phong {
namespace {
using test::expectError;
using test::expectOneWarning;

using Parsed = test::ParsedSm;
Parsed parse(const std::string& text) { return test::parseSmText(text); }

const std::string kObjects = "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n";

TEST(SmFreeText, NotesAfterTheLastObjectAreIgnoredWithOneWarning) {
  Parsed p = parse(kObjects +
                   "\n===== notes =====\nMODEL 5 was the old house\nID 3\n"
                   "#CAMERA\nNEAR 0.5\n");
  expectOneWarning(p, 6, {"text after the last of the 1 records of #Objects", "ignored"});
  ASSERT_EQ(p.sm.objects.size(), 1u);
  EXPECT_EQ(p.sm.objects[0].model->id, 0);
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  EXPECT_EQ(p.sm.cameras[0].nearPlane, 0.5f);  // the next section is read again
}

TEST(SmFreeText, AfterTheLastCamera) {
  Parsed p = parse("#Cameras: 1\nID 0\nNEAR 0.1\n\nCamera 1 was the menu's\n");
  expectOneWarning(p, 5, {"records of #Cameras"});
}

TEST(SmFreeText, WithoutABreakItIsAnUnknownKeyword) {
  // A word close to none is a key of the author's program, skipped; one close to a key is an
  // error that names it.
  Parsed p = parse(kObjects + "MATERIAL 0\n");
  expectOneWarning(p, 5, {"unknown keyword 'MATERIAL' in an object record", "skipped"});
  p = parse(kObjects + "MODLE 0\n");
  expectError(p, 5, {"unknown keyword 'MODLE' in an object record", "did you mean 'MODEL'?"});
}

TEST(SmFreeText, BeforeTheCountIsReachedItIsAnUnknownKeyword) {
  Parsed p = parse("#Objects: 2\nID 0\nMODEL 0\nSHADER 0\n\nMATERIAL 0\nID 1\nMODEL 0\nSHADER 0\n");
  expectOneWarning(p, 6, {"unknown keyword 'MATERIAL'", "skipped"});
  EXPECT_EQ(p.sm.objects.size(), 2u);
}

}  // namespace
}  // namespace phong
