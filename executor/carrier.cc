#include "executor/carrier.h"

#include <algorithm>
#include <cmath>

#include "common/config.h"
#include "physics/compliance.h"

namespace sa::executor {

Carrier::Carrier(std::shared_ptr<const World> world, double control_period_s)
    : world_(std::move(world)),
      m_(mj_copyModel(nullptr, world_->model())),
      d_(mj_makeData(m_)),
      ik_(world_->robot_ptr()) {
  substeps_ = std::max(1, static_cast<int>(std::lround(control_period_s / m_->opt.timestep)));
  const int n = world_->robot().dof();
  q_target_ = world_->robot().home();
  q_prev_ = q_target_;
  q_interp_.resize(n);
  ik_result_.q.resize(n);
  ik_rule_ = HandIkRuleFor(world_->robot());
}

Carrier::~Carrier() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void Carrier::Reset(const Pose& scene_pose, double settle_s) {
  const mjModel* base = world_->model();
  // Per-trial state of the model copy: scene pose, welds, constraint parameters.
  std::copy(base->eq_active, base->eq_active + base->neq, m_->eq_active);
  std::copy(base->eq_data, base->eq_data + mjNEQDATA * base->neq, m_->eq_data);
  std::copy(base->eq_solref, base->eq_solref + mjNREF * base->neq, m_->eq_solref);
  std::copy(base->eq_solimp, base->eq_solimp + mjNIMP * base->neq, m_->eq_solimp);
  std::copy(base->geom_solref, base->geom_solref + mjNREF * base->ngeom, m_->geom_solref);
  std::copy(base->geom_solimp, base->geom_solimp + mjNIMP * base->ngeom, m_->geom_solimp);
  std::copy(base->geom_friction, base->geom_friction + 3 * base->ngeom, m_->geom_friction);
  std::copy(base->jnt_solref, base->jnt_solref + mjNREF * base->njnt, m_->jnt_solref);
  std::copy(base->jnt_solimp, base->jnt_solimp + mjNIMP * base->njnt, m_->jnt_solimp);
  world_->PlaceScene(m_, scene_pose);
  // The IK's restart generator restarts with the trial: results depend on the trial alone,
  // not on which trials this thread ran before.
  ik_.Reseed(world_->robot().ik_options().seed);
  mj_resetData(m_, d_);
  d_->xfrc_applied[6 * world_->hand_body() + 2] = world_->hand_lift_n();
  std::copy(world_->qpos_home().begin(), world_->qpos_home().end(), d_->qpos);
  q_target_ = world_->robot().home();
  q_prev_ = q_target_;
  ik_counts_ = IkCounts();
  ik_rule_ = HandIkRuleFor(world_->robot());
  std::copy(world_->ctrl_home().begin(), world_->ctrl_home().end(), d_->ctrl);
  mj_forward(m_, d_);
  // The commanded hand pose is the tool site's pose at the joint targets (the hand itself hangs
  // a little below it under gravity: m g / K = 2.4 mm).
  target_ = ik_.ToolPose(q_target_);
  Hold(static_cast<int>(std::lround(settle_s / control_period_s())));
}

void Carrier::PhysicsStep(const Eigen::VectorXd& q_cmd) {
  const auto& joints = world_->ik_joints();
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].actuator >= 0) d_->ctrl[joints[i].actuator] = q_cmd[static_cast<int>(i)];
  mj_step1(m_, d_);
  // Feed-forward gravity (and Coriolis) compensation of the robot's own dofs only.
  for (int dof : world_->robot_dofs()) d_->qfrc_applied[dof] = d_->qfrc_bias[dof];
  mj_step2(m_, d_);
  if (hook_) hook_(m_, d_);
}

Vec3 Carrier::ToolForceWorld() const {
  // The sensor reads the tool's interaction with the hand in the site frame; the wrench the world
  // exerts on the tool is minus that (with gravity: plus the tool's weight, removed by the skill's
  // bias, paper section 4.3).
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r(d_->site_xmat + 9 * world_->ft_site());
  return -(r * Eigen::Map<const Vec3>(d_->sensordata + world_->ft_force_adr()));
}

