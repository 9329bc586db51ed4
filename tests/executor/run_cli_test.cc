// `skillagent run` through the command line: bad input is exit 2 with a message that names the
// offending file or option; a good run is exit 0 with the JSON eval's users expect.
// Each test captures the CLI's output in a folder of its own (CliFixture): CTest runs the two
// tests at once, and a shared stderr file let one read the other's output.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

}  // namespace
