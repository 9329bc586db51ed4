#include "envs/baselines.h"

#include <algorithm>
#include <cmath>

#include "envs/scene.h"

namespace sa::envs {

using policies::Controller;

namespace {

class OpenLoop : public Controller {
 public:
  explicit OpenLoop(int act_dim) : act_dim_(act_dim) {}
  std::string name() const override { return "open-loop"; }
  void Act(const double*, double* action) override { std::fill(action, action + act_dim_, 0.0); }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<OpenLoop>(*this); }

 private:
  int act_dim_;
};

/// The force estimate a controller can form from the observation: unit vector times the centre
/// of its magnitude bin (floor(|f|/f_step) + 1/2) f_step.
Vec3 EstimatedForce(const double* fhat, double f_desc, double f_step) {
  const Vec3 u(fhat[0], fhat[1], fhat[2]);
  if (u.squaredNorm() < 0.5) return Vec3::Zero();
  return u * (f_desc + 0.5) * f_step;
}

/// Admittance on the PR-PR / RV-RV observation [c, fhat, f_desc].
class Admittance : public Controller {
 public:
  /// `use_yield` false: the direction-only law (no lateral yield even if the env accepts one).
  Admittance(const EnvConfig& cfg, bool use_yield)
      : k_dir_(cfg.classical.direction_gain),
        k_lat_(use_yield && !cfg.direction.direction_only ? cfg.classical.lateral_gain_m_per_n : 0.0),
        dead_band_(cfg.classical.dead_band_n),
        f_step_(cfg.common.f_step_n),
        env_direction_only_(cfg.direction.direction_only),
        dc_max_(cfg.direction.dc_max),
        yield_max_(cfg.direction.yield_max_m) {}
  std::string name() const override { return k_lat_ > 0 ? "classical" : "direction-only"; }
  void Act(const double* obs, double* action) override {
    const Vec3 c(obs[0], obs[1], obs[2]);
    const Vec3 f = EstimatedForce(obs + 3, obs[6], f_step_);
    Vec3 dc = Vec3::Zero(), lat = Vec3::Zero();
    if (f.norm() > dead_band_) {
      const Vec3 f_perp = f - f.dot(c) * c;
      dc = k_dir_ * f_perp / f.norm();  // the unit force's component orthogonal to the motion
      lat = k_lat_ * f_perp;
    }
    for (int i = 0; i < 3; ++i) action[i] = std::clamp(dc[i] / dc_max_, -1.0, 1.0);
    if (env_direction_only_) return;
    for (int i = 0; i < 3; ++i)
      action[3 + i] = yield_max_ > 0 ? std::clamp(lat[i] / yield_max_, -1.0, 1.0) : 0.0;
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<Admittance>(*this); }

 private:
  double k_dir_, k_lat_, dead_band_, f_step_;
  bool env_direction_only_;
  double dc_max_, yield_max_;
};

/// PI force control on the PC1-PC1 observation [n, d, dfhat, f_desk] (skills::WipePi): e = F-u
/// - f_c is the force error's component along the observed normal; d_n = kp e + ki sum(e).
/// In a residual env (action.residual: classical) the agent adds the same PI to the action, so
/// every baseline acts as a correction to it: the classical law is the zero correction, and
/// open-loop (d_n = 0) cancels the PI's d_n.
class ForcePi : public Controller {
 public:
  /// `classical` false: open-loop (d_n = 0) in a residual env.
  ForcePi(const EnvConfig& cfg, bool classical)
      : classical_(classical),
        residual_env_(cfg.pc1.residual_on_classical),
        f_step_(cfg.common.f_step_n),
        pi_{cfg.classical.kp_m_per_n, cfg.classical.ki_m_per_n, cfg.pc1.dn_max_m, 0} {}
  std::string name() const override { return classical_ ? "classical" : "open-loop"; }
  void Reset() override { pi_.integral_n = 0; }
  void Act(const double* obs, double* action) override {
    const double dn = pi_.Step(skills::ObservedNormalError(f_step_, obs));
    const double total = classical_ ? dn : 0.0;
    const double base = residual_env_ ? dn : 0.0;
    action[0] = std::clamp((total - base) / pi_.dn_max_m, -1.0, 1.0);
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<ForcePi>(*this); }

 private:
  bool classical_, residual_env_;
  double f_step_;
  skills::WipePi pi_;
};

}  // namespace

std::unique_ptr<Controller> MakeBaseline(const std::string& name, const EnvConfig& cfg) {
  const std::string skill = skills::Name(cfg.common.skill);
  const bool pc1 = cfg.common.skill == skills::ContactSkill::kPc1Pc1;
  const int act_dim = pc1 ? 1 : (cfg.direction.direction_only ? 3 : 6);
  if (name == "open-loop") {
    if (pc1 && cfg.pc1.residual_on_classical) return std::make_unique<ForcePi>(cfg, false);
    return std::make_unique<OpenLoop>(act_dim);
  }
  if (name == "classical") {
    if (pc1) return std::make_unique<ForcePi>(cfg, true);
    return std::make_unique<Admittance>(cfg, /*use_yield=*/true);
  }
  if (name == "direction-only" && !pc1) return std::make_unique<Admittance>(cfg, /*use_yield=*/false);
  throw InputError("unknown controller '" + name + "' for " + skill +
                   (pc1 ? " (choose open-loop or classical)"
                        : " (choose open-loop, classical or direction-only)"));
}

}  // namespace sa::envs
