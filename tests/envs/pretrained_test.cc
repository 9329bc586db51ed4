// The committed pretrained policies (models/policies/*.h5) still load, fit their env and do their
// skill: a guard against env or runtime changes that silently break them.
#include <gtest/gtest.h>

#include "envs/evaluate.h"
#include "envs/factory.h"
#include "policies/policy_controller.h"

namespace sa::envs {
namespace {

TEST(Pretrained, PoliciesLoadAndSucceed) {
  for (const char* name : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string root = SA_SOURCE_DIR;
    auto ctrl = policies::LoadPolicyController(root + "/models/policies/" + name + ".h5");
    EnvConfig cfg = LoadEnvConfig(root + "/configs/envs/" + name + ".yaml");
    EXPECT_EQ(ctrl->policy().skill(), skills::Name(cfg.common.skill));
    // The file's inputs are the env's observation (e.g. the same history_steps).
    EXPECT_EQ(ctrl->policy().data().obs_names, MakeEnvs(cfg, 1)[0]->spec().obs_names) << name;
    EvalOptions o;
    o.episodes = 20;
    o.threads = 2;
    EvalResult r = Evaluate(cfg, *ctrl, o);
    EXPECT_GE(r.summary.success_rate, 0.95) << name;
    if (cfg.common.skill == skills::ContactSkill::kPc1Pc1) {
      EXPECT_LT(r.summary.force_rmse_n, 2.0) << name;
    } else {
      EXPECT_LT(r.summary.mean_abs_force_n, 3.0) << name;
    }
  }
}

// A skill agent a user can trust holds beyond its default range: at 1.5x the env config's
// demonstration error (PR-PR, RV-RV 22.5 deg; PC1-PC1 15 deg) each committed policy still
// succeeds in >= 0.9 of the episodes (issue 12).
TEST(Pretrained, PoliciesHoldAtOneAndAHalfTimesTheirErrorRange) {
  for (const char* name : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string root = SA_SOURCE_DIR;
    auto ctrl = policies::LoadPolicyController(root + "/models/policies/" + name + ".h5");
    EnvConfig cfg = LoadEnvConfig(root + "/configs/envs/" + name + ".yaml");
    cfg.common.fixed_error_deg = 1.5 * cfg.common.max_error_deg;
    EvalOptions o;
    o.episodes = 40;
    o.seed = 777;
    o.threads = 2;
    const EvalResult r = Evaluate(cfg, *ctrl, o);
    EXPECT_GE(r.summary.success_rate, 0.9) << name << " at " << cfg.common.fixed_error_deg << " deg";
  }
}

}  // namespace
}  // namespace sa::envs
