// Joint-limit avoidance of the IK (robots/ik.h, IkOptions::limit_weight and limit_gain): the
// limit-weighted least-squares step and the null-space push away from the limits, both active in
// tracking solves (the executor's, without the home posture). A redundant arm turning its hand
// by a large angle in small tracking steps keeps every joint off its limits where the plain
// least-squares step runs joints into them; a joint near its limit takes less of the task; a
// non-redundant arm tracks exactly as before; a hand held still does not move the arm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/config.h"
#include "common/rng.h"
#include "robots/ik.h"
#include "robots/robot.h"
#include "tests/robots/test_robots.h"

namespace sa::robots {
namespace {

using test::Source;

using test::RandomQ;

// Smallest distance of any limited joint to its nearer limit, as a fraction of its range.
double MinLimitMargin(const Robot& robot, const Eigen::VectorXd& q) {
  double m = 0.5;
  for (int i = 0; i < robot.dof(); ++i) {
    const IkJoint& j = robot.joints()[i];
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) continue;
    m = std::min(m, std::min(q[i] - j.lower, j.upper - q[i]) / (j.upper - j.lower));
  }
  return m;
}

// The executor's tracking options (executor/carrier.cc: no attraction toward home), with the
// limit avoidance as configured or off (the plain damped least squares with clamping).
IkOptions TrackingOptions(const Robot& robot, bool limit_avoidance) {
  IkOptions o = robot.ik_options();
  o.posture_gain = 0;
  if (!limit_avoidance) {
    o.limit_weight = 0;
    o.limit_gain = 0;
  }
  return o;
}

struct Turn {
  int steps = 0;
  int followed = 0;         // steps within the executor's 1 mm / 0.01 rad (then it stops)
  double min_margin = 0.5;  // MinLimitMargin over the followed steps
};

// Turns the hand from its pose at q0 about a vertical axis through `hinge` by `angle_rad` in
// steps of 0.01 rad (the executor's largest turn per control step), each step tracked from the
// last solution with dt = 50 ms (the velocity limits apply), until a step misses.
Turn TrackTurn(std::shared_ptr<const Robot> robot, const IkOptions& options,
               const Eigen::VectorXd& q0, const Eigen::Vector3d& hinge, double angle_rad) {
  IkSolver solver(robot, options);
  const Pose start = solver.ToolPose(q0);
  Turn t;
  t.steps = static_cast<int>(std::ceil(angle_rad / 0.01));
  t.min_margin = MinLimitMargin(*robot, q0);
  Eigen::VectorXd q = q0;
  IkResult r;
  for (int k = 1; k <= t.steps; ++k) {
    const Eigen::Quaterniond turn(
        Eigen::AngleAxisd(-angle_rad * k / t.steps, Eigen::Vector3d::UnitZ()));
    const Pose target{hinge + turn * (start.pos - hinge), (turn * start.quat).normalized()};
    solver.Track(target, q, 0.05, &r);
    if (r.pos_err_m > 1e-3 || r.rot_err_rad > 0.01) break;
    q = r.q;
    ++t.followed;
    t.min_margin = std::min(t.min_margin, MinLimitMargin(*robot, q));
  }
  return t;
}

// Fetch (8 joints with the torso) opening the fridge door of configs/tasks/open_fridge.yaml at
// its workspace point: the handle at (0.85, -0.10, 0.80) m, approached along +x with the fingers
// horizontal, the hinge 0.45 m to the left and 0.05 m behind; the hand turns 65 deg about -z
// (the 60 deg goal and a margin). Start postures: global solutions of the grasp pose from random
// seeds, every joint outside the last 10% of its range.
TEST(LimitAvoidance, RedundantArmTurningItsHandKeepsEveryJointOffItsLimits) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  ASSERT_GT(robot->ik_options().limit_weight, 0);
  ASSERT_GT(robot->ik_options().limit_gain, 0);
  const Pose grasp{Eigen::Vector3d(0.85, -0.10, 0.80),
                   Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))};
  const Eigen::Vector3d hinge = grasp.pos + Eigen::Vector3d(0.05, 0.45, 0);
  const double angle = 65 * M_PI / 180;
  IkOptions one_attempt = robot->ik_options();
  one_attempt.restarts = 0;
  IkSolver global(robot, one_attempt);
  Rng rng(7);
  std::vector<double> with, without;
  int plain_at_limit = 0;
  for (int s = 0; s < 60; ++s) {
    const IkResult g = global.Solve(grasp, RandomQ(*robot, rng));
    if (g.status != IkStatus::kConverged || MinLimitMargin(*robot, g.q) < 0.1) continue;
    const Turn on = TrackTurn(robot, TrackingOptions(*robot, true), g.q, hinge, angle);
    const Turn off = TrackTurn(robot, TrackingOptions(*robot, false), g.q, hinge, angle);
    // With the avoidance the whole turn is followed and no joint comes within 1% of its range
    // of a limit (0.043 rad for the wrist flex).
    EXPECT_EQ(on.followed, on.steps) << "start " << s << ": " << g.q.transpose();
    EXPECT_GT(on.min_margin, 0.01) << "start " << s << ": " << g.q.transpose();
    std::printf("start %2d (margin %.3f): with %3d/%d steps, min margin %.4f; without %3d/%d, %.4f\n", s,
                MinLimitMargin(*robot, g.q), on.followed, on.steps, on.min_margin, off.followed,
                off.steps, off.min_margin);
    with.push_back(on.min_margin);
    without.push_back(off.min_margin);
    if (off.min_margin < 0.002 || off.followed < off.steps) ++plain_at_limit;
  }
  ASSERT_GE(with.size(), 10u);  // enough start postures (23 with this generator)
  std::sort(with.begin(), with.end());
  std::sort(without.begin(), without.end());
  // The plain step runs a joint onto its limit from most starts (the wrist or elbow flex, as
  // the executor's door on Fetch did); with the avoidance the typical margin stays above 2%.
  EXPECT_GT(plain_at_limit, static_cast<int>(with.size()) * 3 / 4)
      << plain_at_limit << " of " << with.size();
  EXPECT_LT(without[without.size() / 2], 0.002);
  EXPECT_GT(with[with.size() / 2], 0.02);
}

