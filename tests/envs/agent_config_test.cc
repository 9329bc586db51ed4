// The skill agent's config (skills/agent.h) has one reader, skills::ParseAgentConfig: envs/
// applies it to the YAML its EnvConfig writes, the executor to the env config stored in a policy
// file. Each setting is the env config's, and the agent's spec is the env's.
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
    // Each agent setting is the env config's (the agent reads them from the YAML it writes).
    const CommonConfig& m = cfg.common;
    EXPECT_EQ(a.skill, m.skill) << name;
    EXPECT_EQ(a.max_steps, m.max_steps) << name;
    EXPECT_EQ(a.step_m, m.step_m) << name;
    EXPECT_EQ(a.ramp_steps, m.ramp_steps) << name;
    EXPECT_EQ(a.noise_floor_n, m.noise_floor_n) << name;
    EXPECT_EQ(a.f_step_n, m.f_step_n) << name;
    EXPECT_EQ(a.history_steps, m.history_steps) << name;
    EXPECT_EQ(a.residual_on_classical, m.residual_on_classical) << name;
    if (m.skill == skills::ContactSkill::kPc1Pc1) {
      EXPECT_EQ(a.target_force_n, cfg.pc1.target_force_n) << name;
      EXPECT_EQ(a.dn_max_m, cfg.pc1.dn_max_m) << name;
      EXPECT_EQ(a.correction_dead_zone, m.residual_on_classical ? cfg.pc1.correction_dead_zone : 0)
          << name;
      EXPECT_EQ(a.f_max, cfg.pc1.f_max) << name;
      EXPECT_EQ(a.error_integral, m.error_integral) << name;
      EXPECT_EQ(a.normal_error, m.normal_error) << name;
      if (m.residual_on_classical) {
        EXPECT_EQ(a.pi_kp_m_per_n, cfg.classical.kp_m_per_n) << name;
        EXPECT_EQ(a.pi_ki_m_per_n, cfg.classical.ki_m_per_n) << name;
      }
    } else {
      EXPECT_EQ(a.direction_only, cfg.direction.direction_only) << name;
      EXPECT_EQ(a.dc_max, cfg.direction.dc_max) << name;
      EXPECT_EQ(a.yield_max_m, cfg.direction.yield_max_m) << name;
      if (m.residual_on_classical) {
        EXPECT_EQ(a.admittance.direction_gain, cfg.classical.direction_gain) << name;
        EXPECT_EQ(a.admittance.lateral_gain_m_per_n, cfg.classical.lateral_gain_m_per_n) << name;
        EXPECT_EQ(a.admittance.dead_band_n, cfg.classical.dead_band_n) << name;
      }
    }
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
