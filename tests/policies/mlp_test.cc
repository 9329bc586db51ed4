#include "policies/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/rng.h"
#include "tests/policies/random_mlp.h"

namespace sa::policies {
namespace {

using test::RandomMlp;

// The documented numerics (mlp.h), written as plainly as possible.
std::vector<double> NaiveForward(const Mlp& m, std::vector<double> x) {
  for (size_t i = 0; i < m.layers.size(); ++i) {
    const DenseLayer& l = m.layers[i];
    std::vector<double> y(l.w.rows());
    for (Eigen::Index j = 0; j < l.w.rows(); ++j) {
      double s = l.b[j];
      for (Eigen::Index k = 0; k < l.w.cols(); ++k) s = s + l.w(j, k) * x[k];
      y[j] = i + 1 < m.layers.size() ? Tanh(s) : s;
    }
    x = y;
  }
  return x;
}

double UlpError(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

TEST(Tanh, WithinThreeUlpAndSpecialValues) {
  Rng g(7);
  double worst = 0;
  for (int i = 0; i < 300000; ++i) {
    double x = g.Uniform(-25, 25);
    if (i >= 150000) {  // small magnitudes down to 1e-12; two statements fix the draws' order
      const double sign_and_mantissa = g.Uniform(-1, 1);
      x = sign_and_mantissa * std::pow(10.0, -g.Uniform(0, 12));
    }
    worst = std::max(worst, UlpError(Tanh(x), tanhl(static_cast<long double>(x))));
    ASSERT_EQ(Tanh(-x), -Tanh(x)) << x;
  }
  for (double x : {0.625, std::nextafter(0.625, 0.0), 19.0, 22.0, 1e-300, 5e-324}) {
    worst = std::max(worst, UlpError(Tanh(x), tanhl(static_cast<long double>(x))));
  }
  EXPECT_LE(worst, 3.0);
  EXPECT_EQ(Tanh(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Tanh(-0.0)));
  EXPECT_EQ(Tanh(INFINITY), 1.0);
  EXPECT_EQ(Tanh(-INFINITY), -1.0);
  EXPECT_EQ(Tanh(1e300), 1.0);
  EXPECT_TRUE(std::isnan(Tanh(NAN)));
}

TEST(Tanh, ActivateInPlaceIsElementwiseOnEveryPath) {
  Rng g(3);
  for (const std::string& path : internal::AvailableKernelPaths()) {
    ASSERT_TRUE(internal::SetKernelPath(path));
    for (int n = 0; n <= 37; ++n) {
      std::vector<double> x(n + 1);
      for (double& v : x) v = g.Uniform(-6, 6);
      std::vector<double> y = x;
      ActivateInPlace(Activation::kTanh, y.data() + 1, n);  // unaligned start
      EXPECT_EQ(y[0], x[0]);
      for (int i = 0; i < n; ++i) ASSERT_EQ(y[i + 1], Tanh(x[i + 1])) << path << " n=" << n;
    }
  }
  internal::SetKernelPath(internal::AvailableKernelPaths().back());
}

TEST(MlpForward, EveryKernelPathMatchesTheNaiveReferenceBitForBit) {
  Rng g(11);
  const std::vector<std::vector<int>> shapes = {
      {10, 64, 64, 3}, {1, 1}, {3, 5}, {17, 33, 9, 1}, {64, 64}, {10, 64, 64, 1}, {7, 40, 2}};
  const auto paths = internal::AvailableKernelPaths();
  EXPECT_GE(paths.size(), 1u);
  for (const auto& dims : shapes) {
    const Mlp m = RandomMlp(dims, g);
    MlpWorkspace ws;
    ws.Resize(m);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> in(dims.front());
      for (double& v : in) v = 2 * g.Normal();
      const std::vector<double> want = NaiveForward(m, in);
      for (const std::string& path : paths) {
        ASSERT_TRUE(internal::SetKernelPath(path));
        std::vector<double> out(dims.back(), -7);
        MlpForward(m, in.data(), ws, out.data());
        ASSERT_EQ(0, std::memcmp(out.data(), want.data(), sizeof(double) * out.size()))
            << "path " << path << " shape " << dims.size() << " trial " << trial;
      }
    }
  }
  ASSERT_TRUE(internal::SetKernelPath(paths.back()));
  EXPECT_EQ(internal::KernelPath(), paths.back());
  EXPECT_FALSE(internal::SetKernelPath("vax"));
}

}  // namespace
}  // namespace sa::policies
