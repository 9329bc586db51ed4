#include "skills/agent.h"

#include <algorithm>
#include <cmath>

#include "common/config.h"

namespace sa::skills {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr int kDirectionObsDim = 7;  // c (3), fhat (3), f_desc
constexpr int kWipeObsDim = 10;      // n (3), d (3), dfhat (3), f_desk
constexpr double kMaxForceSteps = 100;  // PR-PR, RV-RV: f_desc saturates here
constexpr double kMaxErrorSum = 200;    // PC1-PC1's err_sum saturates here, N (anti-windup)

int SceneObsDim(const AgentConfig& cfg) {
  if (cfg.skill != ContactSkill::kPc1Pc1) return kDirectionObsDim;
  return kWipeObsDim + (cfg.error_integral ? 1 : 0) + (cfg.normal_error ? 1 : 0);
}

int ActDim(const AgentConfig& cfg) {
  if (cfg.skill == ContactSkill::kPc1Pc1) return 1;
  return cfg.direction_only ? 3 : 6;
}

/// Writes f/|f| (zero at or below the noise floor) into fhat; returns floor(|f| / f_step)
/// (section 4.2: the policy sees the force only as a direction and a coarse magnitude).
double EncodeForce(const AgentConfig& cfg, const Vector3d& f, double* fhat) {
  const double mag = f.norm();
  for (int i = 0; i < 3; ++i) fhat[i] = mag > cfg.noise_floor_n ? f[i] / mag : 0.0;
  return std::floor(mag / cfg.f_step_n);
}

/// The paper's observation (without the history).
void WriteSceneObs(const AgentConfig& cfg, const AgentState& s, const Vector3d& f, double* obs) {
  if (!s.wipe) {
    for (int i = 0; i < 3; ++i) obs[i] = s.c[i];
    obs[6] = std::min(EncodeForce(cfg, f, obs + 3), kMaxForceSteps);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    obs[i] = s.n[i];
    obs[3 + i] = s.d[i];
  }
  // df = f - f_d with f_d = f_0 + (f_c - f_0.n) n and the sensor bias f_0 = 0 (section 4.3).
  const Vector3d df = f - cfg.target_force_n * s.n;
  EncodeForce(cfg, df, obs + 6);
  obs[9] = std::min(WipeForceErrorSteps(cfg, s, f), static_cast<double>(cfg.f_max + 1));
}

/// PC1-PC1's values derived from the paper's ten, after them: err_sum (error_integral), then e_n
/// (normal_error), the normal error the ten encode.
void WriteWipeExtras(const AgentConfig& cfg, const AgentState& s, double* obs) {
  int i = kWipeObsDim;
  if (cfg.error_integral) obs[i++] = s.err_sum;
  if (cfg.normal_error) obs[i++] = ObservedNormalError(cfg.f_step_n, obs);
}

void AppendHistory(const AgentState& s, double* obs) {
  std::copy(s.history.begin(), s.history.end(), obs + s.scene_obs_dim);
}

}  // namespace

double WipePi::Step(double e_n) {
  integral_n += e_n;
  const double dn = kp_m_per_n * e_n + ki_m_per_n * integral_n;
  if (std::fabs(dn) > dn_max_m) integral_n -= e_n;
  return std::clamp(dn, -dn_max_m, dn_max_m);
}

void AdmittanceAction(const AgentConfig& cfg, const AdmittanceGains& g, const double* obs,
                      double* action) {
  const Vector3d c(obs[0], obs[1], obs[2]);
  const Vector3d u(obs[3], obs[4], obs[5]);
  // The force estimate the observation allows: the unit vector times its bin's centre.
  const Vector3d f = u.squaredNorm() < 0.5 ? Vector3d::Zero()
                                           : Vector3d(u * (obs[6] + 0.5) * cfg.f_step_n);
  Vector3d dc = Vector3d::Zero(), lat = Vector3d::Zero();
  if (f.norm() > g.dead_band_n) {
    const Vector3d f_perp = f - f.dot(c) * c;
    dc = g.direction_gain * f_perp / f.norm();  // the unit force's part orthogonal to the motion
    lat = g.lateral_gain_m_per_n * f_perp;
  }
  for (int i = 0; i < 3; ++i) action[i] = std::clamp(dc[i] / cfg.dc_max, -1.0, 1.0);
  if (cfg.direction_only) return;
  for (int i = 0; i < 3; ++i)
    action[3 + i] = cfg.yield_max_m > 0 ? std::clamp(lat[i] / cfg.yield_max_m, -1.0, 1.0) : 0.0;
}

