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
                                           : RewardError::kNormal;
  DeclareSpaces({"n_x", "n_y", "n_z", "d_x", "d_y", "d_z", "dfhat_x", "dfhat_y", "dfhat_z", "f_desk"},
                {"d_n"});
}

void Pc1Pc1Env::ResetScene(uint64_t episode_seed, double* obs) {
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
  q_cmd_ = q_surface;
  hand_.Place(m, data_, Vec3::Zero(), q_cmd_);
  p_cmd_ = -n_true_ * Uniform(cfg_.pc1.initial_force_n) / SeriesStiffness(k);
  for (int i = 0; i < 3; ++i) data_->mocap_pos[i] = p_cmd_[i];
  mj_forward(m, data_);
  Settle();

  // The demonstration: the observed normal (with error) and the wipe direction in its plane.
  n_obs_ = TiltAbout(n_true_, DrawErrorRad(), Uniform(0, 2 * M_PI));
  d_ = (Vec3::UnitX() - Vec3::UnitX().dot(n_obs_) * n_obs_).normalized();
  sum_sq_err_ = 0;
  travel_ = 0;
  planned_travel_ = 0;
  for (int t = 0; t < cc.max_steps; ++t) planned_travel_ += StepLength(t);
  Observe(Vec3::Zero(), obs);
}

double Pc1Pc1Env::ForceErrorSteps(const Vec3& f) const {
  const Vec3 df = f - cfg_.pc1.target_force_n * n_obs_;
  return std::floor(df.norm() / cfg_.common.f_step_n);
}

double Pc1Pc1Env::RewardForceErrorSteps(const Vec3& f) const {
  if (reward_error_ == RewardError::kPaper) return ForceErrorSteps(f);
  const double e = std::fabs(f.dot(n_obs_) - cfg_.pc1.target_force_n) / cfg_.common.f_step_n;
  return reward_error_ == RewardError::kNormalFloor ? std::floor(e) : e;
}

void Pc1Pc1Env::Observe(const Vec3& f, double* obs) const {
  for (int i = 0; i < 3; ++i) {
    obs[i] = n_obs_[i];
    obs[3 + i] = d_[i];
  }
  const Vec3 df = f - cfg_.pc1.target_force_n * n_obs_;
  ObserveForce(df, obs + 6);
  obs[9] = std::min(ForceErrorSteps(f), static_cast<double>(cfg_.pc1.f_max + 1));
}

StepResult Pc1Pc1Env::StepScene(const double* action, double* obs) {
  const CommonConfig& cc = cfg_.common;
  const Pc1Pc1Config& pc = cfg_.pc1;
  const double dn = std::clamp(action[0], -1.0, 1.0) * pc.dn_max_m;
  const Vec3 p_next = p_cmd_ + StepLength(t_) * d_ + dn * n_obs_;
  Vec3 f;
  hand_.Drive(model_.get(), data_, p_cmd_, q_cmd_, p_next, q_cmd_, cc.substeps, &f, nullptr);
  p_cmd_ = p_next;
  const double f_normal_true = f.dot(n_true_);
  RecordStep(f, f_normal_true, n_obs_, n_true_);
  const double err = f_normal_true - pc.target_force_n;
  sum_sq_err_ += err * err;
  metrics_.force_rmse_n = std::sqrt(sum_sq_err_ / t_);

  // The skill's conditions (skills/ library): F-u > delta-collision or F-u < delta-zero (detached)
  // along the observed normal; S = goal-s AND T = goal-t when the wipe's planned path (t_max
  // steps) is done. The paper's RL reward adds f_desk > f_max as the collision test.
  travel_ += StepLength(t_ - 1);
  const bool goal = CheckSkill(f, d_, n_obs_.cross(d_), n_obs_, travel_, planned_travel_, 1e-9);
  const double f_desk = RewardForceErrorSteps(f);
  const bool detached = f.dot(n_obs_) < cc.delta_zero_n;
  // The paper's collision test counts whole f_step units whatever the reward's resolution.
  if (std::floor(f_desk) > pc.f_max) FirePenalty("f_desk > f_max (F-u > delta-collision)");
  StepResult r;
  if (penalty_) {
    metrics_.detached = detached;
    metrics_.overforce = !detached;
    r.reward = -pc.f_max;
    r.terminated = true;
  } else {
    r.reward = pc.f_max / 2.0 - f_desk;
    if (goal) {
      r.reward += pc.f_max / 2.0;
      r.terminated = true;
    }
  }
  metrics_.episode_return += r.reward;
  if (!r.terminated && t_ >= cc.max_steps) r.truncated = true;  // cannot happen: goal at t_max
  if (r.terminated || r.truncated) {
    EndEpisode(goal);
    r.success = metrics_.success;
  }
  Observe(f, obs);
  return r;
}

}  // namespace sa::envs
