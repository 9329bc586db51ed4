// The MJCF models against the facts: joint names, types, axes, limits, origins and link masses,
// and forward kinematics at named poses computed independently from the facts' joint origins.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>


#include "common/rng.h"
#include "robots/robot.h"
#include "tests/robots/test_robots.h"
#include "tests/robots/robot_facts.h"

namespace sa::robots {
namespace {

using test::Source;

void CheckJointsMatchFacts(const mjModel* m, const std::vector<facts::Joint>& joints) {
  EXPECT_EQ(m->njnt, static_cast<int>(joints.size()));
  for (const facts::Joint& f : joints) {
    SCOPED_TRACE(f.name);
    const int j = mj_name2id(m, mjOBJ_JOINT, f.name.c_str());
    ASSERT_GE(j, 0);
    EXPECT_EQ(m->jnt_type[j], f.type == 'p' ? mjJNT_SLIDE : mjJNT_HINGE);
    const bool limited = f.type != 'c';
    EXPECT_EQ(m->jnt_limited[j] != 0, limited);
    if (limited) {
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], f.lower);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], f.upper);
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->jnt_axis[3 * j + k], f.axis[k], 1e-12);
    EXPECT_NEAR(m->jnt_pos[3 * j] + m->jnt_pos[3 * j + 1] + m->jnt_pos[3 * j + 2], 0, 1e-12);
    const int b = m->jnt_bodyid[j];
    EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_BODY, b)), f.child);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->body_pos[3 * b + k], f.xyz[k], 1e-12);
    const Eigen::Quaterniond q(m->body_quat[4 * b], m->body_quat[4 * b + 1],
                               m->body_quat[4 * b + 2], m->body_quat[4 * b + 3]);
    EXPECT_LT((q.toRotationMatrix() - facts::Rpy(f.rpy)).norm(), 1e-6);
    EXPECT_NEAR(m->body_mass[b], f.child_mass, 1e-9);
  }
}

TEST(RobotModel, FetchJointsMatchFacts) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  CheckJointsMatchFacts(robot->model(), facts::FetchJoints());
}

TEST(RobotModel, NextageJointsMatchFacts) {
  auto robot = Robot::Load(Source("configs/robots/nextage.yaml"));
  CheckJointsMatchFacts(robot->model(), facts::NextageJoints());
}

TEST(RobotModel, FingersAreCoupledAndSensorsExist) {
  auto fetch = Robot::Load(Source("configs/robots/fetch.yaml"));
  const mjModel* m = fetch->model();
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, "wrist_force"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, "wrist_torque"), 0);
  auto nextage = Robot::Load(Source("configs/robots/nextage.yaml"));
  EXPECT_GE(mj_name2id(nextage->model(), mjOBJ_SENSOR, "wrist_force"), 0);
  // Every IK joint is driven by a PD actuator.
  for (const auto& robot : {fetch, nextage})
    for (const IkJoint& j : robot->joints()) EXPECT_GE(j.actuator_id, 0) << j.name;
}

// The Fetch arm chain of the facts: torso, 7 arm joints, then gripper_axis (fixed, 0.16645) and
// the tool-frame convention (z = gripper x, y = gripper y): a +90 deg rotation about y.
std::vector<facts::Joint> FetchArmChain() {
  std::vector<facts::Joint> all = facts::FetchJoints(), chain;
  for (const char* n : {"torso_lift_joint", "shoulder_pan_joint", "shoulder_lift_joint",
                        "upperarm_roll_joint", "elbow_flex_joint", "forearm_roll_joint",
                        "wrist_flex_joint", "wrist_roll_joint"})
    for (const auto& j : all)
      if (j.name == n) chain.push_back(j);
  return chain;
}

Eigen::Isometry3d FetchTool() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.16645, 0, 0);
  t.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

void ExpectPoseNear(const Pose& p, const Eigen::Isometry3d& t, double tol) {
  EXPECT_LT((p.pos - t.translation()).norm(), tol) << p.pos.transpose() << " vs "
                                                    << t.translation().transpose();
  EXPECT_LT((p.quat.toRotationMatrix() - t.linear()).norm(), tol);
}

TEST(RobotFk, FetchNamedPosesMatchFacts) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  ASSERT_EQ(robot->dof(), 8);
  auto d = robot->MakeData();
  // Zero ("Fetch Home Pose"): gripper_link at (1.12810, 0, 0.78601) in base_link.
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  Pose p = robot->WorldToBase(robot->ToolPose(zero, d.get()));
  ExpectPoseNear(p, facts::ChainFk(FetchArmChain(), std::vector<double>(8, 0.0), FetchTool()),
                 1e-9);
  EXPECT_LT((p.pos - Eigen::Vector3d(1.12810, 0, 0.78601)).norm(), 1e-5);
  // Torso fully up: z 1.17216.
  zero[0] = 0.38615;
  EXPECT_NEAR(robot->WorldToBase(robot->ToolPose(zero, d.get())).pos.z(), 1.17216, 1e-5);
  // Tuck (tuck_arm.py): gripper_link at about (0.0504, -0.1276, 0.7873).
  const std::vector<double> tuck = {0.05, 1.32, 1.40, -0.2, 1.72, 0.0, 1.66, 0.0};
  p = robot->WorldToBase(robot->ToolPose(Eigen::Map<const Eigen::VectorXd>(tuck.data(), 8),
                                         d.get()));
  ExpectPoseNear(p, facts::ChainFk(FetchArmChain(), tuck, FetchTool()), 1e-9);
  EXPECT_LT((p.pos - Eigen::Vector3d(0.0504, -0.1276, 0.7873)).norm(), 2e-4);
}

