// A policy's action means what its training env's action meant: a correction to the classical
// law (action.residual: classical; PC1-PC1's PI, PR-PR / RV-RV's admittance) or the whole action
// (none). `eval` of each committed policy in an env whose action.residual differs is exit 2
// naming both; in its own, exit 0. For the wipe the PI gains, the action scale, f_step and the
// correction dead zone are part of that base.
#include <string>

#include "tests/cli/cli_fixture.h"

namespace {

using namespace sa::cli_test;

class CliResidual : public CliFixture {
 protected:
  CliResidual() : CliFixture("cli_residual", 120) {}
};

TEST_F(CliResidual, EvalRefusesAPolicyInAnEnvWithAnotherResidualBase) {
  for (const std::string skill : {"pc1_pc1", "rv_rv", "pr_pr"}) {
    const std::string eval = "eval --env " + kSrc + "/configs/envs/" + skill + ".yaml --policy " +
                             kSrc + "/models/policies/" + skill + ".h5 --episodes 1 --threads 1";
    int refused = 0, accepted = 0;
    for (const char* residual : {"none", "classical"}) {
      const Result r = Cli(eval + " --set action.residual=" + residual);
      if (r.code == 0) {
        ++accepted;
        continue;
      }
      ++refused;
      EXPECT_EQ(r.code, 2) << r.err;
      EXPECT_NE(r.err.find(skill + ".h5: policy trained with action.residual: "),
                std::string::npos)
          << r.err;
      EXPECT_NE(r.err.find(std::string("has action.residual: ") + residual), std::string::npos)
          << r.err;
    }
    EXPECT_EQ(refused, 1) << skill;
    EXPECT_EQ(accepted, 1) << skill;
  }
}

// The wipe's correction dead zone is part of its action's meaning: another one is refused too.
TEST_F(CliResidual, EvalRefusesAWipePolicyInAnEnvWithAnotherDeadZone) {
  const Result r = Cli("eval --env " + kSrc + "/configs/envs/pc1_pc1.yaml --policy " + kSrc +
                       "/models/policies/pc1_pc1.h5 --episodes 1 --threads 1"
                       " --set action.correction_dead_zone=0.3");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("correction dead zone 0.3"), std::string::npos) << r.err;
}

}  // namespace
