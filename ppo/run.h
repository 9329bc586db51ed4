// A training run in a run folder (runs/X): config and provenance, progress.csv (SB3 column
// names), a live progress line, periodic held-out evaluation, atomic checkpoints (last and best),
// stop-and-save on request (Ctrl-C), exact resume, divergence handling, summary.json.
//
// Layout of a run folder:
//   config.yaml            resolved train config (with seed and total_steps)
//   env_config.yaml        resolved env config
//   run.json               seed, version, threads
//   progress.csv           one row per iteration
//   checkpoints/last.ckpt  the latest state (written every checkpoint.every_iterations, at every
//                          evaluation, on stop and at the end)
//   checkpoints/best.ckpt  the state with the best evaluation mean reward so far
//   summary.json           at the end (or on stop)
// Every file is written with WriteFileAtomic (durable, never partial) and progress rows with
// AppendToFile; a resume drops rows past the checkpoint and a torn last row, and removes the
// temporary files a killed write left.
//   run.lock               flock(2)-locked while a training runs in the folder (holds its pid);
//                          a second training into the folder is refused at start (InputError)
#pragma once

#include <atomic>
#include <string>

#include "common/json.h"
#include "ppo/train_config.h"
#include "ppo/trainer.h"
#include "sa_version.h"

namespace sa::ppo {

struct RunOptions {
  std::string out_dir;
  int threads = 2;
  bool resume = false;
  bool progress_line = true;               // live line on stderr
  double progress_interval_s = 10;         // when stderr is not a terminal: a line this often
  const std::atomic<bool>* stop = nullptr;  // checked after every iteration (Ctrl-C)
  std::string version = SA_VERSION;
  std::string env_config_yaml;             // resolved env config, saved in the run and checkpoints
  Dist* dist = nullptr;                    // the ranks of an MPI job (ppo/dist.h); null: one process
};

struct RunResult {
  bool interrupted = false;
  int64_t steps = 0;
  double wall_s = 0, steps_per_s = 0;
  Json summary;
};

/// Runs (or, with opt.resume, continues from out_dir/checkpoints/last.ckpt) the training. On
/// resume the config must match the checkpoint's except total_steps. Throws InputError for bad
/// input (e.g. an existing run without --resume, or a folder another training holds), Diverged
/// (a JobFailed) on NaN/Inf: the last good checkpoint is kept.
RunResult RunTraining(TrainConfig cfg, const EnvFactory& make_envs, const RunOptions& opt);

}  // namespace sa::ppo
