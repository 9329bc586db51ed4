// `skillagent run` through the command line: bad input is exit 2 with a message that names the
// offending file or option; a good run is exit 0 with the JSON eval's users expect.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct Result {
  int code;
  std::string err;
};

Result RunVerb(const std::string& args) {
  const std::string bin = SA_BINARY_DIR;
  const std::string err_file = bin + "/run_cli_err.txt";
  const std::string cmd = "cd " + std::string(SA_SOURCE_DIR) + " && OMP_WAIT_POLICY=passive " +
                          bin + "/cli/skillagent run " + args + " >/dev/null 2>" + err_file;
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

const std::string kDrawer = "--task configs/tasks/drawer.yaml --robot configs/robots/fetch.yaml";

TEST(RunCli, BadInputIsExitTwoNamingTheCulprit) {
  Result r = RunVerb(kDrawer + " --agents magic");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--agents"), std::string::npos) << r.err;
  r = RunVerb(kDrawer + " --trials 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
  r = RunVerb("--task configs/tasks/none.yaml --robot configs/robots/fetch.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("none.yaml"), std::string::npos) << r.err;
  r = RunVerb("--task configs/tasks/drawer.yaml --robot configs/robots/none.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("none.yaml"), std::string::npos) << r.err;
  // A policy folder whose pr_pr.h5 is another skill's policy (same shapes as RV-RV's).
  const std::string dir = std::string(SA_BINARY_DIR) + "/run_cli_policies";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(SA_SOURCE_DIR) + "/models/policies/rv_rv.h5",
                             dir + "/pr_pr.h5",
                             std::filesystem::copy_options::overwrite_existing);
  r = RunVerb(kDrawer + " --policies " + dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("pr_pr.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("RV-RV"), std::string::npos) << r.err;
  // A missing policy file.
  std::filesystem::remove(dir + "/pr_pr.h5");
  r = RunVerb(kDrawer + " --policies " + dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("pr_pr.h5"), std::string::npos) << r.err;
}

TEST(RunCli, NominalDrawerWritesItsJson) {
  const std::string json = std::string(SA_BINARY_DIR) + "/run_cli.json";
  std::filesystem::remove(json);
  const Result r = RunVerb(kDrawer + " --nominal --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (const char* key : {"\"success_rate\": 1", "\"tasks\"", "\"failures\"", "\"ik\"",
                          "\"real_time_factor\"", "\"OP-PR\"", "\"PR-OP\""})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
}

}  // namespace
