// The direction-correcting skills PR-PR and RV-RV share their observation, action and step
// (paper section 4.3: "the training of RV-RV is the same as that of PR-PR"):
// observation c_t (3), unit force (3), floor(|f|/f_step) (1); action dc (3) [+ lateral yield (3)
// unless direction_only]; c_{t+1} = normalize(c_t + dc), the hand steps step_m along c_{t+1} plus
// the yield projected orthogonal to c_{t+1}; reward -|f|.
#pragma once

#include "envs/contact_env.h"

namespace sa::envs {

/// Decodes a normalised action into the new direction and the lateral yield displacement.
struct DirectionAction : DirectionConfig {
  /// c_new = normalize(c + dc); yield_m orthogonal to c_new, norm clamped to max_norm_m.
  void Apply(const double* a, const Vec3& c, double max_norm_m, Vec3* c_new, Vec3* yield_m) const;
};

class DirectionEnv : public ContactEnv {
 protected:
  DirectionEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);

  /// Moves one control step along the corrected estimate; with `turn_hand` the hand's
  /// orientation turns by the change of direction about the grasp centre (RV-RV). Returns the
  /// step-mean force on the hand and the step length along c.
  Vec3 MoveAlongEstimate(const double* action, bool turn_hand, double* step_len);
  /// Reward -|f|, the safety stop, termination at the goal (if `terminate_on_goal`) or the
  /// time-out, the episode's success; then the next observation.
  StepResult FinishStep(const Vec3& f, const Vec3& dir_true, bool goal, bool terminate_on_goal,
                        double* obs);
  void Observe(const Vec3& f, double* obs) const;

  DirectionAction action_;
  Vec3 c_;      // direction estimate c_t
  Vec3 p_cmd_;  // commanded hand (mocap) pose
  Quat q_cmd_;
};

}  // namespace sa::envs
