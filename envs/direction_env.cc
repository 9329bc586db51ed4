#include "envs/direction_env.h"

#include <algorithm>

namespace sa::envs {

void DirectionAction::Apply(const double* a, const Vec3& c, double max_norm_m, Vec3* c_new,
                            Vec3* yield_m) const {
  const Vec3 dc(a[0] * dc_max, a[1] * dc_max, a[2] * dc_max);
  Vec3 cn = c + dc;
  const double n = cn.norm();
  *c_new = n > 1e-9 ? Vec3(cn / n) : c;  // a correction that cancels c keeps the old direction
  yield_m->setZero();
  if (direction_only) return;
  Vec3 y(a[3] * yield_max_m, a[4] * yield_max_m, a[5] * yield_max_m);
  y -= y.dot(*c_new) * *c_new;
  const double yn = y.norm();
  if (yn > max_norm_m) y *= max_norm_m / yn;
  *yield_m = y;
}

DirectionEnv::DirectionEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base)
    : ContactEnv(cfg, base), action_{cfg.direction} {
  std::vector<std::string> act = {"dc_x", "dc_y", "dc_z"};
  if (!action_.direction_only) act.insert(act.end(), {"yield_x", "yield_y", "yield_z"});
  DeclareSpaces({"c_x", "c_y", "c_z", "fhat_x", "fhat_y", "fhat_z", "f_desc"}, std::move(act));
}

Vec3 DirectionEnv::MoveAlongEstimate(const double* action, bool turn_hand, double* step_len) {
  const double len = StepLength(t_);
  Vec3 c_new, yield;
  action_.Apply(action, c_, len, &c_new, &yield);
  // RV-RV: the hand turns by the change of direction about the grasp centre (section 4.3).
  const Quat q_next =
      turn_hand ? Quat((Quat::FromTwoVectors(c_, c_new) * q_cmd_).normalized()) : q_cmd_;
  const Vec3 p_next = p_cmd_ + len * c_new + yield;
  Vec3 f;
  hand_.Drive(model_.get(), data_, p_cmd_, q_cmd_, p_next, q_next, cfg_.common.substeps, &f,
              nullptr);
  p_cmd_ = p_next;
  q_cmd_ = q_next;
  c_ = c_new;
  *step_len = len;
  return f;
}

StepResult DirectionEnv::FinishStep(const Vec3& f, const Vec3& dir_true, bool goal,
                                    bool terminate_on_goal, double* obs) {
  const CommonConfig& cc = cfg_.common;
  StepResult r;
  r.reward = -f.norm();
  metrics_.final_dir_error_deg = AngleDeg(c_, dir_true);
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
  Observe(f, obs);
  return r;
}

void DirectionEnv::Observe(const Vec3& f, double* obs) const {
  for (int i = 0; i < 3; ++i) obs[i] = c_[i];
  obs[6] = std::min(ObserveForce(f, obs + 3), 100.0);
}

}  // namespace sa::envs
