/// Numbers as sentences write them (core/input/error.h): rounded, and in
/// full where printf's %g would switch to e-notation.

#include <gtest/gtest.h>

#include "kleg/core/input/error.h"

namespace kleg::test {
namespace {

TEST(RoundedText, WritesLargeAndSmallNumbersOutInFull) {
  EXPECT_EQ(roundedText(126117.3), "126100");
  EXPECT_EQ(roundedText(30000.0), "30000");
  EXPECT_EQ(roundedText(706293.0), "706300");
  EXPECT_EQ(roundedText(0.0005), "0.0005");
  EXPECT_EQ(roundedText(-4480.2), "-4480");
}

TEST(RoundedText, KeepsItsDigitsAndENotationBeyondTheRange) {
  EXPECT_EQ(roundedText(126.14), "126.1");
  EXPECT_EQ(roundedText(2.4), "2.4");
  EXPECT_EQ(roundedText(0.04999999999999999), "0.05");
  EXPECT_EQ(roundedText(3.2e12), "3.2e+12");
  EXPECT_EQ(roundedText(1.5e-7), "1.5e-07");
  EXPECT_EQ(roundedText(126117.3, 2), "130000");
}

}  // namespace
}  // namespace kleg::test
