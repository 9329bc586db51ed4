// IK properties on both robots: round trips, limits and finiteness for any target, tracking,
// posture, velocity bounds, the Jacobian against mj_jacSite, and no allocation while solving.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "robots/ik.h"
#include "robots/robot.h"
#include "tests/robots/test_robots.h"
#include "tests/support/alloc_counter.h"

namespace sa::robots {
namespace {

using test::Source;

using test::RandomQ;

struct Case {
  const char* name;
  const char* config;
  std::vector<std::string> lock, unlock;
};

class IkRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(IkRoundTrip, RandomConfigurationsAreRecovered) {
  const Case& c = GetParam();
  auto robot = Robot::Load(Source(c.config), RobotOverrides{c.lock, c.unlock});
  IkSolver solver(robot);
  auto d = robot->MakeData();
  Rng rng(42);
  int converged = 0;
  const int kSamples = 60;
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::VectorXd q_true = RandomQ(*robot, rng);
    const Pose target = robot->ToolPose(q_true, d.get());
    IkResult r = solver.Solve(target, robot->home());
    ASSERT_TRUE(robot->WithinLimits(r.q)) << r.q.transpose();
    if (r.status != IkStatus::kConverged) {
      ADD_FAILURE() << "sample " << s << ": " << IkStatusName(r.status) << " pos_err " << r.pos_err_m
                    << " rot_err " << r.rot_err_rad << " attempts " << r.attempts
                    << "\n  q_true " << q_true.transpose() << "\n  q      " << r.q.transpose();
      continue;
    }
    ++converged;
    // Check the answer independently of the solver's own error estimate.
    const Pose reached = robot->ToolPose(r.q, d.get());
    EXPECT_LT((reached.pos - target.pos).norm(), 1e-5);
    EXPECT_LT(RotationError(target.quat, reached.quat).norm(), 1e-5);
    EXPECT_LT(r.pos_err_m, 1e-5);
    EXPECT_LT(r.rot_err_rad, 1e-5);
  }
  EXPECT_EQ(converged, kSamples);
}

INSTANTIATE_TEST_SUITE_P(
    Robots, IkRoundTrip,
    ::testing::Values(Case{"Fetch", "configs/robots/fetch.yaml", {}, {}},
                      Case{"FetchTorsoLocked", "configs/robots/fetch.yaml", {"torso_lift_joint"}, {}},
                      Case{"Nextage", "configs/robots/nextage.yaml", {}, {}},
                      Case{"NextageWithWaist", "configs/robots/nextage.yaml", {}, {"CHEST_JOINT0"}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

void ExpectSafe(const Robot& robot, const IkResult& r) {
  ASSERT_EQ(r.q.size(), robot.dof());
  EXPECT_TRUE(r.q.allFinite()) << r.q.transpose();
  EXPECT_TRUE(robot.WithinLimits(r.q)) << r.q.transpose();
  EXPECT_FALSE(std::isnan(r.pos_err_m));
  EXPECT_FALSE(std::isnan(r.rot_err_rad));
}

TEST(Ik, UnreachableAndInvalidTargetsGiveFiniteInLimitResults) {
  for (const char* config : {"configs/robots/fetch.yaml", "configs/robots/nextage.yaml"}) {
    SCOPED_TRACE(config);
    auto robot = Robot::Load(Source(config));
    IkOptions o = robot->ik_options();
    o.restarts = 5;
    IkSolver solver(robot, o);
    const Pose base = robot->base_pose();
    std::vector<Pose> targets;
    targets.push_back(Pose{base.pos + Eigen::Vector3d(5, 0, 0), Eigen::Quaterniond::Identity()});
    targets.push_back(Pose{base.pos + Eigen::Vector3d(0, 0, -3), Eigen::Quaterniond(0, 1, 0, 0)});
    targets.push_back(Pose{base.pos, Eigen::Quaterniond::Identity()});  // inside the body
    for (const Pose& t : targets) {
      IkResult r = solver.Solve(t, robot->home());
      ExpectSafe(*robot, r);
      EXPECT_EQ(r.status, IkStatus::kUnreachable);
      solver.Track(t, robot->home(), 0.0, &r);
      ExpectSafe(*robot, r);
    }
    // Non-finite target, NaN and out-of-limit seeds.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    IkResult r = solver.Solve(Pose{Eigen::Vector3d(nan, 0, 0), Eigen::Quaterniond::Identity()},
                              robot->home());
    ExpectSafe(*robot, r);
    EXPECT_EQ(r.status, IkStatus::kUnreachable);
    r = solver.Solve(Pose{Eigen::Vector3d(0.5, 0, 1), Eigen::Quaterniond(0, 0, 0, 0)},
                     robot->home());
    ExpectSafe(*robot, r);
    Eigen::VectorXd bad_seed = Eigen::VectorXd::Constant(robot->dof(), nan);
    bad_seed[0] = 100.0;
    MjDataPtr d = robot->MakeData();
    const Pose reachable = robot->ToolPose(robot->home(), d.get());
    r = solver.Solve(reachable, bad_seed);
    ExpectSafe(*robot, r);
    EXPECT_EQ(r.status, IkStatus::kConverged);
    r = solver.Solve(reachable, Eigen::VectorXd::Zero(1));  // wrong size: starts from home
    ExpectSafe(*robot, r);
  }
}

// A skill-like path: the target moves <= 5 mm / 1 deg per step from the current solution.
TEST(Ik, TrackingFollowsSmallSteps) {
  for (const char* config : {"configs/robots/fetch.yaml", "configs/robots/nextage.yaml"}) {
    SCOPED_TRACE(config);
    auto robot = Robot::Load(Source(config));
    IkSolver solver(robot);
    auto d = robot->MakeData();
    Rng rng(3);
    // Three normals drawn in a fixed order (a constructor's arguments are evaluated in any order).
    auto normal3 = [&rng] {
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) v[k] = rng.Normal();
      return v;
    };
    Eigen::VectorXd q = robot->home();
    Pose target = robot->ToolPose(q, d.get());
    IkResult r;
    int converged = 0;
    const int kSteps = 300;
    for (int s = 0; s < kSteps; ++s) {
      // Random step of 5 mm and 1 deg, biased back toward the start to stay in the workspace.
      const Eigen::Vector3d dir = normal3();
      const Eigen::Vector3d axis = normal3();
      target.pos += 0.005 * dir.normalized();
      target.quat = (Eigen::AngleAxisd(M_PI / 180, axis.normalized()) * target.quat).normalized();
      solver.Track(target, q, 0.0, &r);
      ExpectSafe(*robot, r);
      if (r.status == IkStatus::kConverged) ++converged;
      q = r.q;
      target = robot->ToolPose(q, d.get());  // next step starts from what was reached
    }
    EXPECT_EQ(converged, kSteps);
  }
}

TEST(Ik, TrackingRespectsVelocityBoundsWithDt) {
  auto robot = Robot::Load(Source("configs/robots/nextage.yaml"));
  IkSolver solver(robot);
  auto d = robot->MakeData();
  Pose target = robot->ToolPose(robot->home(), d.get());
  target.pos += Eigen::Vector3d(0.1, 0.05, 0.05);  // far for one 10 ms step
  IkResult r;
  const double dt = 0.01;
  solver.Track(target, robot->home(), dt, &r);
  ExpectSafe(*robot, r);
  for (int i = 0; i < robot->dof(); ++i)
    EXPECT_LE(std::abs(r.q[i] - robot->home()[i]), robot->joints()[i].max_velocity * dt + 1e-12);
  EXPECT_NE(r.status, IkStatus::kConverged);
}

TEST(Ik, JacobianMatchesMjJacSite) {
  for (const char* config : {"configs/robots/fetch.yaml", "configs/robots/nextage.yaml"}) {
    const bool nextage = std::string(config).find("nextage") != std::string::npos;
    auto robot = Robot::Load(Source(config),
                             nextage ? RobotOverrides{{}, {"CHEST_JOINT0"}} : RobotOverrides{});
    IkSolver solver(robot);
    auto d = robot->MakeData();
    Rng rng(5);
    for (int s = 0; s < 10; ++s) {
      const Eigen::VectorXd q = RandomQ(*robot, rng);
      const Eigen::MatrixXd jac = solver.ToolJacobian(q);
      robot->SetQ(q, d.get());
      mj_kinematics(robot->model(), d.get());
      mj_comPos(robot->model(), d.get());
      const int nv = robot->model()->nv;
      std::vector<mjtNum> jp(3 * nv), jr(3 * nv);
      mj_jacSite(robot->model(), d.get(), jp.data(), jr.data(), robot->tool_site());
      for (int i = 0; i < robot->dof(); ++i) {
        const int dof = robot->model()->jnt_dofadr[robot->joints()[i].joint_id];
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(jac(k, i), jp[k * nv + dof], 1e-12);
          EXPECT_NEAR(jac(3 + k, i), jr[k * nv + dof], 1e-12);
        }
      }
    }
  }
}

TEST(Ik, PostureKeepsTheRedundantArmNearHome) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  auto d = robot->MakeData();
  const Pose target = robot->ToolPose(robot->home(), d.get());
  IkOptions with = robot->ik_options(), without = with;
  without.posture_gain = 0;
  with.posture_min_error_m = 0;  // let the posture act until convergence
  IkSolver a(robot, with), b(robot, without);
  Rng rng(11);
  double sum_with = 0, sum_without = 0;
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd seed = robot->home();
    for (int i = 0; i < seed.size(); ++i) seed[i] += 0.2 * rng.Normal();
    robot->Clamp(seed);
    IkResult ra = a.Solve(target, seed), rb = b.Solve(target, seed);
    ASSERT_EQ(ra.status, IkStatus::kConverged);
    ASSERT_EQ(rb.status, IkStatus::kConverged);
    sum_with += (ra.q - robot->home()).norm();
    sum_without += (rb.q - robot->home()).norm();
  }
  EXPECT_LT(sum_with, 0.8 * sum_without) << sum_with << " vs " << sum_without;
}

TEST(Ik, SolvingDoesNotAllocate) {
  for (const char* config : {"configs/robots/fetch.yaml", "configs/robots/nextage.yaml"}) {
    auto robot = Robot::Load(Source(config));
    IkSolver solver(robot);
    auto d = robot->MakeData();
    Rng rng(9);
    std::vector<Pose> targets;
    std::vector<Eigen::VectorXd> seeds;
    for (int s = 0; s < 20; ++s) {
      seeds.push_back(RandomQ(*robot, rng));
      targets.push_back(robot->ToolPose(RandomQ(*robot, rng), d.get()));
    }
    IkResult r;
    solver.Track(targets[0], seeds[0], 0.0, &r);  // sizes r.q
    const uint64_t before = sa::testing::AllocationCount();
    for (int s = 0; s < 20; ++s) {
      solver.Track(targets[s], seeds[s], 0.01, &r);
      solver.Solve(targets[s], seeds[s], &r);
    }
    EXPECT_EQ(sa::testing::AllocationCount() - before, 0u) << config;
  }
}

}  // namespace
}  // namespace sa::robots
