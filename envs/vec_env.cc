#include "envs/vec_env.h"

#include <algorithm>
#include <cstring>

#include "common/rng.h"

namespace sa::envs {

uint64_t EpisodeSeed(uint64_t seed, uint64_t env_index, uint64_t episode) {
  return SplitMix64(StreamSeed(seed, env_index) ^ episode);  // unchanged since the first runs
}

VecEnv::VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads, int first_index)
    : envs_(std::move(envs)), threads_(std::max(1, threads)), first_(first_index) {
  results_.resize(envs_.size());
  metrics_.resize(envs_.size());
}

void VecEnv::Reset(uint64_t seed, double* obs) {
  const int n = size(), od = spec().obs_dim;
  state_.seed = seed;
  state_.episode.assign(n, 0);
  state_.actions.assign(n, {});
#ifdef SA_HAVE_OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static)
#endif
  for (int i = 0; i < n; ++i) envs_[i]->Reset(EpisodeSeed(seed, first_ + i, 0), obs + i * od);
}

void VecEnv::Step(const double* actions, double* obs, double* rewards, uint8_t* terminated,
                  uint8_t* truncated, double* final_obs, std::vector<EpisodeMetrics>* finished) {
  const int n = size(), od = spec().obs_dim, ad = spec().act_dim;
#ifdef SA_HAVE_OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static)
#endif
  for (int i = 0; i < n; ++i) {
    std::vector<double>& hist = state_.actions[i];
    for (int k = 0; k < ad; ++k) hist.push_back(std::clamp(actions[i * ad + k], -1.0, 1.0));
    StepResult r = envs_[i]->Step(hist.data() + hist.size() - ad, obs + i * od);
    results_[i] = r;
    rewards[i] = r.reward;
    terminated[i] = r.terminated;
    truncated[i] = r.truncated && !r.terminated;
    if (final_obs) std::memcpy(final_obs + i * od, obs + i * od, sizeof(double) * od);
    if (r.terminated || r.truncated) {
      metrics_[i] = envs_[i]->Metrics();
      hist.clear();
      ++state_.episode[i];
      envs_[i]->Reset(EpisodeSeed(state_.seed, first_ + i, state_.episode[i]), obs + i * od);
    }
  }
  if (finished) {
    finished->clear();
    for (int i = 0; i < n; ++i)
      if (results_[i].terminated || results_[i].truncated) finished->push_back(metrics_[i]);
  }
}

VecEnvState VecEnv::SaveState() const { return state_; }

void VecEnv::RestoreState(const VecEnvState& state, double* obs) {
  const int n = size(), od = spec().obs_dim, ad = spec().act_dim;
  state_ = state;
#ifdef SA_HAVE_OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static)
#endif
  for (int i = 0; i < n; ++i) {
    envs_[i]->Reset(EpisodeSeed(state_.seed, first_ + i, state_.episode[i]), obs + i * od);
    const std::vector<double>& hist = state_.actions[i];
    for (size_t s = 0; s + ad <= hist.size(); s += ad) envs_[i]->Step(hist.data() + s, obs + i * od);
  }
}

}  // namespace sa::envs
