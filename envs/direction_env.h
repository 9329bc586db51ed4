// The direction-correcting skills PR-PR and RV-RV share their observation, action and step
// (paper section 4.3: "the training of RV-RV is the same as that of PR-PR"):
// observation c_t (3), unit force (3), floor(|f|/f_step) (1); action dc (3) [+ lateral yield (3)
// unless direction_only]; c_{t+1} = normalize(c_t + dc), the hand steps step_m along c_{t+1} plus
// the yield projected orthogonal to c_{t+1} (skills/agent.h); reward -|f|.
#pragma once

#include "envs/contact_env.h"

namespace sa::envs {

class DirectionEnv : public ContactEnv {
 protected:
  using ContactEnv::ContactEnv;

  /// Starts the agent at the commanded hand pose with the demonstrated direction c_0 and writes
  /// the first observation.
  void BeginAgent(const Vec3& p_cmd, const Quat& q_cmd, const Vec3& c0, double* obs);
  /// Moves one control step along the corrected estimate (RV-RV: the hand turns with it).
  /// Returns the step-mean force on the hand and the step length along c.
  Vec3 MoveAlongEstimate(const double* action, double* step_len);
  /// |a_yield| of the last MoveAlongEstimate's action (clipped to [-1, 1]; 0 if direction-only).
  double last_yield_action_ = 0;
  /// Reward -|f|, the safety stop, termination at the goal (if `terminate_on_goal`) or the
  /// time-out, the episode's success; then the next observation.
  StepResult FinishStep(const Vec3& f, const Vec3& dir_true, bool goal, bool terminate_on_goal,
                        double* obs);
};

}  // namespace sa::envs
