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

/// PI force control on the PC1-PC1 observation [n, d, dfhat, f_desk]: e = F-u - f_c is the
/// force error's component along the observed normal; d_n = kp e + ki sum(e).
class ForcePi : public Controller {
 public:
  explicit ForcePi(const EnvConfig& cfg)
      : kp_(cfg.classical.kp_m_per_n),
        ki_(cfg.classical.ki_m_per_n),
        f_step_(cfg.common.f_step_n),
        dn_max_(cfg.pc1.dn_max_m) {}
  std::string name() const override { return "classical"; }
  void Reset() override { integral_ = 0; }
  void Act(const double* obs, double* action) override {
    const Vec3 n(obs[0], obs[1], obs[2]);
    const double e = EstimatedForce(obs + 6, obs[9], f_step_).dot(n);
    integral_ += e;
    const double dn = kp_ * e + ki_ * integral_;
    action[0] = std::clamp(dn / dn_max_, -1.0, 1.0);
    // Anti-windup: do not integrate further while the action saturates.
    if (std::fabs(dn) > dn_max_) integral_ -= e;
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<ForcePi>(*this); }

 private:
  double kp_, ki_, f_step_, dn_max_;
  double integral_ = 0;
};

}  // namespace

std::unique_ptr<Controller> MakeBaseline(const std::string& name, const EnvConfig& cfg) {
  const std::string skill = skills::Name(cfg.common.skill);
  const bool pc1 = cfg.common.skill == skills::ContactSkill::kPc1Pc1;
  const int act_dim = pc1 ? 1 : (cfg.direction.direction_only ? 3 : 6);
  if (name == "open-loop") return std::make_unique<OpenLoop>(act_dim);
  if (name == "classical") {
    if (pc1) return std::make_unique<ForcePi>(cfg);
    return std::make_unique<Admittance>(cfg, /*use_yield=*/true);
  }
  if (name == "direction-only" && !pc1) return std::make_unique<Admittance>(cfg, /*use_yield=*/false);
  throw InputError("unknown controller '" + name + "' for " + skill +
                   (pc1 ? " (choose open-loop or classical)"
                        : " (choose open-loop, classical or direction-only)"));
}

}  // namespace sa::envs
