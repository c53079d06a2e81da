// The command-line number parsers every command shares (src/cli/number_parsing.h).
#include "cli/number_parsing.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "cli/command.h"

namespace ruleta::cli {
namespace {

TEST(ParseFinite, AcceptsDecimalAndScientific) {
  EXPECT_EQ(parse_finite("1.5", "--x"), 1.5);
  EXPECT_EQ(parse_finite("-2e-3", "--x"), -2e-3);
}

TEST(ParseFinite, RejectsJunkTrailingTextAndInfinities) {
  for (const char* bad : {"", "abc", "1.5x", "1 2", "inf", "nan", "1e999"})
    EXPECT_THROW(parse_finite(bad, "--x"), UsageError) << bad;
}

TEST(ParseFinite, MessageNamesOptionAndText) {
  try {
    parse_finite("abc", "--lower");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--lower: 'abc' is not a finite number");
  }
}

TEST(ParseWhole, IntegerScientificAndPowerNotation) {
  EXPECT_EQ(parse_whole("1000000", "--n", 1, 1u << 30), 1000000u);
  EXPECT_EQ(parse_whole("1e6", "--n", 1, 1u << 30), 1000000u);
  EXPECT_EQ(parse_whole("2^20", "--n", 1, 1u << 30), 1u << 20);
  // Integers beyond 2^53 only in plain digits, exactly.
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(parse_whole("18446744073709551615", "--seed", 0, max), max);
  EXPECT_EQ(parse_whole("0", "--seed", 0, max), 0u);
}

TEST(ParseWhole, RejectsFractionsNegativesOutOfRangeAndInexactBigNumbers) {
  for (const char* bad : {"", "x", "1.5", "-3", "2.5e0", "0", "2^31", "1e300", "1e17", "2^0.5"})
    EXPECT_THROW(parse_whole(bad, "--n", 1, 1u << 30), UsageError) << bad;
}

TEST(ParseWhole, MessageNamesRange) {
  try {
    parse_whole("0", "--walks", 2, 100);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--walks must be a whole number in [2, 100], got '0'");
  }
}

TEST(SplitTrim, KeepsEmptyItems) {
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(split("a,", ','), (std::vector<std::string>{"a", ""}));
  EXPECT_EQ(trim(" \t x y \t"), "x y");
  EXPECT_EQ(trim("   "), "");
}

}  // namespace
}  // namespace ruleta::cli
