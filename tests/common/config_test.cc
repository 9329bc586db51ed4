#include "common/config.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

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

// Found by fuzz_env_config: a list or mapping as a key escaped as yaml-cpp's BadConversion
// (the CLI's exit 1) instead of a refusal naming the line.
TEST(ConfigReader, ListOrMappingAsKeyRefused) {
  auto read = [](ConfigReader& r) { r.Child("sim").Int("substeps", 1); };
  EXPECT_EQ(ErrorOf("sim:\n  ? [substeps]: 10\n", read),
            "test.yaml:2:5: a key under 'sim' is a list or mapping; keys are plain names");
  EXPECT_EQ(ErrorOf("{a: 1}: 2\n", [](ConfigReader&) {}),
            "test.yaml:1:1: a key is a list or mapping; keys are plain names");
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

// yaml-cpp keeps both entries of a repeated key and a lookup finds the first: refuse it, at any
// depth, naming both lines; the same key in different mappings (or behind an alias) is fine.
TEST(ConfigReader, KeyGivenTwiceNamesBothLines) {
  std::string e =
      ErrorOf("ppo:\n  gamma: 0.9\n  n_steps: 8\n  gamma: 0.5\n", [](ConfigReader&) {});
  EXPECT_NE(e.find("test.yaml:4:3: key 'ppo.gamma': given twice, at lines 2 and 4"),
            std::string::npos) << e;
  e = ErrorOf("a: 1\na: 1\n", [](ConfigReader&) {});
  EXPECT_NE(e.find("test.yaml:2:1: key 'a': given twice, at lines 1 and 2"), std::string::npos)
      << e;
  e = ErrorOf("steps:\n  - a: 1\n  - a: 2\n    b: {c: 1, c: 2}\n", [](ConfigReader&) {});
  EXPECT_NE(
      e.find("test.yaml:4:15: key 'steps[1].b.c': given twice, on line 4 (columns 9 and 15)"),
      std::string::npos)
      << e;
  e = ErrorOf("a: {x: 1}\nb: {x: 2}\nl: [{x: 1}, {x: 2}]\nc: &k {y: 1}\nd: *k\n",
              [](ConfigReader& r) {
                r.Child("a").Int("x", 0);
                r.Child("b").Int("x", 0);
                r.SequenceSize("l");
                r.Child("c").Int("y", 0);
                r.Child("d").Int("y", 0);
              });
  EXPECT_EQ(e, "");
}

TEST(ConfigReader, EmptyAndMultiDocumentRefused) {
  for (const char* text : {"", "\n\n", "# only a comment\n", "---\n", "~\n"}) {
    std::string e = ErrorOf(text, [](ConfigReader&) {});
    EXPECT_NE(e.find("test.yaml: empty config (no keys)"), std::string::npos) << text << ": " << e;
  }
  EXPECT_EQ(ErrorOf("{}\n", [](ConfigReader&) {}), "");  // an explicit empty mapping: defaults
  std::string e = ErrorOf("a: 1\n---\na: 2\n", [](ConfigReader& r) { r.Int("a", 0); });
  EXPECT_NE(e.find("test.yaml:2:1: a second YAML document"), std::string::npos) << e;
}

TEST(ConfigReader, NonFiniteNumbersRefusedWithTheValue) {
  for (const char* v : {".nan", ".NaN", ".inf", "-.inf", "+.Inf"}) {
    std::string e =
        ErrorOf(std::string("k: ") + v + "\n", [](ConfigReader& r) { r.Double("k", 0); });
    EXPECT_NE(e.find("test.yaml:1:4: key 'k': must be a finite number (got '" + std::string(v) +
                     "')"), std::string::npos) << e;
  }
  std::string e = ErrorOf("k: [1, .nan]\n", [](ConfigReader& r) { r.Doubles("k", {}); });
  EXPECT_NE(e.find("test.yaml:1:8: key 'k': must be a finite number (got '.nan')"),
            std::string::npos) << e;
  e = ErrorOf("k: [0, .inf]\n", [](ConfigReader& r) { r.Range("k", {0, 1}); });
  EXPECT_NE(e.find("must be a finite number (got '.inf')"), std::string::npos) << e;
}

TEST(ConfigReader, IntegersBeyondTheirRangeRefused) {
  std::string e = ErrorOf("k: 3000000000\n", [](ConfigReader& r) { r.Int32("k", 1, 1); });
  EXPECT_NE(e.find("test.yaml:1:4: key 'k': out of range [1, 2147483647] (got 3000000000)"),
            std::string::npos) << e;
  e = ErrorOf("k: -3000000000\n", [](ConfigReader& r) { r.Int32("k", 1); });
  EXPECT_NE(e.find("out of range [-2147483648, 2147483647] (got -3000000000)"), std::string::npos)
      << e;
  e = ErrorOf("k: 99999999999999999999\n", [](ConfigReader& r) { r.Int("k", 1, 0); });
  EXPECT_NE(e.find("key 'k': out of range [0, 9223372036854775807] (got 99999999999999999999)"),
            std::string::npos) << e;
  e = ErrorOf("k: 1.5\n", [](ConfigReader& r) { r.Int32("k", 1); });
  EXPECT_NE(e.find("key 'k': expected an integer, got '1.5'"), std::string::npos) << e;
  ConfigReader r = ConfigReader::FromString("k: 2147483647\n", "t.yaml");
  EXPECT_EQ(r.Int32("k", 0), 2147483647);
}

TEST(ReadFile, RefusesWhatIsNotARegularFile) {
  namespace fs = std::filesystem;
  auto error_of = [](const std::string& path, size_t max = kMaxConfigBytes) {
    try {
      ReadFile(path, "config file", max);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string dir = std::string(SA_BINARY_DIR) + "/read_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(error_of(dir), dir + ": is a directory, not a config file");
  try {
    ConfigReader::FromFile(dir);
    ADD_FAILURE() << "a directory read as a config";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a config file");
  }
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), fifo + ": is a FIFO (named pipe), not a config file");  // no block
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: is a character device, not a config file");
  const std::string big = dir + "/big.yaml";
  std::ofstream(big) << std::string(101, 'a');
  EXPECT_EQ(error_of(big, 100), big + ": too large for a config file (101 bytes; at most 100)");
  EXPECT_EQ(error_of(big, 101), "");
  fs::remove_all(dir);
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
