// `skillagent train CONFIG`: trains a skill with the PPO trainer (ppo/run.h) into a run folder.
// Ctrl-C saves a checkpoint and exits 0; --resume continues bit-exactly; divergence exits 1.
#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "envs/factory.h"
#include "ppo/dist.h"
#include "ppo/run.h"
#include "ppo/train_config.h"
#include "sa_version.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnInterrupt(int) { g_stop.store(true); }

struct Opts {
  std::string config, out, json;
  int64_t seed = -1, total_steps = -1;  // -1: the config's
  int threads = 2;
  bool resume = false, quiet = false;
};

void Run(const Opts& o) {
  sa::ppo::TrainConfig cfg = sa::ppo::ReadTrainConfig(o.config);
  if (o.seed >= 0) cfg.seed = static_cast<uint64_t>(o.seed);
  if (o.total_steps > 0) cfg.total_steps = o.total_steps;
  // Under mpirun every rank trains its block of the envs and shards; rank 0 writes the run folder.
  sa::ppo::Dist& dist = sa::ppo::World();
  sa::ppo::RunOptions ro;
  ro.dist = &dist;
  ro.out_dir = o.out.empty()
                   ? "runs/" + std::filesystem::path(o.config).stem().string()
                   : o.out;
  ro.threads = o.threads;
  ro.resume = o.resume;
  ro.progress_line = !o.quiet && dist.root();
  ro.stop = &g_stop;
  ro.version = SA_VERSION;
  const sa::envs::EnvConfig env =
      sa::envs::LoadEnvConfig(cfg.env, "", {cfg.env_overrides, o.config + " env_overrides"});
  ro.env_config_yaml = sa::envs::EnvConfigToYaml(env);  // what the policy was trained on
  sa::ppo::EnvFactory factory = [env](int n) { return sa::envs::MakeEnvs(env, n); };

  // Ctrl-C (and SIGTERM) ask the loop to save and stop after the current iteration; a second
  // Ctrl-C kills at once (SA_RESETHAND), which is safe too: checkpoints are atomic.
  struct sigaction sa_new = {};
  sa_new.sa_handler = OnInterrupt;
  sa_new.sa_flags = SA_RESETHAND;
  sigemptyset(&sa_new.sa_mask);
  sigaction(SIGINT, &sa_new, nullptr);
  sigaction(SIGTERM, &sa_new, nullptr);

  if (!o.quiet && dist.root())
    std::cerr << "training " << o.config << " seed " << cfg.seed << " for " << cfg.total_steps
              << " steps on " << (dist.size() > 1 ? std::to_string(dist.size()) + " ranks x " : "")
              << o.threads << " threads -> " << ro.out_dir << (o.resume ? " (resuming)" : "")
              << "\n";
  sa::ppo::RunResult r = sa::ppo::RunTraining(cfg, factory, ro);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  if (r.interrupted && dist.root())
    std::cerr << "interrupted at " << r.steps << " steps: saved " << ro.out_dir
              << "/checkpoints/last.ckpt; continue with --resume\n";
  if (!dist.root()) return;
  sa::Json& s = r.summary;
  std::FILE* human = sa::cli::HumanFile(o.json);
  std::fprintf(human, "run %s: %lld steps in %.1f s (%.0f steps/s)\n", ro.out_dir.c_str(),
               static_cast<long long>(r.steps), r.wall_s, r.steps_per_s);
  std::fprintf(human, "final eval: %s\n", s["final_eval"].Dump(-1).c_str());
  if (!o.json.empty()) sa::WriteJson(o.json, s);
}

// Alone, errors leave through main (exit 2 bad input, 1 failed job). In an MPI job a rank that
// fails ends the whole job with that code (MPI_Abort), naming the rank; the others would wait in
// the next exchange for ever. A rank killed outright is reported by mpirun, which ends the job.
void RunOnEveryRank(const Opts& o) {
  sa::ppo::Dist& dist = sa::ppo::World();
  if (dist.size() == 1) return Run(o);
  const auto fail = [&](const char* what, int code) {
    std::fprintf(stderr, "skillagent train: rank %d of %d: %s\n", dist.rank(), dist.size(), what);
    dist.Abort(code);
  };
  try {
    Run(o);
  } catch (const sa::InputError& e) {
    fail(e.what(), 2);
  } catch (const std::exception& e) {
    fail(e.what(), 1);
  }
}

void SetupTrain(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("train", "Train a skill agent with PPO (configs/train/*.yaml)");
  cmd->add_option("config", o->config, "train config, e.g. configs/train/pr_pr.yaml")->required();
  cmd->add_option("--out", o->out, "run folder (default runs/<config name>)");
  // The config's range of `seed:` (ppo/train_config.cc).
  sa::cli::AddNumber(cmd, "--seed", o->seed, "run seed (overrides the config)", 0, INT64_MAX);
  sa::cli::AddNumber(cmd, "--threads", o->threads, "threads for envs and the learner", 1, 1024)
      ->capture_default_str();
  sa::cli::AddNumber(cmd, "--total-steps", o->total_steps,
                     "environment steps (overrides the config)", 1, INT64_MAX);
  cmd->add_flag("--resume", o->resume, "continue from the run folder's last checkpoint");
  cmd->add_flag("--quiet", o->quiet, "no progress line");
  cmd->add_option("--json", o->json, "write summary.json's content to FILE ('-' for stdout)");
  cmd->callback([o] { RunOnEveryRank(*o); });
}

}  // namespace
SA_REGISTER_VERB("train", SetupTrain);
