// The UR5e model against Universal Robots' published DH table (data/robots/ur5e_kinematics.yaml):
// forward kinematics computed here from the table alone (no MuJoCo), compared with the MJCF's
// flange and tool sites through the config loader; masses, centres of mass, limits, torques.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "common/rng.h"
#include "robots/robot.h"
#include "tests/robots/test_robots.h"

namespace sa::robots {
namespace {

using test::Source;

// UR5e row of "DH Parameters for calculations of kinematics and dynamics" (Universal Robots).
constexpr std::array<double, 6> kD = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
constexpr std::array<double, 6> kA = {0, -0.425, -0.3922, 0, 0, 0};
constexpr std::array<double, 6> kAlpha = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
constexpr std::array<double, 6> kMass = {3.761, 8.058, 2.846, 1.37, 1.3, 0.365};
const std::array<Eigen::Vector3d, 6> kCom = {
    Eigen::Vector3d(0, -0.02561, 0.00193), Eigen::Vector3d(0.2125, 0, 0.11336),
    Eigen::Vector3d(0.15, 0.0, 0.0265),    Eigen::Vector3d(0, -0.0018, 0.01634),
    Eigen::Vector3d(0, 0.0018, 0.01634),   Eigen::Vector3d(0, 0, -0.001159)};
// The project's choices (models/robots/ur5e.xml): DH frame 0 is base_link turned by pi about z;
// the tool site is 0.10 m out of the flange along its normal, axes as the flange's.
constexpr double kToolOffset = 0.10;
const char* const kLinks[6] = {"shoulder_link", "upper_arm_link", "forearm_link",
                               "wrist_1_link",  "wrist_2_link",   "wrist_3_link"};

// Standard DH: T = Rz(theta) Tz(d) Tx(a) Rx(alpha), written out element by element.
Eigen::Matrix4d DhTransform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d t;
  t << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return t;
}

// DH frames 1..6 in base_link for joint vector q (frames[k-1] = frame k).
std::array<Eigen::Matrix4d, 6> DhFrames(const Eigen::VectorXd& q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 0) = -1;  // Rz(pi): base_link -> DH frame 0
  t(1, 1) = -1;
  std::array<Eigen::Matrix4d, 6> frames;
  for (int i = 0; i < 6; ++i) {
    t = t * DhTransform(q[i], kD[i], kA[i], kAlpha[i]);
    frames[i] = t;
  }
  return frames;
}

Eigen::Matrix4d ToolFromFlange() {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(2, 3) = kToolOffset;
  return t;
}

// The pose of site `name` in the robot's base frame, from the kinematics in d.
Pose SiteInBase(const Robot& robot, const mjData* d, const char* name) {
  const int s = mj_name2id(robot.model(), mjOBJ_SITE, name);
  EXPECT_GE(s, 0) << name;
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->site_xmat[9 * s + 3 * i + j];
  Pose world{Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]),
             Eigen::Quaterniond(r)};
  return robot.WorldToBase(world);
}

void ExpectPoseEqualsDh(const Pose& p, const Eigen::Matrix4d& t, const Eigen::VectorXd& q,
                        const char* what) {
  const Eigen::Vector3d dp = p.pos - t.block<3, 1>(0, 3);
  EXPECT_LT(dp.norm(), 1e-6) << what << " position off by " << dp.transpose() << " at q "
                             << q.transpose();
  const Eigen::Matrix3d dr = p.quat.toRotationMatrix().transpose() * t.block<3, 3>(0, 0);
  const double angle = Eigen::AngleAxisd(dr).angle();
  EXPECT_LT(angle, 1e-9) << what << " orientation off by " << angle << " rad at q "
                         << q.transpose();
}

std::vector<Eigen::VectorXd> TestVectors(const Robot& robot) {
  std::vector<Eigen::VectorXd> qs;
  qs.push_back(Eigen::VectorXd::Zero(6));
  qs.push_back(robot.home());
  Eigen::VectorXd q(6);
  q << M_PI / 2, -M_PI / 2, 0, -M_PI / 2, 0, 0;  // upright, wrist folded
  qs.push_back(q);
  q << 0.3, -0.8, 1.2, -2.0, -1.1, 2.5;
  qs.push_back(q);
  q << -2.7, -2.2, -2.9, 4.0, 5.5, -6.0;
  qs.push_back(q);
  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < 6; ++i)
      q[i] = rng.Uniform(robot.joints()[i].lower, robot.joints()[i].upper);
    qs.push_back(q);
  }
  return qs;
}

