// The viewer's error box holds the errors as format() writes them, line by line.
#include "app/error_overlay.h"

#include <gtest/gtest.h>

namespace phong {
namespace {

TEST(ErrorOverlay, HoldsTheErrorsAndTheirNotesAsTheTerminalShowsThem) {
  const std::string text = "ID 0\nPOSITON 1.0, 2.0, 3.0\nSCALE 1.0\n";
  Diagnostics diags;
  SourceReporter r(diags, "scenes/x/SM.txt", text);
  r.warning(1, 1, 2, "a warning the box leaves to the terminal");
  r.note(1, 1, 2, "a note about that warning");
  r.error(2, 1, 7, "unknown keyword 'POSITON'");
  r.note("did you mean POSITION?");
  r.error(3, 10, 1, "expected 3 numbers (x, y, z) after SCALE, found 1");

  const std::vector<ErrorLine> lines = errorLines(diags);
  std::string joined;
  for (const ErrorLine& l : lines) joined += l.text + "\n";
  Diagnostics errors;
  for (size_t i = 2; i < diags.items().size(); ++i) errors.add(diags.items()[i]);
  EXPECT_EQ(joined, format(errors));

  using K = ErrorLine::Kind;
  const std::vector<K> kinds{K::Error, K::Source, K::Caret, K::Note, K::Error, K::Source, K::Caret};
  ASSERT_EQ(lines.size(), kinds.size()) << joined;
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i].kind, kinds[i]) << lines[i].text;
  EXPECT_EQ(lines[0].text, "scenes/x/SM.txt:2:1: error: unknown keyword 'POSITON'");
  EXPECT_EQ(lines[2].text, "   | ^~~~~~~");
}

}  // namespace
}  // namespace phong
