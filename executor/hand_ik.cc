#include "executor/hand_ik.h"

#include <cmath>

namespace sa::executor {

namespace {
constexpr double kInexactPosM = 1e-3;
constexpr double kInexactRotRad = 0.01;
constexpr double kSoftWristNmPerRad = 100;
constexpr double kSoftWristRotRad = 0.15;
constexpr double kSoftWristRotationWeight = 0.1;
}  // namespace

HandIkRule HandIkRuleFor(const robots::Robot& robot, double wrist_stiffness_nm_per_rad) {
  HandIkRule rule;
  rule.tracking = robot.ik_options();
  // Tracking without the posture term: a redundant arm (e.g. with a torso lift) would otherwise
  // drift through its null space toward home at up to its velocity limits every step, shaking
  // the hand; the global solves keep it.
  rule.tracking.posture_gain = 0;
  rule.inexact_pos_m = kInexactPosM;
  const bool soft = wrist_stiffness_nm_per_rad < kSoftWristNmPerRad;
  // A soft wrist's orientation miss costs little torque: 6.25 N m/rad x 0.15 rad = 0.9 N m, 2 N
  // at a door handle 0.45 m out.
  rule.inexact_rot_rad = soft ? kSoftWristRotRad : kInexactRotRad;
  rule.tracking.rotation_scale_m =
      robot.ik_options().rotation_scale_m * (soft ? kSoftWristRotationWeight : 1.0);
  return rule;
}

HandStep SolveHandStep(robots::IkSolver& ik, const HandIkRule& rule, const robots::Pose& target,
                       const Eigen::VectorXd& q, double dt_s, robots::IkResult* tracked,
                       robots::IkResult* resolved) {
  const robots::Robot& robot = ik.robot();
  ik.set_options(rule.tracking);
  ik.Track(target, q, dt_s, tracked);
  ik.set_options(robot.ik_options());
  if (tracked->status == robots::IkStatus::kConverged) return HandStep::kTracked;
  if (tracked->pos_err_m < rule.inexact_pos_m && tracked->rot_err_rad < rule.inexact_rot_rad)
    return HandStep::kTracked;  // within a millimetre: keep tracking on this branch
  // Tracking can run onto the other elbow branch against the limits (robots/ik.h): re-solve
  // globally from the posture seed. The arm cannot jump, so the solution is taken only if it
  // lies within twice the joints' velocity reach of this step; else the step is refused.
  ik.Solve(target, robot.home(), resolved);
  bool ok = resolved->status == robots::IkStatus::kConverged;
  for (int i = 0; ok && i < robot.dof(); ++i)
    ok = std::fabs(resolved->q[i] - q[i]) <= 2 * robot.joints()[i].max_velocity * dt_s;
  return ok ? HandStep::kResolved : HandStep::kUnreachable;
}

}  // namespace sa::executor
