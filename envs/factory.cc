#include "envs/factory.h"

#include "envs/contact_env.h"
#include "envs/pc1_pc1.h"
#include "envs/pr_pr.h"
#include "envs/rv_rv.h"

namespace sa::envs {

std::unique_ptr<Env> MakeContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base) {
  const std::string s = skills::Name(cfg.common.skill);
  try {
    switch (cfg.common.skill) {
      case skills::ContactSkill::kPrPr: return std::make_unique<PrPrEnv>(cfg, base);
      case skills::ContactSkill::kRvRv: return std::make_unique<RvRvEnv>(cfg, base);
      case skills::ContactSkill::kPc1Pc1: return std::make_unique<Pc1Pc1Env>(cfg, base);
    }
  } catch (const ModelElementMissing& e) {  // an MJCF that does not fit the skill
    throw InputError(cfg.common.model_path + ": does not fit the skill " + s + " (" + cfg.file +
                     "): " + e.what());
  }
  throw InputError(cfg.file + ": unknown skill '" + s + "'");
}

std::vector<std::unique_ptr<Env>> MakeEnvs(const EnvConfig& config, int n) {
  std::shared_ptr<const mjModel> base = LoadModel(config.common.model_path);
  std::vector<std::unique_ptr<Env>> envs;
  envs.reserve(n);
  for (int i = 0; i < n; ++i) envs.push_back(MakeContactEnv(config, base));
  return envs;
}

std::vector<std::unique_ptr<Env>> MakeEnvs(const std::string& config_path, int n) {
  return MakeEnvs(LoadEnvConfig(config_path), n);
}

}  // namespace sa::envs
