#include "envs/contact_env.h"

#include <algorithm>
#include <cmath>

namespace sa::envs {

ContactEnv::ContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base)
    : cfg_(cfg), model_(CopyModel(base.get())) {
  model_->opt.timestep = cfg_.common.timestep_s;
  data_ = mj_makeData(model_.get());
  hand_.Bind(model_.get());
  spec_.name = cfg_.common.skill;
  program_ = skills::CompileSkill(cfg_.common.termination);
  thresholds_.delta_zero_n = cfg_.common.delta_zero_n;
  thresholds_.delta_collision_n = cfg_.common.delta_collision_n;
  skills::ValidateThresholds(thresholds_);
  spec_.max_steps = cfg_.common.max_steps;
}

ContactEnv::~ContactEnv() { mj_deleteData(data_); }

void ContactEnv::DeclareSpaces(std::vector<std::string> obs_names,
                               std::vector<std::string> act_names) {
  scene_obs_dim_ = static_cast<int>(obs_names.size());
  const int k = cfg_.common.history_steps;
  std::vector<std::string> names = obs_names;
  for (int h = 1; h <= k; ++h) {
    const std::string prefix = "prev" + std::to_string(h) + "_";
    for (const std::string& n : obs_names) names.push_back(prefix + n);
    for (const std::string& n : act_names) names.push_back(prefix + n);
  }
  spec_.obs_dim = static_cast<int>(names.size());
  spec_.obs_names = std::move(names);
  spec_.act_dim = static_cast<int>(act_names.size());
  spec_.act_names = std::move(act_names);
  history_.assign(static_cast<size_t>(k) * (scene_obs_dim_ + spec_.act_dim), 0.0);
  last_scene_obs_.assign(scene_obs_dim_, 0.0);
}

void ContactEnv::Reset(uint64_t episode_seed, double* obs) {
  ResetScene(episode_seed, obs);
  // Before the first step the history holds the first observation with zero actions (at rest).
  const int entry = scene_obs_dim_ + spec_.act_dim;
  for (size_t e = 0; e < history_.size(); e += entry) {
    std::copy(obs, obs + scene_obs_dim_, history_.begin() + e);
    std::fill_n(history_.begin() + e + scene_obs_dim_, spec_.act_dim, 0.0);
  }
  std::copy(obs, obs + scene_obs_dim_, last_scene_obs_.begin());
  AppendHistory(obs);
}

StepResult ContactEnv::Step(const double* action, double* obs) {
  const StepResult r = StepScene(action, obs);
  if (history_.empty()) return r;
  const int entry = scene_obs_dim_ + spec_.act_dim;
  std::copy_backward(history_.begin(), history_.end() - entry, history_.end());
  std::copy(last_scene_obs_.begin(), last_scene_obs_.end(), history_.begin());
  for (int i = 0; i < spec_.act_dim; ++i)
    history_[scene_obs_dim_ + i] = std::clamp(action[i], -1.0, 1.0);
  std::copy(obs, obs + scene_obs_dim_, last_scene_obs_.begin());
  AppendHistory(obs);
  return r;
}

void ContactEnv::AppendHistory(double* obs) const {
  std::copy(history_.begin(), history_.end(), obs + scene_obs_dim_);
}

void ContactEnv::BeginEpisode(uint64_t seed) {
  rng_.seed(seed);
  mj_resetData(model_.get(), data_);
  metrics_ = EpisodeMetrics();
  t_ = 0;
  sum_abs_force_ = 0;
  penalty_ = false;
  trace_.clear();
  SetWeld(model_.get(), hand_.grip_eq(), cfg_.common.weld_stiffness_n_per_m,
          cfg_.common.weld_stiffness_n_per_m * cfg_.common.weld_damping_ratio_s,
          cfg_.common.impedance_d, cfg_.common.wrist_stiffness_nm_per_rad);
}

