// Numeric command-line options with a declared range, and the stream a verb writes its
// human-readable lines to. Every numeric option of every verb is declared with AddNumber or
// AddNumberList: main() refuses to start when one is not (UndeclaredNumericOptions), so a value
// outside its range, NaN or an infinity is always exit 2 naming the flag.
#pragma once

#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "common/json.h"

namespace sa::cli {

/// A numeric option's declared range (inclusive), as `skillagent flags` lists it.
struct NumberRange {
  Json lo, hi;  // exact: integers as integers
  bool integer = false;
  bool list = false;
};

namespace internal {

void RegisterRange(const CLI::Option* option, NumberRange range);

template <typename T>
std::string NumberText(T v) {
  if constexpr (std::is_integral_v<T>) return std::to_string(v);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

template <typename T>
std::string RangeText(T lo, T hi) {
  return "[" + NumberText(lo) + ", " + NumberText(hi) + "]";
}

/// Empty if `text` is a number of type T within [lo, hi]; otherwise why not. An integer is
/// rewritten in decimal (CLI11 itself would read "010" as octal and let "-1" wrap around).
template <typename T>
std::string CheckBounded(std::string& text, T lo, T hi) {
  const std::string quoted = "'" + text + "'";
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
    return quoted + " is not a number";
  char* end = nullptr;
  errno = 0;
  const double approx = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return quoted + " is not a number";
  const bool overflow = errno == ERANGE && std::isinf(approx);
  if (!overflow && !std::isfinite(approx)) return quoted + " is not a finite number";
  const std::string out_of_range = quoted + " is out of range " + RangeText(lo, hi);
  if (overflow || approx < static_cast<double>(lo) || approx > static_cast<double>(hi))
    return out_of_range;
  if constexpr (std::is_integral_v<T>) {
    T value{};
    const char* first = text.c_str() + (text[0] == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(first, text.c_str() + text.size(), value);
    if (ec == std::errc::result_out_of_range) return out_of_range;
    if (ec != std::errc() || ptr != text.c_str() + text.size())
      return quoted + " is not an integer";
    if (value < lo || value > hi) return out_of_range;
    text = std::to_string(value);
  }
  return "";
}

template <typename T>
NumberRange MakeRange(T lo, T hi, bool list) {
  NumberRange r;
  if constexpr (std::is_integral_v<T>) {
    r.lo = Json(static_cast<std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>>(lo));
    r.hi = Json(static_cast<std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>>(hi));
  } else {
    r.lo = Json(static_cast<double>(lo));
    r.hi = Json(static_cast<double>(hi));
  }
  r.integer = std::is_integral_v<T>;
  r.list = list;
  return r;
}

}  // namespace internal

/// A validator (a transforming one: it hands CLI11 integers in decimal): the value (each item of
/// a list) is a finite number of type T in [lo, hi]; otherwise exit 2 with "--flag: '<value>' is
/// out of range [lo, hi]" (or "is not a finite number", "is not an integer", "is not a number").
/// Unlike CLI::Range it refuses NaN.
template <typename T>
CLI::Validator Bounded(T lo, T hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) { return internal::CheckBounded<T>(text, lo, hi); },
      internal::RangeText(lo, hi), "bounded");
}

/// Adds the numeric option `name` with the range [lo, hi] the value must lie in.
template <typename T>
CLI::Option* AddNumber(CLI::App* cmd, const std::string& name, T& out, const std::string& help,
                       std::type_identity_t<T> lo, std::type_identity_t<T> hi) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  CLI::Option* option = cmd->add_option(name, out, help)->transform(Bounded<T>(lo, hi));
  internal::RegisterRange(option, internal::MakeRange<T>(lo, hi, false));
  return option;
}

/// Adds the option `name` (e.g. "--pos") taking a comma-separated list of numbers ("0.6,0,0.5"),
/// split by CLI11's delimiter into `out` (kept as it is when the option is not given; repeated
/// options append), each item in [lo, hi]. A bad item is refused while parsing, exit 2, naming the
/// option and the item: "--pos: 'x' is not a number". CLI11 skips empty items ("1,,2" is 1,2).
template <typename T>
CLI::Option* AddNumberList(CLI::App* cmd, const std::string& name, std::vector<T>& out,
                           const std::string& help, std::type_identity_t<T> lo,
                           std::type_identity_t<T> hi) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  CLI::Option* option = cmd->add_option(name, out, help)
                            ->delimiter(',')
                            ->allow_extra_args(false)
                            ->transform(Bounded<T>(lo, hi));
  internal::RegisterRange(option, internal::MakeRange<T>(lo, hi, true));
  return option;
}

/// "0.6,0,0.5": a list of numbers as given on the command line (for messages).
template <typename T>
std::string NumberListText(const std::vector<T>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if constexpr (std::is_integral_v<T>) {
      out += (i ? "," : "") + std::to_string(v[i]);
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v[i]));
      out += (i ? "," : "") + std::string(buf);
    }
  }
  return out;
}

/// "bench env": the words that invoke `cmd` (empty for the top-level app).
std::string CommandPath(const CLI::App& cmd);

/// Every numeric option (CLI11 type INT, UINT or FLOAT) of `app` and its subcommands that was
/// not declared with AddNumber / AddNumberList, as "<command path> <option>".
std::vector<std::string> UndeclaredNumericOptions(const CLI::App& app);

/// Every command under `app`: its path, whether it takes --json, its required options and
/// positionals, and its numeric options with their ranges (the hidden `skillagent flags`).
Json CommandsJson(const CLI::App& app);

/// Where a verb writes its human-readable lines (tables, summaries): stderr when its `--json`
/// value is "-" (stdout then holds the JSON document alone: DESIGN.md, "The command line"),
/// stdout otherwise.
std::FILE* HumanFile(const std::string& json);
std::ostream& HumanOut(const std::string& json);

}  // namespace sa::cli
