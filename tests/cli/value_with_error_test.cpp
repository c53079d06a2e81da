// The value(error) notation of the text outputs (cli/value_with_error.h): two significant
// digits of the error, the value rounded to the same place, fixed or scientific notation.
#include "cli/value_with_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ruleta::cli {
namespace {

TEST(ValueWithError, TwoSignificantDigitsOfTheError) {
  EXPECT_EQ(format_value_with_error(0.99964, 0.00013), "0.99964(13)");
  EXPECT_EQ(format_value_with_error(0.999638, 0.000134), "0.99964(13)");
  EXPECT_EQ(format_value_with_error(-2.5, 0.25), "-2.50(25)");
  EXPECT_EQ(format_value_with_error(12345.0, 45.0), "12345(45)");
  EXPECT_EQ(format_value_with_error(1234.5, 1.2), "1234.5(12)");
  // The error rounds up to the next power of ten: 0.0999 → 0.10.
  EXPECT_EQ(format_value_with_error(0.0999, 0.0999), "0.10(10)");
  // A value smaller than its error, and one that rounds to zero.
  EXPECT_EQ(format_value_with_error(0.0, 0.5), "0.00(50)");
  EXPECT_EQ(format_value_with_error(-0.001, 0.5), "0.00(50)");
  // Half away from zero.
  EXPECT_EQ(format_value_with_error(0.125, 0.011), "0.125(11)");
  EXPECT_EQ(format_value_with_error(0.1255, 0.0011), "0.1255(11)");
}

TEST(ValueWithError, ScientificOutsideTheFixedRange) {
  EXPECT_EQ(format_value_with_error(123456.7, 123.4), "1.2346(12)e+05");
  EXPECT_EQ(format_value_with_error(12345.0, 123.0),
            "1.235(12)e+04");  // no ambiguous trailing zeros
  EXPECT_EQ(format_value_with_error(1.234e-7, 5.6e-10), "1.2340(56)e-07");
  EXPECT_EQ(format_value_with_error(1.0e-5, 1.0e-7), "1.000(10)e-05");
  EXPECT_EQ(format_value_with_error(9999999.6, 1.2), "9.9999996(12)e+06");
  EXPECT_EQ(format_value_with_error(999999.6, 1.2), "999999.6(12)");
  EXPECT_EQ(format_value_with_error(0.00012345, 0.00000012), "0.00012345(12)");
  EXPECT_EQ(format_value_with_error(12.0, 345.0),
            "0.1(35)e+02");  // the error's exponent, the larger
}

TEST(ValueWithError, ExactNonFiniteAndBeyondDoublePrecision) {
  EXPECT_EQ(format_value_with_error(1.0, 0.0), "1 (exact)");
  EXPECT_EQ(format_value_with_error(0.1, 0.0), "0.1 (exact)");
  EXPECT_EQ(format_value_with_error(std::nan(""), 1.0), "nan");
  EXPECT_EQ(format_value_with_error(-std::numeric_limits<double>::infinity(), 1.0), "-inf");
  EXPECT_EQ(format_value_with_error(0.25, std::numeric_limits<double>::infinity()), "0.25 ± inf");
  EXPECT_EQ(format_value_with_error(1.0 / 3.0, std::nan("")), "0.3333333333 ± nan");
  EXPECT_EQ(format_value_with_error(0.5, 6.7e-19), "0.5 ± 6.7e-19");
  EXPECT_TRUE(error_in_parentheses(0.5, 1e-3));
  EXPECT_FALSE(error_in_parentheses(0.5, 6.7e-19));
  EXPECT_FALSE(error_in_parentheses(0.5, 0.0));
  EXPECT_FALSE(error_in_parentheses(0.5, std::nan("")));
}

TEST(ValueWithError, ErrorAndIntervalAtTheSamePrecision) {
  EXPECT_EQ(format_error(0.99964, 0.00013), "0.00013");
  EXPECT_EQ(format_error(123456.7, 123.4), "1.2e+02");
  EXPECT_EQ(format_error(1.0, 0.0), "0");
  EXPECT_EQ(format_interval(0.99938, 0.99990, 0.99964, 0.00013), "[0.99938, 0.99990]");
  EXPECT_EQ(format_interval(123214.9, 123698.5, 123456.7, 123.4), "[1.2321e+05, 1.2370e+05]");
  EXPECT_EQ(format_interval(9.89, 10.09, 9.99, 0.05), "[9.890, 10.090]");
  EXPECT_EQ(format_interval(1.0, 1.0, 1.0, 0.0), "[1, 1]");
}

TEST(ValueWithError, ShortestRoundTrip) {
  EXPECT_EQ(format_shortest(0.1), "0.1");
  EXPECT_EQ(format_shortest(1e300), "1e+300");
  EXPECT_EQ(format_shortest(0.50000000000000022), "0.5000000000000002");
  EXPECT_EQ(format_shortest(std::nan("")), "nan");
}

}  // namespace
}  // namespace ruleta::cli
