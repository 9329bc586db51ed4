// Carrying the hand (paper section 4): each control step a world hand target -> IK tracking
// (robots/) -> joint targets interpolated over the physics substeps -> the robot's joint PD
// (MJCF gains x joint_pd.gain_scale) with feed-forward gravity compensation on the robot's dofs
// (MuJoCo 2.2.2 has no gravcomp: qfrc_applied = qfrc_bias between mj_step1 and mj_step2). The
// hand hangs from the flange through the compliant weld `grip`; the wrist F/T sensor inside the
// hand is read as the step mean of the wrench the world exerts on the tool, in the world frame
// (as the training envs read it).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "executor/hand_ik.h"
#include "executor/world.h"
#include "robots/ik.h"

namespace sa::executor {

/// IK bookkeeping of a trial.
struct IkCounts {
  int tracking_solves = 0;   ///< control steps tracked
  int inexact = 0;           ///< tracking missed the 1e-5 tolerance but within 1 mm / 0.01 rad
                             ///< (0.15 rad with a soft wrist)
  int global_resolves = 0;   ///< tracking missed: re-solved globally from the posture seed
  int unreachable = 0;       ///< no solution near the current posture (the step was refused)
  double max_pos_err_m = 0;  ///< largest position error of an accepted solution
};

/// How a control step went.
enum class CarryStatus { kOk, kUnreachable };

class Carrier {
 public:
  /// `control_period_s`: the skill agents' control period (training: 10 x 5 ms = 50 ms); the
  /// physics runs at the robot model's timestep.
  Carrier(std::shared_ptr<const World> world, double control_period_s);
  ~Carrier();
  Carrier(const Carrier&) = delete;
  Carrier& operator=(const Carrier&) = delete;

  /// Starts a trial: fresh model copy state, scene at `scene_pose`, robot at home, hand on the
  /// tool site, welds off, then `settle_s` at rest.
  void Reset(const Pose& scene_pose, double settle_s);

  /// One control step toward `hand_target` (world): IK for the tool site, PD + gravity
  /// compensation over the substeps. Writes the step-mean wrench on the tool (world frame).
  CarryStatus Step(const Pose& hand_target, Vec3* f_world, Vec3* tau_world);
  /// One control step toward joint targets `q` (IK order, clamped into the limits), the
  /// commanded hand pose becoming the tool site's pose at q.
  void StepJoints(const Eigen::VectorXd& q, Vec3* f_world, Vec3* tau_world);
  /// A global IK solve for `hand_target` seeded from the current joint targets (free-space
  /// motion planning in joint space); false if it did not converge.
  bool SolveGlobal(const Pose& hand_target, Eigen::VectorXd* q);
  /// Control steps a joint-space move from the current targets to q needs at `fraction` of
  /// every joint's velocity limit.
  int JointMoveSteps(const Eigen::VectorXd& q, double fraction) const;
  /// Holds the current joint targets for `steps` control steps.
  void Hold(int steps, Vec3* f_world = nullptr);

  /// The commanded hand pose (the last IK target).
  const Pose& hand_target() const { return target_; }
  /// Current pose of the hand's tool frame (world).
  Pose ToolPose() const;
  /// Attaches a declared object to the tool at its current relative pose / releases it.
  void Attach(const std::string& object);
  void Release(const std::string& object);
  /// The coupling weld's stiffness (translational N/m, damping C/K s, rotational N m/rad).
  void SetCoupling(double k_n_per_m, double damping_ratio_s, double rot_k_nm_per_rad);
  /// Contact spring-damper and friction of every collidable scene geom (per contact point), the
  /// grasp welds (the same stiffness, as RV-RV's training grasp; a 100 kN/m grasp made the
  /// hand-object chain ring at 1 ms: drawer classical 0.0, wipe policy 0.15 success) and the stop
  /// stiffness of limited scene slide joints.
  void SetContacts(double k_n_per_m, double damping_ratio_s, double friction);
  /// The scene's own contact parameters again (MuJoCo's near-critically damped default where the
  /// scene file sets none): a released object lands on them, not on the hand's lively spring.
  void RestoreSceneContacts();
  /// Whether body b is `root` or hangs below it.
  bool Below(int b, int root) const;
  /// Whether body b hangs below the scene's root body.
  bool InScene(int b) const { return Below(b, world_->scene_body()); }

  const IkCounts& ik_counts() const { return ik_counts_; }
  const Eigen::VectorXd& q_target() const { return q_target_; }
  mjModel* model() { return m_; }
  mjData* data() { return d_; }
  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_; }
  const World& world() const { return *world_; }
  double control_period_s() const { return substeps_ * m_->opt.timestep; }
  int substeps() const { return substeps_; }
  /// Called after every physics substep (recording), may be empty.
  void set_substep_hook(std::function<void(const mjModel*, const mjData*)> hook) {
    hook_ = std::move(hook);
  }

 private:
  void PhysicsStep(const Eigen::VectorXd& q_cmd);
  void Interpolate(Vec3* f_world, Vec3* tau_world);
  Vec3 ToolForceWorld() const;
  Vec3 ToolTorqueWorld() const;

  std::shared_ptr<const World> world_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  robots::IkSolver ik_;
  robots::IkResult ik_result_;
  HandIkRule ik_rule_;  // the step rule (a soft wrist follows larger orientation misses)
  int substeps_ = 1;
  Eigen::VectorXd q_target_, q_prev_, q_interp_;
  Pose target_;
  IkCounts ik_counts_;
  std::function<void(const mjModel*, const mjData*)> hook_;
};

}  // namespace sa::executor