Vec3 Carrier::ToolTorqueWorld() const {
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r(d_->site_xmat + 9 * world_->ft_site());
  return -(r * Eigen::Map<const Vec3>(d_->sensordata + world_->ft_torque_adr()));
}

CarryStatus Carrier::Step(const Pose& hand_target, Vec3* f_world, Vec3* tau_world) {
  const robots::Robot& robot = world_->robot();
  const double dt = control_period_s();
  ++ik_counts_.tracking_solves;
  // The step rule of executor/hand_ik.h (the plan checks a task's poses with the same rule).
  const HandStep step = SolveHandStep(ik_, ik_rule_, hand_target, q_target_, dt, &ik_result_,
                                      &ik_result_);
  const bool ok = step != HandStep::kUnreachable;
  if (step == HandStep::kTracked && ik_result_.status != robots::IkStatus::kConverged)
    ++ik_counts_.inexact;  // within a millimetre: keep tracking on this branch
  if (step != HandStep::kTracked) ++ik_counts_.global_resolves;
  if (!ok) ++ik_counts_.unreachable;
  q_prev_ = q_target_;
  if (ok) {
    q_target_ = ik_result_.q;
    robot.Clamp(q_target_);  // IK guarantees the limits; this keeps the guarantee explicit
    target_ = hand_target;
    ik_counts_.max_pos_err_m = std::max(ik_counts_.max_pos_err_m, ik_result_.pos_err_m);
  }
  Interpolate(f_world, tau_world);
  return ok ? CarryStatus::kOk : CarryStatus::kUnreachable;
}

void Carrier::StepJoints(const Eigen::VectorXd& q, Vec3* f_world, Vec3* tau_world) {
  q_prev_ = q_target_;
  q_target_ = q;
  world_->robot().Clamp(q_target_);
  target_ = ik_.ToolPose(q_target_);
  Interpolate(f_world, tau_world);
}

bool Carrier::SolveGlobal(const Pose& hand_target, Eigen::VectorXd* q) {
  ik_.Solve(hand_target, q_target_, &ik_result_);
  *q = ik_result_.q;
  return ik_result_.status == robots::IkStatus::kConverged;
}

int Carrier::JointMoveSteps(const Eigen::VectorXd& q, double fraction) const {
  const auto& joints = world_->robot().joints();
  double steps = 1;
  for (size_t i = 0; i < joints.size(); ++i)
    steps = std::max(steps, std::fabs(q[static_cast<int>(i)] - q_target_[static_cast<int>(i)]) /
                                (fraction * joints[i].max_velocity * control_period_s()));
  return static_cast<int>(std::ceil(steps));
}

void Carrier::Interpolate(Vec3* f_world, Vec3* tau_world) {
  // Joint targets interpolated over the substeps, as the training envs interpolate the mocap.
  Vec3 f_sum = Vec3::Zero(), tau_sum = Vec3::Zero();
  for (int k = 1; k <= substeps_; ++k) {
    const double alpha = static_cast<double>(k) / substeps_;
    q_interp_ = q_prev_ + alpha * (q_target_ - q_prev_);
    PhysicsStep(q_interp_);
    f_sum += ToolForceWorld();
    if (tau_world) tau_sum += ToolTorqueWorld();
  }
  if (f_world) *f_world = f_sum / substeps_;
  if (tau_world) *tau_world = tau_sum / substeps_;
}

void Carrier::Hold(int steps, Vec3* f_world) {
  Vec3 f_sum = Vec3::Zero();
  for (int s = 0; s < steps; ++s)
    for (int k = 0; k < substeps_; ++k) {
      PhysicsStep(q_target_);
      f_sum += ToolForceWorld();
    }
  if (f_world) *f_world = steps > 0 ? Vec3(f_sum / (steps * substeps_)) : ToolForceWorld();
}

Pose Carrier::ToolPose() const {
  const int b = world_->tool_body();
  Pose p;
  p.pos = Vec3(d_->xpos[3 * b], d_->xpos[3 * b + 1], d_->xpos[3 * b + 2]);
  p.quat = Quat(d_->xquat[4 * b], d_->xquat[4 * b + 1], d_->xquat[4 * b + 2], d_->xquat[4 * b + 3])
               .normalized();
  return p;
}

