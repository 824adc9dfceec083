/// Scenario numbers read with std::from_chars: the same double as
/// yaml-cpp's stream conversion for every plain decimal text, and none for
/// any other text, which is then read by yaml-cpp as before.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "kleg/core/input/decimal_number.h"

namespace kleg::test {
namespace {

/// yaml-cpp's reading of `text` as a double, bit for bit.
bool sameAsYamlCpp(const std::string& text, double value) {
  const double streamed = YAML::Node(text).as<double>();
  return std::memcmp(&streamed, &value, sizeof value) == 0;
}

TEST(DecimalNumber, PlainDecimalsReadAsYamlCppReadsThem) {
  std::vector<std::string> texts = {"0",     "-0",     "+0",    "1",      "-1",       "+2.5",     "0.1",  "1.",
                                    ".5",    "-.5",    "007",   "1e3",    "1E-3",     "2.5e+02",  "-3.e2", "30.0",
                                    "0.45",  "0.02",   "1e308", "1.7976931348623157e308", "2.2250738585072014e-308",
                                    "123456789012345678901234567890", "0.30000000000000004", "9007199254740993"};
  std::mt19937_64 random(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  const char* formats[] = {"%.17g", "%.3g", "%.6f", "%.12e", "%g"};
  while (texts.size() < 4000) {
    const std::uint64_t b = bits(random);
    double x = 0.0;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x) || std::abs(x) < 1e-300 || std::abs(x) > 1e300) continue;
    char text[400];
    std::snprintf(text, sizeof text, formats[texts.size() % 5], x);
    texts.push_back(text);
  }
  for (const std::string& text : texts) {
    const std::optional<double> value = decimalNumber(text);
    ASSERT_TRUE(value.has_value()) << text;
    EXPECT_TRUE(sameAsYamlCpp(text, *value)) << text;
  }
}

TEST(DecimalNumber, AnyOtherTextIsLeftToYamlCpp) {
  for (const char* text : {"", "+", "-", ".", "e5", "1e", "1e+", "1.5.2", "0x10", "1_000", " 1", "1 ", "inf", ".inf",
                           "nan", ".NaN", "1e400", "-1e400", "1e-400", "4.9e-324", "1,5", "١", "1f", "--1", "+-1"})
    EXPECT_FALSE(decimalNumber(text).has_value()) << text;
}

}  // namespace
}  // namespace kleg::test
