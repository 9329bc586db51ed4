// `skillagent run --report DIR` as a user runs it: the built binary on the shipped drawer task
// writes DIR/data.json and scripts/run_report.py's DIR/index.html with its PNGs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

int Shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(CliRun, ReportWritesIndexAndPlots) {
  if (Shell("/usr/bin/python3 -c 'import numpy, matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const std::string src = SA_SOURCE_DIR, bin = SA_BINARY_DIR;
  const std::filesystem::path dir = bin + "/run_report_test";
  std::filesystem::remove_all(dir);
  const std::string cmd = bin + "/cli/skillagent run --task " + src +
                          "/configs/tasks/drawer.yaml --robot " + src +
                          "/configs/robots/fetch.yaml --nominal --report " + dir.string() +
                          " >/dev/null 2>&1";
  ASSERT_EQ(Shell(cmd), 0) << cmd;
  ASSERT_TRUE(std::filesystem::exists(dir / "data.json"));
  ASSERT_TRUE(std::filesystem::exists(dir / "index.html"));
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".png" && std::filesystem::file_size(e.path()) > 1000) ++pngs;
  EXPECT_GE(pngs, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "drawer_force.png"));
  std::ifstream in(dir / "index.html");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("drawer_force.png"), std::string::npos);
  EXPECT_NE(page.find("success rate"), std::string::npos);
}

}  // namespace
