// Bad input through the command line: every case exits 2 and the message names the file (with
// line and column), the key or the offending value. Commands run under
// `timeout`, so a regression that hangs (a FIFO read, /dev/zero) fails instead of blocking.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/cli_fixture.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace sa::cli_test;

// Each test runs in a folder of its own (CliFixture: ctest runs this file's tests as parallel
// processes); a command is killed after 20 s unless it says otherwise (code 137: it hung).
class BadInput : public CliFixture {
 protected:
  BadInput() : CliFixture("cli_bad_input", 20) {}

  // An env config with its relative model path made absolute, so it can live in the test folder.
  std::string EnvCopy(const std::string& shipped, const std::string& name) const {
    std::string env = ReadText(kSrc + "/configs/envs/" + shipped);
    env.replace(env.find("model: ../../"), 13, "model: " + kSrc + "/");
    return Write(name, env);
  }
};

const std::string kEnv = kSrc + "/configs/envs/pc1_pc1.yaml";

// A small train config; `ppo_extra` lands inside ppo: after n_steps (line 5) and batch_size (6).
std::string TrainConfig(const std::string& ppo_extra, const std::string& tail = "") {
  return "env: " + kEnv + "\n" +  // 1
         "n_envs: 1\n"            // 2
         "total_steps: 256\n"     // 3
         "ppo:\n"                 // 4
         "  n_steps: 64\n"        // 5
         "  batch_size: 64\n" +   // 6
         ppo_extra +              // 7...
         "  n_epochs: 1\n"
         "eval:\n"
         "  every_steps: 1000000\n"
         "  episodes: 1\n" +
         tail;
}

// `gamma: 0.9` then `gamma: 0.5`: yaml-cpp's lookup would read 0.9; refused naming both lines.
TEST_F(BadInput, KeyGivenTwiceNamesBothLines) {
  const std::string train =
      Write("dup_train.yaml", TrainConfig("  gamma: 0.9\n  ent_coef: 0\n  gamma: 0.5\n"));
  const fs::path out = dir_ / "dup_run";
  EXPECT_REFUSED(Cli("train " + train + " --out " + out.string() + " --quiet"),
                 train + ":9:3: key 'ppo.gamma': given twice, at lines 7 and 9 (remove one)");
  EXPECT_FALSE(fs::exists(out)) << "a refused config must not start a run";

  // Every config kind reads through the same reader.
  std::string env = ReadText(kEnv);
  env.replace(env.find("model: ../../"), 13, "model: " + kSrc + "/");
  const std::string env_dup = Write("dup_env.yaml", env + "skill: RV-RV\n");
  EXPECT_REFUSED(Cli("eval --env " + env_dup + " --episodes 1"),
                 env_dup + ":" + std::to_string(std::count(env.begin(), env.end(), '\n') + 1) +
                     ":1: key 'skill': given twice, at lines 2 and ");
  const std::string robot = Write("dup_robot.yaml", "name: a\nik:\n  restarts: 1\n  restarts: 2\n");
  EXPECT_REFUSED(Cli("robot info --robot " + robot),
                 robot + ":4:3: key 'ik.restarts': given twice, at lines 3 and 4");
  const std::string task = Write("dup_task.yaml", "name: t\nscene: s.xml\nname: u\n");
  EXPECT_REFUSED(Cli("task check --task " + task),
                 task + ":3:1: key 'name': given twice, at lines 1 and 3");
}

TEST_F(BadInput, NonFiniteNumbersRefusedWithTheValue) {
  const std::string nan = Write("nan_train.yaml", TrainConfig("  gamma: .nan\n"));
  EXPECT_REFUSED(Cli("train " + nan + " --out " + (dir_ / "nan_run").string() + " --quiet"),
                 nan + ":7:10: key 'ppo.gamma': must be a finite number (got '.nan')");
  const std::string inf = Write("inf_train.yaml", TrainConfig("  learning_rate: .inf\n"));
  EXPECT_REFUSED(Cli("train " + inf + " --out " + (dir_ / "inf_run").string() + " --quiet"),
                 inf + ":7:18: key 'ppo.learning_rate': must be a finite number (got '.inf')");
  std::string env = ReadText(kEnv);
  env.replace(env.find("model: ../../"), 13, "model: " + kSrc + "/");
  env.replace(env.find("step_m: 0.005"), 13, "step_m: -.inf");
  const std::string env_inf = Write("inf_env.yaml", env);
  EXPECT_REFUSED(Cli("eval --env " + env_inf + " --episodes 1"),
                 "key 'episode.step_m': must be a finite number (got '-.inf')");
  EXPECT_NE(Cli("eval --env " + env_inf + " --episodes 1").err.find(env_inf + ":9:11:"),
            std::string::npos);
}

