#include "export/from_checkpoint.h"

#include <algorithm>
#include <vector>

namespace sa::exporter {

policies::PolicyData PolicyDataFromCheckpoint(const ppo::CheckpointPolicy& c,
                                              const std::string& source,
                                              const ExportOptions& options) {
  policies::PolicyData d = ppo::ToPolicyData(c, source);
  // Reference observations from the normalisation statistics, then the trainer's deterministic
  // action computed from the checkpoint itself: clamp(MlpForward(actor, normalised obs), -1, 1).
  AddReferenceSet(d, options);
  policies::MlpWorkspace ws;
  ws.Resize(c.actor);
  std::vector<double> z(d.obs_dim());
  const int o = d.obs_dim(), a = d.act_dim();
  for (int r = 0; r < d.reference_count; ++r) {
    const double* obs = d.reference_obs.data() + size_t(r) * o;
    double* mu = d.reference_actor_output.data() + size_t(r) * a;
    double* action = d.reference_action.data() + size_t(r) * a;
    c.obs_norm.Apply(obs, z.data());
    policies::MlpForward(c.actor, z.data(), ws, mu);
    for (int k = 0; k < a; ++k) action[k] = std::clamp(mu[k], -1.0, 1.0);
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
