// `FILTER LINEAR_LINEAR LINEAR` (hungnguyenmanhGL's RM1.txt:17): two filter names joined without
// MIPMAP, read as LINEAR_MIPMAP_LINEAR, with a warning. Not for magnification.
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

Parsed texture(const std::string& filterLine) {
  return parse("#2D Textures: 1\nID 1\nFILE ../Resources/Textures/Woman2.tga\nWRAP REPEAT\n" +
               filterLine + "\n");
}

TEST(FilterNames, LinearLinearIsLinearMipmapLinear) {
  Parsed p = texture("FILTER LINEAR_LINEAR LINEAR");
  expectOneWarning(p, 5, {"'LINEAR_LINEAR' is not a GL filter name", "LINEAR_MIPMAP_LINEAR"});
  ASSERT_EQ(p.rm.textures.size(), 1u);
  EXPECT_EQ(p.rm.textures[0].sampler.minFilter, Filter::LinearMipmapLinear);
  EXPECT_EQ(p.rm.textures[0].sampler.magFilter, Filter::Linear);
  EXPECT_EQ(p.diags.items()[0].col, 8);
}

TEST(FilterNames, TheOtherJoinedPairs) {
  const std::pair<const char*, Filter> cases[] = {{"NEAREST_NEAREST", Filter::NearestMipmapNearest},
                                                  {"LINEAR_NEAREST", Filter::LinearMipmapNearest},
                                                  {"nearest_linear", Filter::NearestMipmapLinear},
                                                  {"GL_LINEAR_LINEAR", Filter::LinearMipmapLinear}};
  for (const auto& [word, filter] : cases) {
    Parsed p = texture(std::string("MINFILTER ") + word);
    EXPECT_EQ(p.diags.errorCount(), 0u) << word << "\n" << format(p.diags);
    EXPECT_EQ(p.diags.warningCount(), 1u) << word;
    ASSERT_EQ(p.rm.textures.size(), 1u) << word;
    EXPECT_EQ(p.rm.textures[0].sampler.minFilter, filter) << word;
  }
}

TEST(FilterNames, NotForMagnification) {
  Parsed p = texture("FILTER LINEAR LINEAR_LINEAR");
  expectError(p, 5, {"unknown magnification filter 'LINEAR_LINEAR'", "NEAREST or LINEAR"});
}

TEST(FilterNames, OtherWordsStayErrors) {
  Parsed p = texture("FILTER TRILINEAR LINEAR");
  expectError(p, 5, {"unknown minification filter 'TRILINEAR'"});
}

}  // namespace
}  // namespace phong
