// MPI data-parallel training and distributed sweeps through the `skillagent` command:
// a tiny RV-RV training under `mpirun --oversubscribe -np 2` (and 4) equals 1 rank x 2 threads
// bit for bit; a run started on 2 ranks resumes on 1 (and the other way) to the unbroken run's
// state; a sweep of 4 tiny jobs over 2 ranks gives the sequential table, and a second sweep reruns
// nothing; a killed rank ends the job with a failure and leaves an intact checkpoint; SIGTERM to
// the ranks stops them after the same iteration (exit 0) and the run resumes bit-exactly.
// Skipped with a message when the build has no MPI or mpirun is not on PATH.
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
#include <sstream>
#include <thread>

#include "common/config.h"
#include "ppo/checkpoint.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kBin = std::string(SA_BINARY_DIR) + "/cli/skillagent";
const std::string kSrc = SA_SOURCE_DIR;

std::string Dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sa_mpi_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A tiny RV-RV training: 4 envs x 64 steps per iteration, minibatch 128 in 2 shards, 2 epochs.
std::string TinyConfig(const std::string& dir, const std::string& name, int64_t steps,
                       const std::string& extra = "") {
  const std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << "env: " << kSrc << "/configs/envs/rv_rv.yaml\n"
                      << "n_envs: 4\n"
                      << "total_steps: " << steps << "\n"
                      << "seed: 3\n"
                      // constant lr: a linear schedule depends on total_steps, which resume changes
                      << "ppo: {n_steps: 64, batch_size: 128, n_epochs: 2, grad_shards: 2}\n"
                      << "policy: {hidden: [16, 16], log_std_init: -1.0}\n"
                      << "eval: {every_steps: 512, episodes: 6}\n"
                      << "checkpoint: {every_iterations: 1}\n"
                      << extra;
  return path;
}

bool HaveMpi(std::string* why) {
#ifndef SA_HAVE_MPI
  *why = "built without MPI (find_package(MPI) found none): the MPI tests are skipped";
  return false;
#else
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) {
    *why = "mpirun is not on PATH: the MPI tests are skipped";
    return false;
  }
  // Open MPI refuses root unless asked; the test containers run as root.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  ::setenv("OMP_WAIT_POLICY", "passive", 0);
  return true;
#endif
}

#define REQUIRE_MPI()                         \
  do {                                        \
    std::string why;                          \
    if (!HaveMpi(&why)) GTEST_SKIP() << why;  \
  } while (0)

// Runs a shell command; returns its exit code (128 + signal if killed); output to `log`.
int Sh(const std::string& cmd, const std::string& log) {
  const int st = std::system(("(" + cmd + ") > '" + log + "' 2>&1").c_str());
  if (WIFEXITED(st)) return WEXITSTATUS(st);
  return 128 + WTERMSIG(st);
}

std::string Mpirun(int ranks) {
  return "mpirun --oversubscribe --bind-to none -np " + std::to_string(ranks) + " ";
}

std::string Train(const std::string& cfg, const std::string& out, int threads,
                  const std::string& extra = "") {
  return kBin + " train " + cfg + " --out " + out + " --threads " + std::to_string(threads) +
         " --quiet " + extra;
}

// Every record of the training state (everything but provenance and wall-clock times).
std::string State(const std::string& run) {
  const sa::ppo::CheckpointData d = sa::ppo::CheckpointData::Read(run + "/checkpoints/last.ckpt");
  sa::ppo::CheckpointData s;
  for (const char* k : {"model/params", "adam/m", "adam/v", "norm/obs_mean", "norm/obs_var",
                        "norm/ret_mean", "norm/ret_var", "norm/ret", "state/obs_raw",
                        "venv/actions", "ep/returns", "ep/lengths", "ep/success"})
    s.Put(k, d.F64(k));
  for (const char* k : {"rng/env", "rng/learner", "venv/episode", "venv/action_lens",
                        "state/steps", "state/iterations", "state/n_updates", "adam/t"})
    s.Put(k, d.U64(k));
  s.PutF64("norm/obs_count", d.GetF64("norm/obs_count"));
  s.PutF64("run/best_eval", d.GetF64("run/best_eval"));
  return s.Serialize();
}

