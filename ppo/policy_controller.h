// A trained policy as an envs::Controller: normalise the observation with the frozen statistics,
// run the actor with policies::MlpForward (the runtime's kernel), and emit the Gaussian mean
// clipped to [-1, 1] (deterministic evaluation).
#pragma once

#include <memory>
#include <vector>

#include "envs/controller.h"
#include "policies/mlp.h"
#include "ppo/checkpoint.h"

namespace sa::ppo {

class PolicyController : public envs::Controller {
 public:
  explicit PolicyController(std::shared_ptr<const CheckpointPolicy> policy);
  std::string name() const override { return "policy"; }
  void Act(const double* obs, double* action) override;
  std::unique_ptr<envs::Controller> Clone() const override;

  const CheckpointPolicy& policy() const { return *policy_; }

 private:
  std::shared_ptr<const CheckpointPolicy> policy_;
  policies::MlpWorkspace ws_;
  std::vector<double> obs_n_;
};

}  // namespace sa::ppo
