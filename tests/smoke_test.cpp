#include <gtest/gtest.h>

#include "formats/diagnostics.h"

TEST(Diagnostics, FormatsLikeACompiler) {
  phong::Diagnostics ds;
  phong::SourceReporter r(ds, "SM.txt", "ID 0\nPOSITION 1, 2\n");
  r.error(2, 10, 1, "expected 3 numbers after POSITION, found 2");
  EXPECT_EQ(phong::format(ds),
            "SM.txt:2:10: error: expected 3 numbers after POSITION, found 2\n"
            " 2 | POSITION 1, 2\n"
            "   |          ^\n");
}
