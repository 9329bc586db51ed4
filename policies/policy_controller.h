// A policy as a Controller (policies/controller.h), for `skillagent eval --policy FILE.h5` and
// `--checkpoint`, the trainer's evaluation and the skill executor: every path runs a trained
// policy through this one runtime controller. Header-only; no envs/, no MuJoCo.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "policies/controller.h"
#include "policies/policy.h"

namespace sa::policies {

/// Deterministic (mean) action of a shared immutable Policy with this controller's own
/// workspace. Act allocates nothing; Clone shares the weights and brings a new workspace.
/// A policy file and the checkpoint it was exported from (ppo::ToPolicyData) act bit for bit
/// alike, so `eval --policy` and `eval --checkpoint` give the same metrics.
class PolicyController : public Controller {
 public:
  explicit PolicyController(std::shared_ptr<const Policy> policy)
      : policy_(std::move(policy)), ws_(*policy_) {}

  std::string name() const override { return "policy"; }
  void Act(const double* obs, double* action) override { policy_->Act(obs, ws_, action); }
  std::unique_ptr<Controller> Clone() const override {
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
