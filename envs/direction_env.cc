#include "envs/direction_env.h"

#include <algorithm>
#include <cmath>

namespace sa::envs {

void DirectionEnv::BeginAgent(const Vec3& p_cmd, const Quat& q_cmd, const Vec3& c0, double* obs) {
  skills::Demonstration demo;
  demo.direction = c0;
  skills::BeginEpisode(agent_cfg_, p_cmd, q_cmd, demo, &agent_, obs);
}

Vec3 DirectionEnv::MoveAlongEstimate(const double* action, double* step_len) {
  last_yield_action_ = 0;
  if (!cfg_.direction.direction_only) {
    double sq = 0;
    for (int i = 3; i < 6; ++i) sq += std::pow(std::clamp(action[i], -1.0, 1.0), 2);
    last_yield_action_ = std::sqrt(sq);
  }
  Vec3 f;
  *step_len = DriveAgent(action, &f).step_m;
  return f;
}

StepResult DirectionEnv::FinishStep(const Vec3& f, const Vec3& dir_true, bool goal,
                                    bool terminate_on_goal, double* obs) {
  const CommonConfig& cc = cfg_.common;
  StepResult r;
  metrics_.final_dir_error_deg = AngleDeg(agent_.c, dir_true);
  r.reward = -f.norm() - cfg_.direction.yield_cost_n * last_yield_action_ -
             cfg_.direction.direction_cost_n_per_deg * metrics_.final_dir_error_deg;
  if (f.norm() > cc.safety_stop_n) {
    // The stop protects the simulation, it is not part of the task: it truncates the episode (the
    // trainer bootstraps from the value of the state it stopped in) rather than terminating it,
    // so crashing into it never pays. As a termination, ending costly episodes that way beat
    // running on (docs/training.md: RV-RV with gamma 0.995 learned exactly that).
    r.truncated = true;
    FirePenalty("safety stop |f| > " + std::to_string(static_cast<int>(cc.safety_stop_n)) + " N");
  } else if (terminate_on_goal && goal) {
    r.terminated = true;
  } else if (t_ >= cc.max_steps) {
    r.truncated = true;
  }
  metrics_.episode_return += r.reward;
  if (r.terminated || r.truncated) {
    EndEpisode(goal);
    r.success = metrics_.success;
  }
  skills::Observe(agent_cfg_, f, &agent_, obs);
  return r;
}

}  // namespace sa::envs