// The weighting itself: a redundant arm asked for a hand motion that the plain least squares
// would make mostly with a joint 3% of its range from a limit makes it with the other joints.
TEST(LimitAvoidance, AJointNearItsLimitTakesLessOfTheTask) {
  auto robot = Robot::Load(Source("configs/robots/fetch.yaml"));
  const int wrist = 6;  // wrist_flex_joint, [-2.16, 2.16]
  ASSERT_EQ(robot->joints()[wrist].name, "wrist_flex_joint");
  Eigen::VectorXd q = robot->home();
  const IkJoint& w = robot->joints()[wrist];
  q[wrist] = w.lower + 0.03 * (w.upper - w.lower);
  IkOptions weighted = TrackingOptions(*robot, true);
  weighted.limit_gain = 0;  // the weighting alone, without the null-space push
  IkSolver plain(robot, TrackingOptions(*robot, false)), avoiding(robot, weighted);
  // The hand motion of the wrist alone moving 0.05 rad toward its limit.
  Eigen::VectorXd q_goal = q;
  q_goal[wrist] -= 0.05;
  const Pose target = plain.ToolPose(q_goal);
  IkResult a, b;
  plain.Track(target, q, 0, &a);
  avoiding.Track(target, q, 0, &b);
  ASSERT_EQ(a.status, IkStatus::kConverged);
  ASSERT_EQ(b.status, IkStatus::kConverged);
  const double plain_move = q[wrist] - a.q[wrist], avoiding_move = q[wrist] - b.q[wrist];
  EXPECT_GT(plain_move, 0.01);  // the plain step moves the wrist toward its limit
  EXPECT_LT(avoiding_move, 0.5 * plain_move) << plain_move << " vs " << avoiding_move;
  // ... and the weighting does not keep a joint from leaving its limit: the opposite motion
  // moves the wrist as much as the plain step does.
  Eigen::VectorXd q_away = q;
  q_away[wrist] += 0.05;
  const Pose away = plain.ToolPose(q_away);
  plain.Track(away, q, 0, &a);
  avoiding.Track(away, q, 0, &b);
  ASSERT_EQ(a.status, IkStatus::kConverged);
  ASSERT_EQ(b.status, IkStatus::kConverged);
  EXPECT_GE(b.q[wrist] - q[wrist], 0.9 * (a.q[wrist] - q[wrist]));
}

