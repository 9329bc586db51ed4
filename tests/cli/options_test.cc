// The numeric options of cli/options_common.h: Bounded refuses what CLI::Range lets through
// (NaN, a "-1" that CLI11 wraps around to 2^64 - 1, an octal "010"), and
// UndeclaredNumericOptions finds a numeric option declared without its range, which makes
// `skillagent` refuse to start (cli/main.cc).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cli/options_common.h"

namespace {

using sa::cli::AddNumber;
using sa::cli::AddNumberList;

// The value `text` leaves in an option of type T with range [lo, hi], or the parse error.
template <typename T>
std::string Parse(const std::string& text, T lo, T hi) {
  CLI::App app;
  T value{};
  AddNumber(&app, "--x", value, "", lo, hi);
  try {
    app.parse("--x=" + text, false);
  } catch (const CLI::ParseError& e) {
    return std::string("error: ") + e.what();
  }
  return std::to_string(value);
}

TEST(NumericOptions, BoundedRefusesNonFiniteAndOutOfRange) {
  EXPECT_EQ(Parse<double>("nan", -1, 1), "error: --x: 'nan' is not a finite number");
  EXPECT_EQ(Parse<double>("-inf", -1, 1), "error: --x: '-inf' is not a finite number");
  EXPECT_EQ(Parse<double>("1e400", -1, 1), "error: --x: '1e400' is out of range [-1, 1]");
  EXPECT_EQ(Parse<double>("1.5", -1, 1), "error: --x: '1.5' is out of range [-1, 1]");
  EXPECT_EQ(Parse<double>("-0.5", -1, 1), std::to_string(-0.5));
  EXPECT_EQ(Parse<int>("nan", 1, 10), "error: --x: 'nan' is not a finite number");
  EXPECT_EQ(Parse<int>("1e300", 1, 10), "error: --x: '1e300' is out of range [1, 10]");
  EXPECT_EQ(Parse<int>("2.5", 1, 10), "error: --x: '2.5' is not an integer");
  EXPECT_EQ(Parse<int>("x", 1, 10), "error: --x: 'x' is not a number");
  EXPECT_EQ(Parse<int>("5x", 1, 10), "error: --x: '5x' is not a number");
  EXPECT_EQ(Parse<int>("010", 1, 10), "10");  // decimal, not CLI11's octal 8
  EXPECT_EQ(Parse<int>("+7", 1, 10), "7");
}

TEST(NumericOptions, SeedsTakeEveryUint64AndNoNegative) {
  EXPECT_EQ(Parse<uint64_t>("18446744073709551615", 0, UINT64_MAX), "18446744073709551615");
  EXPECT_EQ(Parse<uint64_t>("18446744073709551616", 0, UINT64_MAX),
            "error: --x: '18446744073709551616' is out of range [0, 18446744073709551615]");
  // CLI11's own conversion reads "-1" as 2^64 - 1.
  EXPECT_EQ(Parse<uint64_t>("-1", 0, UINT64_MAX),
            "error: --x: '-1' is out of range [0, 18446744073709551615]");
  // strtoll saturates without an error: 2^63 would have been INT64_MAX.
  EXPECT_EQ(Parse<int64_t>("9223372036854775808", 0, INT64_MAX),
            "error: --x: '9223372036854775808' is out of range [0, 9223372036854775807]");
}

TEST(NumericOptions, ListItemsAreEachBounded) {
  CLI::App app;
  std::vector<int> sizes;
  AddNumberList(&app, "--sizes", sizes, "", 1, 4096);
  app.parse("--sizes 4,64,2", false);
  EXPECT_EQ(sizes, (std::vector<int>{4, 64, 2}));
  sizes.clear();
  try {
    app.parse("--sizes 4,0,2", false);
    ADD_FAILURE() << "0 accepted";
  } catch (const CLI::ParseError& e) {
    EXPECT_STREQ(e.what(), "--sizes: '0' is out of range [1, 4096]");
  }
}

TEST(NumericOptions, UndeclaredNumericOptionsAreFound) {
  CLI::App app;
  CLI::App* verb = app.add_subcommand("verb");
  CLI::App* nested = verb->add_subcommand("nested");
  int declared = 1, forgotten = 1;
  double forgotten_too = 0;
  std::vector<double> list;
  std::string text;
  bool flag = false;
  AddNumber(verb, "--declared", declared, "", 1, 10);
  verb->add_option("--forgotten", forgotten, "")->check(CLI::Range(1, 10));
  verb->add_option("--text", text, "");
  verb->add_flag("--flag", flag, "");
  nested->add_option("--list", list, "")->delimiter(',');
  nested->add_option("--forgotten-too", forgotten_too, "");
  EXPECT_EQ(sa::cli::UndeclaredNumericOptions(app),
            (std::vector<std::string>{"verb --forgotten", "verb nested --list",
                                      "verb nested --forgotten-too"}));
}

}  // namespace
