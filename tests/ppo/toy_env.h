// A 1-D point-mass reaching task that PPO learns in seconds (tests only).
// obs = (x - goal, v), act = (thrust) in [-1, 1]; v <- 0.8 v + 0.2 a, x <- x + 0.1 v;
// reward -|x - goal| per step; time-out after 40 steps (truncated); leaving |x - goal| > 3
// terminates with -5. Success: |x - goal| < 0.1 at the end.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "envs/env.h"
#include "common/rng.h"

namespace sa::ppo::testing {

class ToyEnv : public envs::Env {
 public:
  explicit ToyEnv(int nan_after_steps = -1) : nan_after_(nan_after_steps) {
    spec_.name = "TOY";
    spec_.obs_dim = 2;
    spec_.act_dim = 1;
    spec_.obs_names = {"dx", "v"};
    spec_.act_names = {"thrust"};
    spec_.max_steps = 40;
  }
  const envs::EnvSpec& spec() const override { return spec_; }
  void Reset(uint64_t seed, double* obs) override {
    Rng r(seed);
    x_ = 2.0 * r.Uniform() - 1.0;
    v_ = 0;
    t_ = 0;
    ret_ = 0;
    force_ = 0;
    Obs(obs);
  }
  envs::StepResult Step(const double* action, double* obs) override {
    const double a = std::clamp(action[0], -1.0, 1.0);
    v_ = 0.8 * v_ + 0.2 * a;
    x_ += 0.1 * v_;
    ++t_;
    ++total_;
    envs::StepResult r;
    r.reward = -std::fabs(x_);
    force_ += std::fabs(a);
    if (std::fabs(x_) > 3) {
      r.reward = -5;
      r.terminated = true;
    } else if (t_ >= spec_.max_steps) {
      r.truncated = true;
      r.success = std::fabs(x_) < 0.1;
    }
    ret_ += r.reward;
    Obs(obs);
    if (nan_after_ >= 0 && total_ > nan_after_) obs[0] = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  envs::EpisodeMetrics Metrics() const override {
    envs::EpisodeMetrics m;
    m.steps = t_;
    m.episode_return = ret_;
    m.success = t_ >= spec_.max_steps && std::fabs(x_) < 0.1;
    m.mean_abs_force_n = t_ ? force_ / t_ : 0;
    return m;
  }

 private:
  void Obs(double* o) const {
    o[0] = x_;
    o[1] = v_;
  }
  envs::EnvSpec spec_;
  double x_ = 0, v_ = 0, ret_ = 0, force_ = 0;
  int t_ = 0;
  long total_ = 0;
  int nan_after_;
};

inline std::vector<std::unique_ptr<envs::Env>> MakeToyEnvs(int n, int nan_after = -1) {
  std::vector<std::unique_ptr<envs::Env>> v;
  for (int i = 0; i < n; ++i) v.push_back(std::make_unique<ToyEnv>(nan_after));
  return v;
}

}  // namespace sa::ppo::testing