// A hand held still moves nothing, even with joints inside their limit zones: the avoidance has
// no self-motion of its own (the executor's tracking must not drift the arm, docs/executor.md).
TEST(LimitAvoidance, AStillTargetMovesNoJoint) {
  for (const char* config : {"configs/robots/fetch.yaml", "configs/robots/nextage.yaml",
                             "configs/robots/ur5e.yaml"}) {
    auto robot = Robot::Load(Source(config));
    IkSolver solver(robot, TrackingOptions(*robot, true));
    Eigen::VectorXd q = robot->home();
    for (int i = 0; i < robot->dof(); ++i) {
      const IkJoint& j = robot->joints()[i];
      if (std::isfinite(j.lower) && std::isfinite(j.upper)) q[i] = j.upper - 0.02 * (j.upper - j.lower);
    }
    IkResult r;
    solver.Track(solver.ToolPose(q), q, 0.05, &r);
    ASSERT_EQ(r.status, IkStatus::kConverged) << config;
    EXPECT_EQ((r.q - q).cwiseAbs().maxCoeff(), 0.0) << config;
  }
}

// A non-redundant arm has no null space: along random 5 mm / 1 deg tracking walks (through
// configurations near the limits too) the avoidance reaches the same solutions as the plain step.
TEST(LimitAvoidance, NonRedundantArmTracksAsWithoutIt) {
  for (const char* config : {"configs/robots/ur5e.yaml", "configs/robots/nextage.yaml"}) {
    auto robot = Robot::Load(Source(config));
    ASSERT_EQ(robot->dof(), 6);
    IkSolver plain(robot, TrackingOptions(*robot, false)), avoiding(robot, TrackingOptions(*robot, true));
    Rng rng(3);
    int compared = 0, plain_converged = 0, avoiding_converged = 0, near_limit = 0;
    double max_diff = 0;
    for (int walk = 0; walk < 10; ++walk) {
      Eigen::VectorXd q = RandomQ(*robot, rng);
      for (int k = 0; k < 30; ++k, ++compared) {
        Eigen::VectorXd dq(robot->dof());
        for (int i = 0; i < dq.size(); ++i) dq[i] = 0.02 * rng.Normal();
        Eigen::VectorXd q_next = q + dq;
        robot->Clamp(q_next);
        const Pose target = plain.ToolPose(q_next);
        IkResult a, b;
        plain.Track(target, q, 0, &a);
        avoiding.Track(target, q, 0, &b);
        plain_converged += a.status == IkStatus::kConverged;
        avoiding_converged += b.status == IkStatus::kConverged;
        if (a.status == IkStatus::kConverged && b.status == IkStatus::kConverged) {
          // The same solution, to the solver's tolerance (1e-5 m, 1e-5 rad) through the
          // Jacobian's conditioning; a step is 0.02 rad per joint.
          max_diff = std::max(max_diff, (a.q - b.q).cwiseAbs().maxCoeff());
          if (MinLimitMargin(*robot, b.q) < 0.1) ++near_limit;
        }
        q = b.q;
      }
    }
    std::printf("%s: %d steps, converged plain %d, avoiding %d, %d near a limit, max |dq| %.2g\n",
                config, compared, plain_converged, avoiding_converged, near_limit, max_diff);
    EXPECT_GE(avoiding_converged, plain_converged) << config;
    EXPECT_GT(avoiding_converged, compared * 9 / 10) << config;
    EXPECT_LT(max_diff, 1e-3) << config;
    EXPECT_GT(near_limit, 0) << config << ": the walks never entered a limit zone";
  }
}

TEST(LimitAvoidance, OptionsAreReadAndCheckedFromTheConfig) {
  const std::string name = Source("configs/robots/limit_test.yaml");
  const std::string head =
      "name: t\nmjcf: ../../models/robots/fetch.xml\nbase_body: base_link\ntool_site: tool\n"
      "joints:\n  - {name: shoulder_pan_joint, max_velocity: 1}\nik:\n";
  auto robot = Robot::FromYaml(head + "  limit_weight: 2.5\n  limit_gain: 0.2\n", name);
  EXPECT_EQ(robot->ik_options().limit_weight, 2.5);
  EXPECT_EQ(robot->ik_options().limit_gain, 0.2);
  robot = Robot::FromYaml(head + "  limit_weight: 0\n  limit_gain: 0\n", name);
  EXPECT_EQ(robot->ik_options().limit_weight, 0);  // off
  for (const std::string bad : {"  limit_weight: -1\n", "  limit_gain: 1.5\n", "  limit_gain: x\n"}) {
    try {
      Robot::FromYaml(head + bad, name);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("limit_test.yaml:8:"), std::string::npos) << what;
      EXPECT_NE(what.find(bad.find("weight") != std::string::npos ? "ik.limit_weight" : "ik.limit_gain"),
                std::string::npos)
          << what;
    }
  }
}

}  // namespace
}  // namespace sa::robots
