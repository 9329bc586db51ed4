// The committed pretrained policies (models/policies/*.h5) still load, fit their env and do their
// skill: a guard against env or runtime changes that silently break them.
#include <gtest/gtest.h>

#include "envs/evaluate.h"
#include "envs/factory.h"
#include "policies/policy_controller.h"

namespace sa::envs {
namespace {

TEST(Pretrained, PoliciesLoadAndSucceed) {
  // Each policy's force metric on these 20 episodes (seed 12345) when the file was committed,
  // the same figures as `skillagent eval --env configs/envs/<name>.yaml --policy
  // models/policies/<name>.h5 --episodes 20 --seed 12345 --json -`: mean |f| for PR-PR and RV-RV,
  // the normal-force RMSE for PC1-PC1. A retrained or damaged policy, or an env change, that
  // costs more than a quarter of it fails here; the classical laws give 0.84 / 2.50 / 0.83 on
  // Baselines' episodes, so 1.25x is about where a policy stops beating the law it replaces.
  struct Expected {
    const char* name;
    double force_metric_n;
  };
  for (const Expected e : {Expected{"pr_pr", 0.665}, Expected{"rv_rv", 2.216},
                           Expected{"pc1_pc1", 0.876}}) {
    const std::string root = SA_SOURCE_DIR;
    const std::string name = e.name;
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
    const double metric = cfg.common.skill == skills::ContactSkill::kPc1Pc1
                              ? r.summary.force_rmse_n
                              : r.summary.mean_abs_force_n;
    EXPECT_LT(metric, 1.25 * e.force_metric_n) << name;
  }
}

// A skill agent a user can trust holds beyond its default range: at 1.5x the env config's
// demonstration error (PR-PR, RV-RV 22.5 deg; PC1-PC1 15 deg) each committed policy still
// succeeds in >= 0.9 of the episodes.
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
