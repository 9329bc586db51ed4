#include "robots/robot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/config.h"

namespace sa::robots {

const char* JointKindName(JointKind kind) {
  switch (kind) {
    case JointKind::kRevolute:
      return "revolute";
    case JointKind::kContinuous:
      return "continuous";
    case JointKind::kPrismatic:
      return "prismatic";
  }
  return "?";
}

// Builds a Robot from a config reader; all validation happens here (load phase).
class RobotLoader {
 public:
  static std::shared_ptr<const Robot> Build(ConfigReader& r, const RobotOverrides& overrides) {
    std::shared_ptr<Robot> robot(new Robot());
    RobotLoader loader(r, robot.get());
    loader.ReadModel();
    loader.ReadFrames();
    loader.ReadPosture();
    loader.ReadJoints(overrides);
    loader.ReadIkOptions();
    loader.ReadExecution();
    r.Finish();
    loader.ComputeBasePose();
    return robot;
  }

 private:
  RobotLoader(ConfigReader& r, Robot* robot) : r_(r), robot_(robot) {}

  void ReadModel() {
    robot_->config_path_ = r_.file();
    robot_->name_ = r_.RequiredString("name");
    robot_->mjcf_path_ = ResolveRelative(r_.file(), r_.RequiredString("mjcf"));
    char error[1024] = "";
    robot_->model_ = mj_loadXML(robot_->mjcf_path_.c_str(), nullptr, error, sizeof(error));
    if (!robot_->model_)
      r_.Fail("mjcf", "cannot load MJCF '" + robot_->mjcf_path_ + "': " + error);
  }

  int Lookup(ConfigReader& c, const std::string& key, int type, const char* what,
             std::string* name_out) {
    *name_out = c.RequiredString(key);
    int id = mj_name2id(robot_->model_, type, name_out->c_str());
    if (id < 0)
      c.Fail(key, std::string("no ") + what + " named '" + *name_out + "' in " +
                      robot_->mjcf_path_);
    return id;
  }

  void ReadFrames() {
    const mjModel* m = robot_->model_;
    robot_->base_body_ = Lookup(r_, "base_body", mjOBJ_BODY, "body", &robot_->base_body_name_);
    robot_->tool_site_ = Lookup(r_, "tool_site", mjOBJ_SITE, "site", &robot_->tool_site_name_);
    if (r_.Has("ft_site"))
      robot_->ft_site_ = Lookup(r_, "ft_site", mjOBJ_SITE, "site", &robot_->ft_site_name_);
    else
      r_.String("ft_site", "");
    robot_->reference_qpos_.assign(m->qpos0, m->qpos0 + m->nq);
  }

  // `posture`: joint name -> position of the joints the IK does not move (e.g. a parked arm).
  // It lives in the config, not in an MJCF keyframe, so the robot's MJCF can be composed with a
  // scene (a keyframe's qpos length would no longer match the composed model).
  void ReadPosture() {
    ConfigReader c = r_.Child("posture");
    const mjModel* m = robot_->model_;
    if (!c.node().IsDefined() || c.node().IsNull()) return;
    if (!c.node().IsMap()) r_.Fail("posture", "expected a mapping joint name -> position");
    for (const auto& kv : c.node()) {
      const std::string name = KeyName(c.file(), kv.first, c.path());
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j < 0) c.Fail(name, "no joint named '" + name + "' in " + robot_->mjcf_path_);
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
        c.Fail(name, "joint '" + name + "' must be a hinge or slide joint");
      const bool limited = m->jnt_limited[j];
      const double lo = limited ? m->jnt_range[2 * j] : -std::numeric_limits<double>::infinity();
      const double hi = limited ? m->jnt_range[2 * j + 1] : std::numeric_limits<double>::infinity();
      robot_->reference_qpos_[m->jnt_qposadr[j]] = c.Double(name, 0.0, lo, hi);
      robot_->posture_[name] = robot_->reference_qpos_[m->jnt_qposadr[j]];
    }
  }