double DeadZoned(double a, double z) {
  return std::clamp(std::copysign(std::max(std::fabs(a) - z, 0.0), a), -1.0, 1.0);
}

double ActionForDeadZoned(double c, double z) {
  return c == 0 ? 0.0 : std::copysign(std::fabs(c) + z, c);
}

double ObservedNormalError(double f_step_n, const double* obs) {
  const Vector3d u(obs[6], obs[7], obs[8]);
  if (u.squaredNorm() < 0.5) return 0;
  return u.dot(Vector3d(obs[0], obs[1], obs[2])) * (obs[9] + 0.5) * f_step_n;
}

const char* Name(ContactSkill skill) {
  switch (skill) {
    case ContactSkill::kPrPr: return "PR-PR";
    case ContactSkill::kRvRv: return "RV-RV";
    case ContactSkill::kPc1Pc1: return "PC1-PC1";
  }
  return "?";
}

const std::vector<std::string>& Terminations(ContactSkill skill) {
  static const std::vector<std::string> pr{"PR-PR", "OP-PR", "PR-OP"};
  static const std::vector<std::string> rv{"RV-RV", "OR-RV", "RV-OR"};
  static const std::vector<std::string> pc{"PC1-PC1"};
  return skill == ContactSkill::kPrPr ? pr : skill == ContactSkill::kRvRv ? rv : pc;
}

const std::vector<std::string>& ContactSkillNames() {
  static const std::vector<std::string> names{"PR-PR", "RV-RV", "PC1-PC1"};
  return names;
}

std::optional<ContactSkill> ContactSkillOf(std::string_view name) {
  for (ContactSkill s : {ContactSkill::kPrPr, ContactSkill::kRvRv, ContactSkill::kPc1Pc1})
    for (const std::string& t : Terminations(s))
      if (name == t) return s;
  return std::nullopt;
}

AgentConfig ParseAgentConfig(const std::string& env_config_yaml, const std::string& name) {
  // The ranges are envs/env_config.cc's; Finish() is not called: the scene's keys stay unread.
  ConfigReader r = ConfigReader::FromString(env_config_yaml, name);
  AgentConfig c;
  c.skill = *ContactSkillOf(r.Choice("skill", "", ContactSkillNames()));
  ConfigReader ep = r.Child("episode");
  c.max_steps = ep.Int32("max_steps", c.max_steps, 1, 100000);
  c.step_m = ep.Double("step_m", c.step_m, 1e-5, 0.05);
  c.ramp_steps = ep.Int32("ramp_steps", c.ramp_steps, 0, 100);
  ConfigReader obs = r.Child("observation");
  c.noise_floor_n = obs.Double("noise_floor_n", c.noise_floor_n, 0, 100);
  c.f_step_n = obs.PositiveDouble("f_step_n", c.f_step_n);
  c.history_steps = obs.Int32("history_steps", c.history_steps, 0, 8);
  ConfigReader act = r.Child("action");
  ConfigReader th = r.Child("thresholds");
  if (c.skill == ContactSkill::kPc1Pc1) {
    c.dn_max_m = act.Double("dn_max_m", c.dn_max_m, 1e-6, 0.05);
    c.target_force_n = th.PositiveDouble("target_force_n", c.target_force_n);
    c.f_max = th.Int32("f_max", c.f_max, 1, 10000);
    c.error_integral = obs.Bool("error_integral", c.error_integral);
    c.normal_error = obs.Bool("normal_error", c.normal_error);
  } else {
    c.direction_only = act.Choice("mode", "direction_and_yield",
                                  {"direction_and_yield", "direction_only"}) == "direction_only";
    c.dc_max = act.Double("dc_max", c.dc_max, 1e-6, 1);
    c.yield_max_m = act.Double("yield_max_m", c.yield_max_m, 0, 0.05);
    c.turn_hand = c.skill == ContactSkill::kRvRv;
  }
  c.residual_on_classical =
      act.Choice("residual", "none", {"none", "classical"}) == "classical";
  if (c.residual_on_classical) {
    ConfigReader cl = r.Child("classical");
    if (c.skill == ContactSkill::kPc1Pc1) {
      c.pi_kp_m_per_n = cl.Double("kp_m_per_n", c.pi_kp_m_per_n, 0, 0.01);
      c.pi_ki_m_per_n = cl.Double("ki_m_per_n", c.pi_ki_m_per_n, 0, 0.01);
      c.correction_dead_zone = act.Double("correction_dead_zone", c.correction_dead_zone, 0, 0.9);
    } else {
      AdmittanceGains& g = c.admittance;
      g.direction_gain = cl.Double("direction_gain", g.direction_gain, 0, 1);
      g.lateral_gain_m_per_n = cl.Double("lateral_gain_m_per_n", g.lateral_gain_m_per_n, 0, 0.01);
      g.dead_band_n = cl.Double("dead_band_n", g.dead_band_n, 0, 100);
    }
  }
  return c;
}

