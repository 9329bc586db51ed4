// Kinematic facts of Fetch and NEXTAGE OPEN copied from data/robots/*_kinematics.yaml (URDF
// joint origins, axes, limits, link masses), used by the tests to check the MJCF models and to
// compute forward kinematics independently of MuJoCo.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

namespace sa::robots::facts {

inline constexpr double kInf = INFINITY;

struct Joint {
  std::string name;
  char type;  // 'r' revolute, 'c' continuous, 'p' prismatic
  std::string child;
  Eigen::Vector3d xyz;
  Eigen::Vector3d rpy;
  Eigen::Vector3d axis;
  double lower, upper;
  double child_mass;
};

// fetch.urdf (every moving joint of the MJCF).
inline std::vector<Joint> FetchJoints() {
  return {
      {"r_wheel_joint", 'c', "r_wheel_link", {0.0012914, -0.18738, 0.055325}, {0, 0, 0}, {0, 1, 0}, -kInf, kInf, 4.3542},
      {"l_wheel_joint", 'c', "l_wheel_link", {0.0012914, 0.18738, 0.055325}, {0, 0, 0}, {0, 1, 0}, -kInf, kInf, 4.3542},
      {"torso_lift_joint", 'p', "torso_lift_link", {-0.086875, 0, 0.37743}, {0, 0, 0}, {0, 0, 1}, 0, 0.38615, 10.7796},
      {"head_pan_joint", 'r', "head_pan_link", {0.053125, 0, 0.603001417713939}, {0, 0, 0}, {0, 0, 1}, -1.57, 1.57, 2.2556},
      {"head_tilt_joint", 'r', "head_tilt_link", {0.14253, 0, 0.057999}, {0, 0, 0}, {0, 1, 0}, -0.76, 1.45, 0.9087},
      {"shoulder_pan_joint", 'r', "shoulder_pan_link", {0.119525, 0, 0.34858}, {0, 0, 0}, {0, 0, 1}, -1.6056, 1.6056, 2.5587},
      {"shoulder_lift_joint", 'r', "shoulder_lift_link", {0.117, 0, 0.0599999999999999}, {0, 0, 0}, {0, 1, 0}, -1.221, 1.518, 2.6615},
      {"upperarm_roll_joint", 'c', "upperarm_roll_link", {0.219, 0, 0}, {0, 0, 0}, {1, 0, 0}, -kInf, kInf, 2.3311},
      {"elbow_flex_joint", 'r', "elbow_flex_link", {0.133, 0, 0}, {0, 0, 0}, {0, 1, 0}, -2.251, 2.251, 2.1299},
      {"forearm_roll_joint", 'c', "forearm_roll_link", {0.197, 0, 0}, {0, 0, 0}, {1, 0, 0}, -kInf, kInf, 1.6563},
      {"wrist_flex_joint", 'r', "wrist_flex_link", {0.1245, 0, 0}, {0, 0, 0}, {0, 1, 0}, -2.16, 2.16, 1.725},
      {"wrist_roll_joint", 'c', "wrist_roll_link", {0.1385, 0, 0}, {0, 0, 0}, {1, 0, 0}, -kInf, kInf, 0.1354},
      {"r_gripper_finger_joint", 'p', "r_gripper_finger_link", {0, 0.015425, 0}, {0, 0, 0}, {0, 1, 0}, 0.0, 0.05, 0.0798},
      {"l_gripper_finger_joint", 'p', "l_gripper_finger_link", {0, -0.015425, 0}, {0, 0, 0}, {0, -1, 0}, 0.0, 0.05, 0.0798},
  };
}

// NextageOpen.urdf (all 15 joints).
inline std::vector<Joint> NextageJoints() {
  const double r = 0.261799;
  return {
      {"CHEST_JOINT0", 'r', "CHEST_JOINT0_Link", {0, 0, 0}, {0, 0, 0}, {0, 0, 1}, -2.84489, 2.84489, 3.0},
      {"HEAD_JOINT0", 'r', "HEAD_JOINT0_Link", {0, 0, 0.5695}, {0, 0, 0}, {0, 0, 1}, -1.22173, 1.22173, 0.317929},
      {"HEAD_JOINT1", 'r', "HEAD_JOINT1_Link", {0, 0, 0}, {0, 0, 0}, {0, 1, 0}, -0.349066, 1.22173, 0.0808593},
      {"RARM_JOINT0", 'r', "RARM_JOINT0_Link", {0, -0.145, 0.370296}, {r, 0, 0}, {0, 0, 1}, -1.53589, 1.53589, 1.32626},
      {"RARM_JOINT1", 'r', "RARM_JOINT1_Link", {0, 0, 0}, {0, 0, 0}, {0, 1, 0}, -2.44346, 1.0472, 1.14898},
      {"RARM_JOINT2", 'r', "RARM_JOINT2_Link", {0, -0.095, -0.25}, {0, 0, 0}, {0, 1, 0}, -2.75762, 0, 0.577518},
      {"RARM_JOINT3", 'r', "RARM_JOINT3_Link", {-0.03, 0, 0}, {0, 0, 0}, {0, 0, 1}, -2.87979, 1.8326, 0.457418},
      {"RARM_JOINT4", 'r', "RARM_JOINT4_Link", {0, 0, -0.235}, {0, 0, 0}, {0, 1, 0}, -1.74533, 1.74533, 0.418434},
      {"RARM_JOINT5", 'r', "RARM_JOINT5_Link", {-0.047, 0, -0.09}, {0, 0, 0}, {1, 0, 0}, -2.84489, 2.84489, 1.05156},
      {"LARM_JOINT0", 'r', "LARM_JOINT0_Link", {0, 0.145, 0.370296}, {-r, 0, 0}, {0, 0, 1}, -1.53589, 1.53589, 1.32626},
      {"LARM_JOINT1", 'r', "LARM_JOINT1_Link", {0, 0, 0}, {0, 0, 0}, {0, 1, 0}, -2.44346, 1.0472, 1.14898},
      {"LARM_JOINT2", 'r', "LARM_JOINT2_Link", {0, 0.095, -0.25}, {0, 0, 0}, {0, 1, 0}, -2.75762, 0, 0.577518},
      {"LARM_JOINT3", 'r', "LARM_JOINT3_Link", {-0.03, 0, 0}, {0, 0, 0}, {0, 0, 1}, -1.8326, 2.87979, 0.457418},
      {"LARM_JOINT4", 'r', "LARM_JOINT4_Link", {0, 0, -0.235}, {0, 0, 0}, {0, 1, 0}, -1.74533, 1.74533, 0.418434},
      {"LARM_JOINT5", 'r', "LARM_JOINT5_Link", {-0.047, 0, -0.09}, {0, 0, 0}, {1, 0, 0}, -2.84489, 2.84489, 1.05156},
  };
}

/// URDF rpy (fixed-axis X-Y-Z) as a rotation matrix: Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d Rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Forward kinematics of a serial chain of the joints above, URDF style:
/// T = prod(Origin_i * Motion_i(q_i)) * tool, in the frame of the first joint's parent.
inline Eigen::Isometry3d ChainFk(const std::vector<Joint>& chain, const std::vector<double>& q,
                                 const Eigen::Isometry3d& tool) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < chain.size(); ++i) {
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.translation() = chain[i].xyz;
    origin.linear() = Rpy(chain[i].rpy);
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (chain[i].type == 'p')
      motion.translation() = q[i] * chain[i].axis;
    else
      motion.linear() = Eigen::AngleAxisd(q[i], chain[i].axis.normalized()).toRotationMatrix();
    t = t * origin * motion;
  }
  return t * tool;
}

}  // namespace sa::robots::facts
