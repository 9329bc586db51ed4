// A controller maps an env's observation to its normalised action: the open-loop and classical
// baselines (envs/baselines.h) and trained policies (wrapped elsewhere) share this interface.
#pragma once

#include <memory>
#include <string>

#include "envs/env.h"

namespace sa::envs {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Called at the start of every episode (controllers with state, e.g. an integrator, reset it).
  virtual void Reset() {}
  /// obs: spec.obs_dim values; action: spec.act_dim values in [-1, 1].
  virtual void Act(const double* obs, double* action) = 0;
  /// An independent copy for another thread (shares immutable data such as weights).
  virtual std::unique_ptr<Controller> Clone() const = 0;
};

}  // namespace sa::envs