double ContactEnv::Uniform(double lo, double hi) {
  // 53 random bits -> [0, 1): identical on every platform (unlike std distributions).
  const double u = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

double ContactEnv::DrawErrorRad() {
  const double deg = cfg_.common.fixed_error_deg >= 0 ? cfg_.common.fixed_error_deg
                                                       : Uniform(0, cfg_.common.max_error_deg);
  metrics_.error_angle_deg = deg;
  return deg * M_PI / 180.0;
}

Quat ContactEnv::TiltBody(int body, const Vec3& nominal, const Range& tilt_deg, Vec3* tilted) {
  const double tilt = Uniform(tilt_deg) * M_PI / 180.0;
  *tilted = TiltAbout(nominal, tilt, Uniform(0, 2 * M_PI));
  const Quat q = Quat::FromTwoVectors(nominal, *tilted);
  mjtNum* bq = model_->body_quat + 4 * body;
  bq[0] = q.w();
  bq[1] = q.x();
  bq[2] = q.y();
  bq[3] = q.z();
  return q;
}

void ContactEnv::Settle() {
  const int n = static_cast<int>(std::lround(cfg_.common.settle_s / model_->opt.timestep));
  for (int i = 0; i < n; ++i) mj_step(model_.get(), data_);
}

double ContactEnv::StepLength(int t) const {
  const int ramp = cfg_.common.ramp_steps;
  if (t < ramp) return cfg_.common.step_m * (t + 1) / (ramp + 1);
  return cfg_.common.step_m;
}

double ContactEnv::ObserveForce(const Vec3& f, double* fhat) const {
  const double mag = f.norm();
  for (int i = 0; i < 3; ++i) fhat[i] = mag > cfg_.common.noise_floor_n ? f[i] / mag : 0.0;
  return std::floor(mag / cfg_.common.f_step_n);
}

void ContactEnv::RecordStep(const Vec3& f, double f_normal, const Vec3& dir_est,
                            const Vec3& dir_true) {
  const double mag = f.norm();
  ++t_;
  sum_abs_force_ += mag;
  metrics_.steps = t_;
  metrics_.mean_abs_force_n = sum_abs_force_ / t_;
  metrics_.peak_force_n = std::max(metrics_.peak_force_n, mag);
  if (!record_trace_) return;
  StepTrace s;
  const Vec3 p = hand_.ToolPos(data_);
  for (int i = 0; i < 3; ++i) {
    s.f_world[i] = f[i];
    s.dir_est[i] = dir_est[i];
    s.dir_true[i] = dir_true[i];
    s.hand_pos[i] = p[i];
  }
  s.f_normal_n = f_normal;
  trace_.push_back(s);
}

void ContactEnv::FirePenalty(const std::string& reason) {
  if (penalty_) return;
  penalty_ = true;
  metrics_.overforce = true;
  metrics_.failure = reason + " at step " + std::to_string(t_);
}

bool ContactEnv::CheckSkill(const Vec3& f, const Vec3& s, const Vec3& t, const Vec3& u,
                            double pos_s, double goal_s, double tol_s) {
  skills::Measurements m;
  skills::SetDragFromForce(f.data(), s.data(), t.data(), u.data(), &m);
  m.position = {pos_s, 0, 0};
  m.goal = {goal_s, 0, 0};
  skills::Thresholds th = thresholds_;
  th.goal_tolerance[0] = tol_s;
  skills::Evaluation e = skills::Evaluate(program_, th, m, /*with_reason=*/false);
  if (e.penalty && !penalty_) {
    e = skills::Evaluate(program_, th, m, /*with_reason=*/true);
    FirePenalty(e.Reason());
  }
  return e.reward;
}

void ContactEnv::EndEpisode(bool success) {
  metrics_.success = success && !penalty_;
  if (!metrics_.success && metrics_.failure.empty()) metrics_.failure = "goal not reached";
}

double ContactEnv::SeriesStiffness(double k_contact) const {
  const double kw = cfg_.common.weld_stiffness_n_per_m;
  return 1.0 / (1.0 / kw + 1.0 / k_contact);
}

}  // namespace sa::envs
