#include "policies/policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "common/config.h"
#include "common/rng.h"
#include "tests/support/alloc_counter.h"

namespace sa::policies {
namespace {

std::string ErrorOf(PolicyData d) {
  try {
    Policy::FromData(std::move(d), "p.h5");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The documented deterministic action (policy.h), through MlpForward.
void ManualAct(const PolicyData& d, const double* obs, MlpWorkspace& ws, double* action) {
  std::vector<double> z(d.obs_dim());
  for (int i = 0; i < d.obs_dim(); ++i)
    z[i] = std::clamp((obs[i] - d.obs_norm.mean[i]) / std::sqrt(d.obs_norm.var[i] + d.obs_norm.eps),
                      -d.obs_norm.clip, d.obs_norm.clip);
  MlpForward(d.actor, z.data(), ws, action);
  for (int k = 0; k < d.act_dim(); ++k) action[k] = std::clamp(action[k], -1.0, 1.0);
}

TEST(Policy, ActEqualsMlpForwardBitForBitOn10000Observations) {
  const PolicyData d = RandomPolicyData(10, {64, 64}, 3, 42);
  auto policy = Policy::FromData(d);
  PolicyWorkspace ws(*policy);
  MlpWorkspace mws;
  mws.Resize(d.actor);
  Rng g(1);
  int clipped = 0;
  for (int i = 0; i < 10000; ++i) {
    double obs[10], a[3], b[3];
    for (double& v : obs) v = 3 * g.Normal();
    if (i % 1000 == 0) obs[0] = 1e6;  // exercises the observation clip
    policy->Act(obs, ws, a);
    ManualAct(d, obs, mws, b);
    ASSERT_EQ(0, std::memcmp(a, b, sizeof(a))) << "observation " << i;
    clipped += std::fabs(a[0]) == 1.0;
  }
  EXPECT_LT(clipped, 5000);  // most actions are inside the bounds (the test is not vacuous)
}

TEST(Policy, ActAllocatesNothing) {
  auto policy = Policy::FromData(RandomPolicyData(10, {64, 64}, 3, 1));
  PolicyWorkspace ws(*policy);
  sa::Rng rng(5);
  double obs[10] = {0.1, 0.2, -0.3, 0.4, 0.5, 0.6, -0.7, 0.8, 0.9, 1.0}, a[3], noise[3] = {1, -1, 0};
  policy->Act(obs, ws, a);  // warm-up (lazy kernel selection)
  const uint64_t before = testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {
    policy->Act(obs, ws, a);
    policy->ActWithNoise(obs, noise, ws, a);
    policy->ActStochastic(obs, ws, rng, a);
    obs[0] = a[0];
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  // The counter works: an allocation is seen.
  auto* p = new std::vector<double>(3);
  EXPECT_GT(testing::AllocationCount() - before, 0u);
  delete p;
}

TEST(Policy, StochasticActions) {
  PolicyData d = RandomPolicyData(4, {16}, 2, 3);
  d.action_low = {-100, -100};  // wide bounds: no clipping in this test
  d.action_high = {100, 100};
  auto policy = Policy::FromData(d);
  PolicyWorkspace ws(*policy);
  const double obs[4] = {0.1, -0.2, 0.3, 0.05};
  double mean[2], a[2], zero[2] = {0, 0};
  policy->Act(obs, ws, mean);
  policy->ActWithNoise(obs, zero, ws, a);
  EXPECT_EQ(0, std::memcmp(mean, a, sizeof(a)));
  const double one[2] = {1, 1};
  policy->ActWithNoise(obs, one, ws, a);
  for (int k = 0; k < 2; ++k) EXPECT_DOUBLE_EQ(a[k], mean[k] + std::exp(d.log_std[k]));
  // Same generator state, same actions; the sample moments match mean and exp(log_std).
  sa::Rng r1(9), r2(9);
  double s[2] = {0, 0}, s2[2] = {0, 0};
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double b[2];
    policy->ActStochastic(obs, ws, r1, a);
    policy->ActStochastic(obs, ws, r2, b);
    ASSERT_EQ(0, std::memcmp(a, b, sizeof(a)));
    for (int k = 0; k < 2; ++k) {
      s[k] += a[k];
      s2[k] += (a[k] - mean[k]) * (a[k] - mean[k]);
    }
  }
  for (int k = 0; k < 2; ++k) {
    const double sd = std::exp(d.log_std[k]);
    EXPECT_NEAR(s[k] / n, mean[k], 4 * sd / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(s2[k] / n), sd, 0.03 * sd);
  }
}

TEST(Policy, ActionScalingAndBounds) {
  PolicyData d = RandomPolicyData(3, {8}, 2, 4);
  d.action_scale = {2.0, 0.5};
  d.action_offset = {0.1, -0.1};
  d.action_low = {-0.3, -1};
  d.action_high = {0.3, 1};
  auto policy = Policy::FromData(d);
  PolicyWorkspace ws(*policy);
  Rng g(2);
  for (int i = 0; i < 100; ++i) {
    double obs[3] = {g.Normal(), g.Normal(), g.Normal()}, mu[2], a[2];
    policy->ActorOutput(obs, ws, mu);
    policy->Act(obs, ws, a);
    EXPECT_EQ(a[0], std::clamp(0.1 + 2.0 * mu[0], -0.3, 0.3));
    EXPECT_EQ(a[1], std::clamp(-0.1 + 0.5 * mu[1], -1.0, 1.0));
  }
}

TEST(Policy, NormalisationDisabledPassesObservationsThrough) {
  PolicyData d = RandomPolicyData(3, {8}, 1, 5);
  d.obs_norm.enabled = false;
  auto policy = Policy::FromData(d);
  PolicyWorkspace ws(*policy);
  MlpWorkspace mws;
  mws.Resize(d.actor);
  const double obs[3] = {30, -2, 0.5};
  double mu[1], want[1];
  policy->ActorOutput(obs, ws, mu);
  MlpForward(d.actor, obs, mws, want);
  EXPECT_EQ(mu[0], want[0]);
}

TEST(Policy, SharedByThreadsGivesTheSameActions) {
  auto policy = Policy::FromData(RandomPolicyData(10, {64, 64}, 3, 8));
  std::vector<double> obs(10 * 2000);
  Rng g(3);
  for (double& v : obs) v = g.Normal();
  auto run = [&](std::vector<double>& out) {
    PolicyWorkspace ws(*policy);
    out.resize(3 * 2000);
    for (int i = 0; i < 2000; ++i) policy->Act(&obs[10 * i], ws, &out[3 * i]);
  };
  std::vector<double> single, t1, t2;
  run(single);
  std::thread a([&] { run(t1); }), b([&] { run(t2); });
  a.join();
  b.join();
  EXPECT_EQ(single, t1);
  EXPECT_EQ(single, t2);
}

TEST(Policy, RejectsBadDataNamingTheDataset) {
  PolicyData d = RandomPolicyData(4, {8, 8}, 2, 6);
  PolicyData nan = d;
  nan.actor.layers[1].w(2, 3) = NAN;
  EXPECT_NE(ErrorOf(nan).find("p.h5: dataset '/actor/layer_1/kernel': value"), std::string::npos)
      << ErrorOf(nan);
  PolicyData inf = d;
  inf.log_std[1] = INFINITY;
  EXPECT_NE(ErrorOf(inf).find("'/action/log_std'"), std::string::npos);
  PolicyData shape = d;
  shape.actor.layers[1].w.resize(8, 7);
  shape.actor.layers[1].w.setZero();
  EXPECT_NE(ErrorOf(shape).find("'/actor/layer_1/kernel': input size 7"), std::string::npos);
  PolicyData names = d;
  names.obs_names.pop_back();
  EXPECT_NE(ErrorOf(names).find("'/obs/names': expected 4 values, found 3"), std::string::npos);
  PolicyData var = d;
  var.obs_norm.var[0] = -1;
  EXPECT_NE(ErrorOf(var).find("'/obs/var'"), std::string::npos);
  PolicyData ref = d;
  ref.reference_count = 1;
  ref.reference_obs = {0, 0, 0, 0};
  ref.reference_actor_output = {0.5, 0.5};
  ref.reference_action = {0.5, 0.5};
  EXPECT_NE(ErrorOf(ref).find("does not reproduce its own reference set"), std::string::npos)
      << ErrorOf(ref);
}

TEST(Policy, WeightsChecksumSeesEveryWeight) {
  PolicyData d = RandomPolicyData(4, {8}, 2, 7);
  const uint32_t c = WeightsChecksum(d);
  EXPECT_EQ(c, WeightsChecksum(d));
  PolicyData e = d;
  e.actor.layers[0].b[3] = std::nextafter(e.actor.layers[0].b[3], 1.0);
  EXPECT_NE(c, WeightsChecksum(e));
  e = d;
  e.obs_norm.clip = 5;
  EXPECT_NE(c, WeightsChecksum(e));
}

}  // namespace
}  // namespace sa::policies
