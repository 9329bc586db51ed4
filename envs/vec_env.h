// N environments stepped in parallel (OpenMP over envs). Env i draws its k-th episode seed from
// (run seed, i, k) alone, so results are bit-identical whatever the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "envs/env.h"

namespace sa::envs {

/// Deterministic 64-bit seed for episode `episode` of env `env_index` in a run seeded `seed`.
uint64_t EpisodeSeed(uint64_t seed, uint64_t env_index, uint64_t episode);

/// Resumable state of a VecEnv: per env, the episode counter and the actions applied so far in
/// the current episode (an episode is replayed from its seed and actions; MuJoCo is deterministic).
struct VecEnvState {
  uint64_t seed = 0;
  std::vector<uint64_t> episode;              // per env
  std::vector<std::vector<double>> actions;   // per env, steps x act_dim (clipped actions)
};

class VecEnv {
 public:
  /// `first_index`: the global index of envs[0] when this VecEnv steps one block of a larger
  /// set (a rank of an MPI training, ppo/dist.h): env i draws its episodes as env first_index + i.
  VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads, int first_index = 0);

  int size() const { return static_cast<int>(envs_.size()); }
  const EnvSpec& spec() const { return envs_[0]->spec(); }
  int threads() const { return threads_; }
  Env& env(int i) { return *envs_[i]; }

  /// Starts episode 0 of every env; `obs` is size() x obs_dim, row-major.
  void Reset(uint64_t seed, double* obs);

  /// Steps every env with its row of `actions` (size() x act_dim). A finished env is reset to
  /// its next episode at once: `obs` then holds the new episode's first observation and
  /// `final_obs` (size() x obs_dim) the finished episode's last one. `finished`, if given,
  /// receives the metrics of episodes that ended in this step (in env order).
  void Step(const double* actions, double* obs, double* rewards, uint8_t* terminated,
            uint8_t* truncated, double* final_obs, std::vector<EpisodeMetrics>* finished = nullptr);

  VecEnvState SaveState() const;
  /// Restores a saved state (replays the current episodes); `obs` receives the observations.
  void RestoreState(const VecEnvState& state, double* obs);

 private:
  std::vector<std::unique_ptr<Env>> envs_;
  int threads_;
  int first_;
  VecEnvState state_;
  std::vector<StepResult> results_;
  std::vector<EpisodeMetrics> metrics_;
};

}  // namespace sa::envs
