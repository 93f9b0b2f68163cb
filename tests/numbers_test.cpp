// The strtod and snprintf paths of formats/numbers (the web build's) against std::from_chars and
// std::to_chars, where the standard library has them.
#include "formats/numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

const std::vector<std::string> kTexts = {
    "0",
    "-0",
    "1",
    "1.5",
    ".5",
    "5.",
    "-.5e-2",
    "00012",
    "1.e5",
    "e5",
    "1e",
    "1e+",
    "1e-3x",
    "1E3",
    "+1",
    " 1",
    "0x10",
    "-",
    ".",
    "",
    "abc",
    "inf",
    "-infinity",
    "INF",
    "infx",
    "nan",
    "-nan",
    "nan(123)",
    "nan(",
    "nan()",
    "1e400",
    "-1e400",
    "1e-400",
    "1e-40",
    "1e-45",
    "1e-46",
    "3.4028236e38",
    "3.4028234e38",
    "1.7976931348623157e308",
    "2.4703282292062328e-324",
    "0.000000000000000000000000000000000000000000000000000000000000001",
    "1,5",
    "12abc",
    "123456789012345678901234567890",
    "0.1000000000000000055511151231257827"};

template <typename T>
void expectSameAsStandard(const std::string& s) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  T a = 7, b = 7;
  const auto portable = phong::numberFromCharsPortable(first, last, a);
  const auto standard = phong::numberFromChars(first, last, b);
  EXPECT_EQ(portable.ptr - first, standard.ptr - first) << "'" << s << "'";
  EXPECT_EQ(portable.ec, standard.ec) << "'" << s << "'";
  if (std::isnan(a) || std::isnan(b))
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << "'" << s << "'";
  else
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "'" << s << "': " << a << " vs " << b;
}

TEST(Numbers, PortableShortestTextsAreTheStandardOnes) {
  EXPECT_EQ(phong::shortestNumberPortable(0.5f), "0.5");
  EXPECT_EQ(phong::shortestNumberPortable(-2.0f), "-2");
  EXPECT_EQ(phong::shortestNumberPortable(0.1f), "0.1");
  EXPECT_EQ(phong::shortestNumberPortable(1e10f), "1e+10");
  EXPECT_EQ(phong::shortestNumberPortable(1200000.0f), "1200000");
  EXPECT_EQ(phong::shortestNumberPortable(0.001f), "0.001");
  EXPECT_EQ(phong::shortestNumberPortable(0.0001f), "1e-04");
  EXPECT_EQ(phong::shortestNumberPortable(-0.0f), "-0");
  EXPECT_EQ(phong::shortestNumberPortable(3.4028235e38f), "3.4028235e+38");
  EXPECT_EQ(phong::shortestNumberPortable(-1104846389248.0f), "-1104846389248");
}

TEST(Numbers, PortableReadingIsFromChars) {
  double d = 0;
  float f = 0;
  const std::string s = "1.25e2x";
  auto r = phong::numberFromCharsPortable(s.data(), s.data() + s.size(), d);
  EXPECT_EQ(r.ptr, s.data() + 6);
  EXPECT_EQ(d, 125.0);
  const std::string big = "1e39";
  f = 3;
  r = phong::numberFromCharsPortable(big.data(), big.data() + big.size(), f);
  EXPECT_EQ(r.ec, std::errc::result_out_of_range);
  EXPECT_EQ(f, 3.0f);
}

#if defined(__cpp_lib_to_chars)
TEST(Numbers, PortableReadingMatchesTheStandardLibrary) {
  for (const std::string& s : kTexts) {
    expectSameAsStandard<double>(s);
    expectSameAsStandard<float>(s);
  }
}

TEST(Numbers, PortableShortestMatchesTheStandardLibrary) {
  std::mt19937 random(11);
  std::vector<float> values = {0.0f,          -0.0f, 1.0f,  1e-45f,    1.17549435e-38f,
                               3.4028235e38f, 1e7f,  1e-5f, 123456.0f, 16777216.0f,
                               0.3f};
  for (int i = 0; i < 200000; ++i) {
    const uint32_t bits = static_cast<uint32_t>(random());
    float v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  // Values as scenes write them: a few decimals.
  for (int i = -20000; i <= 20000; ++i) values.push_back(static_cast<float>(i) / 100.0f);
  for (float v : values) {
    const std::string want = phong::shortestNumber(v);
    ASSERT_EQ(phong::shortestNumberPortable(v), want) << want;
  }
}
#endif

}  // namespace