// progress.csv without the two wall-clock columns (time/fps, time/time_elapsed).
std::string Progress(const std::string& run) {
  std::stringstream in(Slurp(run + "/progress.csv")), out;
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    int c = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++c)
      if (c != 2 && c != 3) out << cell << ",";
    out << "\n";
  }
  return out.str();
}

TEST(MpiTrain, RanksTimesThreadsAreBitIdentical) {
  REQUIRE_MPI();
  const std::string d = Dir("split");
  const std::string cfg = TinyConfig(d, "tiny", 1536);
  ASSERT_EQ(Sh(Train(cfg, d + "/1x2", 2), d + "/1x2.log"), 0) << Slurp(d + "/1x2.log");
  ASSERT_EQ(Sh(Mpirun(2) + Train(cfg, d + "/2x1", 1), d + "/2x1.log"), 0) << Slurp(d + "/2x1.log");
  ASSERT_EQ(Sh(Mpirun(4) + Train(cfg, d + "/4x1", 1), d + "/4x1.log"), 0) << Slurp(d + "/4x1.log");
  const std::string ref = State(d + "/1x2");
  EXPECT_EQ(State(d + "/2x1"), ref) << "2 ranks x 1 thread differ from 1 rank x 2 threads";
  EXPECT_EQ(State(d + "/4x1"), ref) << "4 ranks x 1 thread differ from 1 rank x 2 threads";
  EXPECT_EQ(Progress(d + "/2x1"), Progress(d + "/1x2"));
  EXPECT_EQ(Progress(d + "/4x1"), Progress(d + "/1x2"));
  // Rank 0 alone wrote the run folder: one summary, saying how many ranks trained.
  EXPECT_NE(Slurp(d + "/2x1/summary.json").find("\"ranks\": 2"), std::string::npos)
      << Slurp(d + "/2x1/summary.json");
  EXPECT_NE(Slurp(d + "/1x2/summary.json").find("\"ranks\": 1"), std::string::npos);
}

TEST(MpiTrain, ResumeWithAnotherRankCount) {
  REQUIRE_MPI();
  const std::string d = Dir("resume");
  const std::string cfg = TinyConfig(d, "tiny", 1536);
  ASSERT_EQ(Sh(Train(cfg, d + "/whole", 2), d + "/whole.log"), 0) << Slurp(d + "/whole.log");
  // 2 ranks to 768 steps, then 1 process to 1536.
  ASSERT_EQ(Sh(Mpirun(2) + Train(cfg, d + "/2to1", 1, "--total-steps 768"), d + "/a.log"), 0)
      << Slurp(d + "/a.log");
  ASSERT_EQ(Sh(Train(cfg, d + "/2to1", 2, "--resume"), d + "/b.log"), 0) << Slurp(d + "/b.log");
  // And 1 process to 768, then 2 ranks to 1536.
  ASSERT_EQ(Sh(Train(cfg, d + "/1to2", 2, "--total-steps 768"), d + "/c.log"), 0)
      << Slurp(d + "/c.log");
  ASSERT_EQ(Sh(Mpirun(2) + Train(cfg, d + "/1to2", 1, "--resume"), d + "/e.log"), 0)
      << Slurp(d + "/e.log");
  const std::string ref = State(d + "/whole");
  EXPECT_EQ(State(d + "/2to1"), ref);
  EXPECT_EQ(State(d + "/1to2"), ref);
  EXPECT_EQ(Progress(d + "/2to1"), Progress(d + "/whole"));
  EXPECT_EQ(Progress(d + "/1to2"), Progress(d + "/whole"));
}

TEST(MpiTrain, BadInputOnTheRanksExits2) {
  REQUIRE_MPI();
  const std::string d = Dir("bad");
  // More ranks than envs: refused on every rank, the job exits 2 with the reason.
  const std::string cfg = TinyConfig(d, "tiny", 512);
  EXPECT_EQ(Sh(Mpirun(5) + Train(cfg, d + "/r", 1), d + "/r.log"), 2) << Slurp(d + "/r.log");
  EXPECT_NE(Slurp(d + "/r.log").find("n_envs (4) is less than the 5 ranks"), std::string::npos)
      << Slurp(d + "/r.log");
}

