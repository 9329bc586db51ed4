// The skill agent (skills/agent.h): action decoding, the observation's noise floor and bins, the
// history order, the speed ramp and the step check, and no allocation per step.
#include "skills/agent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/support/alloc_counter.h"

namespace sa::skills {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

AgentConfig Direction(ContactSkill skill = ContactSkill::kPrPr) {
  AgentConfig c;
  c.skill = skill;
  c.turn_hand = skill == ContactSkill::kRvRv;
  return c;  // step 5 mm, ramp 3, dc_max 0.05, yield_max 5 mm, floor 0.5 N, f_step 1 N
}

AgentConfig Wipe() {
  AgentConfig c;
  c.skill = ContactSkill::kPc1Pc1;
  return c;  // f_c 10 N, dn_max 3 mm, f_max 15
}

void ExpectNear(const Vector3d& a, const Vector3d& b, double tol = 1e-15) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

std::vector<double> Begin(const AgentConfig& cfg, const Demonstration& demo, AgentState* s,
                          const Vector3d& p = Vector3d::Zero(),
                          const Quaterniond& q = Quaterniond::Identity()) {
  std::vector<double> obs(MakeAgentSpec(cfg).obs_dim);
  BeginEpisode(cfg, p, q, demo, s, obs.data());
  return obs;
}

Demonstration AlongX() {
  Demonstration d;
  d.direction = Vector3d::UnitX();
  return d;
}

TEST(Agent, SpecNamesTheEnvsSpaces) {
  const AgentSpec pr = MakeAgentSpec(Direction());
  EXPECT_EQ(pr.obs_dim, 7);
  EXPECT_EQ(pr.act_dim, 6);
  EXPECT_EQ(pr.obs_names[6], "f_desc");
  EXPECT_EQ(pr.act_names[3], "yield_x");
  AgentConfig only = Direction();
  only.direction_only = true;
  EXPECT_EQ(MakeAgentSpec(only).act_dim, 3);
  AgentConfig wipe = Wipe();
  wipe.history_steps = 2;
  const AgentSpec pc = MakeAgentSpec(wipe);
  EXPECT_EQ(pc.scene_obs_dim, 10);
  EXPECT_EQ(pc.obs_dim, 32);  // 10 + 2 x (10 + 1), README
  EXPECT_EQ(pc.obs_names[10], "prev1_n_x");
  EXPECT_EQ(pc.obs_names[20], "prev1_d_n");
  EXPECT_EQ(pc.obs_names[31], "prev2_d_n");
}

TEST(Agent, StepLengthRampsUp) {
  const AgentConfig c = Direction();
  EXPECT_DOUBLE_EQ(StepLength(c, 0), 0.005 / 4);
  EXPECT_DOUBLE_EQ(StepLength(c, 1), 0.005 / 2);
  EXPECT_DOUBLE_EQ(StepLength(c, 2), 0.005 * 3 / 4);
  EXPECT_EQ(StepLength(c, 3), 0.005);
  EXPECT_EQ(StepLength(c, 100), 0.005);
}

TEST(Agent, DecodesDirectionCorrectionAndYield) {
  const AgentConfig cfg = Direction();
  AgentState s;
  Begin(cfg, AlongX(), &s, Vector3d(1, 2, 3));
  for (int t = 0; t < 3; ++t) {  // past the ramp, straight on
    const double zero[6] = {};
    DecodeAction(cfg, zero, &s);
  }
  const Vector3d p0 = s.p_cmd;
  ExpectNear(p0, Vector3d(1 + 0.005 * 6 / 4, 2, 3));
  // dc = (0, 0.05, 0); the yield (2.5 mm, 0, 2.5 mm) loses its part along c_new.
  const double a[6] = {0, 1, 0, 0.5, 0, 0.5};
  const AgentMove m = DecodeAction(cfg, a, &s);
  const Vector3d c_new = Vector3d(1, 0.05, 0).normalized();
  ExpectNear(s.c, c_new);
  Vector3d yield(0.0025, 0, 0.0025);
  yield -= yield.dot(c_new) * c_new;
  ASSERT_LT(yield.norm(), 0.005);  // within the step: not clamped
  EXPECT_EQ(m.step_m, 0.005);
  ExpectNear(m.p_from, p0);
  ExpectNear(m.p_to, p0 + 0.005 * c_new + yield);
  ExpectNear(s.p_cmd, m.p_to);
  EXPECT_NEAR(yield.dot(c_new), 0, 1e-18);
  EXPECT_TRUE(m.q_to.isApprox(Quaterniond::Identity()));  // PR-PR: the hand does not turn
  EXPECT_EQ(s.t, 4);
}

TEST(Agent, YieldIsClampedToTheRampedStepAndActionsToOne) {
  const AgentConfig cfg = Direction();
  AgentState s;
  Begin(cfg, AlongX(), &s);
  const double a[6] = {0, 0, 0, 0, 7, 0};  // clipped to 1: 5 mm, more than the first step
  const AgentMove m = DecodeAction(cfg, a, &s);
  EXPECT_EQ(m.step_m, 0.005 / 4);
  ExpectNear(m.p_to, Vector3d(0.005 / 4, 0.005 / 4, 0));
  EXPECT_EQ(s.last_action[4], 1.0);
}

TEST(Agent, DirectionOnlyHasNoYieldAndACancelledCorrectionKeepsTheDirection) {
  AgentConfig cfg = Direction();
  cfg.direction_only = true;
  cfg.dc_max = 1;
  AgentState s;
  Begin(cfg, AlongX(), &s);
  const double a[3] = {-1, 0, 0};  // c + dc = 0
  const AgentMove m = DecodeAction(cfg, a, &s);
  ExpectNear(s.c, Vector3d::UnitX());
  ExpectNear(m.p_to, Vector3d(0.005 / 4, 0, 0));
}

TEST(Agent, RvRvTurnsTheHandWithTheDirection) {
  const AgentConfig cfg = Direction(ContactSkill::kRvRv);
  AgentState s;
  const Quaterniond q0(Eigen::AngleAxisd(0.3, Vector3d::UnitZ()));
  Begin(cfg, AlongX(), &s, Vector3d::Zero(), q0);
  const double a[6] = {0, 1, 0, 0, 0, 0};
  const AgentMove m = DecodeAction(cfg, a, &s);
  const Vector3d c_new = Vector3d(1, 0.05, 0).normalized();
  const Quaterniond want = Quaterniond::FromTwoVectors(Vector3d::UnitX(), c_new) * q0;
  EXPECT_TRUE(m.q_to.isApprox(want, 1e-15));
  EXPECT_NEAR(Eigen::AngleAxisd(m.q_to * q0.inverse()).angle(), std::atan(0.05), 1e-12);
  EXPECT_TRUE(m.q_from.isApprox(q0));
}

TEST(Agent, WipeStepsAlongDAndPressesAlongN) {
  const AgentConfig cfg = Wipe();
  Demonstration demo;
  demo.normal = Vector3d::UnitZ();
  demo.wipe_direction = Vector3d::UnitX();
  AgentState s;
  Begin(cfg, demo, &s, Vector3d(0, 0, -0.001));
  const double a[1] = {-0.5};
  const AgentMove m = DecodeAction(cfg, a, &s);
  ExpectNear(m.p_to, Vector3d(0.005 / 4, 0, -0.001 - 0.0015));
  EXPECT_TRUE(m.q_to.isApprox(Quaterniond::Identity()));
}

// A residual wipe agent adds the PI's d_n on the current observation to the policy's:
// d_n = kp e + ki sum(e) + dn_max a, clamped to dn_max, with the PI's sum frozen while it saturates.
TEST(Agent, ResidualWipeAddsThePiLawToThePolicysCorrection) {
  AgentConfig cfg = Wipe();
  cfg.residual_on_classical = true;
  cfg.pi_kp_m_per_n = 2e-4;
  cfg.pi_ki_m_per_n = 2e-5;
  Demonstration demo;
  demo.normal = Vector3d::UnitZ();
  demo.wipe_direction = Vector3d::UnitX();
  AgentState s;
  const std::vector<double> first = Begin(cfg, demo, &s);
  // At rest: df = -f_c n, 10 bins, so the observed normal error is -(10 + 1/2) N.
  EXPECT_DOUBLE_EQ(ObservedNormalError(cfg.f_step_n, first.data()), -10.5);
  const double a[1] = {0.25};
  AgentMove m = DecodeAction(cfg, a, &s);
  // e < 0 (too little force): the PI moves the hand along -n, into the surface.
  const double pi1 = 2e-4 * -10.5 + 2e-5 * -10.5;
  EXPECT_NEAR((m.p_to - m.p_from).dot(demo.normal), pi1 + 0.25 * 0.003, 1e-15);
  std::vector<double> obs(10);
  Observe(cfg, Vector3d(0, 0, 12.3), &s, obs.data());  // 2 bins above f_c: e = +2.5 N
  m = DecodeAction(cfg, a, &s);
  const double pi2 = 2e-4 * 2.5 + 2e-5 * (-10.5 + 2.5);
  EXPECT_NEAR((m.p_to - m.p_from).dot(demo.normal), pi2 + 0.25 * 0.003, 1e-15);
  // A large error saturates the PI at dn_max and the sum is not taken; the total is clamped too.
  Observe(cfg, Vector3d(0, 0, 100), &s, obs.data());
  const double one[1] = {1};
  m = DecodeAction(cfg, one, &s);
  EXPECT_NEAR((m.p_to - m.p_from).dot(demo.normal), 0.003, 1e-15);
  EXPECT_DOUBLE_EQ(s.pi.integral_n, -10.5 + 2.5);
  // Without the residual, the same action is the policy's alone.
  AgentState plain;
  Begin(Wipe(), demo, &plain);
  m = DecodeAction(Wipe(), a, &plain);
  EXPECT_NEAR((m.p_to - m.p_from).dot(demo.normal), 0.25 * 0.003, 1e-15);
}

// The correction's dead zone z: a correction |a| <= z leaves the PI's d_n alone, a larger one is
// applied as |a| - z with its sign (continuous at the edge); the history keeps the policy's
// clipped a; ActionForDeadZoned inverts it, reaching a full correction from beyond 1.
TEST(Agent, ResidualWipeCorrectionHasADeadZone) {
  AgentConfig cfg = Wipe();
  cfg.residual_on_classical = true;
  cfg.pi_kp_m_per_n = 2e-4;
  cfg.history_steps = 1;
  cfg.correction_dead_zone = 0.1;
  AgentConfig pi_only = cfg;
  pi_only.correction_dead_zone = 0;
  Demonstration demo;
  demo.normal = Vector3d::UnitZ();
  demo.wipe_direction = Vector3d::UnitX();
  const double pi = 2e-4 * -10.5;  // at rest the observed error is -10.5 N
  EXPECT_DOUBLE_EQ(DeadZoned(ActionForDeadZoned(1.0, 0.1), 0.1), 1.0);
  EXPECT_DOUBLE_EQ(DeadZoned(1.5, 0.1), 1.0);
  for (const double a : {0.0, 0.05, -0.1, 0.3, -0.3, 1.0}) {
    AgentState s, p;
    Begin(cfg, demo, &s);
    Begin(pi_only, demo, &p);
    const double shrunk = std::fabs(a) <= 0.1 ? 0.0 : std::copysign(std::fabs(a) - 0.1, a);
    EXPECT_DOUBLE_EQ(DeadZoned(a, 0.1), shrunk) << a;
    if (shrunk != 0) {
      EXPECT_DOUBLE_EQ(ActionForDeadZoned(shrunk, 0.1), a) << a;
    }
    const AgentMove m = DecodeAction(cfg, &a, &s);
    const AgentMove ref = DecodeAction(pi_only, &shrunk, &p);
    EXPECT_NEAR((m.p_to - m.p_from).dot(demo.normal), std::max(pi + shrunk * 0.003, -0.003), 1e-15)
        << a;
    ExpectNear(m.p_to, ref.p_to);
    std::vector<double> obs(MakeAgentSpec(cfg).obs_dim);
    Observe(cfg, Vector3d(0, 0, 10), &s, obs.data());
    EXPECT_DOUBLE_EQ(obs[10 + 10], a);  // the history's action: the policy's own
  }
}

// The admittance (the PR-PR / RV-RV classical law) turns the motion along the force the
// constraint exerts and yields to it: dc = k f_perp / |f|, yield = g f_perp on the force the
// observation allows (its bin's centre), nothing inside the dead band.
TEST(Agent, AdmittanceTurnsTowardTheForcesOrthogonalPart) {
  const AgentConfig cfg = Direction();
  const AdmittanceGains g{0.02, 2e-4, 0.5};
  // c = x; the force points back along -x and up along +z: 2 bins, |f| ~ 2.5 N.
  const Vector3d u = Vector3d(-1, 0, 1).normalized();
  const double obs[7] = {1, 0, 0, u.x(), u.y(), u.z(), 2};
  double a[6];
  AdmittanceAction(cfg, g, obs, a);
  const Vector3d f_perp = Vector3d(0, 0, u.z() * 2.5);
  EXPECT_NEAR(a[0], 0, 1e-15);
  EXPECT_NEAR(a[2], 0.02 * f_perp.z() / 2.5 / 0.05, 1e-15);  // toward +z, the force's side
  EXPECT_NEAR(a[5], 2e-4 * f_perp.z() / 0.005, 1e-15);
  EXPECT_GT(a[2], 0);
  const double quiet[7] = {1, 0, 0, 0, 0, 0, 0};  // below the noise floor: no correction
  AdmittanceAction(cfg, g, quiet, a);
  for (double v : a) EXPECT_EQ(v, 0);
}

// A residual PR-PR / RV-RV agent decodes clip(a + the admittance's action on o_t, -1, 1); the
// history keeps the policy's own (clipped) action.
TEST(Agent, ResidualDirectionAgentAddsTheAdmittanceToThePolicysCorrection) {
  AgentConfig cfg = Direction();
  cfg.history_steps = 1;
  cfg.residual_on_classical = true;
  cfg.admittance = {0.02, 2e-4, 0.5};
  AgentConfig plain = cfg;
  plain.residual_on_classical = false;
  AgentState s, p;
  Begin(cfg, AlongX(), &s);
  Begin(plain, AlongX(), &p);
  const double a[6] = {0, 0, 0.5, 0, 0, 0.2};
  // At rest (no force) the base is zero: the same move as the plain agent's.
  AgentMove ms = DecodeAction(cfg, a, &s), mp = DecodeAction(plain, a, &p);
  ExpectNear(ms.p_to, mp.p_to);
  std::vector<double> obs(MakeAgentSpec(cfg).obs_dim), obs_p(obs.size());
  const Vector3d f(-3, 0, 3);
  Observe(cfg, f, &s, obs.data());
  Observe(plain, f, &p, obs_p.data());
  double base[6], sum[6];
  AdmittanceAction(cfg, cfg.admittance, obs.data(), base);
  for (int i = 0; i < 6; ++i) sum[i] = std::clamp(a[i] + base[i], -1.0, 1.0);
  ms = DecodeAction(cfg, a, &s);
  mp = DecodeAction(plain, sum, &p);
  ExpectNear(ms.p_to, mp.p_to);
  EXPECT_TRUE(ms.q_to.isApprox(mp.q_to));
  EXPECT_GT(base[2], 0.1);  // the base did act
  // The history holds the policy's action, not the sum.
  Observe(cfg, f, &s, obs.data());
  EXPECT_DOUBLE_EQ(obs[7 + 7 + 2], 0.5);
}

// normal_error appends e_n, the normal force error the paper's ten values encode, after err_sum.
TEST(Agent, WipeObservesTheNormalErrorAfterItsSum) {
  AgentConfig cfg = Wipe();
  cfg.error_integral = true;
  cfg.normal_error = true;
  const AgentSpec spec = MakeAgentSpec(cfg);
  ASSERT_EQ(spec.obs_dim, 12);
  EXPECT_EQ(spec.obs_names[10], "err_sum");
  EXPECT_EQ(spec.obs_names[11], "e_n");
  Demonstration demo;
  demo.normal = Vector3d::UnitZ();
  demo.wipe_direction = Vector3d::UnitX();
  AgentState s;
  const std::vector<double> first = Begin(cfg, demo, &s);
  EXPECT_EQ(first[10], 0.0);    // nothing summed before the first step
  EXPECT_EQ(first[11], -10.5);  // at rest: df = -f_c n, 10 bins
  std::vector<double> obs(12);
  const double a[1] = {0};
  DecodeAction(cfg, a, &s);
  Observe(cfg, Vector3d(0, 0, 12.3), &s, obs.data());  // 2 bins over f_c
  EXPECT_EQ(obs[11], 2.5);
  EXPECT_EQ(obs[10], 2.5);
  DecodeAction(cfg, a, &s);
  Observe(cfg, Vector3d(0, 0, 7.5), &s, obs.data());  // 2 bins under
  EXPECT_EQ(obs[11], -2.5);
  EXPECT_EQ(obs[10], 0.0);
  cfg.error_integral = false;  // e_n alone takes err_sum's place
  EXPECT_EQ(MakeAgentSpec(cfg).obs_names[10], "e_n");
}

TEST(Agent, ObservesUnitForceWithNoiseFloorAndMagnitudeBins) {
  const AgentConfig cfg = Direction();
  AgentState s;
  const std::vector<double> first = Begin(cfg, AlongX(), &s);
  EXPECT_EQ(first, (std::vector<double>{1, 0, 0, 0, 0, 0, 0}));  // at rest: no force
  std::vector<double> obs(7);
  const double zero[6] = {};
  DecodeAction(cfg, zero, &s);
  Observe(cfg, Vector3d(0.3, 0.3, 0), &s, obs.data());  // |f| = 0.42 N: under the floor
  EXPECT_EQ(obs, (std::vector<double>{1, 0, 0, 0, 0, 0, 0}));
  DecodeAction(cfg, zero, &s);
  Observe(cfg, Vector3d(0, -3, 4), &s, obs.data());  // 5 N
  EXPECT_EQ(obs, (std::vector<double>{1, 0, 0, 0, -0.6, 0.8, 5}));
  DecodeAction(cfg, zero, &s);
  Observe(cfg, Vector3d(0, 0, 4.99), &s, obs.data());
  EXPECT_EQ(obs[6], 4);
  DecodeAction(cfg, zero, &s);
  Observe(cfg, Vector3d(1e4, 0, 0), &s, obs.data());
  EXPECT_EQ(obs[6], 100);  // saturates
}

TEST(Agent, WipeObservesTheForceError) {
  const AgentConfig cfg = Wipe();
  Demonstration demo;
  demo.normal = Vector3d::UnitZ();
  demo.wipe_direction = Vector3d::UnitX();
  AgentState s;
  const std::vector<double> first = Begin(cfg, demo, &s);
  // df = 0 - f_c n: the error points against n, 10 bins.
  EXPECT_EQ(first, (std::vector<double>{0, 0, 1, 1, 0, 0, 0, 0, -1, 10}));
  std::vector<double> obs(10);
  const double a[1] = {0};
  DecodeAction(cfg, a, &s);
  Observe(cfg, Vector3d(0.2, 0, 10.1), &s, obs.data());  // |df| = 0.22 N: under the floor
  EXPECT_EQ(obs, (std::vector<double>{0, 0, 1, 1, 0, 0, 0, 0, 0, 0}));
  DecodeAction(cfg, a, &s);
  Observe(cfg, Vector3d(0, 0, 200), &s, obs.data());
  EXPECT_EQ(obs[9], 16);  // f_max + 1
  EXPECT_EQ(WipeForceErrorSteps(cfg, s, Vector3d(0, 0, 200)), 190);
}

TEST(Agent, HistoryHoldsPreviousObservationsAndClippedActionsNewestFirst) {
  AgentConfig cfg = Direction();
  cfg.direction_only = true;
  cfg.history_steps = 2;
  AgentState s;
  const std::vector<double> o0 = Begin(cfg, AlongX(), &s);
  ASSERT_EQ(o0.size(), 27u);  // 7 + 2 x (7 + 3)
  auto entry = [](const std::vector<double>& obs, int k) {  // prev-k (observation, action)
    return std::vector<double>(obs.begin() + 7 + 10 * (k - 1), obs.begin() + 7 + 10 * k);
  };
  auto cat = [](std::vector<double> o, std::vector<double> a) {
    o.insert(o.end(), a.begin(), a.end());
    return o;
  };
  const std::vector<double> scene0(o0.begin(), o0.begin() + 7);
  EXPECT_EQ(entry(o0, 1), cat(scene0, {0, 0, 0}));  // at rest before the first step
  EXPECT_EQ(entry(o0, 2), cat(scene0, {0, 0, 0}));
  std::vector<double> o1(27), o2(27);
  const double a1[3] = {0.5, 2, 0};
  DecodeAction(cfg, a1, &s);
  Observe(cfg, Vector3d(0, 2, 0), &s, o1.data());
  EXPECT_EQ(entry(o1, 1), cat(scene0, {0.5, 1, 0}));  // (o_0, clipped a_1)
  EXPECT_EQ(entry(o1, 2), cat(scene0, {0, 0, 0}));
  const std::vector<double> scene1(o1.begin(), o1.begin() + 7);
  EXPECT_EQ(scene1[4], 1.0);
  const double a2[3] = {0, 0, -0.25};
  DecodeAction(cfg, a2, &s);
  Observe(cfg, Vector3d::Zero(), &s, o2.data());
  EXPECT_EQ(entry(o2, 1), cat(scene1, {0, 0, -0.25}));
  EXPECT_EQ(entry(o2, 2), cat(scene0, {0.5, 1, 0}));
}

TEST(Agent, StepCheckEvaluatesTheSkillsProgram) {
  const RewardProgram prog = CompileSkill("PR-PR");
  Thresholds th;
  th.delta_zero_n = 0.5;
  th.delta_collision_n = 20;
  const Vector3d s = Vector3d::UnitX(), t = Vector3d::UnitY(), u = Vector3d::UnitZ();
  Evaluation e = CheckStep(prog, th, Vector3d(-3, 5, 0), s, t, u, 0.1, 0.1, 0.01, false);
  EXPECT_FALSE(e.penalty);
  EXPECT_TRUE(e.reward);  // S = goal-s
  e = CheckStep(prog, th, Vector3d(-3, 5, 0), s, t, u, 0.05, 0.1, 0.01, false);
  EXPECT_FALSE(e.reward);
  e = CheckStep(prog, th, Vector3d(0, -25, 0), s, t, u, 0.1, 0.1, 0.01, true);
  EXPECT_TRUE(e.penalty);
  EXPECT_NE(std::string(e.Reason()).find("F-t > delta-collision"), std::string::npos)
      << e.Reason();
  e = CheckStep(prog, th, Vector3d(0, -25, 0), s, t, u, 0.1, 0.1, 0.01, false);
  EXPECT_STREQ(e.Reason(), "");
}

TEST(Agent, StepsAllocateNothingAfterBegin) {
  for (const AgentConfig& base : {Direction(ContactSkill::kRvRv), Wipe()}) {
    AgentConfig cfg = base;
    cfg.history_steps = 2;
    Demonstration demo;
    demo.direction = demo.normal = Vector3d::UnitZ();
    demo.wipe_direction = Vector3d::UnitX();
    AgentState s;
    std::vector<double> obs = Begin(cfg, demo, &s);
    const RewardProgram prog = CompileSkill(Name(cfg.skill));
    const Thresholds th;
    const double a[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6};
    const uint64_t before = testing::AllocationCount();
    for (int i = 0; i < 10; ++i) {
      DecodeAction(cfg, a, &s);
      Observe(cfg, Vector3d(1, 2, 3), &s, obs.data());
      CheckStep(prog, th, Vector3d(1, 2, 3), Vector3d::UnitX(), Vector3d::UnitY(),
                Vector3d::UnitZ(), 0, 1, 0.01, false);
    }
    EXPECT_EQ(testing::AllocationCount(), before) << Name(cfg.skill);
  }
}

}  // namespace
}  // namespace sa::skills
