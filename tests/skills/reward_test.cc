#include "skills/reward.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include "common/rng.h"
#include "skills/taxonomy.h"
#include "tests/support/alloc_counter.h"

namespace sa::skills {
namespace {

Thresholds Th() {
  Thresholds th;
  th.delta_zero_n = 1;
  th.delta_collision_n = 20;
  th.delta_gap = 0.01;
  th.goal_tolerance = {0.005, 0.005, 0.005};
  return th;
}

// In contact along T and U (above delta-zero, below delta-collision), far from every goal.
Measurements InContact() {
  Measurements m;
  m.drag_minus_n = {0, 5, 5};
  m.drag_plus_n = {0, 5, 5};
  m.goal = {1, 1, 1};
  return m;
}

TEST(Compile, OrRvProgram) {
  RewardProgram p = CompileSkill("Door-open");
  EXPECT_STREQ(p.skill.data(), "OR-RV");
  EXPECT_EQ(p.motion, Motion::kRotation);
  ASSERT_EQ(p.num_penalties, 2);
  EXPECT_EQ(p.penalties[0].atom, (Atom{Predicate::kDragAboveCollision, Axis::kT}));
  EXPECT_EQ(p.penalties[1].atom, (Atom{Predicate::kDragAboveCollision, Axis::kU}));
  ASSERT_EQ(p.num_reward, 2);
  EXPECT_EQ(p.reward[0], (Atom{Predicate::kDragAlongBelowZero, Axis::kS}));
  EXPECT_EQ(p.reward[1], (Atom{Predicate::kAtGoal, Axis::kS}));
  EXPECT_EQ(p.reward_phase, Phase::kAlways);
  EXPECT_THROW(CompileSkill("nope"), InputError);
}

TEST(Compile, PhasedRulesGateTheReward) {
  EXPECT_EQ(CompileSkill("NC-PC-b").reward_phase, Phase::kAfterTransition);  // B4
  EXPECT_EQ(CompileSkill("PC-NC-b").reward_phase, Phase::kAfterTransition);  // B5
  EXPECT_EQ(CompileSkill("NC-PR").reward_phase, Phase::kAfterTransition);    // B9
  EXPECT_EQ(CompileSkill("TR-NC").reward_phase, Phase::kAlways);             // B8
}

TEST(Evaluate, CollisionPenaltyWithReason) {
  RewardProgram p = CompileSkill("OR-RV");
  Measurements m = InContact();
  m.drag_minus_n[1] = 23.1;
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);
  EXPECT_FALSE(e.succeeded());
  EXPECT_TRUE(e.terminated());
  EXPECT_EQ(e.penalties_fired, 0b01);
  EXPECT_STREQ(e.Reason(), "penalty: F-t > delta-collision (23.1 N > 20 N)");
  m.drag_minus_n[2] = 30;
  e = Evaluate(p, Th(), m);
  EXPECT_EQ(e.penalties_fired, 0b11);
  EXPECT_STREQ(
      e.Reason(),
      "penalty: F-t > delta-collision (23.1 N > 20 N); F-u > delta-collision (30 N > 20 N)");
}

TEST(Evaluate, AReasonPrintsAValueJustPastItsThresholdApartFromIt) {
  RewardProgram p = CompileSkill("OR-RV");
  Measurements m = InContact();
  m.drag_minus_n[1] = 20.004;  // %.3g alone would print "20 N > 20 N"
  EXPECT_STREQ(Evaluate(p, Th(), m).Reason(), "penalty: F-t > delta-collision (20.004 N > 20 N)");
  m.drag_minus_n[1] = 20.4;
  EXPECT_STREQ(Evaluate(p, Th(), m).Reason(), "penalty: F-t > delta-collision (20.4 N > 20 N)");
}

TEST(Evaluate, DrawerCloseTerminatesOnDragOnset) {
  // PR-OP (A2): "if F-s > delta-zero, reward" - the drawer reached its stop.
  RewardProgram p = CompileSkill("PR-OP");
  Measurements m = InContact();
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_FALSE(e.terminated());
  EXPECT_STREQ(e.Reason(), "running: not yet F-s > delta-zero (0 N <= 1 N)");
  m.drag_minus_n[0] = 6;
  e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.succeeded());
  EXPECT_STREQ(e.Reason(), "reward: F-s > delta-zero (6 N > 1 N)");
}

TEST(Evaluate, DrawerOpenNeedsReleaseAndGoal) {
  // OP-PR (A3): F+s < delta-zero AND S = goal-s.
  RewardProgram p = CompileSkill("OP-PR");
  Measurements m = InContact();
  m.drag_plus_n[0] = 4;  // still pushed by the closed drawer's stop
  m.goal[0] = 0.2;
  m.position[0] = 0.198;
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_FALSE(e.reward);
  EXPECT_EQ(e.reward_terms_met, 0b10);
  EXPECT_STREQ(e.Reason(), "running: not yet F+s < delta-zero (4 N >= 1 N)");
  m.drag_plus_n[0] = 0;
  e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.succeeded());
  EXPECT_STREQ(e.Reason(),
               "reward: F+s < delta-zero (0 N < 1 N) AND S = goal-s (|S - goal-s| = 0.002 m <= "
               "0.005 m)");
}

