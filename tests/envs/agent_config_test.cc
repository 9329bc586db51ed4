// The skill agent's config (skills/agent.h) is the same whether envs/ fills it from its EnvConfig
// or the executor parses it from the env config stored in a policy file, and the agent's spec is
// the env's: training and execution agree by construction.
#include <gtest/gtest.h>

#include "envs/env_config.h"
#include "envs/factory.h"
#include "policies/policy.h"
#include "skills/agent.h"

namespace sa::envs {
namespace {

const std::string kRoot = SA_SOURCE_DIR;

TEST(AgentConfig, ThePolicyFilesEnvConfigGivesTheEnvsAgent) {
  for (const char* name : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    auto policy = policies::Policy::Load(kRoot + "/models/policies/" + name + ".h5");
    ASSERT_FALSE(policy->data().env_config_yaml.empty()) << name;
    const skills::AgentConfig from_file =
        skills::ParseAgentConfig(policy->data().env_config_yaml, std::string(name) + ".h5");
    const skills::AgentConfig from_env =
        AgentConfigFrom(LoadEnvConfig(kRoot + "/configs/envs/" + name + ".yaml"));
    EXPECT_EQ(from_file, from_env) << name;
    EXPECT_EQ(skills::MakeAgentSpec(from_file).obs_names, policy->data().obs_names) << name;
    EXPECT_EQ(skills::MakeAgentSpec(from_file).act_names, policy->data().act_names) << name;
  }
}

TEST(AgentConfig, EveryEnvConfigRoundTripsAndNamesTheEnvsSpaces) {
  for (const char* name :
       {"pr_pr", "rv_rv", "pc1_pc1", "pr_pr_direction_only", "rv_rv_direction_only"}) {
    const EnvConfig cfg = LoadEnvConfig(kRoot + "/configs/envs/" + name + ".yaml");
    const skills::AgentConfig a = AgentConfigFrom(cfg);
    EXPECT_EQ(skills::ParseAgentConfig(EnvConfigToYaml(cfg), name), a) << name;
    EXPECT_EQ(a.turn_hand, cfg.common.skill == skills::ContactSkill::kRvRv) << name;
    const skills::AgentSpec spec = skills::MakeAgentSpec(a);
    const EnvSpec env_spec = MakeEnvs(cfg, 1)[0]->spec();
    EXPECT_EQ(spec.skill, env_spec.name) << name;
    EXPECT_EQ(spec.obs_names, env_spec.obs_names) << name;
    EXPECT_EQ(spec.act_names, env_spec.act_names) << name;
    EXPECT_EQ(spec.obs_dim, env_spec.obs_dim) << name;
    EXPECT_EQ(spec.act_dim, env_spec.act_dim) << name;
  }
}

TEST(AgentConfig, HistoryAndActionModeComeFromTheYaml) {
  EnvConfig cfg = LoadEnvConfig(kRoot + "/configs/envs/pr_pr_direction_only.yaml");
  cfg.common.history_steps = 2;
  const skills::AgentConfig a = skills::ParseAgentConfig(EnvConfigToYaml(cfg), "t");
  EXPECT_TRUE(a.direction_only);
  EXPECT_EQ(a.history_steps, 2);
  const skills::AgentSpec spec = skills::MakeAgentSpec(a);
  EXPECT_EQ(spec.obs_dim, 7 + 2 * (7 + 3));
  EXPECT_EQ(spec.obs_names[7], "prev1_c_x");
  EXPECT_EQ(spec.obs_names[14], "prev1_dc_x");
  EXPECT_EQ(spec.obs_names[17], "prev2_c_x");
  EXPECT_THROW(skills::ParseAgentConfig("skill: PR-PR\nepisode: {step_m: -1}\n", "bad.yaml"),
               InputError);
}

}  // namespace
}  // namespace sa::envs
