// PR-PR (drawer / peg in channel, paper section 4.3 "Drawer-adjust"): the hand pushes a grasped
// peg along a prismatic constraint whose axis it knows only from the demonstration (with error).
// Observation: c_t (3), unit force (3), floor(|f|/f_step) (1).
// Action: dc (3) [+ lateral yield (3) unless direction_only]; c_{t+1} = normalize(c_t + dc),
// the hand steps step_m along c_{t+1} plus the yield projected orthogonal to c_{t+1}.
// Reward -|f|; fixed-length episodes. Also used for RV-RV (door), which adds the rotation.
#pragma once

#include "envs/contact_env.h"

namespace sa::envs {

/// The direction-correcting action shared by PR-PR and RV-RV: decodes a normalised action into
/// the new direction and the lateral yield displacement.
struct DirectionAction {
  bool direction_only = false;
  double dc_max = 0.05;
  double yield_max_m = 0.005;
  int dim() const { return direction_only ? 3 : 6; }
  /// c_new = normalize(c + dc); yield_m orthogonal to c_new, norm clamped to max_norm_m.
  void Apply(const double* a, const Vec3& c, double max_norm_m, Vec3* c_new, Vec3* yield_m) const;
};

class PrPrEnv : public ContactEnv {
 public:
  PrPrEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);
  void Reset(uint64_t episode_seed, double* obs) override;
  StepResult Step(const double* action, double* obs) override;

 private:
  void Observe(const Vec3& f, double* obs) const;

  DirectionAction action_;
  int channel_body_;
  int walls_[4];
  int stop_;
  int pegs_[2];
  Vec3 axis_, t_axis_, u_axis_;  // true constraint frame (S, T, U)
  Vec3 c_;                       // direction estimate
  Vec3 p_cmd_, p_start_;
  Quat q_cmd_;
  double commanded_travel_ = 0;
};

}  // namespace sa::envs