  // The executor's settings of this robot (robots/robot.h ExecutionSettings).
  void ReadExecution() {
    ExecutionSettings& e = robot_->execution_;
    ConfigReader w = r_.Child("workspace");
    const std::vector<double> p = w.Doubles("position", {e.workspace_position.x(),
                                                          e.workspace_position.y(),
                                                          e.workspace_position.z()}, 3);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p[i])) w.Fail("position", "must be finite");
      e.workspace_position[i] = p[i];
    }
    e.workspace_yaw_rad = w.Double("yaw_deg", 0.0, -180.0, 180.0) * M_PI / 180.0;
    ConfigReader h = r_.Child("hand_coupling");
    e.coupling_stiffness_n_per_m = h.Double("stiffness_n_per_m", e.coupling_stiffness_n_per_m, 1.0, 1e7);
    e.coupling_damping_ratio_s = h.Double("damping_ratio_s", e.coupling_damping_ratio_s, 0.0, 1.0);
    e.arm_stiffness_n_per_m = h.Double("arm_stiffness_n_per_m", e.arm_stiffness_n_per_m, 0.0, 1e9);
    if (e.arm_stiffness_n_per_m > 0 && e.arm_stiffness_n_per_m <= e.coupling_stiffness_n_per_m)
      h.Fail("arm_stiffness_n_per_m", "must exceed stiffness_n_per_m (the arm is in series)");
    e.coupling_wrist_stiffness_nm_per_rad =
        h.Double("wrist_stiffness_nm_per_rad", e.coupling_wrist_stiffness_nm_per_rad, 0.01, 1e7);
    ConfigReader pd = r_.Child("joint_pd");
    e.pd_gain_scale = pd.Double("gain_scale", e.pd_gain_scale, 1e-3, 1e4);
    e.pd_damping_scale = pd.Double("damping_scale", std::sqrt(e.pd_gain_scale), 1e-3, 1e4);
    e.timestep_s = pd.Double("timestep_s", 0.0, 0.0, 0.01);
  }

  bool MovesTool(int joint_id) const {
    const mjModel* m = robot_->model_;
    for (int b = m->site_bodyid[robot_->tool_site_]; b > 0; b = m->body_parentid[b])
      if (b == m->jnt_bodyid[joint_id]) return true;
    return false;
  }

  IkJoint ReadJoint(ConfigReader& c) {
    const mjModel* m = robot_->model_;
    IkJoint j;
    j.joint_id = Lookup(c, "name", mjOBJ_JOINT, "joint", &j.name);
    const int type = m->jnt_type[j.joint_id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
      c.Fail("name", "joint '" + j.name + "' must be a hinge or slide joint");
    if (!MovesTool(j.joint_id))
      c.Fail("name", "joint '" + j.name + "' does not move the tool site '" +
                         robot_->tool_site_name_ + "'");
    const bool limited = m->jnt_limited[j.joint_id];
    j.kind = type == mjJNT_SLIDE ? JointKind::kPrismatic
                                 : (limited ? JointKind::kRevolute : JointKind::kContinuous);
    const double inf = std::numeric_limits<double>::infinity();
    j.lower = limited ? m->jnt_range[2 * j.joint_id] : -inf;
    j.upper = limited ? m->jnt_range[2 * j.joint_id + 1] : inf;
    j.qpos_adr = m->jnt_qposadr[j.joint_id];
    if (!c.Has("max_velocity")) c.Fail("max_velocity", "required");
    j.max_velocity = c.PositiveDouble("max_velocity", 1.0);
    j.home = c.Double("home", robot_->reference_qpos_[j.qpos_adr]);
    if (j.home < j.lower || j.home > j.upper)
      c.Fail("home", "outside the joint's range [" + std::to_string(j.lower) + ", " +
                         std::to_string(j.upper) + "]");
    j.posture_weight = c.Double("posture_weight", 1.0, 0.0, 1e3);
    for (int a = 0; a < m->nu; ++a)
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j.joint_id) {
        j.actuator_id = a;
        break;
      }
    return j;
  }

  void ReadJoints(const RobotOverrides& overrides) {
    const size_t n = r_.SequenceSize("joints");
    if (n == 0) r_.Fail("joints", "required: the ordered joints the IK may move");
    std::vector<IkJoint> all;
    std::vector<bool> locked;
    for (size_t i = 0; i < n; ++i) {
      ConfigReader c = r_.ChildAt("joints", i);
      IkJoint j = ReadJoint(c);
      for (const IkJoint& other : all)
        if (other.joint_id == j.joint_id) c.Fail("name", "joint '" + j.name + "' listed twice");
      locked.push_back(c.Bool("locked", false));
      all.push_back(std::move(j));
    }
    ApplyOverrides(overrides, all, &locked);
    for (size_t i = 0; i < all.size(); ++i) {
      robot_->reference_qpos_[all[i].qpos_adr] = all[i].home;
      (locked[i] ? robot_->locked_ : robot_->joints_).push_back(all[i]);
    }
    if (robot_->joints_.empty()) r_.Fail("joints", "every joint is locked");
    if (robot_->dof() > Robot::kMaxDof)
      r_.Fail("joints", "at most " + std::to_string(Robot::kMaxDof) + " IK joints");
    robot_->home_.resize(robot_->dof());
    for (int i = 0; i < robot_->dof(); ++i) robot_->home_[i] = robot_->joints_[i].home;
  }

  void ApplyOverrides(const RobotOverrides& o, const std::vector<IkJoint>& all,
                      std::vector<bool>* locked) {
    auto apply = [&](const std::vector<std::string>& names, bool value, const char* flag) {
      for (const std::string& name : names) {
        auto it = std::find_if(all.begin(), all.end(), [&](auto& j) { return j.name == name; });
        if (it == all.end())
          throw InputError(r_.file() + ": " + flag + " " + name +
                           ": no such joint in the config's 'joints'");
        (*locked)[it - all.begin()] = value;
      }
    };
    apply(o.lock, true, "lock");
    apply(o.unlock, false, "unlock");
  }

  void ReadIkOptions() {
    ConfigReader c = r_.Child("ik");
    IkOptions& o = robot_->ik_options_;
    o.max_iterations = c.Int32("max_iterations", o.max_iterations, 1, 100000);
    o.restarts = c.Int32("restarts", o.restarts, 0, 100000);
    o.tracking_iterations = c.Int32("tracking_iterations", o.tracking_iterations, 1, 100000);
    o.pos_tolerance_m = c.Double("pos_tolerance_m", o.pos_tolerance_m, 1e-12, 1.0);
    o.rot_tolerance_rad = c.Double("rot_tolerance_rad", o.rot_tolerance_rad, 1e-12, 1.0);
    o.rotation_scale_m = c.Double("rotation_scale_m", o.rotation_scale_m, 1e-6, 10.0);
    o.damping = c.Double("damping", o.damping, 0.0, 1.0);
    o.error_damping = c.Double("error_damping", o.error_damping, 0.0, 1e3);
    o.max_step_rad = c.Double("max_step_rad", o.max_step_rad, 1e-6, 3.2);
    o.max_step_m = c.Double("max_step_m", o.max_step_m, 1e-6, 1.0);
    o.posture_gain = c.Double("posture_gain", o.posture_gain, 0.0, 1.0);
    o.posture_min_error_m = c.Double("posture_min_error_m", o.posture_min_error_m, 0.0, 1.0);
    o.limit_weight = c.Double("limit_weight", o.limit_weight, 0.0, 1e6);
    o.limit_gain = c.Double("limit_gain", o.limit_gain, 0.0, 1.0);
    o.unreachable_pos_m = c.Double("unreachable_pos_m", o.unreachable_pos_m, 0.0, 10.0);
    o.unreachable_rot_rad = c.Double("unreachable_rot_rad", o.unreachable_rot_rad, 0.0, 4.0);
    o.seed = static_cast<uint64_t>(c.Int("seed", static_cast<int64_t>(o.seed), 0));
  }

  void ComputeBasePose() {
    MjDataPtr d = robot_->MakeData();
    const int b = robot_->base_body_;
    robot_->base_pose_.pos = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    robot_->base_pose_.quat = Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1],
                                                 d->xquat[4 * b + 2], d->xquat[4 * b + 3])
                                  .normalized();
  }

  ConfigReader& r_;
  Robot* robot_;
};

