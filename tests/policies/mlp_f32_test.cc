// The float32 runtime path (policies/mlp.h MlpF32, policies/policy.h ActFloat32): its tanh's
// accuracy, its kernel on every instruction-set path against the documented float numerics bit
// for bit, its distance from the double reference on random networks and on the committed
// policies' reference sets, the refusal of float32 for a policy it does not reproduce, and no
// allocation per call. This file is compiled with -ffp-contract=off (tests/policies/CMakeLists.txt)
// so that its plain float reference is a separate multiply and add per term, as documented.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/rng.h"
#include "tests/policies/random_mlp.h"
#include "policies/mlp.h"
#include "policies/policy.h"
#include "policies/policy_controller.h"
#include "tests/support/alloc_counter.h"

namespace sa::policies {
namespace {

// Restores the best kernel path after a test that switches paths.
struct BestPathAfter {
  ~BestPathAfter() { internal::SetKernelPath(internal::AvailableKernelPaths().back()); }
};

// Spacing of floats at |exact| (the float ulp the error is measured in).
double FloatUlp(double exact) {
  if (exact == 0) return std::ldexp(1.0, -149);
  int e;
  std::frexp(std::fabs(exact), &e);  // |exact| in [2^(e-1), 2^e)
  return std::ldexp(1.0, std::max(e - 24, -149));
}

TEST(TanhF32, WithinOnePointSixUlpAndSpecialValuesOnEveryPath) {
  BestPathAfter restore;
  for (const std::string& path : internal::AvailableKernelPaths()) {
    ASSERT_TRUE(internal::SetKernelPath(path));
    Rng g(17);
    double worst = 0;
    for (int i = 0; i < 400000; ++i) {
      float x = static_cast<float>(g.Uniform(-12, 12));
      if (i % 4 == 1) x = static_cast<float>(g.Uniform(0.55, 0.7));  // around the branch point
      if (i % 4 == 2) {  // small magnitudes down to 1e-30; two statements fix the draws' order
        const double sign_and_mantissa = g.Uniform(-1, 1);
        x = static_cast<float>(sign_and_mantissa * std::pow(10.0, -g.Uniform(0, 30)));
      }
      const double exact = std::tanh(static_cast<double>(x));  // double: far finer than a float ulp
      worst = std::max(worst, std::fabs(TanhF32(x) - exact) / FloatUlp(exact));
      ASSERT_EQ(TanhF32(-x), -TanhF32(x)) << x;
    }
    // A scan of every float once gave 1.59 ulp (mlp.h); the sample must not exceed it.
    EXPECT_LE(worst, 1.6) << path;
    EXPECT_GT(worst, 0.5) << path << ": the sample does not probe the error at all";
    EXPECT_EQ(TanhF32(0.0f), 0.0f);
    EXPECT_TRUE(std::signbit(TanhF32(-0.0f)));
    EXPECT_EQ(TanhF32(INFINITY), 1.0f);
    EXPECT_EQ(TanhF32(-INFINITY), -1.0f);
    EXPECT_EQ(TanhF32(9.5f), 1.0f);
    EXPECT_EQ(TanhF32(1e30f), 1.0f);
    EXPECT_TRUE(std::isnan(TanhF32(NAN)));
  }
}

TEST(TanhF32, ActivateInPlaceIsElementwiseAndTheSameOnEveryPath) {
  BestPathAfter restore;
  std::vector<float> want;
  for (const std::string& path : internal::AvailableKernelPaths()) {
    ASSERT_TRUE(internal::SetKernelPath(path));
    std::vector<float> all;
    for (int n = 0; n <= 70; ++n) {
      Rng gn(100 + n);
      std::vector<float> x(n + 1);
      for (float& v : x) v = static_cast<float>(gn.Uniform(-6, 6));
      std::vector<float> y = x;
      ActivateInPlace(Activation::kTanh, y.data() + 1, n);  // unaligned start, every tail length
      EXPECT_EQ(y[0], x[0]);
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(y[i + 1], TanhF32(x[i + 1])) << path << " n=" << n;
        all.push_back(y[i + 1]);
      }
    }
    if (want.empty()) want = all;
    ASSERT_EQ(0, std::memcmp(all.data(), want.data(), sizeof(float) * all.size())) << path;
  }
}

using test::RandomMlp;

// mlp.h's float32 numerics, written plainly: weights rounded to float; a layer of at most 8
// outputs in four partial sums over k mod 4, combined (s0 + s1) + (s2 + s3); wider layers one sum
// in ascending k; TanhF32 between layers.
std::vector<float> ReferenceF32(const Mlp& m, std::vector<float> x) {
  for (size_t i = 0; i < m.layers.size(); ++i) {
    const DenseLayer& l = m.layers[i];
    std::vector<float> y(l.w.rows());
    for (Eigen::Index j = 0; j < l.w.rows(); ++j) {
      float s[4] = {static_cast<float>(l.b[j]), 0, 0, 0};
      const bool split = l.w.rows() <= 8;
      for (Eigen::Index k = 0; k < l.w.cols(); ++k) {
        const float p = static_cast<float>(l.w(j, k)) * x[k];
        float& acc = s[split ? k % 4 : 0];
        acc = acc + p;
      }
      const float sum = split ? (s[0] + s[1]) + (s[2] + s[3]) : s[0];
      y[j] = i + 1 < m.layers.size() ? TanhF32(sum) : sum;
    }
    x = y;
  }
  return x;
}

void ExpectKernelMatchesReference(const std::vector<int>& dims, int trials, Rng& g) {
  BestPathAfter restore;
  const Mlp m = RandomMlp(dims, g);
  const MlpF32 f = ToFloat32(m);
  ASSERT_EQ(f.in_dim(), dims.front());
  ASSERT_EQ(f.out_dim(), dims.back());
  MlpWorkspaceF32 ws;
  ws.Resize(f);
  std::string shape;
  for (int d : dims) shape += (shape.empty() ? "" : "-") + std::to_string(d);
  for (int t = 0; t < trials; ++t) {
    std::vector<float> in(dims.front());
    for (float& v : in) v = static_cast<float>(2 * g.Normal());
    const std::vector<float> want = ReferenceF32(m, in);
    for (const std::string& path : internal::AvailableKernelPaths()) {
      ASSERT_TRUE(internal::SetKernelPath(path));
      std::vector<float> out(dims.back(), -7);
      MlpForward(f, in.data(), ws, out.data());
      ASSERT_EQ(0, std::memcmp(out.data(), want.data(), sizeof(float) * out.size()))
          << "path " << path << " shape " << shape << " trial " << t;
    }
  }
}

TEST(MlpForwardF32, EveryPathMatchesTheDocumentedNumericsBitForBit) {
  Rng g(31);
  for (int out = 1; out <= 40; ++out) ExpectKernelMatchesReference({7, 64, out}, 10, g);
  for (int out = 1; out <= 40; ++out) ExpectKernelMatchesReference({3, out, 5}, 10, g);
  for (int in = 1; in <= 9; ++in) ExpectKernelMatchesReference({in, 6}, 10, g);  // tails of k mod 4
  ExpectKernelMatchesReference({7, 64, 64, 6}, 200, g);   // PR-PR, RV-RV
  ExpectKernelMatchesReference({35, 64, 64, 1}, 200, g);  // PC1-PC1
  ExpectKernelMatchesReference({7, 128, 128, 6}, 50, g);
  ExpectKernelMatchesReference({1, 1}, 10, g);
}

// Largest |a - b| / (1 + |b|) over the components.
double Deviation(const double* a, const double* b, int n) {
  double d = 0;
  for (int k = 0; k < n; ++k) d = std::max(d, std::fabs(a[k] - b[k]) / (1.0 + std::fabs(b[k])));
  return d;
}

TEST(PolicyFloat32, WithinToleranceOfFloat64OnRandomNetworks) {
  Rng g(8);
  const std::vector<std::vector<int>> shapes = {
      {7, 64, 64, 6}, {35, 64, 64, 1}, {10, 64, 64, 3}, {7, 128, 128, 6}, {32, 256, 256, 8}};
  for (const auto& s : shapes) {
    const PolicyData d = RandomPolicyData(s.front(), {s[1], s[2]}, s.back(), 40 + s.front());
    auto policy = Policy::FromData(d);
    PolicyWorkspace ws(*policy);
    const int o = s.front(), a = s.back();
    std::vector<double> obs(o), ref(a), got(a);
    double worst = 0;
    for (int i = 0; i < 10000; ++i) {
      for (double& v : obs) v = 3 * g.Normal();
      if (i % 1000 == 0) obs[0] = 1e6;  // the observation clip
      policy->ActorOutput(obs.data(), ws, ref.data());
      policy->ActorOutputFloat32(obs.data(), ws, got.data());
      worst = std::max(worst, Deviation(got.data(), ref.data(), a));
      policy->Act(obs.data(), ws, ref.data());
      policy->Act(Precision::kFloat32, obs.data(), ws, got.data());
      worst = std::max(worst, Deviation(got.data(), ref.data(), a));
    }
    // Measured below 1e-6 on these shapes: float rounding, far inside the tolerance.
    EXPECT_LT(worst, kFloat32Tolerance / 10) << s.front() << "-...-" << s.back();
    EXPECT_GT(worst, 0.0) << "float32 must differ from float64 somewhere (or it is not float32)";
  }
}

// The documented float32 action (policy.h), through the float32 kernel.
void ManualActFloat32(const PolicyData& d, const double* obs, MlpWorkspaceF32& ws,
                      const MlpF32& f, double* action) {
  std::vector<float> z(d.obs_dim()), mu(d.act_dim());
  const float c = static_cast<float>(d.obs_norm.clip);
  for (int i = 0; i < d.obs_dim(); ++i) {
    const float mean = static_cast<float>(d.obs_norm.mean[i]);
    const float inv_sd = static_cast<float>(1.0 / std::sqrt(d.obs_norm.var[i] + d.obs_norm.eps));
    z[i] = std::clamp((static_cast<float>(obs[i]) - mean) * inv_sd, -c, c);
  }
  MlpForward(f, z.data(), ws, mu.data());
  for (int k = 0; k < d.act_dim(); ++k)
    action[k] = std::clamp(static_cast<double>(mu[k]), d.action_low[k], d.action_high[k]);
}

TEST(PolicyFloat32, ActFloat32IsTheDocumentedFormulaBitForBit) {
  const PolicyData d = RandomPolicyData(10, {64, 64}, 3, 42);
  auto policy = Policy::FromData(d);
  PolicyWorkspace ws(*policy);
  const MlpF32 f = ToFloat32(d.actor);
  MlpWorkspaceF32 fws;
  fws.Resize(f);
  Rng g(1);
  for (int i = 0; i < 10000; ++i) {
    double obs[10], a[3], b[3];
    for (double& v : obs) v = 3 * g.Normal();
    if (i % 1000 == 0) obs[3] = -1e6;
    policy->ActFloat32(obs, ws, a);
    ManualActFloat32(d, obs, fws, f, b);
    ASSERT_EQ(0, std::memcmp(a, b, sizeof(a))) << "observation " << i;
  }
}

TEST(PolicyFloat32, CommittedPoliciesReproduceTheirReferenceSetsWithinTolerance) {
  for (const char* skill : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string path = std::string(SA_SOURCE_DIR) + "/models/policies/" + skill + ".h5";
    auto policy = Policy::Load(path);
    EXPECT_EQ(policy->float32_problem(), "") << path;
    // Measured: 7.4e-7 (PR-PR), 9.4e-8 (RV-RV), 2.3e-7 (PC1-PC1).
    EXPECT_LT(policy->float32_max_deviation(), kFloat32Tolerance / 10) << path;
    EXPECT_GT(policy->float32_max_deviation(), 0.0) << path;
    // The same by hand, on each row of the reference set.
    PolicyWorkspace ws(*policy);
    const PolicyData& d = policy->data();
    std::vector<double> got(d.act_dim());
    for (int r = 0; r < d.reference_count; ++r) {
      policy->ActFloat32(&d.reference_obs[size_t(r) * d.obs_dim()], ws, got.data());
      EXPECT_LE(Deviation(got.data(), &d.reference_action[size_t(r) * d.act_dim()], d.act_dim()),
                kFloat32Tolerance)
          << path << " row " << r;
    }
  }
}

// A network float32 cannot follow: y = 1e8 x0 - 1e8 x1 + 0.5 with x0 - x1 = 1e-9 (lost when the
// observation is rounded to float). Its reference set is exact in float64.
PolicyData CancellingPolicy() {
  PolicyData d = RandomPolicyData(2, {}, 1, 3);
  d.obs_norm.enabled = false;
  d.actor.layers[0].w << 1e8, -1e8;
  d.actor.layers[0].b << 0.5;
  d.action_low = {-10};
  d.action_high = {10};
  d.reference_count = 1;
  d.reference_obs = {1.0 + 1e-9, 1.0};
  const double mu = (0.5 + 1e8 * (1.0 + 1e-9)) + -1e8 * 1.0;  // the kernel's order
  d.reference_actor_output = {mu};
  d.reference_action = {mu};
  return d;
}

TEST(PolicyFloat32, APolicyFloat32CannotReproduceLoadsButRefusesFloat32) {
  auto policy = Policy::FromData(CancellingPolicy(), "cancel.h5");
  EXPECT_NE(policy->float32_problem().find("cancel.h5: dataset '/reference/actor_output': row 0 "
                                           "component 0"),
            std::string::npos)
      << policy->float32_problem();
  EXPECT_NE(policy->float32_problem().find("float32 tolerance"), std::string::npos);
  EXPECT_GT(policy->float32_max_deviation(), kFloat32Tolerance);
  EXPECT_NO_THROW(PolicyController(policy, Precision::kFloat64));
  try {
    PolicyController c(policy, Precision::kFloat32);
    ADD_FAILURE() << "float32 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), policy->float32_problem());
  }
}

TEST(PolicyFloat32, ControllerActsInItsPrecisionAndClonesKeepIt) {
  auto policy = Policy::FromData(RandomPolicyData(10, {64, 64}, 3, 21));
  PolicyController c32(policy, Precision::kFloat32), c64(policy);
  EXPECT_EQ(c32.precision(), Precision::kFloat32);
  EXPECT_EQ(c64.precision(), Precision::kFloat64);
  std::unique_ptr<Controller> clone = c32.Clone();
  EXPECT_EQ(static_cast<PolicyController*>(clone.get())->precision(), Precision::kFloat32);
  PolicyWorkspace ws(*policy);
  const double obs[10] = {0.3, -0.2, 0.1, 0, 1, -1, 0.5, 0.25, -0.75, 2};
  double want32[3], want64[3], a[3], b[3], c[3];
  policy->ActFloat32(obs, ws, want32);
  policy->Act(obs, ws, want64);
  c32.Act(obs, a);
  clone->Act(obs, b);
  c64.Act(obs, c);
  EXPECT_EQ(0, std::memcmp(a, want32, sizeof(a)));
  EXPECT_EQ(0, std::memcmp(b, want32, sizeof(b)));
  EXPECT_EQ(0, std::memcmp(c, want64, sizeof(c)));
  EXPECT_NE(0, std::memcmp(want32, want64, sizeof(c)));
}

TEST(PolicyFloat32, ActFloat32AndItsControllerAllocateNothing) {
  auto policy = Policy::FromData(RandomPolicyData(35, {64, 64}, 1, 2));
  PolicyWorkspace ws(*policy);
  PolicyController c(policy, Precision::kFloat32);
  std::vector<double> obs(35, 0.25);
  double a[1], mu[1];
  policy->ActFloat32(obs.data(), ws, a);  // warm-up (lazy kernel selection)
  c.Act(obs.data(), a);
  const uint64_t before = testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {
    policy->ActFloat32(obs.data(), ws, a);
    policy->ActorOutputFloat32(obs.data(), ws, mu);
    c.Act(obs.data(), a);
    obs[i % 35] = a[0];
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0u);
  auto* p = new std::vector<double>(3);  // the counter works
  EXPECT_GT(testing::AllocationCount() - before, 0u);
  delete p;
}

TEST(Precision, NamesRoundTripAndUnknownNamesAreRejected) {
  for (Precision p : {Precision::kFloat64, Precision::kFloat32}) {
    Precision q = p == Precision::kFloat64 ? Precision::kFloat32 : Precision::kFloat64;
    ASSERT_TRUE(ParsePrecision(PrecisionName(p), &q));
    EXPECT_EQ(q, p);
  }
  EXPECT_EQ(PrecisionName(Precision::kFloat64), "float64");
  EXPECT_EQ(PrecisionName(Precision::kFloat32), "float32");
  Precision p = Precision::kFloat64;
  for (const char* bad : {"", "float16", "double", "Float32", "fp32"}) {
    EXPECT_FALSE(ParsePrecision(bad, &p)) << bad;
  }
}

}  // namespace
}  // namespace sa::policies
