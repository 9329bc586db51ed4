// The command-line tests' harness: runs the built `skillagent` through a shell, with stdout and
// stderr captured in a folder of the test's own (<build>/<folder>/<test name>, removed after it).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace sa::cli_test {

namespace fs = std::filesystem;

inline const std::string kSrc = SA_SOURCE_DIR;
inline const std::string kSkillagent = std::string(SA_BINARY_DIR) + "/cli/skillagent";

struct Result {
  int code;
  std::string out, err;
};

inline std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CliFixture : public ::testing::Test {
 protected:
  /// `timeout_s`: the run is killed after this long (a hang fails the test instead of CTest).
  CliFixture(std::string folder, int timeout_s) : folder_(std::move(folder)), timeout_s_(timeout_s) {}

  void SetUp() override {
    dir_ = fs::path(SA_BINARY_DIR) / folder_ /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `skillagent ARGS` with `env` (e.g. "LD_PRELOAD=...") before it on the command line.
  Result Cli(const std::string& args, const std::string& env = "") const {
    return Run(args, env, timeout_s_);
  }
  /// The same with a time limit of its own (a hang is killed: code 137).
  Result Cli(const std::string& args, int timeout_s) const { return Run(args, "", timeout_s); }

  /// Writes `text` to the test's folder as `name`; its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  fs::path dir_;

 private:
  Result Run(const std::string& args, const std::string& env, int timeout_s) const {
    // `env` applies to skillagent alone (through env(1)): a preloaded library built with the
    // sanitizers would not load into the uninstrumented timeout(1).
    const std::string cmd = "OMP_WAIT_POLICY=passive timeout -s KILL " +
                            std::to_string(timeout_s) + " env " + env + " " + kSkillagent + " " +
                            args + " >" +
                            (dir_ / "out.txt").string() + " 2>" + (dir_ / "err.txt").string();
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ReadText(dir_ / "out.txt"),
            ReadText(dir_ / "err.txt")};
  }

  std::string folder_;
  int timeout_s_;
};

}  // namespace sa::cli_test

// A refusal: exit 2 and `part` in stderr (the file, key or value the message must name).
#define EXPECT_REFUSED(r, part)                                                                 \
  do {                                                                                          \
    const sa::cli_test::Result r_ = (r);                                                        \
    EXPECT_EQ(r_.code, 2) << r_.err;                                                            \
    EXPECT_NE(r_.err.find(part), std::string::npos) << "'" << (part) << "' not in: " << r_.err; \
  } while (0)