AgentSpec MakeAgentSpec(const AgentConfig& cfg) {
  AgentSpec spec;
  spec.skill = Name(cfg.skill);
  std::vector<std::string> obs;
  if (cfg.skill == ContactSkill::kPc1Pc1) {
    obs = {"n_x", "n_y", "n_z", "d_x", "d_y", "d_z", "dfhat_x", "dfhat_y", "dfhat_z", "f_desk"};
    if (cfg.error_integral) obs.push_back("err_sum");
    if (cfg.normal_error) obs.push_back("e_n");
    spec.act_names = {"d_n"};
  } else {
    obs = {"c_x", "c_y", "c_z", "fhat_x", "fhat_y", "fhat_z", "f_desc"};
    spec.act_names = {"dc_x", "dc_y", "dc_z"};
    if (!cfg.direction_only)
      spec.act_names.insert(spec.act_names.end(), {"yield_x", "yield_y", "yield_z"});
  }
  spec.scene_obs_dim = static_cast<int>(obs.size());
  spec.obs_names = obs;
  for (int h = 1; h <= cfg.history_steps; ++h) {
    const std::string prefix = "prev" + std::to_string(h) + "_";
    for (const std::string& n : obs) spec.obs_names.push_back(prefix + n);
    for (const std::string& n : spec.act_names) spec.obs_names.push_back(prefix + n);
  }
  spec.obs_dim = static_cast<int>(spec.obs_names.size());
  spec.act_dim = static_cast<int>(spec.act_names.size());
  return spec;
}

double StepLength(const AgentConfig& cfg, int t) {
  const int ramp = cfg.ramp_steps;
  if (t < ramp) return cfg.step_m * (t + 1) / (ramp + 1);
  return cfg.step_m;
}

void BeginEpisode(const AgentConfig& cfg, const Vector3d& p_start, const Quaterniond& q_start,
                  const Demonstration& demo, AgentState* s, double* obs) {
  s->wipe = cfg.skill == ContactSkill::kPc1Pc1;
  s->scene_obs_dim = SceneObsDim(cfg);
  s->err_sum = 0;
  s->pi = WipePi{cfg.pi_kp_m_per_n, cfg.pi_ki_m_per_n, cfg.dn_max_m, 0};
  s->act_dim = ActDim(cfg);
  s->t = 0;
  s->c = demo.direction;
  s->n = demo.normal;
  s->d = demo.wipe_direction;
  s->p_cmd = p_start;
  s->q_cmd = q_start;
  const int entry = s->scene_obs_dim + s->act_dim;
  s->history.assign(static_cast<size_t>(cfg.history_steps) * entry, 0.0);
  s->last_action.assign(s->act_dim, 0.0);
  WriteSceneObs(cfg, *s, Vector3d::Zero(), obs);
  if (s->wipe) WriteWipeExtras(cfg, *s, obs);
  // Before the first step the history holds the first observation with zero actions (at rest).
  for (size_t e = 0; e < s->history.size(); e += entry)
    std::copy(obs, obs + s->scene_obs_dim, s->history.begin() + e);
  s->last_obs.assign(obs, obs + s->scene_obs_dim);
  AppendHistory(*s, obs);
}

