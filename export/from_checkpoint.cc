#include "export/from_checkpoint.h"

#include <memory>

#include "ppo/policy_controller.h"

namespace sa::exporter {

policies::PolicyData PolicyDataFromCheckpoint(const ppo::CheckpointPolicy& c,
                                              const std::string& source,
                                              const ExportOptions& options) {
  policies::PolicyData d;
  d.skill = c.skill;
  d.obs_names = c.obs_names;
  d.act_names = c.act_names;
  d.actor = c.actor;
  d.obs_norm.enabled = c.obs_norm.enabled;
  d.obs_norm.mean.assign(c.obs_norm.mean.data(), c.obs_norm.mean.data() + c.obs_norm.mean.size());
  d.obs_norm.var.assign(c.obs_norm.var.data(), c.obs_norm.var.data() + c.obs_norm.var.size());
  d.obs_norm.clip = c.obs_norm.clip;
  d.obs_norm.eps = c.obs_norm.epsilon;
  d.log_std.assign(c.log_std.data(), c.log_std.data() + c.log_std.size());
  d.train_config_yaml = c.train_config_yaml;
  d.env_config_yaml = c.env_config_yaml;
  d.train_steps = c.steps;
  d.seed = c.seed;
  d.producer = c.version.empty() ? "skillagent" : c.version;
  d.source = source;
  // The trainer's PolicyController clips the mean to [-1, 1]: the defaults (scale 1, offset 0,
  // bounds [-1, 1]) reproduce it exactly.
  policies::FillDefaults(d);
  policies::ValidatePolicyData(d, source);
  // Reference observations from the normalisation statistics, then the trainer's actions.
  AddReferenceSet(d, options);
  auto shared = std::make_shared<const ppo::CheckpointPolicy>(c);
  ppo::PolicyController trainer(shared);
  policies::MlpWorkspace ws;
  ws.Resize(c.actor);
  std::vector<double> z(d.obs_dim());
  const int o = d.obs_dim(), a = d.act_dim();
  for (int r = 0; r < d.reference_count; ++r) {
    const double* obs = d.reference_obs.data() + size_t(r) * o;
    c.obs_norm.Apply(obs, z.data());
    policies::MlpForward(c.actor, z.data(), ws, d.reference_actor_output.data() + size_t(r) * a);
    trainer.Act(obs, d.reference_action.data() + size_t(r) * a);
  }
  return d;
}

policies::PolicyData LoadCheckpointAsPolicyData(const std::string& run_or_file,
                                                const ExportOptions& options) {
  const std::string path = ppo::ResolveCheckpointPath(run_or_file);
  ppo::CheckpointPolicy c = ppo::LoadCheckpointPolicy(path);
  return PolicyDataFromCheckpoint(c, c.kind + " checkpoint " + run_or_file, options);
}

}  // namespace sa::exporter
