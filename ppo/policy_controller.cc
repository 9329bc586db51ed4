#include "ppo/policy_controller.h"

#include <algorithm>

namespace sa::ppo {

PolicyController::PolicyController(std::shared_ptr<const CheckpointPolicy> policy)
    : policy_(std::move(policy)) {
  ws_.Resize(policy_->actor);
  obs_n_.resize(policy_->obs_dim);
}

void PolicyController::Act(const double* obs, double* action) {
  policy_->obs_norm.Apply(obs, obs_n_.data());
  policies::MlpForward(policy_->actor, obs_n_.data(), ws_, action);
  for (int k = 0; k < policy_->act_dim; ++k) action[k] = std::clamp(action[k], -1.0, 1.0);
}

std::unique_ptr<envs::Controller> PolicyController::Clone() const {
  return std::make_unique<PolicyController>(policy_);
}

}  // namespace sa::ppo