TEST(MpiTrain, KilledRankFailsTheJobAndKeepsTheCheckpoint) {
  REQUIRE_MPI();
  const std::string d = Dir("kill");
  const std::string cfg = TinyConfig(d, "long", 4 * 64 * 400);
  const std::string out = d + "/run";
  // Rank 1 (the second app context) writes its pid, then becomes skillagent.
  const std::string cmd = "mpirun --oversubscribe --bind-to none -np 1 " + Train(cfg, out, 1) +
                          " : -np 1 sh -c 'echo $$ > " + d + "/rank1.pid; exec \"$0\" \"$@\"' " +
                          Train(cfg, out, 1) + " > " + d + "/kill.log 2>&1";
  pid_t pid = 0;
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  const std::string ckpt = out + "/checkpoints/last.ckpt";
  const auto t0 = std::chrono::steady_clock::now();
  while (!(fs::exists(ckpt) && fs::exists(d + "/rank1.pid")) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(ckpt)) << Slurp(d + "/kill.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const pid_t rank1 = std::atoi(Slurp(d + "/rank1.pid").c_str());
  ASSERT_GT(rank1, 0);
  ASSERT_EQ(::kill(rank1, SIGKILL), 0);
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st));
  const std::string log = Slurp(d + "/kill.log");
  // The job fails (mpirun's code for a rank killed by a signal is 128 + 9) and says which rank.
  EXPECT_NE(WEXITSTATUS(st), 0) << log;
  EXPECT_NE(log.find("rank 1"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  // The last checkpoint is intact, and the run resumes from it on one process to its budget.
  EXPECT_NO_THROW(sa::ppo::CheckpointData::Read(ckpt));
  ASSERT_EQ(Sh(Train(cfg, out, 2, "--resume --total-steps 3072"), d + "/resume.log"), 0)
      << Slurp(d + "/resume.log");
}

TEST(MpiTrain, SigtermToTheRanksStopsThemTogetherAndResumes) {
  REQUIRE_MPI();
  const std::string d = Dir("sigterm");
  const std::string cfg = TinyConfig(d, "long", 4 * 64 * 400);
  const std::string out = d + "/run";
  // Each rank writes its pid, then becomes skillagent (as a batch scheduler would signal them).
  const std::string wrap = "sh -c 'echo $$ > " + d + "/rank$OMPI_COMM_WORLD_RANK.pid; exec \"$0\" \"$@\"' ";
  const std::string cmd = Mpirun(2) + wrap + Train(cfg, out, 1) + " > " + d + "/term.log 2>&1";
  pid_t pid = 0;
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!(fs::exists(out + "/checkpoints/last.ckpt") && fs::exists(d + "/rank0.pid") &&
           fs::exists(d + "/rank1.pid")) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (const char* r : {"/rank0.pid", "/rank1.pid"})
    ASSERT_EQ(::kill(std::atoi(Slurp(d + r).c_str()), SIGTERM), 0) << Slurp(d + "/term.log");
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0) << Slurp(d + "/term.log");
  const std::string summary = Slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary;
  // Resumed on one process to a fixed budget, it equals an unbroken run of that budget.
  const sa::ppo::CheckpointData ck = sa::ppo::CheckpointData::Read(out + "/checkpoints/last.ckpt");
  const int64_t budget = int64_t(ck.GetU64("state/steps")) + 512;
  const std::string steps = "--total-steps " + std::to_string(budget);
  ASSERT_EQ(Sh(Train(cfg, out, 2, "--resume " + steps), d + "/r.log"), 0) << Slurp(d + "/r.log");
  ASSERT_EQ(Sh(Train(cfg, d + "/whole", 2, steps), d + "/w.log"), 0) << Slurp(d + "/w.log");
  EXPECT_EQ(State(out), State(d + "/whole"));
}