AgentMove DecodeAction(const AgentConfig& cfg, const double* action, AgentState* s) {
  for (int i = 0; i < s->act_dim; ++i) s->last_action[i] = std::clamp(action[i], -1.0, 1.0);
  const double* a = s->last_action.data();
  double with_base[6];  // PR-PR / RV-RV residual: the policy's correction plus the admittance's
  if (!s->wipe && cfg.residual_on_classical) {
    AdmittanceAction(cfg, cfg.admittance, s->last_obs.data(), with_base);
    for (int i = 0; i < s->act_dim; ++i) with_base[i] = std::clamp(with_base[i] + a[i], -1.0, 1.0);
    a = with_base;
  }
  AgentMove m;
  m.p_from = s->p_cmd;
  m.q_from = s->q_cmd;
  m.step_m = StepLength(cfg, s->t);
  const double len = m.step_m;
  if (s->wipe) {
    // PC1-PC1: the tangent step along d plus the policy's d_n along the observed normal. The
    // dead zone (0 without the residual: the clipped action) acts on the action as given, so
    // every correction in [-1, 1] is reachable.
    double dn = DeadZoned(action[0], cfg.correction_dead_zone) * cfg.dn_max_m;
    if (cfg.residual_on_classical)
      dn = std::clamp(s->pi.Step(ObservedNormalError(cfg.f_step_n, s->last_obs.data())) + dn,
                      -cfg.dn_max_m, cfg.dn_max_m);
    m.p_to = s->p_cmd + len * s->d + dn * s->n;
    m.q_to = s->q_cmd;
  } else {
    // PR-PR, RV-RV: correct the direction estimate, then step along it and yield laterally.
    const Vector3d dc(a[0] * cfg.dc_max, a[1] * cfg.dc_max, a[2] * cfg.dc_max);
    const Vector3d cn = s->c + dc;
    const double norm = cn.norm();
    // A correction that cancels c keeps the old direction.
    const Vector3d c_new = norm > 1e-9 ? Vector3d(cn / norm) : s->c;
    Vector3d yield = Vector3d::Zero();
    if (!cfg.direction_only) {
      yield = Vector3d(a[3] * cfg.yield_max_m, a[4] * cfg.yield_max_m, a[5] * cfg.yield_max_m);
      yield -= yield.dot(c_new) * c_new;
      const double yn = yield.norm();
      if (yn > len) yield *= len / yn;
    }
    // RV-RV: the hand turns by the change of direction about the grasp centre (section 4.3).
    m.q_to = cfg.turn_hand
                 ? Quaterniond((Quaterniond::FromTwoVectors(s->c, c_new) * s->q_cmd).normalized())
                 : s->q_cmd;
    m.p_to = s->p_cmd + len * c_new + yield;
    s->c = c_new;
  }
  s->p_cmd = m.p_to;
  s->q_cmd = m.q_to;
  ++s->t;
  return m;
}

void Observe(const AgentConfig& cfg, const Vector3d& f, AgentState* s, double* obs) {
  WriteSceneObs(cfg, *s, f, obs);
  if (s->wipe) {
    if (cfg.error_integral)
      s->err_sum = std::clamp(s->err_sum + ObservedNormalError(cfg.f_step_n, obs), -kMaxErrorSum,
                              kMaxErrorSum);
    WriteWipeExtras(cfg, *s, obs);
  }
  if (!s->history.empty()) {
    // Newest first: shift the entries back by one and put (o_t, a_t) in front.
    const int entry = s->scene_obs_dim + s->act_dim;
    std::copy_backward(s->history.begin(), s->history.end() - entry, s->history.end());
    std::copy(s->last_obs.begin(), s->last_obs.end(), s->history.begin());
    std::copy(s->last_action.begin(), s->last_action.end(), s->history.begin() + s->scene_obs_dim);
  }
  // o_{t+1}: the next history entry's observation and the residual PI's input.
  std::copy(obs, obs + s->scene_obs_dim, s->last_obs.begin());
  if (!s->history.empty()) AppendHistory(*s, obs);
}

double WipeForceErrorSteps(const AgentConfig& cfg, const AgentState& s, const Vector3d& f) {
  const Vector3d df = f - cfg.target_force_n * s.n;
  return std::floor(df.norm() / cfg.f_step_n);
}

Evaluation CheckStep(const RewardProgram& program, const Thresholds& thresholds,
                     const Vector3d& f, const Vector3d& s, const Vector3d& t, const Vector3d& u,
                     double pos_s, double goal_s, double tol_s, bool with_reason) {
  Measurements m;
  SetDragFromForce(f.data(), s.data(), t.data(), u.data(), &m);
  m.position = {pos_s, 0, 0};
  m.goal = {goal_s, 0, 0};
  Thresholds th = thresholds;
  th.goal_tolerance[0] = tol_s;
  return Evaluate(program, th, m, with_reason);
}

}  // namespace sa::skills