void Carrier::Attach(const std::string& object) {
  const int eq = world_->attach_eq(object);
  if (eq < 0) throw InputError("object '" + object + "' was not declared attachable");
  // relpose = the object (body2) in the tool's (body1) frame, now: attaching exerts no force.
  const int b1 = world_->tool_body(), b2 = m_->eq_obj2id[eq];
  const Quat q1(d_->xquat[4 * b1], d_->xquat[4 * b1 + 1], d_->xquat[4 * b1 + 2], d_->xquat[4 * b1 + 3]);
  const Quat q2(d_->xquat[4 * b2], d_->xquat[4 * b2 + 1], d_->xquat[4 * b2 + 2], d_->xquat[4 * b2 + 3]);
  const Vec3 p1(d_->xpos[3 * b1], d_->xpos[3 * b1 + 1], d_->xpos[3 * b1 + 2]);
  const Vec3 p2(d_->xpos[3 * b2], d_->xpos[3 * b2 + 1], d_->xpos[3 * b2 + 2]);
  const Vec3 rel_p = q1.conjugate() * (p2 - p1);
  const Quat rel_q = (q1.conjugate() * q2).normalized();
  mjtNum* data = m_->eq_data + mjNEQDATA * eq;
  for (int i = 0; i < 3; ++i) data[i] = 0;
  for (int i = 0; i < 3; ++i) data[3 + i] = rel_p[i];
  data[6] = rel_q.w();
  data[7] = rel_q.x();
  data[8] = rel_q.y();
  data[9] = rel_q.z();
  m_->eq_active[eq] = 1;
}

void Carrier::Release(const std::string& object) {
  const int eq = world_->attach_eq(object);
  if (eq >= 0) m_->eq_active[eq] = 0;
}

void Carrier::SetCoupling(double k, double ratio, double rot_k) {
  // A soft wrist turns the hand with the grasped object whatever the flange does: the step rule
  // follows larger orientation misses and weighs orientation less (executor/hand_ik.h).
  ik_rule_ = HandIkRuleFor(world_->robot(), rot_k);
  // Damping as trained (C = ratio x K); the weld stiffer by the arm's compliance in series.
  physics::SetWeld(m_, world_->grip_eq(), world_->robot().execution().CouplingWeldStiffness(k),
                   k * ratio, kCouplingImpedance, rot_k);
}

bool Carrier::Below(int b, int root) const {
  for (; b > 0; b = m_->body_parentid[b])
    if (b == root) return true;
  return false;
}

void Carrier::RestoreSceneContacts() {
  const mjModel* base = world_->model();
  for (int g = 0; g < m_->ngeom; ++g) {
    if (!(m_->geom_contype[g] & 2) || !InScene(m_->geom_bodyid[g])) continue;
    std::copy(base->geom_solref + mjNREF * g, base->geom_solref + mjNREF * (g + 1),
              m_->geom_solref + mjNREF * g);
    std::copy(base->geom_solimp + mjNIMP * g, base->geom_solimp + mjNIMP * (g + 1),
              m_->geom_solimp + mjNIMP * g);
    std::copy(base->geom_friction + 3 * g, base->geom_friction + 3 * (g + 1),
              m_->geom_friction + 3 * g);
  }
}

void Carrier::SetContacts(double k, double ratio, double friction) {
  for (int g = 0; g < m_->ngeom; ++g) {
    if (!(m_->geom_contype[g] & 2) || !InScene(m_->geom_bodyid[g])) continue;
    physics::SetGeomContact(m_, g, world_->tool_body(), k, k * ratio, kImpedance, friction);
  }
  // Attach welds (rotational stiffness k/4, as training RV-RV's grasp weld).
  for (int eq = 0; eq < m_->neq; ++eq)
    if (eq != world_->grip_eq() && m_->eq_type[eq] == mjEQ_WELD)
      physics::SetWeld(m_, eq, k, k * ratio, kImpedance, k / 4);
  for (int j = 0; j < m_->njnt; ++j) {
    if (!m_->jnt_limited[j] || m_->jnt_type[j] != mjJNT_SLIDE) continue;
    if (InScene(m_->jnt_bodyid[j])) physics::SetJointLimit(m_, j, k, k * ratio, kImpedance);
  }
}

}  // namespace sa::executor
