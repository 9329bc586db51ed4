// A controller maps an observation to its normalised action: the open-loop and classical
// baselines (envs/baselines.h) and trained policies (policies/policy_controller.h) share this
// interface, so the evaluation (envs/evaluate.h), the trainer's evaluation and the executor run
// them alike. Header-only and free of envs/ and MuJoCo.
#pragma once

#include <memory>
#include <string>

namespace sa::policies {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Called at the start of every episode (controllers with state, e.g. an integrator, reset it).
  virtual void Reset() {}
  /// obs: the observation (obs_dim values); action: act_dim values in [-1, 1].
  virtual void Act(const double* obs, double* action) = 0;
  /// An independent copy for another thread (shares immutable data such as weights).
  virtual std::unique_ptr<Controller> Clone() const = 0;
};

}  // namespace sa::policies
