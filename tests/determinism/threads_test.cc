// One seed gives one training whatever the thread count: PPO on the MuJoCo PR-PR env with
// held-out evaluation every iteration (so the best-checkpoint selection runs), through the run
// folder, with 1 and with 2 threads. The envs record which OpenMP threads step them, so the test
// knows the two-thread run really ran its rollouts and its evaluation on two threads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <bitset>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#ifdef SA_HAVE_OPENMP
#include <omp.h>
#endif

#include "envs/factory.h"
#include "ppo/checkpoint.h"
#include "ppo/run.h"
#include "ppo/train_config.h"
#include "../ppo/run_compare.h"

namespace sa {
namespace {

namespace fs = std::filesystem;

// Bit k set: OpenMP thread k stepped an env of this group.
struct ThreadsSeen {
  std::atomic<uint64_t> rollout{0}, evaluation{0};
};

int ThreadNum() {
#ifdef SA_HAVE_OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// An env that forwards to a real one and records the stepping thread.
class RecordingEnv : public envs::Env {
 public:
  RecordingEnv(std::unique_ptr<envs::Env> inner, std::atomic<uint64_t>* seen)
      : inner_(std::move(inner)), seen_(seen) {}
  const envs::EnvSpec& spec() const override { return inner_->spec(); }
  void Reset(uint64_t episode_seed, double* obs) override { inner_->Reset(episode_seed, obs); }
  envs::StepResult Step(const double* action, double* obs) override {
    seen_->fetch_or(uint64_t{1} << (ThreadNum() & 63), std::memory_order_relaxed);
    return inner_->Step(action, obs);
  }
  envs::EpisodeMetrics Metrics() const override { return inner_->Metrics(); }

 private:
  std::unique_ptr<envs::Env> inner_;
  std::atomic<uint64_t>* seen_;
};

// progress.csv's rows without the wall-clock columns (time/fps, time/time_elapsed).
std::vector<std::string> ProgressWithoutTimers(const fs::path& p) {
  std::vector<std::string> rows;
  std::istringstream in(ppo::testing::ProgressWithoutTimers(p));
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

// summary.json without timings (every key ending in _s), the run's own paths and the thread count.
std::string SummaryWithoutTimers(const fs::path& p) {
  std::string out;
  std::istringstream in(ppo::testing::SummaryWithoutTimers(p));
  for (std::string line; std::getline(in, line);)
    if (line.find("\"threads\"") == std::string::npos) out += line + "\n";
  return out;
}

struct TrainingRun {
  fs::path dir;
  ThreadsSeen seen;
  ppo::RunResult result;
};

void Train(int threads, TrainingRun* run) {
  const std::string env_path = std::string(SA_SOURCE_DIR) + "/configs/envs/pr_pr.yaml";
  // 4 iterations of 4 envs x 32 steps; evaluation of 4 episodes after every iteration.
  ppo::TrainConfig cfg = ppo::ParseTrainConfig(
      "env: " + env_path + "\n"
      "n_envs: 4\n"
      "total_steps: 512\n"
      "seed: 11\n"
      "ppo: {n_steps: 32, batch_size: 64, n_epochs: 2, learning_rate: 3.0e-4,\n"
      "      lr_schedule: linear, grad_shards: 2}\n"
      "policy: {hidden: [16, 16]}\n"
      "eval: {every_steps: 128, episodes: 4, seed: 99}\n"
      "checkpoint: {every_iterations: 1}\n",
      "determinism_test.yaml");
  const envs::EnvConfig env = envs::LoadEnvConfig(cfg.env);
  int calls = 0;
  ppo::EnvFactory factory = [&env, &calls, run](int n) {
    // The trainer makes its rollout envs first, its evaluation envs (one per thread) later.
    std::atomic<uint64_t>* seen = calls++ == 0 ? &run->seen.rollout : &run->seen.evaluation;
    std::vector<std::unique_ptr<envs::Env>> out;
    for (auto& e : envs::MakeEnvs(env, n))
      out.push_back(std::make_unique<RecordingEnv>(std::move(e), seen));
    return out;
  };
  ppo::RunOptions opt;
  opt.out_dir = run->dir.string();
  opt.threads = threads;
  opt.progress_line = false;
  opt.env_config_yaml = envs::EnvConfigToYaml(env);
  run->result = ppo::RunTraining(cfg, factory, opt);
  ASSERT_EQ(calls, 2) << "rollout envs and evaluation envs";
}

void ExpectSameRecords(const fs::path& a, const fs::path& b) {
  const ppo::CheckpointData da = ppo::CheckpointData::Read(a.string());
  const ppo::CheckpointData db = ppo::CheckpointData::Read(b.string());
  ASSERT_EQ(da.records().size(), db.records().size()) << a;
  for (const auto& [name, ra] : da.records()) {
    if (ppo::testing::IsTimerRecord(name)) continue;
    ASSERT_TRUE(db.Has(name)) << name;
    const ppo::CheckpointRecord& rb = db.records().at(name);
    EXPECT_TRUE(ra.f64 == rb.f64 && ra.u64 == rb.u64 && ra.bytes == rb.bytes)
        << a.filename() << " record " << name << " differs";
  }
}

TEST(Determinism, MujocoTrainingWithEvaluationIsTheSameOnOneAndTwoThreads) {
  const fs::path root = fs::temp_directory_path() / ("sa_determinism_" + std::to_string(getpid()));
  fs::remove_all(root);
  TrainingRun one, two;
  one.dir = root / "threads1";
  two.dir = root / "threads2";
  Train(1, &one);
  Train(2, &two);

  const auto bits = [](const std::atomic<uint64_t>& m) { return std::bitset<64>(m.load()).count(); };
  EXPECT_EQ(bits(one.seen.rollout), 1u);
  EXPECT_EQ(bits(one.seen.evaluation), 1u);
#ifdef SA_HAVE_OPENMP
  // Two threads really stepped the rollout envs and the evaluation envs.
  EXPECT_EQ(bits(two.seen.rollout), 2u);
  EXPECT_EQ(bits(two.seen.evaluation), 2u);
#endif

  // Evaluation ran (after each of the 4 iterations, the last one the final) and chose a best
  // checkpoint.
  ASSERT_TRUE(fs::exists(one.dir / "checkpoints" / "best.ckpt"));
  ASSERT_TRUE(fs::exists(two.dir / "checkpoints" / "best.ckpt"));
  const std::vector<std::string> rows = ProgressWithoutTimers(one.dir / "progress.csv");
  ASSERT_EQ(rows.size(), 5u) << "header and 4 iterations";
  for (size_t i = 1; i < rows.size(); ++i) {
    // The last three cells: eval/mean_reward, eval/mean_ep_length, eval/success_rate.
    std::vector<std::string> cells;
    std::stringstream ls(rows[i]);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 19u) << "21 columns less the two timers: " << rows[i];
    for (size_t k = cells.size() - 3; k < cells.size(); ++k)
      EXPECT_FALSE(cells[k].empty()) << "row " << i << " has no evaluation: " << rows[i];
  }
  EXPECT_EQ(rows, ProgressWithoutTimers(two.dir / "progress.csv"));
  ExpectSameRecords(one.dir / "checkpoints" / "last.ckpt", two.dir / "checkpoints" / "last.ckpt");
  ExpectSameRecords(one.dir / "checkpoints" / "best.ckpt", two.dir / "checkpoints" / "best.ckpt");
  EXPECT_EQ(SummaryWithoutTimers(one.dir / "summary.json"),
            SummaryWithoutTimers(two.dir / "summary.json"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace sa
