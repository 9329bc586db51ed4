// common/json: the text nlohmann-json writes for sa::Json, read back by Json::Parse. Integers are
// exact to 64 bits (seeds), doubles round-trip bit for bit, keys keep their order, bad text is
// refused naming the source, line and column.
#include "common/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "common/config.h"

namespace sa {
namespace {

uint64_t Bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

TEST(Json, WritesUint64SeedsExactly) {
  // 2^53 + 1 is the first integer a double cannot hold; the old writer printed it as 2^53.
  const uint64_t above_double = (uint64_t{1} << 53) + 1;
  const uint64_t largest = std::numeric_limits<uint64_t>::max();
  Json j = Json::MakeObject();
  j["seed"] = above_double;
  j["max"] = largest;
  j["min"] = std::numeric_limits<int64_t>::min();
  EXPECT_EQ(j.Dump(-1),
            "{\"seed\":9007199254740993,\"max\":18446744073709551615,"
            "\"min\":-9223372036854775808}");
  const Json back = Json::Parse(j.Dump());
  EXPECT_EQ(back.at("seed").AsUint64(), above_double);
  EXPECT_EQ(back.at("max").AsUint64(), largest);
  EXPECT_EQ(back.at("min").AsInt64(), std::numeric_limits<int64_t>::min());
  EXPECT_THROW(back.at("max").AsInt64(), InputError);   // beyond int64, not wrapped
  EXPECT_THROW(back.at("min").AsUint64(), InputError);  // negative, not wrapped
}

TEST(Json, DoublesRoundTripBitForBit) {
  const double values[] = {0.1,
                           1.0 / 3.0,
                           -2.0 / 7.0,
                           6.02214076e23,
                           1e-300,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::nextafter(1.0, 2.0),  // needs all 17 digits
                           -0.0,
                           3.0};
  Json a = Json::MakeArray();
  for (double v : values) a.Push(v);
  const Json back = Json::Parse(a.Dump());
  ASSERT_EQ(back.size(), std::size(values));
  for (size_t i = 0; i < std::size(values); ++i)
    EXPECT_EQ(Bits(back.at(i).AsDouble()), Bits(values[i])) << i << ": " << a.at(i).Dump();
  // Shortest exact form: 0.1 stays "0.1" (not 0.10000000000000001), an integral double stays a
  // double ("3.0"), 1 + 2^-52 keeps its 17 digits (the old writer's 10 gave 1).
  EXPECT_EQ(Json(0.1).Dump(), "0.1");
  EXPECT_EQ(Json(3.0).Dump(), "3.0");
  EXPECT_EQ(Json(std::nextafter(1.0, 2.0)).Dump(), "1.0000000000000002");
  EXPECT_TRUE(back.at(9).is_number());
  EXPECT_THROW(back.at(9).AsInt64(), InputError);  // 3.0 was written as a double, read as one
}

TEST(Json, KeepsKeyOrderAndEscapes) {
  Json j;
  j["b"] = 1;
  j["a"] = 2.5;
  j["s"] = "x\"y\\\n\x01";
  j["n"] = std::numeric_limits<double>::quiet_NaN();
  j["inf"] = std::numeric_limits<double>::infinity();
  j["list"] = std::vector<double>{1.5, -2};
  j["empty"] = Json::MakeArray();
  EXPECT_EQ(j.Dump(-1),
            "{\"b\":1,\"a\":2.5,\"s\":\"x\\\"y\\\\\\n\\u0001\",\"n\":null,\"inf\":null,"
            "\"list\":[1.5,-2.0],\"empty\":[]}");
  EXPECT_EQ(j.Dump(2).substr(0, 14), "{\n  \"b\": 1,\n  ");
  const Json back = Json::Parse(j.Dump());
  std::vector<std::string> keys;
  for (const auto& kv : back.members()) keys.push_back(kv.first);
  EXPECT_EQ(keys, (std::vector<std::string>{"b", "a", "s", "n", "inf", "list", "empty"}));
  EXPECT_EQ(back.at("s").AsString(), "x\"y\\\n\x01");
  EXPECT_TRUE(back.at("n").is_null());
  EXPECT_EQ(back.at("list").at(1).AsDouble(), -2.0);
  EXPECT_EQ(back.Dump(), j.Dump());
  EXPECT_EQ(back.Find("missing"), nullptr);
}

std::string ParseError(const std::string& text) {
  try {
    Json::Parse(text, "run/summary.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Json, RefusesBadTextNamingSourceLineAndColumn) {
  EXPECT_EQ(ParseError("{\"a\": 1,}"),
            "run/summary.json: parse error at line 1, column 9: syntax error while parsing object "
            "key - unexpected '}'; expected string literal");
  EXPECT_EQ(ParseError("{\n  \"a\": 1,\n  \"b\": tru\n}").rfind("run/summary.json: parse error at line 4", 0),
            0u);
  EXPECT_EQ(ParseError("").rfind("run/summary.json: parse error at line 1, column 1:", 0), 0u);
  EXPECT_EQ(ParseError("{\"a\": 1, \"a\": 2}"),
            "run/summary.json: the key \"a\" is given twice in one object");
  EXPECT_EQ(ParseError("{\"a\": {\"k\": 1}, \"b\": {\"k\": 2}}"), "");  // one key per object
  const Json j = Json::Parse("{\"a\": [1, \"x\"]}");
  try {
    j.at("a").at(1).AsDouble();
    ADD_FAILURE() << "a string read as a number";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "JSON: expected a number, found a string");
  }
  EXPECT_THROW(j.at("b"), InputError);
  EXPECT_THROW(j.at("a").at(2), InputError);
}

}  // namespace
}  // namespace sa
