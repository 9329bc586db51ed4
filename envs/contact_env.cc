#include "envs/contact_env.h"

#include <algorithm>
#include <cmath>

namespace sa::envs {

namespace {
/// 53 random bits -> [0, 1): identical on every platform (unlike std distributions).
double UnitUniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}
}  // namespace

ContactEnv::ContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base)
    : cfg_(cfg), agent_cfg_(AgentConfigFrom(cfg)), model_(CopyModel(base.get())) {
  model_->opt.timestep = cfg_.common.timestep_s;
  data_ = mj_makeData(model_.get());
  hand_.Bind(model_.get());
  const skills::AgentSpec agent_spec = skills::MakeAgentSpec(agent_cfg_);
  spec_.name = agent_spec.skill;
  spec_.obs_dim = agent_spec.obs_dim;
  spec_.act_dim = agent_spec.act_dim;
  spec_.obs_names = agent_spec.obs_names;
  spec_.act_names = agent_spec.act_names;
  program_ = skills::CompileSkill(cfg_.common.termination);
  thresholds_.delta_zero_n = cfg_.common.delta_zero_n;
  thresholds_.delta_collision_n = cfg_.common.delta_collision_n;
  skills::ValidateThresholds(thresholds_);
  spec_.max_steps = cfg_.common.max_steps;
}

ContactEnv::~ContactEnv() { mj_deleteData(data_); }

void ContactEnv::BeginEpisode(uint64_t seed) {
  rng_.seed(seed);
  mj_resetData(model_.get(), data_);
  metrics_ = EpisodeMetrics();
  t_ = 0;
  sum_abs_force_ = 0;
  penalty_ = false;
  trace_.clear();
  weld_k_ = metrics_.hand_stiffness_n_per_m = DrawHandStiffness(seed);
  SetWeld(model_.get(), hand_.grip_eq(), weld_k_,
          weld_k_ * cfg_.common.weld_damping_ratio_s, cfg_.common.impedance_d,
          cfg_.common.wrist_stiffness_nm_per_rad);
}

double ContactEnv::DrawHandStiffness(uint64_t seed) const {
  const CommonConfig& c = cfg_.common;
  const Range& scale = c.hand_stiffness_scale;
  if (scale.first == scale.second) return c.weld_stiffness_n_per_m * scale.first;
  // Its own stream (seeded from the episode's), so that the scene's draws stay those of a
  // config without it: the episodes of the quality bar do not move when this range is added.
  std::mt19937_64 rng(seed ^ 0x68616e642d6b7a31ULL);
  const double u = UnitUniform(rng);
  // Log-uniform: a factor 2 softer is as likely as a factor 2 stiffer.
  const double lo = std::log(scale.first), hi = std::log(scale.second);
  return c.weld_stiffness_n_per_m * std::exp(lo + (hi - lo) * u);
}

double ContactEnv::Uniform(double lo, double hi) { return lo + (hi - lo) * UnitUniform(rng_); }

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

skills::AgentMove ContactEnv::DriveAgent(const double* action, Vec3* f) {
  const skills::AgentMove m = skills::DecodeAction(agent_cfg_, action, &agent_);
  hand_.Drive(model_.get(), data_, m.p_from, m.q_from, m.p_to, m.q_to, cfg_.common.substeps, f,
              nullptr);
  return m;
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
  skills::Evaluation e =
      skills::CheckStep(program_, thresholds_, f, s, t, u, pos_s, goal_s, tol_s, false);
  if (e.penalty && !penalty_) {
    e = skills::CheckStep(program_, thresholds_, f, s, t, u, pos_s, goal_s, tol_s, true);
    FirePenalty(e.Reason());
  }
  return e.reward;
}

void ContactEnv::EndEpisode(bool success) {
  metrics_.success = success && !penalty_;
  if (!metrics_.success && metrics_.failure.empty()) metrics_.failure = "goal not reached";
}

double ContactEnv::SeriesStiffness(double k_contact) const {
  const double kw = weld_k_;
  return 1.0 / (1.0 / kw + 1.0 / k_contact);
}

}  // namespace sa::envs