TEST(Evaluate, RotationalGoalIsInRadians) {
  RewardProgram p = CompileSkill("RV-RV");
  Measurements m = InContact();
  m.goal[0] = 1.0;
  m.position[0] = 0.5;
  EXPECT_STREQ(Evaluate(p, Th(), m).Reason(),
               "running: not yet S = goal-s (|S - goal-s| = 0.5 rad > 0.005 rad)");
}

TEST(Evaluate, WipeKeepsContact) {
  // PC1-PC1: F-u within (delta-zero, delta-collision), reward at the S and T goal.
  RewardProgram p = CompileSkill("Wipe");
  Measurements m = InContact();
  m.drag_minus_n[2] = 0.2;  // lost the surface
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);
  EXPECT_STREQ(e.Reason(), "penalty: F-u < delta-zero (0.2 N < 1 N)");
  m.drag_minus_n[2] = 10;
  m.position = m.goal;
  e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.succeeded());
}

TEST(Evaluate, B5PenaltiesBeforeAndRewardAfterTheTransition) {
  // PC-NC-b: slide off the table edge; U goes D>M.
  RewardProgram p = CompileSkill("PC-NC-b");
  Measurements m;
  m.drag_minus_n = {0, 0, 0.1};
  m.after_transition = false;
  EXPECT_TRUE(Evaluate(p, Th(), m).penalty);  // lost contact before reaching the edge
  m.after_transition = true;
  Evaluation e = Evaluate(p, Th(), m);  // off the edge: losing contact is the goal
  EXPECT_FALSE(e.penalty);
  EXPECT_TRUE(e.succeeded()) << e.Reason();
  m.drag_minus_n[2] = 2;  // still touching after the transition
  EXPECT_FALSE(Evaluate(p, Th(), m).reward);
}

TEST(Evaluate, B4VisionBeforeForceAfterAndGatedReward) {
  // NC-PC-b: approach the table from the side; U goes M>D.
  RewardProgram p = CompileSkill("NC-PC-b");
  Measurements m;
  m.feature[2] = 0.03;  // the table top is 3 cm off
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);
  EXPECT_STREQ(e.Reason(),
               "penalty: |U - feature-u| > delta-gap (|U - feature-u| = 0.03 m > 0.01 m)");
  m.feature[2] = 0.002;
  e = Evaluate(p, Th(), m);
  EXPECT_FALSE(e.penalty);
  EXPECT_FALSE(e.reward);  // S and T are at the goal, but the transition has not happened
  EXPECT_STREQ(e.Reason(), "running: reward terms hold but NOT(AfterTransition)");
  m.after_transition = true;
  e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);  // after the transition the contact must hold: F-u < delta-zero
  m.drag_minus_n[2] = 5;
  EXPECT_TRUE(Evaluate(p, Th(), m).succeeded());
}

TEST(Evaluate, InvalidMeasurementsAreFailSafe) {
  RewardProgram p = CompileSkill("PR-PR");
  Measurements m = InContact();
  m.drag_minus_n[1] = std::nan("");
  Evaluation e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);
  EXPECT_STREQ(e.Reason(), "penalty: F-t > delta-collision (measurement is NaN)");
  m = InContact();
  m.position[0] = std::nan("");
  m.goal[0] = 0;
  EXPECT_FALSE(Evaluate(p, Th(), m).reward);
  // An unseen visual feature cannot be matched (NC-TR, B9 on U).
  p = CompileSkill("NC-TR");
  m = Measurements{};
  m.feature_visible[2] = false;
  e = Evaluate(p, Th(), m);
  EXPECT_TRUE(e.penalty);
  EXPECT_STREQ(e.Reason(), "penalty: |U - feature-u| > delta-gap (feature-u not visible)");
}

TEST(Evaluate, ReasonIsOptional) {
  Evaluation e = Evaluate(CompileSkill("PR-PR"), Th(), InContact(), false);
  EXPECT_STREQ(e.Reason(), "");
}

// Reference semantics straight from the rule table (section 3.4): a penalty fires when its
// clause's phase is active and its condition holds; the reward holds when every reward clause
// holds and, if any clause of the skill is phased, AfterTransition is set.
bool Holds(Atom a, const Thresholds& th, const Measurements& m) {
  const int i = static_cast<int>(a.axis);
  switch (a.predicate) {
    case Predicate::kDragAboveCollision:
      return m.drag_minus_n[i] > th.delta_collision_n;
    case Predicate::kDragBelowZero:
      return m.drag_minus_n[i] < th.delta_zero_n;
    case Predicate::kDragAboveZero:
      return m.drag_minus_n[i] > th.delta_zero_n;
    case Predicate::kDragAlongBelowZero:
      return m.drag_plus_n[i] < th.delta_zero_n;
    case Predicate::kAtGoal:
      return std::fabs(m.position[i] - m.goal[i]) <= th.goal_tolerance[i];
    case Predicate::kFeatureGap:
      return std::fabs(m.position[i] - m.feature[i]) > th.delta_gap;
  }
  return false;
}