TEST(Ur5e, ForwardKinematicsMatchesThePublishedDhTable) {
  auto robot = Robot::Load(Source("configs/robots/ur5e.yaml"));
  ASSERT_EQ(robot->dof(), 6);
  auto d = robot->MakeData();
  for (const Eigen::VectorXd& q : TestVectors(*robot)) {
    ASSERT_TRUE(robot->WithinLimits(q)) << q.transpose();
    const std::array<Eigen::Matrix4d, 6> frames = DhFrames(q);
    const Pose tool = robot->WorldToBase(robot->ToolPose(q, d.get()));
    ExpectPoseEqualsDh(tool, frames[5] * ToolFromFlange(), q, "tool site");
    ExpectPoseEqualsDh(SiteInBase(*robot, d.get(), "flange"), frames[5], q, "flange site");
    ExpectPoseEqualsDh(SiteInBase(*robot, d.get(), "wrist_ft"), frames[5], q, "wrist_ft site");
    // Each link's centre of mass: the published one, given in its DH frame.
    for (int k = 0; k < 6; ++k) {
      const int b = mj_name2id(robot->model(), mjOBJ_BODY, kLinks[k]);
      ASSERT_GE(b, 0) << kLinks[k];
      const Pose com = robot->WorldToBase(
          Pose{Eigen::Vector3d(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]),
               Eigen::Quaterniond::Identity()});
      const Eigen::Vector3d dh_com = (frames[k] * kCom[k].homogeneous()).head<3>();
      EXPECT_LT((com.pos - dh_com).norm(), 1e-6) << kLinks[k] << " at q " << q.transpose();
    }
  }
}

TEST(Ur5e, KnownPosesInTheBaseFrame) {
  auto robot = Robot::Load(Source("configs/robots/ur5e.yaml"));
  auto d = robot->MakeData();
  // q = 0: stretched along base_link +x; the flange sits at x = -(a2 + a3) = 0.8172,
  // y = d4 + d6 = 0.2329 (the tool 0.10 further along y), z = d1 - d5 = 0.0628.
  Pose tool = robot->WorldToBase(robot->ToolPose(Eigen::VectorXd::Zero(6), d.get()));
  EXPECT_LT((tool.pos - Eigen::Vector3d(0.8172, 0.3329, 0.0628)).norm(), 1e-12);
  // Home: the hand ahead at workspace height, pointing forward, fingers along y.
  tool = robot->WorldToBase(robot->ToolPose(robot->home(), d.get()));
  EXPECT_LT((tool.quat * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((tool.quat * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 1e-9);
  EXPECT_NEAR(tool.pos.y(), 0.1333, 1e-9);  // d4: the arm's plane is offset from the base axis
  // The pedestal: base_link 0.70 m above the floor, axes as the world's.
  EXPECT_LT((robot->base_pose().pos - Eigen::Vector3d(0, 0, 0.70)).norm(), 1e-12);
  EXPECT_LT(robot->base_pose().quat.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(Ur5e, MassesLimitsAndTorquesArePublishedValues) {
  auto robot = Robot::Load(Source("configs/robots/ur5e.yaml"));
  const mjModel* m = robot->model();
  const double torque[6] = {150, 150, 150, 28, 28, 28};
  for (int k = 0; k < 6; ++k) {
    const int b = mj_name2id(m, mjOBJ_BODY, kLinks[k]);
    EXPECT_NEAR(m->body_mass[b], kMass[k], 1e-12) << kLinks[k];
    const IkJoint& j = robot->joints()[k];
    EXPECT_NEAR(j.max_velocity, M_PI, 1e-12) << j.name;  // 180 deg/s
    const double range = k == 2 ? M_PI : 2 * M_PI;        // the elbow +-pi, the others +-2 pi
    EXPECT_NEAR(j.lower, -range, 1e-12) << j.name;
    EXPECT_NEAR(j.upper, range, 1e-12) << j.name;
    ASSERT_GE(j.actuator_id, 0) << j.name;
    EXPECT_EQ(m->actuator_biastype[j.actuator_id], mjBIAS_AFFINE) << j.name;
    EXPECT_NEAR(m->actuator_forcerange[2 * j.actuator_id], -torque[k], 1e-12) << j.name;
    EXPECT_NEAR(m->actuator_forcerange[2 * j.actuator_id + 1], torque[k], 1e-12) << j.name;
  }
  // The flange body carries no mass of its own (wrist_3 holds the published 0.365 kg).
  EXPECT_EQ(m->body_mass[mj_name2id(m, mjOBJ_BODY, "flange")], 0.0);
  for (const char* s : {"wrist_force", "wrist_torque"})
    EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, s), 0) << s;
  // Robot geoms touch the floor and scene objects, not each other.
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;  // the floor
    EXPECT_TRUE((m->geom_contype[g] == 1 && m->geom_conaffinity[g] == 0) ||
                (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0))
        << mj_id2name(m, mjOBJ_GEOM, g);
  }
}

}  // namespace
}  // namespace sa::robots
