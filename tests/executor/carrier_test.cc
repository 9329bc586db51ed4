// The robot carries the hand as the training envs' hand was carried: the arm holds still under
// gravity, the compliant coupling has the configured stiffness on each robot (press test), and
// no joint target outside the limits reaches the actuators.
#include <gtest/gtest.h>

#include <cmath>

#include "common/config.h"
#include "executor/carrier.h"
#include "executor/world.h"

namespace sa::executor {
namespace {

std::string Src(const std::string& rel) { return std::string(SA_SOURCE_DIR) + "/" + rel; }

std::shared_ptr<const World> MakeWorld(const std::string& robot,
                                       const std::vector<std::string>& objects = {}) {
  return World::Build(robots::Robot::Load(Src("configs/robots/" + robot + ".yaml")),
                      Src("models/scenes/cabinet.xml"), objects);
}

class PerRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(PerRobot, ArmHeldAtHomeUnderGravityDriftsBelowOneMillimetre) {
  auto world = MakeWorld(GetParam());
  ASSERT_NE(world->model()->opt.gravity[2], 0.0);
  Carrier c(world, 0.05);
  c.Reset(world->scene_pose(), 0.5);
  const Vec3 p0 = c.ToolPose().pos;
  c.Hold(40);  // 2 s
  const double drift = (c.ToolPose().pos - p0).norm();
  EXPECT_LT(drift, 1e-3) << GetParam() << ": drift " << drift * 1e3 << " mm";
}

TEST_P(PerRobot, HandCouplingMeasuresItsConfiguredStiffness) {
  // Press test: the tool is welded to the static scene (200 kN/m, 40x the coupling), then the
  // hand target moves 4 mm along each world axis. The force over the target's displacement
  // relative to the tool (which the obstacle lets move a little) is the stiffness the policy
  // meets: the coupling in series with the arm's servo stiffness.
  auto world = MakeWorld(GetParam(), {"scene"});
  const double k_cfg = world->robot().execution().coupling_stiffness_n_per_m;
  for (int axis = 0; axis < 3; ++axis) {
    Carrier c(world, 0.05);
    c.Reset(world->scene_pose(), 0.3);
    c.SetContacts(2e5, 0.002, 0.3);
    c.Attach("scene");
    Vec3 f0;
    c.Hold(4, &f0);
    const Vec3 p0 = c.ToolPose().pos;
    Pose target = c.hand_target();
    const double delta = 0.004;
    target.pos[axis] += delta;
    Vec3 f;
    ASSERT_EQ(c.Step(target, &f, nullptr), CarryStatus::kOk);
    c.Hold(30, &f);  // settle 1.5 s, then the step mean of the last hold
    c.Hold(2, &f);
    const double k = -(f - f0)[axis] / (delta - (c.ToolPose().pos - p0)[axis]);
    std::printf("press test %s axis %d: %.0f N/m (configured %.0f)\n", GetParam().c_str(), axis, k,
                k_cfg);
    EXPECT_NEAR(k, k_cfg, 0.1 * k_cfg) << GetParam() << " axis " << axis;
  }
}

TEST_P(PerRobot, JointTargetsStayWithinTheLimits) {
  // A target far out of reach: the IK refuses it or returns its best in-limit configuration; the
  // actuators never see a target outside the joint range.
  auto world = MakeWorld(GetParam());
  Carrier c(world, 0.05);
  c.Reset(world->scene_pose(), 0.1);
  Pose target = c.hand_target();
  for (int s = 0; s < 20; ++s) {
    target.pos += Vec3(0.05, -0.04, 0.06);
    Vec3 f;
    c.Step(target, &f, nullptr);
    const auto& joints = world->robot().joints();
    for (size_t i = 0; i < joints.size(); ++i) {
      const int a = world->ik_joints()[i].actuator;
      if (a < 0) continue;
      EXPECT_GE(c.data()->ctrl[a], joints[i].lower - 1e-12);
      EXPECT_LE(c.data()->ctrl[a], joints[i].upper + 1e-12);
    }
  }
  EXPECT_GT(c.ik_counts().unreachable, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, PerRobot, ::testing::Values("fetch", "nextage"));

TEST(World, RefusesAMissingSceneAndUnknownObjects) {
  auto robot = robots::Robot::Load(Src("configs/robots/fetch.yaml"));
  EXPECT_THROW(World::Build(robot, Src("models/scenes/none.xml"), {}), InputError);
  try {
    World::Build(robot, Src("models/scenes/cabinet.xml"), {"no_such_body"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_body"), std::string::npos) << e.what();
  }
}

TEST(World, PlacesTheWorkSiteAtTheRobotsWorkspace) {
  auto world = MakeWorld("nextage");
  mjData* d = mj_makeData(world->model());
  std::copy(world->qpos_home().begin(), world->qpos_home().end(), d->qpos);
  mj_kinematics(world->model(), d);
  const int work = mj_name2id(world->model(), mjOBJ_SITE, "work");
  const Vec3 p(d->site_xpos[3 * work], d->site_xpos[3 * work + 1], d->site_xpos[3 * work + 2]);
  EXPECT_LT((p - world->robot().execution().workspace_position).norm(), 1e-12);
  mj_deleteData(d);
}

}  // namespace
}  // namespace sa::executor