// checkpoint.every_iterations is an int: 3000000000 was cast to a negative number.
TEST_F(BadInput, IntegersBeyondTheirRangeRefused) {
  const std::string big =
      Write("big_train.yaml", TrainConfig("", "checkpoint:\n  every_iterations: 3000000000\n"));
  EXPECT_REFUSED(Cli("train " + big + " --out " + (dir_ / "big_run").string() + " --quiet"),
                 big +
                     ":12:21: key 'checkpoint.every_iterations': out of range [1, 2147483647] "
                     "(got 3000000000)");
  const std::string huge =
      Write("huge_train.yaml", TrainConfig("", "seed: 99999999999999999999\n"));
  EXPECT_REFUSED(Cli("train " + huge + " --out " + (dir_ / "huge_run").string() + " --quiet"),
                 huge +
                     ":11:7: key 'seed': out of range [0, 9223372036854775807] "
                     "(got 99999999999999999999)");
}

TEST_F(BadInput, EmptyFileRefused) {
  const std::string empty = Write("empty.yaml", "");
  EXPECT_REFUSED(Cli("eval --env " + empty),
                 empty + ": empty config (no keys); expected a mapping of keys");
  const std::string comments = Write("comments.yaml", "# nothing but a comment\n");
  EXPECT_REFUSED(Cli("train " + comments + " --out " + (dir_ / "empty_run").string()),
                 comments + ": empty config (no keys)");
}

// Was: "key 'env': required" (the directory read as an empty file).
TEST_F(BadInput, DirectoryAsConfigRefused) {
  const std::string dir = (dir_ / "a_folder").string();
  fs::create_directories(dir);
  EXPECT_REFUSED(Cli("train " + dir + " --out " + (dir_ / "dir_run").string()),
                 dir + ": is a directory, not a config file");
  EXPECT_REFUSED(Cli("eval --env " + dir), dir + ": is a directory, not a config file");
  EXPECT_REFUSED(Cli("robot info --robot " + dir), dir + ": is a directory, not a config file");
}

// A FIFO blocks open(2) and read(2) and /dev/zero never ends: both are refused before a read.
TEST_F(BadInput, FifoAndDevZeroRefusedWithoutHanging) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string eval = "eval --env " + kEnv + " --episodes 1 ";
  EXPECT_REFUSED(Cli(eval + "--policy " + fifo, 10),
                 fifo + ": is a FIFO (named pipe), not a policy file");
  EXPECT_REFUSED(Cli(eval + "--policy /dev/zero", 10),
                 "/dev/zero: is a character device, not a policy file");
  EXPECT_REFUSED(Cli(eval + "--checkpoint " + fifo, 10),
                 fifo + ": is a FIFO (named pipe), not a checkpoint");
  EXPECT_REFUSED(Cli(eval + "--checkpoint /dev/zero", 10),
                 "/dev/zero: is a character device, not a checkpoint");
  EXPECT_REFUSED(Cli("export /dev/zero -o " + (dir_ / "p.h5").string(), 10),
                 "/dev/zero: is a character device, not a checkpoint");
  EXPECT_REFUSED(Cli("train " + fifo + " --out " + (dir_ / "fifo_run").string(), 10),
                 fifo + ": is a FIFO (named pipe), not a config file");
  EXPECT_REFUSED(Cli("eval --env /dev/zero", 10),
                 "/dev/zero: is a character device, not a config file");
}

