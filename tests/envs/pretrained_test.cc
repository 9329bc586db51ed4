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

}  // namespace
}  // namespace sa::envs