std::string TinySweep(const std::string& d) {
  TinyConfig(d, "a", 1024);
  TinyConfig(d, "b", 512);
  const std::string path = d + "/sweep.yaml";
  std::ofstream(path) << "seeds: [1, 2]\n"
                      << "eval: {episodes: 8, seed: 12345, baseline: classical}\n"
                      << "jobs:\n"
                      << "  - {name: RV-RV, variant: a, config: a.yaml, bar: {ratio: 100}}\n"
                      << "  - {name: RV-RV, variant: b, config: b.yaml,\n"
                      << "     overrides: {env_overrides.randomisation.max_error_deg: 12}}\n";
  return path;
}

TEST(MpiSweep, FourJobsOverTwoRanksGiveTheSequentialTable) {
  REQUIRE_MPI();
  const std::string d = Dir("sweep");
  const std::string sweep = TinySweep(d);
  const std::string seq = kBin + " sweep " + sweep + " --threads 1 --out " + d + "/seq";
  const std::string par = Mpirun(2) + kBin + " sweep " + sweep + " --threads 1 --out " + d + "/par";
  ASSERT_EQ(Sh(seq, d + "/seq.log"), 0) << Slurp(d + "/seq.log");
  ASSERT_EQ(Sh(par, d + "/par.log"), 0) << Slurp(d + "/par.log");
  const std::string table = Slurp(d + "/seq/table.tsv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 5) << table;  // header + 4 jobs
  EXPECT_EQ(Slurp(d + "/par/table.tsv"), table);
  const std::string times = Slurp(d + "/par/times.tsv");
  EXPECT_NE(times.find("\t0\ttrained"), std::string::npos) << times;  // both ranks trained
  EXPECT_NE(times.find("\t1\ttrained"), std::string::npos) << times;
  // A finished job is not rerun: the second sweep reuses all four runs and gives the same table.
  ASSERT_EQ(Sh(par, d + "/par2.log"), 0) << Slurp(d + "/par2.log");
  EXPECT_EQ(Slurp(d + "/par/table.tsv"), table);
  const std::string again = Slurp(d + "/par/times.tsv");
  size_t reused = 0;
  for (size_t at = again.find("reused"); at != std::string::npos; at = again.find("reused", at + 1))
    ++reused;
  EXPECT_EQ(reused, 4u) << again;
}

}  // namespace

namespace {

// The bar's issue-12 bounds, on one process: a job that the table's direction error cannot meet
// (<= 0 deg) is MISSED, the same job with a bound of 180 deg is met, and the columns carry the
// policy's and the baseline's figures (RV-RV has a direction error, no settled RMSE).
TEST(Sweep, DirectionAndSettledBoundsAreChecked) {
  const std::string d = Dir("sweep_bar");
  TinyConfig(d, "a", 512);
  const std::string sweep = d + "/sweep.yaml";
  std::ofstream(sweep) << "seeds: [1]\n"
                       << "eval: {episodes: 6, seed: 12345, baseline: classical}\n"
                       << "jobs:\n"
                       << "  - {name: RV-RV, variant: loose, config: a.yaml, bar: {dir_error_deg: 180}}\n"
                       << "  - {name: RV-RV, variant: tight, config: a.yaml, bar: {dir_error_deg: 0}}\n";
  ASSERT_EQ(Sh(kBin + " sweep " + sweep + " --threads 1 --out " + d + "/out", d + "/log"), 0)
      << Slurp(d + "/log");
  std::istringstream table(Slurp(d + "/out/table.tsv"));
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(table, line)) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, '\t');) cells.push_back(c);
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 3u);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(it, rows[0].end()) << name;
    return size_t(it - rows[0].begin());
  };
  for (size_t r : {1, 2}) {
    const double dir = std::strtod(rows[r][col("dir_error_deg")].c_str(), nullptr);
    const double base = std::strtod(rows[r][col("baseline_dir_deg")].c_str(), nullptr);
    EXPECT_GT(dir, 0.0);
    EXPECT_LT(dir, 180.0);
    EXPECT_GT(base, 0.0);
    EXPECT_EQ(rows[r][col("settled_rmse_n")], "nan");
  }
  EXPECT_EQ(rows[1][col("bar")], "met");
  EXPECT_EQ(rows[2][col("bar")], "MISSED");
}

}  // namespace
