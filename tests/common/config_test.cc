#include "common/config.h"

#include <gtest/gtest.h>

#include "common/json.h"

namespace sa {
namespace {

std::string ErrorOf(const std::string& yaml, void (*read)(ConfigReader&)) {
  try {
    ConfigReader r = ConfigReader::FromString(yaml, "test.yaml");
    read(r);
    r.Finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigReader, ReadsValuesAndDefaults) {
  ConfigReader r = ConfigReader::FromString("a: 2.5\nb:\n  c: 3\nname: x\n", "t.yaml");
  EXPECT_DOUBLE_EQ(r.Double("a", 0), 2.5);
  EXPECT_DOUBLE_EQ(r.Double("missing", 7), 7);
  ConfigReader b = r.Child("b");
  EXPECT_EQ(b.Int("c", 0), 3);
  EXPECT_EQ(r.String("name", ""), "x");
  EXPECT_NO_THROW(r.Finish());
}

TEST(ConfigReader, UnknownKeyNamesFileLineAndPath) {
  std::string e = ErrorOf("a: 1\nb:\n  c: 3\n  typo: 4\n", [](ConfigReader& r) {
    r.Double("a", 0);
    r.Child("b").Int("c", 0);
  });
  EXPECT_NE(e.find("test.yaml:4:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'b.typo'"), std::string::npos) << e;
}

TEST(ConfigReader, WrongTypeAndRange) {
  std::string e = ErrorOf("k: abc\n", [](ConfigReader& r) { r.Double("k", 0); });
  EXPECT_NE(e.find("test.yaml:1:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'k'"), std::string::npos) << e;
  e = ErrorOf("k: -5\n", [](ConfigReader& r) { r.PositiveDouble("k", 1); });
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  e = ErrorOf("k: 100\n", [](ConfigReader& r) { r.Double("k", 1, 0, 90); });
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = ErrorOf("k: [3, 1]\n", [](ConfigReader& r) { r.Range("k", {0, 1}); });
  EXPECT_NE(e.find("lo <= hi"), std::string::npos) << e;
  e = ErrorOf("k: maybe\n", [](ConfigReader& r) { r.Choice("k", "a", {"a", "b"}); });
  EXPECT_NE(e.find("must be one of {a, b}"), std::string::npos) << e;
}

TEST(ConfigReader, MalformedYamlHasPosition) {
  std::string e = ErrorOf("a: [1, 2\nb: 3\n", [](ConfigReader&) {});
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(ConfigReader, SequenceOfMappingsIsCheckedStrictly) {
  std::string e = ErrorOf("steps:\n  - a: 1\n  - a: 2\n    b: 3\n", [](ConfigReader& r) {
    for (size_t i = 0; i < r.SequenceSize("steps"); ++i) r.ChildAt("steps", i).Int("a", 0);
  });
  EXPECT_NE(e.find("unknown key 'steps[1].b'"), std::string::npos) << e;
}

TEST(ConfigReader, MissingFile) {
  EXPECT_THROW(ConfigReader::FromFile("/nonexistent/x.yaml"), InputError);
}

TEST(Json, DumpsOrderedObjects) {
  Json j;
  j["b"] = 1;
  j["a"] = 2.5;
  j["s"] = "x\"y";
  j["n"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(j.Dump(-1), "{\"b\":1,\"a\":2.5,\"s\":\"x\\\"y\",\"n\":null}");
}

}  // namespace
}  // namespace sa
