// The controllers every policy is compared with: open-loop (follow the demonstrated
// direction), classical admittance for PR-PR / RV-RV (turn c with the reaction force orthogonal to
// the motion and yield laterally in proportion to it; direction-only: turn c alone), and a PI force
// controller on d_n for PC1-PC1. They read the same observation and emit the same normalised
// action as a policy.
#pragma once

#include <memory>
#include <string>

#include "policies/controller.h"
#include "envs/env_config.h"

namespace sa::envs {

/// Names accepted by MakeBaseline: "open-loop", "classical", "direction-only".
std::unique_ptr<policies::Controller> MakeBaseline(const std::string& name,
                                                   const EnvConfig& cfg);

}  // namespace sa::envs
