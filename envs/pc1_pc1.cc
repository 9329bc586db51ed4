#include "envs/pc1_pc1.h"

#include <algorithm>
#include <cmath>

namespace sa::envs {

Pc1Pc1Env::Pc1Pc1Env(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base)
    : ContactEnv(cfg, base) {
  const mjModel* m = model_.get();
  surface_body_ = BodyId(m, "surface");
  board_geom_ = GeomId(m, "board");
  pad_geom_ = GeomId(m, "pad");
  const std::string& kind = cfg.pc1.reward_force_error;  // validated by the config reader
  reward_error_ = kind == "paper"          ? RewardError::kPaper
                  : kind == "normal_floor" ? RewardError::kNormalFloor
                  : kind == "true_normal"  ? RewardError::kTrueNormal
                                           : RewardError::kNormal;
}

void Pc1Pc1Env::Reset(uint64_t episode_seed, double* obs) {
  BeginEpisode(episode_seed);
  mjModel* m = model_.get();
  const CommonConfig& cc = cfg_.common;

  // Surface pose: the true normal is +z tilted by a drawn angle.
  const Quat q_surface = TiltBody(surface_body_, Vec3::UnitZ(), cfg_.pc1.surface_tilt_deg, &n_true_);

  const double k = Uniform(cc.contact_stiffness_n_per_m);
  const double mu = Uniform(cc.friction);
  SetGeomContact(m, board_geom_, hand_.tool_body(), k, k * cc.contact_damping_ratio_s,
                 cc.impedance_d, mu);
  SetGeomContact(m, pad_geom_, surface_body_, k, k * cc.contact_damping_ratio_s, cc.impedance_d, mu);

  // Pre-state PC1: the pad touches the surface at the origin and the target presses it in by
  // f_init / K_eff (the end of the previous skill); settling builds the force by real motion.
  hand_.Place(m, data_, Vec3::Zero(), q_surface);
  const Vec3 p_cmd = -n_true_ * Uniform(cfg_.pc1.initial_force_n) / SeriesStiffness(k);
  for (int i = 0; i < 3; ++i) data_->mocap_pos[i] = p_cmd[i];
  mj_forward(m, data_);
  Settle();

  // The demonstration: the observed normal (with error) and the wipe direction in its plane.
  skills::Demonstration demo;
  demo.normal = TiltAbout(n_true_, DrawErrorRad(), Uniform(0, 2 * M_PI));
  demo.wipe_direction =
      (Vec3::UnitX() - Vec3::UnitX().dot(demo.normal) * demo.normal).normalized();
  sum_sq_err_ = 0;
  settled_sq_err_ = 0;
  travel_ = 0;
  planned_travel_ = 0;
  last_action_ = 0;
  for (int t = 0; t < cc.max_steps; ++t) planned_travel_ += skills::StepLength(agent_cfg_, t);
  skills::BeginEpisode(agent_cfg_, p_cmd, q_surface, demo, &agent_, obs);
}

double Pc1Pc1Env::RewardForceErrorSteps(const Vec3& f) const {
  if (reward_error_ == RewardError::kPaper)
    return skills::WipeForceErrorSteps(agent_cfg_, agent_, f);
  // true_normal: privileged (the policy never observes n_true, as a robot would not): the force
  // the skill must hold is normal to the real surface, the one the metrics measure.
  const Vec3& n = reward_error_ == RewardError::kTrueNormal ? n_true_ : agent_.n;
  const double e = std::fabs(f.dot(n) - cfg_.pc1.target_force_n) / cfg_.common.f_step_n;
  return reward_error_ == RewardError::kNormalFloor ? std::floor(e) : e;
}

StepResult Pc1Pc1Env::Step(const double* action, double* obs) {
  const CommonConfig& cc = cfg_.common;
  const Pc1Pc1Config& pc = cfg_.pc1;
  Vec3 f;
  const skills::AgentMove move = DriveAgent(action, &f);
  const double a = std::clamp(action[0], -1.0, 1.0);
  const Vec3& n_obs = agent_.n;
  const Vec3& d = agent_.d;
  const double f_normal_true = f.dot(n_true_);
  RecordStep(f, f_normal_true, n_obs, n_true_);
  const double err = f_normal_true - pc.target_force_n;
  sum_sq_err_ += err * err;
  metrics_.force_rmse_n = std::sqrt(sum_sq_err_ / t_);
  if (t_ > kSettleSteps) {
    settled_sq_err_ += err * err;
    metrics_.settled_steps = t_ - kSettleSteps;
    metrics_.settled_rmse_n = std::sqrt(settled_sq_err_ / metrics_.settled_steps);
  }

  // The skill's conditions (skills/ library): F-u > delta-collision or F-u < delta-zero (detached)
  // along the observed normal; S = goal-s AND T = goal-t when the wipe's planned path (t_max
  // steps) is done. The paper's RL reward adds f_desk > f_max as the collision test.
  travel_ += move.step_m;
  const bool goal = CheckSkill(f, d, n_obs.cross(d), n_obs, travel_, planned_travel_, 1e-9);
  const double f_desk = RewardForceErrorSteps(f);
  const bool detached = f.dot(n_obs) < cc.delta_zero_n;
  // The paper's collision test counts whole f_step units whatever the reward's resolution.
  if (std::floor(f_desk) > pc.f_max) FirePenalty("f_desk > f_max (F-u > delta-collision)");
  StepResult r;
  if (penalty_) {
    metrics_.detached = detached;
    metrics_.overforce = !detached;
    r.reward = -pc.f_max;
    r.terminated = true;
  } else {
    r.reward = pc.f_max / 2.0 - f_desk - pc.action_rate_cost * std::fabs(a - last_action_) -
               pc.action_cost * std::fabs(a);
    if (goal) {
      r.reward += pc.f_max / 2.0;
      r.terminated = true;
    }
  }
  last_action_ = a;
  metrics_.episode_return += r.reward;
  if (!r.terminated && t_ >= cc.max_steps) r.truncated = true;  // cannot happen: goal at t_max
  if (r.terminated || r.truncated) {
    EndEpisode(goal);
    r.success = metrics_.success;
  }
  skills::Observe(agent_cfg_, f, &agent_, obs);
  return r;
}

}  // namespace sa::envs
