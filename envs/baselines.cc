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

/// PR-PR / RV-RV's admittance on the observation [c, fhat, f_desc] (skills::AdmittanceAction).
class Admittance : public Controller {
 public:
  /// `use_yield` false: the direction-only law (no lateral yield even if the env accepts one).
  Admittance(const EnvConfig& cfg, bool use_yield)
      : agent_(AgentConfigFrom(cfg)),
        gains_{cfg.classical.direction_gain, use_yield ? cfg.classical.lateral_gain_m_per_n : 0.0,
               cfg.classical.dead_band_n} {}
  std::string name() const override {
    return gains_.lateral_gain_m_per_n > 0 && !agent_.direction_only ? "classical"
                                                                      : "direction-only";
  }
  void Act(const double* obs, double* action) override {
    skills::AdmittanceAction(agent_, gains_, obs, action);
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<Admittance>(*this); }

 private:
  skills::AgentConfig agent_;
  skills::AdmittanceGains gains_;
};

/// PI force control on the PC1-PC1 observation [n, d, dfhat, f_desk] (skills::WipePi): e = F-u
/// - f_c is the force error's component along the observed normal; d_n = kp e + ki sum(e).
class ForcePi : public Controller {
 public:
  explicit ForcePi(const EnvConfig& cfg)
      : f_step_(cfg.common.f_step_n),
        pi_{cfg.classical.kp_m_per_n, cfg.classical.ki_m_per_n, cfg.pc1.dn_max_m, 0} {}
  std::string name() const override { return "classical"; }
  void Reset() override { pi_.integral_n = 0; }
  void Act(const double* obs, double* action) override {
    action[0] = std::clamp(pi_.Step(skills::ObservedNormalError(f_step_, obs)) / pi_.dn_max_m,
                           -1.0, 1.0);
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<ForcePi>(*this); }

 private:
  double f_step_;
  skills::WipePi pi_;
};

/// In a residual env (action.residual: classical) the agent adds the classical law's action to
/// every action it is given, so a baseline acts as the correction (its action - the classical
/// law's on the same observation): the classical law is the zero correction, open-loop cancels
/// it, and each gives the episodes it gives in the plain env. Through the wipe's correction dead
/// zone the action is the one whose dead-zoned correction is that difference.
class AsCorrection : public Controller {
 public:
  AsCorrection(std::unique_ptr<Controller> law, std::unique_ptr<Controller> base, int act_dim,
               double dead_zone)
      : law_(std::move(law)), base_(std::move(base)), act_dim_(act_dim), dead_zone_(dead_zone) {}
  AsCorrection(const AsCorrection& o)
      : law_(o.law_->Clone()),
        base_(o.base_->Clone()),
        act_dim_(o.act_dim_),
        dead_zone_(o.dead_zone_) {}
  std::string name() const override { return law_->name(); }
  void Reset() override {
    law_->Reset();
    base_->Reset();
  }
  void Act(const double* obs, double* action) override {
    double base[6];
    law_->Act(obs, action);
    base_->Act(obs, base);
    for (int i = 0; i < act_dim_; ++i)
      action[i] = skills::ActionForDeadZoned(std::clamp(action[i] - base[i], -1.0, 1.0), dead_zone_);
  }
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<AsCorrection>(*this);
  }

 private:
  std::unique_ptr<Controller> law_, base_;
  int act_dim_;
  double dead_zone_;
};

std::unique_ptr<Controller> MakeLaw(const std::string& name, const EnvConfig& cfg, int act_dim) {
  const bool pc1 = cfg.common.skill == skills::ContactSkill::kPc1Pc1;
  if (name == "open-loop") return std::make_unique<OpenLoop>(act_dim);
  if (name == "classical" && pc1) return std::make_unique<ForcePi>(cfg);
  if (name == "classical") return std::make_unique<Admittance>(cfg, /*use_yield=*/true);
  if (name == "direction-only" && !pc1) return std::make_unique<Admittance>(cfg, /*use_yield=*/false);
  throw InputError("unknown controller '" + name + "' for " + skills::Name(cfg.common.skill) +
                   (pc1 ? " (choose open-loop or classical)"
                        : " (choose open-loop, classical or direction-only)"));
}

}  // namespace

std::unique_ptr<Controller> MakeBaseline(const std::string& name, const EnvConfig& cfg) {
  const bool pc1 = cfg.common.skill == skills::ContactSkill::kPc1Pc1;
  const int act_dim = pc1 ? 1 : (cfg.direction.direction_only ? 3 : 6);
  std::unique_ptr<Controller> law = MakeLaw(name, cfg, act_dim);
  if (!cfg.common.residual_on_classical) return law;
  const double dead_zone = pc1 ? cfg.pc1.correction_dead_zone : 0.0;
  return std::make_unique<AsCorrection>(std::move(law), MakeLaw("classical", cfg, act_dim), act_dim,
                                        dead_zone);
}

}  // namespace sa::envs
