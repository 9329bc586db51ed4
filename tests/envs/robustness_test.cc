// Randomisation beyond the demonstration error: the hand-coupling stiffness a robot
// presents, the settled-error metric of the wipe, failures grouped by their condition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "envs/baselines.h"
#include "envs/evaluate.h"
#include "envs/factory.h"

namespace sa::envs {
namespace {

std::string Config(const char* name) {
  return std::string(SA_SOURCE_DIR) + "/configs/envs/" + name + ".yaml";
}

EnvConfig WithOverride(const char* name, const std::vector<std::string>& sets) {
  EnvOverrides ov;
  for (const auto& s : sets) ov.Set(s, "test");
  return LoadEnvConfig(Config(name), "", ov);
}

// One episode in two configs that differ in a reward term only: both envs start from one seed
// and take the same actions, so the caller can assert their observations stay equal (oa, ob).
struct PairedEnvs {
  PairedEnvs(const EnvConfig& first, const EnvConfig& second, uint64_t seed)
      : a(MakeEnvs(first, 1)), b(MakeEnvs(second, 1)), oa(a[0]->spec().obs_dim), ob(oa.size()) {
    a[0]->Reset(seed, oa.data());
    b[0]->Reset(seed, ob.data());
  }
  std::pair<StepResult, StepResult> Step(const double* action) {
    const StepResult ra = a[0]->Step(action, oa.data());
    return {ra, b[0]->Step(action, ob.data())};
  }
  std::vector<std::unique_ptr<Env>> a, b;
  std::vector<double> oa, ob;
};

// The scale is drawn log-uniformly per episode within its range, and a fixed scale is exact.
TEST(HandStiffness, DrawnLogUniformlyWithinTheScaleRange) {
  EnvConfig cfg = WithOverride("pc1_pc1", {"randomisation.hand_stiffness_scale=[0.5, 2]"});
  auto envs = MakeEnvs(cfg, 1);
  std::vector<double> obs(envs[0]->spec().obs_dim);
  std::vector<double> k;
  for (uint64_t s = 0; s < 400; ++s) {
    envs[0]->Reset(s, obs.data());
    k.push_back(envs[0]->Metrics().hand_stiffness_n_per_m);
  }
  std::sort(k.begin(), k.end());
  EXPECT_GE(k.front(), 2500 - 1e-9);
  EXPECT_LE(k.back(), 10000 + 1e-9);
  EXPECT_LT(k.front(), 2700);   // the range is covered at both ends
  EXPECT_GT(k.back(), 9300);
  EXPECT_NEAR(k[200], 5000, 600);  // log-uniform: the median is the geometric mean
  EnvConfig fixed = WithOverride("pc1_pc1", {"randomisation.hand_stiffness_scale=0.5"});
  auto one = MakeEnvs(fixed, 1);
  one[0]->Reset(7, obs.data());
  EXPECT_EQ(one[0]->Metrics().hand_stiffness_n_per_m, 2500);
}

// The drawn stiffness is the stiffness the physics has: the wipe starts pressed with its drawn
// initial force (the start pose is computed from the weld and contact springs in series), so a
// softer or stiffer hand still starts at that force if, and only if, the weld has the drawn value
// (a weld left at 5 kN/m would press 13 N at x0.4). The rest before the first step is 3 s: a soft
// hand (x0.4: 2 kN/m under ~12 kg of apparent mass, damping ratio 0.13) rings for ~1 s, longer
// than the episodes' 0.1 s settle.
TEST(HandStiffness, TheDrawnStiffnessIsTheWeldsMeasuredStiffness) {
  for (const char* scale : {"0.4", "1", "2.5"}) {
    EnvConfig cfg = WithOverride("pc1_pc1", {std::string("randomisation.hand_stiffness_scale=") +
                                                 scale,
                                             "randomisation.initial_force_n=6",
                                             "episode.settle_s=3",
                                             "randomisation.max_error_deg=0",
                                             "randomisation.surface_tilt_deg=0",
                                             "contact.stiffness_n_per_m=20000"});
    auto ctrl = MakeBaseline("open-loop", cfg);
    EvalOptions o;
    o.episodes = 3;
    o.threads = 1;
    o.trace_episodes = 3;
    const EvalResult r = Evaluate(cfg, *ctrl, o);
    for (const auto& trace : r.traces) {
      ASSERT_FALSE(trace.empty());
      // The first step slides 1/4 of a step along the board: the normal force is still ~6 N.
      EXPECT_NEAR(trace[0].f_normal_n, 6.0, 0.9) << "scale " << scale;
    }
  }
}

// settled_rmse_n is the normal-force RMSE after the first kSettleSteps steps: for a PC1-PC1
// episode it is at most the whole-episode RMSE plus the transient's share, and it is reported.
TEST(SettledRmse, SkipsTheTransientOfEachWipe) {
  EnvConfig cfg = LoadEnvConfig(Config("pc1_pc1"));
  auto ctrl = MakeBaseline("classical", cfg);
  EvalOptions o;
  o.episodes = 10;
  o.threads = 2;
  o.trace_episodes = 10;
  const EvalResult r = Evaluate(cfg, *ctrl, o);
  for (size_t k = 0; k < r.episodes.size(); ++k) {
    const EpisodeMetrics& e = r.episodes[k];
    const auto& tr = r.traces[k];
    ASSERT_GT(static_cast<int>(tr.size()), kSettleSteps) << k;
    double sq = 0;
    for (size_t t = kSettleSteps; t < tr.size(); ++t) {
      const double err = tr[t].f_normal_n - cfg.pc1.target_force_n;
      sq += err * err;
    }
    const int n = static_cast<int>(tr.size()) - kSettleSteps;
    EXPECT_EQ(e.settled_steps, n);
    EXPECT_NEAR(e.settled_rmse_n, std::sqrt(sq / n), 1e-9) << k;
  }
  EXPECT_TRUE(std::isfinite(r.summary.settled_rmse_n));
  const Json j = SummaryJson(r);
  EXPECT_NE(j.Dump().find("settled_rmse_n"), std::string::npos);
  // The direction skills have no such metric.
  EnvConfig pr = LoadEnvConfig(Config("pr_pr"));
  auto cl = MakeBaseline("classical", pr);
  o.trace_episodes = 0;
  EXPECT_FALSE(std::isfinite(Evaluate(pr, *cl, o).summary.settled_rmse_n));
}

// PC1-PC1's error_integral: an 11th scene value err_sum, the running sum of the normal force error
// the observation shows ((dfhat.n) (f_desk + 1/2) f_step, the PI's integral), zero at the start.
TEST(ErrorIntegral, SumsTheObservedNormalErrorEveryStep) {
  EnvConfig cfg = LoadEnvConfig(Config("pc1_pc1"));
  cfg.common.history_steps = 0;
  cfg.common.error_integral = true;
  cfg.common.normal_error = false;
  auto envs = MakeEnvs(cfg, 1);
  ASSERT_EQ(envs[0]->spec().obs_dim, 11);
  EXPECT_EQ(envs[0]->spec().obs_names[10], "err_sum");
  std::vector<double> obs(11);
  envs[0]->Reset(5, obs.data());
  EXPECT_EQ(obs[10], 0.0);
  double sum = 0;
  for (double u : {0.5, -0.2, 1.0, 0.0}) {
    envs[0]->Step(&u, obs.data());
    const double along_n = obs[6] * obs[0] + obs[7] * obs[1] + obs[8] * obs[2];
    if (obs[6] * obs[6] + obs[7] * obs[7] + obs[8] * obs[8] > 0.5)
      sum += along_n * (obs[9] + 0.5) * cfg.common.f_step_n;
    EXPECT_NEAR(obs[10], sum, 1e-12);
  }
  EXPECT_NE(sum, 0.0);  // the steps pressed off f_c
}

TEST(Failures, GroupedByTheirConditionWithoutValues) {
  EXPECT_EQ(FailureCondition("penalty: F-t > delta-collision (23.1 N > 20 N) at step 12"),
            "penalty: F-t > delta-collision");
  EXPECT_EQ(FailureCondition("penalty: F-t > delta-collision (23.1 N > 20 N); F-u > "
                             "delta-collision (30 N > 20 N) at step 3"),
            "penalty: F-t > delta-collision; F-u > delta-collision");
  EXPECT_EQ(FailureCondition("goal not reached"), "goal not reached");
}

// reward.direction_cost_n_per_deg: the same episode and actions with and without the cost differ
// in reward by exactly the cost times the angle between c_t and the door's true tangent, and in
// nothing else (the cost is a reward term, not physics).
TEST(DirectionCost, ChargesTheEstimatesAngleToTheTrueDirection) {
  for (const char* skill : {"rv_rv", "pr_pr"}) {
    EnvConfig plain = WithOverride(skill, {"reward.direction_cost_n_per_deg=0"});
    EnvConfig costly = WithOverride(skill, {"reward.direction_cost_n_per_deg=0.5"});
    ASSERT_EQ(costly.direction.direction_cost_n_per_deg, 0.5);
    PairedEnvs p(plain, costly, 11);
    std::vector<double> act(p.a[0]->spec().act_dim, 0.0);
    double charged = 0;
    for (int t = 0; t < 30; ++t) {
      act[0] = 0.3 * std::sin(0.4 * t);  // turn the estimate about
      act[1] = -0.2;
      const auto [ra, rb] = p.Step(act.data());
      ASSERT_EQ(p.oa, p.ob) << skill << " step " << t;
      const double angle = p.b[0]->Metrics().final_dir_error_deg;
      ASSERT_GT(angle, 0.0);
      EXPECT_NEAR(ra.reward - rb.reward, 0.5 * angle, 1e-9) << skill << " step " << t;
      charged += ra.reward - rb.reward;
      if (ra.terminated || ra.truncated) break;
    }
    EXPECT_GT(charged, 0.0) << skill;
  }
}

// thresholds.reward_force_error: true_normal charges the force along the real surface normal:
// with no demonstration error it is the observed-normal reward exactly, with 10 deg it differs;
// the physics and the observations are the same either way.
TEST(TrueNormalReward, MeasuresTheForceAlongTheRealNormal) {
  for (double error_deg : {0.0, 10.0}) {
    EnvConfig observed = WithOverride("pc1_pc1", {"thresholds.reward_force_error=normal"});
    EnvConfig real = WithOverride("pc1_pc1", {"thresholds.reward_force_error=true_normal"});
    observed.common.fixed_error_deg = real.common.fixed_error_deg = error_deg;
    PairedEnvs p(observed, real, 3);
    double differ = 0;
    for (int t = 0; t < 30; ++t) {
      const double act = 0.2 * std::sin(0.3 * t);
      const auto [ra, rb] = p.Step(&act);
      ASSERT_EQ(p.oa, p.ob) << error_deg << " deg, step " << t;
      if (error_deg == 0) {
        EXPECT_NEAR(ra.reward, rb.reward, 1e-12) << "step " << t;
      }
      differ = std::max(differ, std::fabs(ra.reward - rb.reward));
      if (ra.terminated || ra.truncated) break;
    }
    if (error_deg > 0) {
      EXPECT_GT(differ, 0.05);
    }
  }
}

// reward.action_rate_cost (PC1-PC1): with and without it the same episode differs in reward by
// exactly the cost times |a_t - a_{t-1}| (clipped actions, a_{-1} = 0), and in nothing else.
TEST(ActionRateCost, ChargesTheChangeOfTheNormalAction) {
  EnvConfig plain = LoadEnvConfig(Config("pc1_pc1"));
  EnvConfig costly = WithOverride("pc1_pc1", {"reward.action_rate_cost=2"});
  ASSERT_EQ(costly.pc1.action_rate_cost, 2.0);
  PairedEnvs p(plain, costly, 3);
  double prev = 0;
  int charged = 0;
  for (double u : {0.1, 0.1, -0.15, 1.5, -0.8, 0.05}) {
    const auto [ra, rb] = p.Step(&u);
    ASSERT_EQ(p.oa, p.ob);
    const double clipped = std::clamp(u, -1.0, 1.0);
    EXPECT_NEAR(ra.reward - rb.reward, 2.0 * std::fabs(clipped - prev), 1e-12) << "u " << u;
    charged += ra.reward != rb.reward;
    prev = clipped;
    ASSERT_FALSE(ra.terminated || ra.truncated);
  }
  EXPECT_EQ(charged, 5);  // every step but the repeated 0.1
}

// reward.action_cost (PC1-PC1): the same episode differs in reward by exactly the cost times
// |a_t| (the clipped policy action: in a residual env the correction, not the PI's d_n).
TEST(ActionCost, ChargesThePolicysCorrection) {
  EnvConfig plain = WithOverride("pc1_pc1", {"reward.action_cost=0"});
  ASSERT_TRUE(plain.common.residual_on_classical);
  EnvConfig costly = WithOverride("pc1_pc1", {"reward.action_cost=3"});
  ASSERT_EQ(costly.pc1.action_cost, 3.0);
  PairedEnvs p(plain, costly, 5);
  for (double u : {0.0, 0.2, -0.3, 1.7, 0.0}) {
    const auto [ra, rb] = p.Step(&u);
    ASSERT_EQ(p.oa, p.ob);
    EXPECT_NEAR(ra.reward - rb.reward, 3.0 * std::fabs(std::clamp(u, -1.0, 1.0)), 1e-12) << u;
    ASSERT_FALSE(ra.terminated || ra.truncated);
  }
}

}  // namespace
}  // namespace sa::envs
