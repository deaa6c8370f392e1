// The command line's number parser: what CLI11's Range let through.

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/cases/number_text.hpp"

namespace syncopt::cases {
namespace {

constexpr NumberRule kRule{-50, 150, "degC"};

TEST(CliNumbers, AcceptsFiniteNumbersInRange) {
  double v = 0;
  EXPECT_EQ(check_number("--x", "40", kRule, &v), "");
  EXPECT_EQ(v, 40);
  EXPECT_EQ(check_number("--x", "-2.5e1", kRule, &v), "");
  EXPECT_EQ(v, -25);
  EXPECT_EQ(check_number("--x", "150", kRule, &v), "");
}

TEST(CliNumbers, RejectsNonFinitePartialEmptyAndOutOfRange) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999", "", "40abc", "abc", "4 0", "151", "-50.001"}) {
    double v = 7;
    const std::string why = check_number("--x", bad, kRule, &v);
    EXPECT_NE(why, "") << bad;
    EXPECT_NE(why.find("[-50, 150] degC"), std::string::npos) << why;
    EXPECT_EQ(v, 7) << "nothing assigned for " << bad;
  }
}

TEST(CliNumbers, ListsRejectEmptyElements) {
  std::vector<double> v;
  EXPECT_EQ(check_number_list("--t", "40,0,-20", kRule, &v), "");
  EXPECT_EQ(v, (std::vector<double>{40, 0, -20}));
  for (const char* bad : {"40,,20", ",40", "40,", ",", "", "40,nan"}) EXPECT_NE(check_number_list("--t", bad, kRule), "") << bad;
  EXPECT_NE(check_number_list("--t", "40,,20", kRule).find("element 2"), std::string::npos);
}

TEST(CliNumbers, WholeNumbersAreDigitsInRange) {
  std::uint64_t v = 0;
  EXPECT_EQ(check_whole_number("--n", "42", 1, 100, &v), "");
  EXPECT_EQ(v, 42u);
  EXPECT_EQ(check_whole_number("--n", "18446744073709551615", 0, UINT64_MAX, &v), "");
  EXPECT_EQ(v, UINT64_MAX);
  for (const char* bad : {"", "-1", "+1", "1e3", "1.0", "nan", "inf", " 1", "0x10", "18446744073709551616"})
    EXPECT_NE(check_whole_number("--n", bad, 0, UINT64_MAX), "") << bad;
  EXPECT_EQ(check_whole_number("--n", "0", 1, 100), "--n: 0 is outside the accepted range [1, 100]");
  EXPECT_EQ(check_whole_number("--n", "-1", 1, 100), "--n: '-1' is not a whole number; accepted a whole number in [1, 100]");
}

} // namespace
} // namespace syncopt::cases