// Two trainings into one run folder: the second is refused at start (exit 2, naming the lock and
// the holder's pid) and the first runs on; kill -9 of the first releases the lock.
TEST_F(BadInput, SecondTrainingIntoTheSameFolderRefused) {
  const std::string cfg = Write("lock_train.yaml", TrainConfig(""));
  const fs::path out = dir_ / "lock_run";
  const std::string lock = (out / "run.lock").string();
  const std::string log = (dir_ / "first.txt").string();

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> args = {kSkillagent,  "train",         cfg,          "--out",
                                   out.string(), "--total-steps", "1000000000", "--threads",
                                   "1",          "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  pid_t first = -1;
  ASSERT_EQ(posix_spawn(&first, kSkillagent.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  struct KillOnExit {  // never leave the training behind when an assertion returns early
    pid_t pid;
    ~KillOnExit() {
      if (pid > 0 && ::kill(pid, SIGKILL) == 0) ::waitpid(pid, nullptr, 0);
    }
  } guard{first};

  // The lock file holds the pid once the lock is taken (read only: never contend for the lock).
  const std::string pid_line = std::to_string(first) + "\n";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (ReadText(lock) != pid_line && std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(first, nullptr, WNOHANG) == first) {
      guard.pid = -1;
      FAIL() << "the first training ended early: " << ReadText(log);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(ReadText(lock), pid_line) << ReadText(log);

  EXPECT_REFUSED(Cli("train " + cfg + " --out " + out.string() + " --quiet"),
                 lock + ": the run folder is in use by another training (pid " +
                     std::to_string(first) + "); wait for it to end or use another --out");
  EXPECT_REFUSED(Cli("train " + cfg + " --out " + out.string() + " --resume --quiet"),
                 lock + ": the run folder is in use by another training");
  EXPECT_EQ(::waitpid(first, nullptr, WNOHANG), 0)
      << "the first training stopped: " << ReadText(log);

  ASSERT_EQ(::kill(first, SIGKILL), 0);
  ASSERT_EQ(::waitpid(first, nullptr, 0), first);
  guard.pid = -1;
  // The kernel released the flock with the process.
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0) << "the lock outlived kill -9";
  ::close(fd);
}

}  // namespace

namespace {

// `tune --write` on a symlinked config keeps the link and writes its target (rename(2) of a
// temporary file over the link used to replace the link by a plain file).
TEST_F(BadInput, TuneWriteThroughASymlinkKeepsTheLink) {
  fs::create_directories(dir_ / "real");
  const std::string target = EnvCopy("pc1_pc1.yaml", "real/env.yaml");
  const std::string before = ReadText(target);
  const fs::path link = dir_ / "link.yaml";
  fs::create_symlink(target, link);
  const Result r = Cli("tune --env " + link.string() + " --episodes 1 --threads 1 --write", 120);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced by a file";
  EXPECT_EQ(fs::read_symlink(link), fs::path(target));
  const std::string after = ReadText(target);
  EXPECT_NE(after, before);
  EXPECT_NE(after.find("  tuned: \"skillagent tune: "), std::string::npos) << after;
  EXPECT_NE(r.err.find("wrote the best gains to " + target), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(dir_ / "real"))
    EXPECT_EQ(e.path().filename(), "env.yaml") << "left behind: " << e.path();
}

// A PR-PR policy has the RV-RV env's dimensions (7 observations, 6 actions): only its skill name
// tells them apart, and it is refused by it.
TEST_F(BadInput, PolicyOfAnotherSkillWithTheSameDimensionsRefused) {
  const std::string policy = kSrc + "/models/policies/pr_pr.h5";
  const Result r = Cli("eval --env " + kSrc + "/configs/envs/rv_rv.yaml --episodes 1 --policy " +
                       policy);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(policy), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("PR-PR"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("RV-RV"), std::string::npos) << r.err;
}

// An env config whose MJCF lacks what its skill needs: the PR-PR scene (a drawer on a slide)
// given to RV-RV (a door on a hinge) is refused naming the MJCF and the missing element.
TEST_F(BadInput, MjcfThatDoesNotFitTheSkillRefused) {
  std::string env = ReadText(EnvCopy("rv_rv.yaml", "rv_on_pr.yaml"));
  const size_t at = env.find("models/training/rv_rv.xml");
  ASSERT_NE(at, std::string::npos) << env;
  env.replace(at, 25, "models/training/pr_pr.xml");
  const std::string cfg = Write("rv_on_pr.yaml", env);
  EXPECT_REFUSED(Cli("eval --env " + cfg + " --episodes 1"),
                 kSrc + "/models/training/pr_pr.xml: does not fit the skill RV-RV (" + cfg +
                     "): model has no ");

  // The executor: a scene without the `work` site every scene carries.
  std::string scene = ReadText(kSrc + "/models/scenes/whiteboard.xml");
  const size_t work = scene.find("<site name=\"work\"");
  ASSERT_NE(work, std::string::npos);
  scene.replace(work, 17, "<site name=\"elsewhere\"");
  const std::string scene_file = Write("whiteboard.xml", scene);
  std::string task = ReadText(kSrc + "/configs/tasks/wipe.yaml");
  task.replace(task.find("scene: ../../models/scenes/whiteboard.xml"), 41, "scene: " + scene_file);
  const std::string task_file = Write("wipe.yaml", task);
  EXPECT_REFUSED(Cli("run --task " + task_file + " --robot " + kSrc +
                     "/configs/robots/fetch.yaml --agents classical --trials 1", 120),
                 scene_file + ": no site named 'work'");
}

// IK input from the command line: Inf/NaN positions and quaternions and a bad time step are
// refused by the flags' ranges (exit 2, naming the flag and the value), a non-unit quaternion by
// the IK's input check, instead of "did not converge" (exit 1).
TEST_F(BadInput, IkInputsRefusedWithTheValue) {
  const std::string ik = "robot ik --robot " + kSrc + "/configs/robots/fetch.yaml ";
  EXPECT_REFUSED(Cli(ik + "--pos inf,0,0.5 --quat 1,0,0,0"), "--pos: 'inf' is not a finite number");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,nan --quat 1,0,0,0"), "--pos: 'nan' is not a finite number");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat nan,0,0,0"),
                 "--quat: 'nan' is not a finite number");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat 2,0,0,0"), "--quat: '2' is out of range [-1, 1]");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat 1,1,0,0"),
                 "target quaternion (w, x, y, z) = (1, 1, 0, 0) is not a unit quaternion (norm "
                 "1.41421");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat 0,0,0,0"), "is not a unit quaternion (norm 0;");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat 1,0,0,0 --mode track --dt -0.05"),
                 "--dt: '-0.05' is out of range [0, 10]");
  EXPECT_REFUSED(Cli(ik + "--pos 0.6,0,0.5 --quat 1,0,0,0 --mode track --dt inf"),
                 "--dt: 'inf' is not a finite number");
  // Rounded unit quaternions are normalised, not refused (0.7071^2 * 2 = 0.99998).
  const Result ok = Cli(ik + "--pos 0.6,0,0.8 --quat 0.7071,0,0.7071,0 --mode track --dt 0.05");
  EXPECT_NE(ok.code, 2) << ok.err;
}

// A task model's position that is not finite quotes the value at its line and column.
TEST_F(BadInput, TaskPositionNotFiniteQuotesTheValue) {
  std::string task = ReadText(kSrc + "/configs/tasks/wipe.yaml");
  task.replace(task.find("scene: ../../"), 13, "scene: " + kSrc + "/");
  const std::string from = "      - [-0.11, 0, -0.20]";
  const size_t at = task.find(from);
  ASSERT_NE(at, std::string::npos);
  task.replace(at, from.size(), "      - [-0.11, .inf, -0.20]");
  const std::string file = Write("inf_task.yaml", task);
  const int line = static_cast<int>(std::count(task.begin(), task.begin() + at, '\n')) + 1;
  EXPECT_REFUSED(Cli("task check --task " + file),
                 file + ":" + std::to_string(line) + ":17: key 'tasks[2].hand_trajectory[0]': "
                        "must be a finite number (got '.inf')");
}

}  // namespace