TEST(RobotFk, FetchRandomPosesMatchIndependentChain) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  auto d = robot->MakeData();
  Rng rng(7);
  for (int s = 0; s < 50; ++s) {
    std::vector<double> q(8);
    for (int i = 0; i < 8; ++i) {
      const auto& j = robot->joints()[i];
      const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
      const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
      q[i] = rng.Uniform(lo, hi);
    }
    Pose p = robot->WorldToBase(
        robot->ToolPose(Eigen::Map<const Eigen::VectorXd>(q.data(), 8), d.get()));
    ExpectPoseNear(p, facts::ChainFk(FetchArmChain(), q, FetchTool()), 1e-9);
  }
}

// The Nextage right-arm chain from WAIST: CHEST_JOINT0, RARM_JOINT0..5.
std::vector<facts::Joint> NextageRightChain() {
  std::vector<facts::Joint> all = facts::NextageJoints(), chain;
  for (const auto& j : all)
    if (j.name == "CHEST_JOINT0" || j.name.rfind("RARM", 0) == 0) chain.push_back(j);
  return chain;
}

// Hand tip (-0.199, 0, 0) in J5 with z = -x of J5 (approach), y = J5 y: -90 deg about y.
Eigen::Isometry3d NextageTool() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(-0.199, 0, 0);
  t.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

TEST(RobotFk, NextageInitPoseMatchesFacts) {
  auto robot = Robot::Load(Source("configs/robots/nextage.yaml"));
  ASSERT_EQ(robot->dof(), 6);
  auto d = robot->MakeData();
  const std::vector<double> init = {-0.010471975511965976, 0.0, -1.7453292519943295,
                                    0.26529004630313807, 0.16406094968746698,
                                    0.05585053606381855};
  EXPECT_LT((robot->home() - Eigen::Map<const Eigen::VectorXd>(init.data(), 6)).norm(), 1e-15);
  Pose p = robot->WorldToBase(robot->ToolPose(robot->home(), d.get()));
  std::vector<double> chain_q = {0.0};
  chain_q.insert(chain_q.end(), init.begin(), init.end());
  ExpectPoseNear(p, facts::ChainFk(NextageRightChain(), chain_q, NextageTool()), 1e-9);
  // Facts (derived): J5 origin at (0.3256, -0.1824, 0.0676) in WAIST; the hand points down.
  const Eigen::Isometry3d j5 =
      facts::ChainFk(NextageRightChain(), chain_q, Eigen::Isometry3d::Identity());
  EXPECT_LT((j5.translation() - Eigen::Vector3d(0.3256, -0.1824, 0.0676)).norm(), 1e-4);
  const int ft = robot->ft_site();
  const Eigen::Vector3d ft_world(d->site_xpos[3 * ft], d->site_xpos[3 * ft + 1],
                                 d->site_xpos[3 * ft + 2]);
  EXPECT_LT((robot->WorldToBase(Pose{ft_world, Eigen::Quaterniond::Identity()}).pos -
             Eigen::Vector3d(0.3256, -0.1824, 0.0676))
                .norm(),
            1e-4);
  const Eigen::Vector3d approach = p.quat * Eigen::Vector3d::UnitZ();
  EXPECT_LT((approach - Eigen::Vector3d(0.002, 0, -1).normalized()).norm(), 2e-3);
  // WAIST stands 0.97 m above the floor.
  EXPECT_NEAR(robot->base_pose().pos.z(), 0.97, 1e-12);
}

TEST(RobotFk, NextageZeroPoseMatchesFacts) {
  auto robot = Robot::Load(Source("configs/robots/nextage.yaml"));
  auto d = robot->MakeData();
  Pose p = robot->WorldToBase(robot->ToolPose(Eigen::VectorXd::Zero(6), d.get()));
  ExpectPoseNear(p, facts::ChainFk(NextageRightChain(), std::vector<double>(7, 0.0), NextageTool()),
                 1e-9);
  const Eigen::Isometry3d j5 =
      facts::ChainFk(NextageRightChain(), std::vector<double>(7, 0.0), Eigen::Isometry3d::Identity());
  EXPECT_LT((j5.translation() - Eigen::Vector3d(-0.0770, -0.0879, -0.2097)).norm(), 1e-4);
  EXPECT_LT((p.quat * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-9);
}

}  // namespace
}  // namespace sa::robots
