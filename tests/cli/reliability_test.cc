// Environment faults and real signals through the command line: a read-only output
// folder or a full disk is exit 1 with a message naming the path, and every earlier file of the
// run stays as it was; SIGINT and SIGTERM sent to a training child save and exit 0, and the
// resumed run equals an uninterrupted one bit for bit (with lr_schedule: linear and target_kl,
// as every shipped train config has). The faults run in a user + mount namespace (unshare -rm)
// on a small tmpfs, so they need no root; where namespaces are unavailable they are skipped.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/cli_fixture.h"
#include "tests/ppo/run_compare.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using sa::ppo::testing::ReadText;

const std::string kSrc = SA_SOURCE_DIR;
const std::string kBin = SA_BINARY_DIR;
const std::string kSkillagent = kBin + "/cli/skillagent";

// Each test in a folder of its own (CliFixture); the commands run through Shell below.
class Reliability : public sa::cli_test::CliFixture {
 protected:
  Reliability() : CliFixture("cli_reliability", 600) {}
  // A small PC1-PC1 training: 64 iterations of 64 steps, an evaluation every 1024 steps (best
  // checkpoint selection), a checkpoint every 4 iterations, the shipped configs' lr_schedule:
  // linear and target_kl.
  std::string TrainConfig() const {
    return Write("train.yaml", "env: " + kSrc + "/configs/envs/pc1_pc1.yaml\n" +
                                   "n_envs: 1\n"
                                   "total_steps: 4096\n"
                                   "seed: 3\n"
                                   "ppo:\n"
                                   "  n_steps: 64\n"
                                   "  batch_size: 32\n"
                                   "  n_epochs: 2\n"
                                   "  lr_schedule: linear\n"
                                   "  target_kl: 0.02\n"
                                   "eval:\n"
                                   "  every_steps: 1024\n"
                                   "  episodes: 1\n"
                                   "checkpoint:\n"
                                   "  every_iterations: 4\n");
  }
};

struct Result {
  int code;
  std::string err;
};

// Runs a shell command line; its exit code, and what it wrote to `err_file`.
Result Shell(const std::string& cmd, const fs::path& err_file) {
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ReadText(err_file)};
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Every regular file below `dir` but run.lock (it holds the pid of the last training) with its
// bytes, by relative path.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "run.lock") continue;
    out[fs::relative(e.path(), dir).string()] = ReadText(e.path());
  }
  return out;
}

bool NamespacesWork() {
  return std::system("unshare -rm sh -c 'mount -t tmpfs -o size=64k tmpfs /mnt' >/dev/null 2>&1") ==
         0;
}

// A finished run on a tmpfs, the tmpfs made read-only (or filled up), then the run resumed for
// more steps: exit 1, a message naming the path it could not write, every file as before.
// `fault` is the shell command that breaks the tmpfs at $D.
Result ResumeAfterFault(const fs::path& dir, const std::string& cfg, const std::string& fault) {
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  const std::string D = mnt.string(), G = dir.string(), sa = kSkillagent;
  const std::string script =
      "set -u; export OMP_WAIT_POLICY=passive; D=" + Quote(D) + "; G=" + Quote(G) +
      "\n"
      "mount -t tmpfs -o size=4m tmpfs \"$D\" || exit 77\n" +
      sa + " train " + cfg + " --out \"$D/run\" --threads 1 --total-steps 256 --quiet " +
      ">/dev/null 2>\"$G/first.err\" || exit 78\n"
      "cp -a \"$D/run\" \"$G/before\"\n" +
      fault + "\n" + sa + " train " + cfg +
      " --out \"$D/run\" --resume --threads 1 --total-steps 512 --quiet >/dev/null "
      "2>\"$G/second.err\"\n"
      "echo $? >\"$G/code\"\n" +
      sa + " export \"$D/run\" -o \"$D/policy.h5\" >/dev/null 2>\"$G/export.err\"\n"
      "echo $? >\"$G/export_code\"\n"
      "cp -a \"$D/run\" \"$G/after\"\n"
      "ls -a \"$D\" \"$D/run\" \"$D/run/checkpoints\" >\"$G/listing\"\n";
  const fs::path script_file = dir / "fault.sh";
  std::ofstream(script_file) << script;
  const Result r = Shell("unshare -rm sh " + script_file.string() + " 2>" +
                             (dir / "script.err").string(),
                         dir / "script.err");
  return r;
}

