// The IK rule of one control step as the executor carries the hand (docs/executor.md, "IK"):
// track the new hand target from the current joint targets (no posture term, the joints'
// velocity reach per step); a miss within 1 mm / 0.01 rad (0.15 rad with a soft wrist) is
// followed; a larger miss is re-solved globally from the posture seed and taken only if it lies
// within twice the joints' velocity reach of the step; otherwise the step is refused. The
// carrier (executor/carrier.h) steps the robot with it and the plan (executor/plan.h) checks a
// task model's poses with it, so both decide reachability the same way.
#pragma once

#include <Eigen/Core>

#include <limits>

#include "robots/ik.h"
#include "robots/pose.h"
#include "robots/robot.h"

namespace sa::executor {

/// The settings of the step rule: the tracking solve's options and the miss it still follows.
struct HandIkRule {
  robots::IkOptions tracking;    ///< the robot's options without the posture term
  double inexact_pos_m = 1e-3;   ///< a tracking miss below this (and below inexact_rot_rad) ...
  double inexact_rot_rad = 0.01; ///< ... is followed on the same branch
};

/// The rule for a hand held through a wrist of `wrist_stiffness_nm_per_rad` (infinity: a rigid
/// wrist, the rule at the start of a trial). A soft wrist (below 100 N m/rad, RV-RV's 6.25) turns the hand with the
/// grasped object whatever the flange does: an orientation miss up to 0.15 rad is followed and
/// the tracking solve weighs orientation at a tenth, so position wins where both cannot hold.
HandIkRule HandIkRuleFor(const robots::Robot& robot,
                          double wrist_stiffness_nm_per_rad = std::numeric_limits<double>::infinity());

/// How a step's solve went.
enum class HandStep {
  kTracked,      ///< the tracking solve converged or missed within the rule's tolerance
  kResolved,     ///< tracking missed; the global re-solve is within the joints' reach
  kUnreachable,  ///< neither: the run refuses the step
};

/// One control step toward `target` (world) from joint targets `q` over `dt_s`. `tracked`
/// receives the tracking solve; `resolved` the global re-solve when one was needed (it may be
/// the same object as `tracked`: then only the last solve is kept). The accepted configuration
/// is tracked->q for kTracked and resolved->q for kResolved. Allocation-free once both results'
/// q have the robot's size. The solver's options are the robot's again on return.
HandStep SolveHandStep(robots::IkSolver& ik, const HandIkRule& rule, const robots::Pose& target,
                       const Eigen::VectorXd& q, double dt_s, robots::IkResult* tracked,
                       robots::IkResult* resolved);

}  // namespace sa::executor