std::shared_ptr<const Robot> Robot::Load(const std::string& config_path,
                                         const RobotOverrides& overrides) {
  ConfigReader r = ConfigReader::FromFile(config_path);
  return RobotLoader::Build(r, overrides);
}

std::shared_ptr<const Robot> Robot::FromYaml(const std::string& yaml,
                                             const std::string& config_name,
                                             const RobotOverrides& overrides) {
  ConfigReader r = ConfigReader::FromString(yaml, config_name);
  return RobotLoader::Build(r, overrides);
}

Robot::~Robot() {
  if (model_) mj_deleteModel(model_);
}

MjDataPtr Robot::MakeData() const {
  MjDataPtr d(mj_makeData(model_));
  SetQ(home_, d.get());
  mj_forward(model_, d.get());
  return d;
}

void Robot::SetQ(const Eigen::Ref<const Eigen::VectorXd>& q, mjData* d) const {
  std::copy(reference_qpos_.begin(), reference_qpos_.end(), d->qpos);
  WriteQ(q, d);
}

void Robot::WriteQ(const Eigen::Ref<const Eigen::VectorXd>& q, mjData* d) const {
  for (int i = 0; i < dof(); ++i) d->qpos[joints_[i].qpos_adr] = q[i];
}

void Robot::ReadQ(const mjData* d, Eigen::Ref<Eigen::VectorXd> q) const {
  for (int i = 0; i < dof(); ++i) q[i] = d->qpos[joints_[i].qpos_adr];
}

void Robot::SetTargets(const Eigen::Ref<const Eigen::VectorXd>& q, mjData* d) const {
  for (int i = 0; i < dof(); ++i)
    if (joints_[i].actuator_id >= 0) d->ctrl[joints_[i].actuator_id] = q[i];
}

Pose Robot::ToolPose(const Eigen::Ref<const Eigen::VectorXd>& q, mjData* d) const {
  SetQ(q, d);
  mj_kinematics(model_, d);
  return ToolPoseFrom(d);
}

Pose Robot::ToolPoseFrom(const mjData* d) const {
  const int s = tool_site_;
  Pose p;
  p.pos = Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
  mjtNum quat[4];
  mju_mat2Quat(quat, d->site_xmat + 9 * s);
  p.quat = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized();
  return p;
}

bool Robot::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) return false;
    if (q[i] < joints_[i].lower - tol || q[i] > joints_[i].upper + tol) return false;
  }
  return true;
}

void Robot::Clamp(Eigen::Ref<Eigen::VectorXd> q) const {
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) q[i] = joints_[i].home;
    q[i] = std::clamp(q[i], joints_[i].lower, joints_[i].upper);
  }
}

}  // namespace sa::robots
