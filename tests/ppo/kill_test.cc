// kill -9 aimed at the write window. A child process trains the
// toy task into a run folder with SA_KILL_AT=N (common/kill_point.h): it dies by SIGKILL at the
// N-th kill point it passes, for every N from 1 until a child finishes without dying. The kill
// points lie inside every write (temporary file written, synced, renamed; a progress row half
// appended), before each checkpoint save and after each iteration. After each kill a second child
// resumes the run (or starts it, when no checkpoint was saved yet) to the end, and the folder must
// equal an uninterrupted run's bit for bit: the last and best checkpoints (every record but the
// wall-clock timers), progress.csv (every row and column but time/fps and time/time_elapsed, no
// torn last line), summary.json (every key but the timers); and no temporary file is left.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/config.h"
#include "ppo/checkpoint.h"
#include "ppo/run.h"
#include "tests/ppo/run_compare.h"
#include "toy_env.h"

extern char** environ;

namespace sa::ppo {
namespace {

namespace fs = std::filesystem;

// 6 iterations of 256 steps; evaluations (and best-checkpoint saves) at 768 and 1536 steps and
// at the end; a checkpoint every 2 iterations, so rows past the last checkpoint exist to drop.
TrainConfig KillConfig() {
  return ParseTrainConfig(
      "env: toy.yaml\n"
      "n_envs: 4\n"
      "total_steps: 1536\n"
      "seed: 11\n"
      "ppo: {n_steps: 64, batch_size: 128, n_epochs: 2, learning_rate: 1.0e-3}\n"
      "eval: {every_steps: 768, episodes: 4}\n"
      "checkpoint: {every_iterations: 2}\n",
      "toy.yaml");
}

// The child: trains into SA_PPO_KILL_RUN_DIR, resuming when a checkpoint exists.
TEST(KillChild, Train) {
  const char* dir = std::getenv("SA_PPO_KILL_RUN_DIR");
  if (!dir) GTEST_SKIP() << "only run as the child of KillNine.EveryKillPointResumesBitExact";
  RunOptions o;
  o.progress_line = false;
  o.out_dir = dir;
  o.resume = fs::exists(std::string(dir) + "/checkpoints/last.ckpt");
  o.threads = 1;
  o.env_config_yaml = "toy: true\n";
  RunTraining(KillConfig(), [](int n) { return testing::MakeToyEnvs(n); }, o);
}

struct Child {
  int status = 0;
  std::string err;
};

// Runs this test binary's KillChild.Train in a child process, with SA_KILL_AT=kill_at if > 0.
Child RunChild(const fs::path& dir, long kill_at, const fs::path& err_file) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("SA_KILL_AT=", 0) != 0) env.push_back(*e);
  env.push_back("SA_PPO_KILL_RUN_DIR=" + dir.string());
  env.push_back("OMP_WAIT_POLICY=passive");
  if (kill_at > 0) env.push_back("SA_KILL_AT=" + std::to_string(kill_at));
  std::vector<char*> envp;
  for (auto& s : env) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string filter = "--gtest_filter=KillChild.Train";
  char* argv[] = {const_cast<char*>(self.c_str()), filter.data(), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  Child c;
  if (posix_spawn(&pid, self.c_str(), &fa, nullptr, argv, envp.data()) != 0) {
    c.status = -1;
    return c;
  }
  posix_spawn_file_actions_destroy(&fa);
  ::waitpid(pid, &c.status, 0);
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  c.err = ss.str();
  return c;
}

TEST(KillNine, EveryKillPointResumesBitExact) {
  const fs::path root = fs::temp_directory_path() / ("sa_kill_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path ref = root / "reference";
  const Child r = RunChild(ref, 0, root / "reference.err");
  ASSERT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0) << r.err;
  const std::string ref_last = testing::CheckpointWithoutTimers(ref / "checkpoints/last.ckpt");
  const std::string ref_best = testing::CheckpointWithoutTimers(ref / "checkpoints/best.ckpt");
  const std::string ref_progress = testing::ProgressWithoutTimers(ref / "progress.csv");
  const std::string ref_summary = testing::SummaryWithoutTimers(ref / "summary.json");
  ASSERT_EQ(std::count(ref_progress.begin(), ref_progress.end(), '\n'), 7) << ref_progress;

  std::set<std::string> names;
  long kills = 0;
  for (long n = 1; n < 1000; ++n) {
    const fs::path run = root / ("kill_" + std::to_string(n));
    const Child k = RunChild(run, n, root / "kill.err");
    if (WIFEXITED(k.status) && WEXITSTATUS(k.status) == 0) break;  // n is past the last point
    ASSERT_TRUE(WIFSIGNALED(k.status) && WTERMSIG(k.status) == SIGKILL) << n << ": " << k.err;
    const std::string tag = "kill point " + std::to_string(n) + ": ";
    const size_t at = k.err.find(tag);
    ASSERT_NE(at, std::string::npos) << k.err;
    const std::string name = k.err.substr(at + tag.size(), k.err.find('\n', at) - at - tag.size());
    names.insert(name);
    ++kills;
    const Child resumed = RunChild(run, 0, root / "resume.err");
    ASSERT_TRUE(WIFEXITED(resumed.status) && WEXITSTATUS(resumed.status) == 0)
        << "resume after kill point " << n << " (" << name << "): " << resumed.err;
    const std::string where = "after kill point " + std::to_string(n) + " (" + name + ")";
    EXPECT_EQ(testing::CheckpointWithoutTimers(run / "checkpoints/last.ckpt"), ref_last) << where;
    EXPECT_EQ(testing::CheckpointWithoutTimers(run / "checkpoints/best.ckpt"), ref_best) << where;
    EXPECT_EQ(testing::ProgressWithoutTimers(run / "progress.csv"), ref_progress) << where;
    EXPECT_EQ(testing::SummaryWithoutTimers(run / "summary.json"), ref_summary) << where;
    EXPECT_EQ(testing::Temporaries(run), std::vector<std::string>{}) << where;
    if (::testing::Test::HasFailure()) break;
    fs::remove_all(run);
  }
  std::printf("%ld kill points survived, at %zu distinct points:", kills, names.size());
  for (const auto& n : names) std::printf(" %s", n.c_str());
  std::printf("\n");
  // Every kind of point was hit: inside a write, a torn and a whole row, both saves, iterations.
  for (const char* must : {"write:written", "write:synced", "write:renamed", "append:torn",
                           "append:synced", "save:best", "save:last", "iteration:done"})
    EXPECT_TRUE(names.count(must)) << must;
  EXPECT_GT(kills, 40);
  fs::remove_all(root);
}

}  // namespace
}  // namespace sa::ppo
