// A policy file as an envs::Controller, for `skillagent eval --policy FILE.h5` and the skill
// executor. Header-only on purpose: sa_policies stays free of envs/ (and MuJoCo); only code that
// already uses envs::Controller includes this header (envs/controller.h is header-only too).
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "envs/controller.h"
#include "policies/policy.h"

namespace sa::policies {

/// Deterministic (mean) action of a shared immutable Policy with this controller's own
/// workspace. Act allocates nothing; Clone shares the weights and brings a new workspace.
/// It computes exactly what ppo::PolicyController computes from the checkpoint it was exported
/// from (bit for bit), so `eval --policy` and `eval --checkpoint` give the same metrics.
class PolicyController : public envs::Controller {
 public:
  explicit PolicyController(std::shared_ptr<const Policy> policy)
      : policy_(std::move(policy)), ws_(*policy_) {}

  /// Same name as ppo::PolicyController, so reports of the two paths are identical.
  std::string name() const override { return "policy"; }
  void Act(const double* obs, double* action) override { policy_->Act(obs, ws_, action); }
  std::unique_ptr<envs::Controller> Clone() const override {
    return std::make_unique<PolicyController>(policy_);
  }

  const Policy& policy() const { return *policy_; }

 private:
  std::shared_ptr<const Policy> policy_;
  PolicyWorkspace ws_;
};

/// Loads `path` (sa::InputError naming the file and dataset on a bad file) as a controller.
inline std::unique_ptr<PolicyController> LoadPolicyController(const std::string& path) {
  return std::make_unique<PolicyController>(Policy::Load(path));
}

}  // namespace sa::policies
