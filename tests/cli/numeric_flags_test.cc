// Every numeric flag of every command refuses NaN, infinities and values outside its declared
// range with exit 2 naming the flag; a value inside the range never crashes the command. The
// flags and their ranges come from the program (`skillagent flags --json -`, which lists what
// AddNumber / AddNumberList declared; main() refuses to start with an undeclared numeric option).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/json.h"
#include "tests/cli/cheap_commands.h"
#include "tests/cli/cli_fixture.h"

namespace {

using namespace sa::cli_test;

// Commands with numeric flags (a command the program lists that is missing here fails
// EveryCommandWithNumericFlagsIsTried).
const std::vector<std::string> kCommands = {
    "bench env", "bench ik", "bench learner", "bench policy", "eval",  "export", "plan", "render",
    "robot fk",  "robot ik", "run",           "skills eval",  "sweep", "train",  "tune"};

// NaN and infinities of both signs, a negative number and a huge one.
const std::vector<std::string> kValues = {"nan", "-nan", "inf", "-inf", "-1", "1e300"};

class NumericFlags : public CliFixture, public ::testing::WithParamInterface<std::string> {
 protected:
  NumericFlags() : CliFixture("cli_numeric_flags", 60) {}
};

const sa::Json* FindCommand(const sa::Json& commands, const std::string& name) {
  for (const sa::Json& c : commands.elements())
    if (c.at("command").AsString() == name) return &c;
  return nullptr;
}

/// `args` without `flag` and its value (the cheap invocation may set the flag under test).
std::string WithoutFlag(const std::string& args, const std::string& flag) {
  std::istringstream in(args);
  std::string out;
  for (std::string word; in >> word;) {
    if (word == flag) {
      in >> word;
      continue;
    }
    out += (out.empty() ? "" : " ") + word;
  }
  return out;
}

bool Inside(const std::string& value, const sa::Json& flag) {
  const double v = std::strtod(value.c_str(), nullptr);
  return std::isfinite(v) && v >= flag.at("lo").AsDouble() && v <= flag.at("hi").AsDouble();
}

TEST_F(NumericFlags, EveryCommandWithNumericFlagsIsTried) {
  const sa::Json commands = ListCommands(dir_);
  ASSERT_GT(commands.size(), 10u) << "skillagent flags --json listed too few commands";
  std::set<std::string> listed;
  for (const sa::Json& c : commands.elements())
    if (c.at("numeric").size() > 0) listed.insert(c.at("command").AsString());
  for (const std::string& c : listed)
    EXPECT_NE(std::find(kCommands.begin(), kCommands.end(), c), kCommands.end())
        << "`" << c << "` has numeric flags: add it to kCommands (and CheapArgs)";
  for (const std::string& c : kCommands) EXPECT_TRUE(listed.count(c)) << c << ": no numeric flags?";
}

// Counts where 0 asks for none (plan: the nominal plan only, no randomised trials).
const std::set<std::string> kCountsFromZero = {"plan --trials"};

// The ranges a user of each kind of flag expects.
TEST_F(NumericFlags, RangesFitTheirKind) {
  const sa::Json commands = ListCommands(dir_);
  for (const sa::Json& c : commands.elements()) {
    for (const sa::Json& f : c.at("numeric").elements()) {
      const std::string flag = f.at("flag").AsString();
      const std::string where = c.at("command").AsString() + " " + flag;
      const double lo = f.at("lo").AsDouble(), hi = f.at("hi").AsDouble();
      EXPECT_LT(lo, hi) << where;
      EXPECT_TRUE(std::isfinite(lo) && std::isfinite(hi)) << where;
      if (flag == "--threads" || flag == "--shards") {
        EXPECT_EQ(lo, 1) << where;
        EXPECT_EQ(hi, 1024) << where;
      }
      if (flag == "--seed" || flag == "--seeds") {
        EXPECT_EQ(lo, 0) << where;
        EXPECT_GE(hi, 9.2e18) << where;  // every seed a config file takes (int64), most any uint64
      }
      for (const char* count : {"--episodes", "--trials", "--samples", "--repeats", "--steps",
                                "--total-steps", "--calls", "--epochs", "--reference-count"})
        if (flag == count) {
          EXPECT_GE(lo, kCountsFromZero.count(where) ? 0 : 1) << where;
          EXPECT_TRUE(f.at("integer").AsBool()) << where;
        }
      if (flag.find("-deg") != std::string::npos) {
        EXPECT_EQ(lo, 0) << where;
        EXPECT_LE(hi, 180) << where;
      }
    }
  }
}

TEST_P(NumericFlags, BadValuesAreExitTwoNamingTheFlag) {
  const std::string command = GetParam();
  const sa::Json commands = ListCommands(dir_);
  const sa::Json* entry = FindCommand(commands, command);
  ASSERT_NE(entry, nullptr) << command << " is not a command any more";
  const std::optional<std::string> cheap = CheapArgs(command, dir_);
  ASSERT_TRUE(cheap.has_value()) << "no cheap invocation of " << command;
  ASSERT_GT(entry->at("numeric").size(), 0u);
  for (const sa::Json& flag : entry->at("numeric").elements()) {
    const std::string name = flag.at("flag").AsString();
    const std::string base = command + " " + WithoutFlag(*cheap, name) + " " + name + "=";
    for (const std::string& value : kValues) {
      const Result r = Cli(base + value);
      if (Inside(value, flag)) {
        EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2)
            << base << value << ": exit " << r.code << "\n"
            << r.err;
      } else {
        EXPECT_EQ(r.code, 2) << base << value << "\n" << r.err;
        EXPECT_NE(r.err.find(name + ": '" + value + "'"), std::string::npos)
            << base << value << ": the message does not name the flag and value:\n"
            << r.err;
      }
    }
  }
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == ' ') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Commands, NumericFlags, ::testing::ValuesIn(kCommands), TestName);

}  // namespace
