// PC1-PC1 (wipe, paper section 4.3): the pad, already in contact (pre-state PC1), is wiped along
// the observed plane while keeping the normal force at f_c. Observation per the paper: observed
// normal n (3), target displacement direction d (3), unit force error (3), floor(|df|/f_step) (1),
// where df = f - f_d and f_d = f_0 + (f_c - f_0.n) n (f_0: sensor reading at contact = its bias,
// zero in simulation). Action: d_n along n added to the step_m tangent step. Reward and
// termination: the paper's piecewise formula with f_max and f_step, where f_desk measures the
// force error the paper's text says the skill controls, F-u - f_c along n
// (thresholds.reward_force_error: normal_floor); the printed |df| also counts df's tangential
// part (sliding friction, the observed normal's error), whose optimum lies off f_c ("paper").
#pragma once

#include "envs/contact_env.h"

namespace sa::envs {

class Pc1Pc1Env : public ContactEnv {
 public:
  Pc1Pc1Env(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);

 private:
  void Reset(uint64_t episode_seed, double* obs) override;
  StepResult Step(const double* action, double* obs) override;

  /// The reward's f_desk: the observation's (skills::WipeForceErrorSteps), or of df's normal
  /// component (reward_force_error).
  double RewardForceErrorSteps(const Vec3& f) const;

  // reward_force_error, decoded once at construction (not a string compare per step).
  enum class RewardError { kNormal, kNormalFloor, kPaper, kTrueNormal };
  RewardError reward_error_;

  int surface_body_, board_geom_, pad_geom_;
  Vec3 n_true_;  // the true normal; the observed one and the wipe direction: agent_.n, agent_.d
  double sum_sq_err_ = 0, settled_sq_err_ = 0;
  double travel_ = 0, planned_travel_ = 0;  // along d: position S and goal-s
  double last_action_ = 0;                  // a_{t-1}, clipped (action_rate_cost)
};

}  // namespace sa::envs
