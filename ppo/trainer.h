// The PPO trainer: rollouts over a VecEnv with running observation normalisation and
// VecNormalize-style reward scaling, GAE, and the minibatch update (ppo/learner.h). Its whole
// state round-trips through a checkpoint, so a resumed run is bit-identical to an unbroken one.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "envs/vec_env.h"
#include "policies/mlp.h"
#include "ppo/checkpoint.h"
#include "ppo/dist.h"
#include "ppo/learner.h"
#include "ppo/model.h"
#include "common/rng.h"
#include "ppo/running_stats.h"
#include "ppo/train_config.h"

namespace sa::ppo {

/// Creates `n` independent environments (e.g. envs::MakeEnvs bound to a config path).
using EnvFactory = std::function<std::vector<std::unique_ptr<envs::Env>>(int n)>;

/// NaN/Inf in observations, rewards, the loss or the weights.
class Diverged : public JobFailed {
 public:
  using JobFailed::JobFailed;
};

/// What one iteration (rollout + update) logged, with SB3's meaning.
struct IterationStats {
  int64_t steps = 0;           // time/total_timesteps
  int64_t iterations = 0;      // time/iterations
  double ep_rew_mean = 0;      // rollout/ep_rew_mean (last 100 episodes, raw reward); NaN if none
  double ep_len_mean = 0;
  double success_rate = 0;     // rollout/success_rate
  double approx_kl = 0, clip_fraction = 0, entropy_loss = 0, explained_variance = 0;
  double learning_rate = 0, loss = 0, pg_loss = 0, value_loss = 0, std = 0, clip_range = 0;
  int64_t n_updates = 0;
  bool kl_stopped = false;
  double rollout_s = 0, learn_s = 0;
  double comm_s = 0;           // of rollout_s + learn_s: exchanging data between ranks
  int64_t sample_epochs = 0;   // samples passed through the learner this iteration
};

/// With a process group of several ranks (`dist`, ppo/dist.h) every rank holds the whole trainer
/// state but steps only its contiguous block of the envs (BlockOf(n_envs)) and computes only its
/// block of the gradient shards. After every env step the ranks exchange their envs' pieces (action,
/// log-prob, value, raw observations, rewards, flags, finished episodes), so every rank then
/// updates the running statistics, normalises and fills the rollout buffer over all envs in env
/// order, exactly as one process does: the weights are the same bits for any ranks x threads.
/// Start, Iterate, Save, Restore and Evaluate are collective (every rank calls them in turn).
class Trainer {
 public:
  Trainer(TrainConfig cfg, EnvFactory make_envs, int threads, Dist* dist = nullptr);

  /// Fresh start: initialises the weights from the seed and resets the envs.
  void Start();
  /// One rollout of n_steps x n_envs and the PPO update. Throws Diverged.
  IterationStats Iterate();

  /// The full resumable state (plus metadata: skill, dims, configs, version).
  CheckpointData Save(const std::string& kind) const;
  /// Restores a state saved by Save() with the same config; InputError on mismatch.
  void Restore(const CheckpointData& d);

  /// The current policy (actor, log-std, frozen normalisation) as a loaded checkpoint would give.
  CheckpointPolicy Policy() const;
  /// Deterministic evaluation on `episodes` episodes from `seed` (one env per thread).
  std::vector<envs::EpisodeMetrics> Evaluate(int episodes, uint64_t seed);

  void set_metadata(std::string train_yaml, std::string env_yaml, std::string version) {
    train_yaml_ = std::move(train_yaml);
    env_yaml_ = std::move(env_yaml);
    version_ = std::move(version);
  }

  const TrainConfig& config() const { return cfg_; }
  const envs::EnvSpec& spec() const { return vec_->spec(); }
  int64_t steps() const { return steps_; }
  int64_t iterations() const { return iterations_; }
  const Eigen::VectorXd& params() const { return params_; }
  const ParamLayout& layout() const { return layout_; }
  Dist& dist() const { return *dist_; }

 private:
  void Normalize(const double* raw, double* out) const;
  void RefreshActingNets();
  void CollectRollout(IterationStats* st);
  void Update(IterationStats* st);
  void ExchangeStep(size_t base);
  std::string LocalEnvState() const;

  TrainConfig cfg_;
  EnvFactory make_envs_;
  int threads_;
  Dist* dist_;
  Block local_;  // this rank's envs [lo, hi) of n_envs
  double comm_s_ = 0;
  std::unique_ptr<envs::VecEnv> vec_;
  std::vector<std::unique_ptr<envs::Env>> eval_envs_;
  ParamLayout layout_;
  std::unique_ptr<Learner> learner_;
  Eigen::VectorXd params_, grad_;
  Adam adam_;
  RunningMeanStd obs_rms_, ret_rms_;
  Eigen::VectorXd ret_;  // running discounted return per env (reward scaling)
  ObsNormalization norm_;
  std::vector<Rng> env_rng_;
  Rng learner_rng_;
  int64_t steps_ = 0, iterations_ = 0, n_updates_ = 0;

  // Acting (per env, so results do not depend on the thread count).
  policies::Mlp actor_, critic_;
  std::vector<policies::MlpWorkspace> ws_actor_, ws_critic_;

  // Current observations (raw and normalised), env-major rows.
  std::vector<double> obs_raw_, obs_n_, final_obs_, final_n_, step_rew_, act_flat_;
  std::vector<uint8_t> term_, trunc_;
  std::vector<envs::EpisodeMetrics> finished_;
  // This rank's envs: their step outputs, and the per-env records exchanged after a step.
  std::vector<double> loc_obs_, loc_final_, loc_rew_, rec_local_, rec_all_;
  std::vector<uint8_t> loc_term_, loc_trunc_;
  std::vector<envs::EpisodeMetrics> finished_all_;

  // Rollout buffer, sample i = t * n_envs + e; obs/actions column-major (dim x N).
  std::vector<double> b_obs_, b_act_, b_logp_, b_val_, b_rew_, b_adv_, b_ret_, last_val_;
  std::vector<uint8_t> b_done_;
  std::vector<int> perm_;

  // Last 100 finished training episodes.
  struct EpInfo {
    double ret, len, success;
  };
  std::deque<EpInfo> ep_info_;

  std::string train_yaml_, env_yaml_, version_;
};

}  // namespace sa::ppo