TEST_F(Reliability, ReadOnlyOutputFolderIsExitOneNamingThePath) {
  if (!NamespacesWork()) GTEST_SKIP() << "unshare -rm (user and mount namespaces) unavailable";
  const std::string cfg = TrainConfig();
  const Result r = ResumeAfterFault(dir_, cfg, "mount -o remount,ro \"$D\"");
  ASSERT_EQ(r.code, 0) << r.err << ReadText(dir_ / "first.err");
  const std::string err = ReadText(dir_ / "second.err");
  EXPECT_EQ(ReadText(dir_ / "code"), "1\n") << err;
  EXPECT_NE(err.find((dir_ / "mnt/run/run.lock").string() + ": cannot create the run folder's lock"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("Read-only file system"), std::string::npos) << err;
  EXPECT_EQ(ReadText(dir_ / "export_code"), "1\n") << ReadText(dir_ / "export.err");
  EXPECT_NE(ReadText(dir_ / "export.err").find((dir_ / "mnt/policy.h5").string() + ": "),
            std::string::npos)
      << ReadText(dir_ / "export.err");
  EXPECT_EQ(Files(dir_ / "after"), Files(dir_ / "before"));
}

TEST_F(Reliability, FullDiskIsExitOneNamingThePathAndKeepsEveryFile) {
  if (!NamespacesWork()) GTEST_SKIP() << "unshare -rm (user and mount namespaces) unavailable";
  const std::string cfg = TrainConfig();
  // Fill the tmpfs to the last byte.
  const Result r = ResumeAfterFault(dir_, cfg, "dd if=/dev/zero of=\"$D/filler\" bs=4096 2>/dev/null; true");
  ASSERT_EQ(r.code, 0) << r.err << ReadText(dir_ / "first.err");
  const std::string err = ReadText(dir_ / "second.err");
  EXPECT_EQ(ReadText(dir_ / "code"), "1\n") << err;
  EXPECT_NE(err.find("failed: " + (dir_ / "mnt/run/").string()), std::string::npos) << err;
  EXPECT_NE(err.find("(No space left on device)"), std::string::npos) << err;
  const std::string export_err = ReadText(dir_ / "export.err");
  EXPECT_EQ(ReadText(dir_ / "export_code"), "1\n") << export_err;
  EXPECT_NE(export_err.find((dir_ / "mnt/policy.h5").string() + ": write failed (No space left"),
            std::string::npos)
      << export_err;
  EXPECT_EQ(Files(dir_ / "after"), Files(dir_ / "before"));
  const std::string listing = ReadText(dir_ / "listing");
  EXPECT_EQ(listing.find(".tmp-"), std::string::npos) << "a temporary file was left:\n" << listing;
}

// ---- Signals ----

pid_t SpawnTraining(const std::vector<std::string>& args, const fs::path& err_file) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {kSkillagent};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kSkillagent.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int WaitExit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

size_t Lines(const fs::path& p) {
  const std::string t = ReadText(p);
  return static_cast<size_t>(std::count(t.begin(), t.end(), '\n'));
}

void ExpectSameRun(const fs::path& a, const fs::path& b, const std::string& what) {
  using namespace sa::ppo::testing;
  EXPECT_EQ(CheckpointWithoutTimers(a / "checkpoints/last.ckpt"),
            CheckpointWithoutTimers(b / "checkpoints/last.ckpt"))
      << what;
  EXPECT_EQ(CheckpointWithoutTimers(a / "checkpoints/best.ckpt"),
            CheckpointWithoutTimers(b / "checkpoints/best.ckpt"))
      << what;
  EXPECT_EQ(ProgressWithoutTimers(a / "progress.csv"), ProgressWithoutTimers(b / "progress.csv"))
      << what;
  EXPECT_EQ(SummaryWithoutTimers(a / "summary.json"), SummaryWithoutTimers(b / "summary.json"))
      << what;
  EXPECT_EQ(Temporaries(b), std::vector<std::string>{}) << what;
}

TEST_F(Reliability, SigintAndSigtermSaveExitZeroAndResumeBitExact) {
  const std::string cfg = TrainConfig();
  const fs::path ref = dir_ / "reference";
  const pid_t r = SpawnTraining({"train", cfg, "--out", ref.string(), "--threads", "1", "--quiet"},
                                dir_ / "reference.err");
  ASSERT_GT(r, 0);
  ASSERT_EQ(WaitExit(r), 0) << ReadText(dir_ / "reference.err");
  ASSERT_EQ(Lines(ref / "progress.csv"), 65u);

  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    const fs::path run = dir_ / name;
    const fs::path err = dir_ / (name + ".err");
    const pid_t pid = SpawnTraining(
        {"train", cfg, "--out", run.string(), "--threads", "1", "--quiet"}, err);
    ASSERT_GT(pid, 0);
    // Two iterations done: the handler is installed and the loop runs.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (Lines(run / "progress.csv") < 3 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(::kill(pid, sig), 0);
    EXPECT_EQ(WaitExit(pid), 0) << name << ": " << ReadText(err);
    const std::string text = ReadText(err);
    EXPECT_NE(text.find("interrupted at "), std::string::npos) << name << ": " << text;
    EXPECT_NE(text.find("/checkpoints/last.ckpt; continue with --resume"), std::string::npos)
        << text;
    EXPECT_NE(ReadText(run / "summary.json").find("\"interrupted\": true"), std::string::npos);
    const size_t rows = Lines(run / "progress.csv") - 1;
    EXPECT_LT(rows, 64u) << name << " came after the end of the run";
    const pid_t resumed = SpawnTraining(
        {"train", cfg, "--out", run.string(), "--threads", "1", "--quiet", "--resume"}, err);
    ASSERT_EQ(WaitExit(resumed), 0) << ReadText(err);
    std::printf("%s after %zu of 64 iterations: saved, exit 0, resumed\n", name.c_str(), rows);
    ExpectSameRun(ref, run, name);
  }
}

}  // namespace
