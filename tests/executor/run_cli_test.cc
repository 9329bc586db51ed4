// `skillagent run` through the command line: bad input is exit 2 with a message that names the
// offending file or option; a good run is exit 0 with the JSON eval's users expect.
// Each test captures the CLI's output in a folder of its own (CliFixture): CTest runs the two
// tests at once, and a shared stderr file let one read the other's output.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/json.h"
#include "tests/cli/cli_fixture.h"

namespace {

using sa::cli_test::kSrc;
using sa::cli_test::ReadText;

const std::string kDrawer = "--task " + kSrc + "/configs/tasks/drawer.yaml --robot " + kSrc +
                            "/configs/robots/fetch.yaml";

class RunCli : public sa::cli_test::CliFixture {
 protected:
  RunCli() : CliFixture("run_cli_test", 600) {}
  sa::cli_test::Result Run(const std::string& args) const { return Cli("run " + args); }
};

TEST_F(RunCli, BadInputIsExitTwoNamingTheCulprit) {
  EXPECT_REFUSED(Run(kDrawer + " --agents magic"), "--agents");
  EXPECT_REFUSED(Run(kDrawer + " --trials 0"), "--trials");
  EXPECT_REFUSED(Run("--task " + kSrc + "/configs/tasks/none.yaml --robot " + kSrc +
                     "/configs/robots/fetch.yaml"),
                 "none.yaml");
  EXPECT_REFUSED(Run("--task " + kSrc + "/configs/tasks/drawer.yaml --robot " + kSrc +
                     "/configs/robots/none.yaml"),
                 "none.yaml");
  // A policy folder whose pr_pr.h5 is another skill's policy (same shapes as RV-RV's).
  const std::string dir = (dir_ / "policies").string();
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kSrc + "/models/policies/rv_rv.h5", dir + "/pr_pr.h5",
                             std::filesystem::copy_options::overwrite_existing);
  const sa::cli_test::Result other = Run(kDrawer + " --policies " + dir);
  EXPECT_REFUSED(other, "pr_pr.h5");
  EXPECT_NE(other.err.find("RV-RV"), std::string::npos) << other.err;
  // A missing policy file.
  std::filesystem::remove(dir + "/pr_pr.h5");
  EXPECT_REFUSED(Run(kDrawer + " --policies " + dir), "pr_pr.h5");
}

TEST_F(RunCli, NominalDrawerWritesItsJson) {
  const std::string json = (dir_ / "run_cli.json").string();
  const sa::cli_test::Result r = Run(kDrawer + " --nominal --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = ReadText(json);
  for (const char* key : {"\"success_rate\": 1", "\"tasks\"", "\"failures\"", "\"ik\"",
                          "\"real_time_factor\"", "\"OP-PR\"", "\"PR-OP\""})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
}

// The float32 kernel runs the same policy through the executor: the drawer still succeeds, and
// its force figures agree with the float64 path's to 1e-4 relative (measured: 8e-8, the float32
// forward's actions differ from float64's by ~1e-6 relative, docs/policy-format.md), yet not
// exactly: equal figures would mean --precision float32 ran the float64 kernel.
TEST_F(RunCli, Float32RunsThePolicyAsFloat64Does) {
  double force[2][2] = {{0, 0}, {0, 0}};  // [precision][drawer-open, drawer-close]
  const char* precisions[2] = {"float64", "float32"};
  for (int i = 0; i < 2; ++i) {
    const std::string json = (dir_ / (std::string(precisions[i]) + ".json")).string();
    const sa::cli_test::Result r =
        Run(kDrawer + " --nominal --precision " + precisions[i] + " --json " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    const sa::Json j = sa::ReadJsonFile(json);
    EXPECT_EQ(j.at("precision").AsString(), precisions[i]);
    EXPECT_EQ(j.at("success_rate").AsDouble(), 1.0) << precisions[i];
    for (int t = 0; t < 2; ++t) force[i][t] = j.at("tasks").at(1 + t).at("mean_abs_force_n").AsDouble();
  }
  for (int t = 0; t < 2; ++t) {
    EXPECT_GT(force[0][t], 0.1);
    EXPECT_NEAR(force[1][t], force[0][t], 1e-4 * force[0][t]) << t;
    EXPECT_NE(force[1][t], force[0][t]) << t;
  }
}

}  // namespace