bool Active(Phase p, bool after) {
  return p == Phase::kAlways || (p == Phase::kAfterTransition) == after;
}

TEST(Evaluate, MatchesReferenceSemanticsOnRandomMeasurements) {
  sa::Rng rng(12345);
  auto force = [&rng] { return rng.Uniform(0, 30); };
  auto pos = [&rng] { return rng.Uniform(-0.01, 0.01); };
  const Thresholds th = Th();
  int rewards = 0, penalties = 0;
  for (const Skill& skill : Skills()) {
    const RewardProgram p = Compile(skill);
    for (int trial = 0; trial < 300; ++trial) {
      Measurements m;
      for (int i = 0; i < kNumAxes; ++i) {
        // Forces often exactly at / around the thresholds, positions near the goals.
        m.drag_minus_n[i] = trial % 3 == 0 ? force() : force() / 15;
        m.drag_plus_n[i] = trial % 2 == 0 ? force() : force() / 30;
        m.position[i] = pos();
        m.feature[i] = pos() * 1.5;
      }
      m.after_transition = trial % 2 == 1;
      bool penalty = false, reward = true, phased = false;
      for (int a = 0; a < kNumAxes; ++a) {
        const Rule& rule = skill.rule(static_cast<Axis>(a));
        for (const Clause& c : rule.clauses) {
          const Atom atom{c.atom.predicate, rule.along_motion ? Axis::kS : static_cast<Axis>(a)};
          phased |= c.phase != Phase::kAlways;
          if (c.effect == Effect::kPenalty) {
            penalty |= Active(c.phase, m.after_transition) && Holds(atom, th, m);
          } else {
            reward &= Holds(atom, th, m);
          }
        }
      }
      reward &= !phased || m.after_transition;
      const Evaluation e = Evaluate(p, th, m);
      ASSERT_EQ(e.penalty, penalty) << skill.name << " trial " << trial << ": " << e.Reason();
      ASSERT_EQ(e.reward, reward) << skill.name << " trial " << trial << ": " << e.Reason();
      rewards += reward;
      penalties += penalty;
    }
  }
  // The sample exercises both outcomes.
  EXPECT_GT(rewards, 100);
  EXPECT_GT(penalties, 100);
}

TEST(Evaluate, AllocatesNothing) {
  std::vector<RewardProgram> programs;
  for (const Skill& s : Skills()) programs.push_back(Compile(s));
  const Thresholds th = Th();
  Measurements m = InContact();
  m.drag_minus_n[1] = 25;
  int fired = 0;
  // Evaluate() runs every control step: it allocates nothing.
  const uint64_t before = sa::testing::AllocationCount();
  for (int step = 0; step < 200; ++step) {
    m.after_transition = step % 2;
    for (const RewardProgram& p : programs) fired += Evaluate(p, th, m).penalty;
  }
  EXPECT_EQ(sa::testing::AllocationCount() - before, 0u);
  EXPECT_GT(fired, 0);
}

TEST(Drag, FromWorldForce) {
  const double s[3] = {1, 0, 0}, t[3] = {0, 1, 0}, u[3] = {0, 0, 1};
  Measurements m;
  const double f_push_back[3] = {-4, 2, -3};  // opposes the motion
  SetDragFromForce(f_push_back, s, t, u, &m);
  EXPECT_DOUBLE_EQ(m.drag_minus_n[0], 4);
  EXPECT_DOUBLE_EQ(m.drag_plus_n[0], 0);
  EXPECT_DOUBLE_EQ(m.drag_minus_n[1], 2);
  EXPECT_DOUBLE_EQ(m.drag_minus_n[2], 3);
  const double f_push_along[3] = {5, 0, 0};  // the surface being left pushes along S (A3)
  SetDragFromForce(f_push_along, s, t, u, &m);
  EXPECT_DOUBLE_EQ(m.drag_minus_n[0], 0);
  EXPECT_DOUBLE_EQ(m.drag_plus_n[0], 5);
}

TEST(Thresholds, ValidateAndRead) {
  EXPECT_NO_THROW(ValidateThresholds(Thresholds{}));
  Thresholds bad;
  bad.delta_collision_n = 1;
  bad.delta_zero_n = 2;
  EXPECT_THROW(ValidateThresholds(bad), InputError);
  ConfigReader r = ConfigReader::FromString(
      "delta_zero_n: 0.5\ndelta_collision_n: 25\ngoal_tolerance: [0.01, 0.002, 0.002]\n", "t.yaml");
  Thresholds th = ReadThresholds(r);
  EXPECT_NO_THROW(r.Finish());
  EXPECT_DOUBLE_EQ(th.delta_zero_n, 0.5);
  EXPECT_DOUBLE_EQ(th.delta_collision_n, 25);
  EXPECT_DOUBLE_EQ(th.goal_tolerance[0], 0.01);
  EXPECT_DOUBLE_EQ(th.delta_gap, Thresholds{}.delta_gap);
  ConfigReader r2 = ConfigReader::FromString("delta_zero_n: 30\n", "t.yaml");
  try {
    ReadThresholds(r2);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be > delta_zero_n"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sa::skills
