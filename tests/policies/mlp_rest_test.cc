// MlpForward's remainder outputs (those after the blocks of register accumulators: the action
// means, the value head, odd widths) on every kernel path against the documented numerics, bit for
// bit: every layer width 1..40 after a 64-wide hidden layer, and the committed policies' shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "common/rng.h"
#include "policies/mlp.h"
#include "tests/policies/random_mlp.h"

namespace sa::policies {
namespace {

using test::RandomMlp;

// mlp.h: y[j] = (((b[j] + W[j,0] x[0]) + W[j,1] x[1]) + ...), a separate multiply and add per
// term (this file is compiled for baseline x86-64: no FMA to contract into), tanh between layers.
std::vector<double> Reference(const Mlp& m, std::vector<double> x) {
  for (size_t i = 0; i < m.layers.size(); ++i) {
    const DenseLayer& l = m.layers[i];
    std::vector<double> y(l.w.rows());
    for (Eigen::Index j = 0; j < l.w.rows(); ++j) {
      double s = l.b[j];
      for (Eigen::Index k = 0; k < l.w.cols(); ++k) {
        const double p = l.w(j, k) * x[k];
        s = s + p;
      }
      y[j] = i + 1 < m.layers.size() ? Tanh(s) : s;
    }
    x = y;
  }
  return x;
}

void ExpectBitIdentical(const std::vector<int>& dims, int trials, Rng& g) {
  const Mlp m = RandomMlp(dims, g);
  MlpWorkspace ws;
  ws.Resize(m);
  std::string shape;
  for (int d : dims) shape += (shape.empty() ? "" : "-") + std::to_string(d);
  for (int t = 0; t < trials; ++t) {
    std::vector<double> in(dims.front());
    for (double& v : in) v = 2 * g.Normal();
    const std::vector<double> want = Reference(m, in);
    for (const std::string& path : internal::AvailableKernelPaths()) {
      ASSERT_TRUE(internal::SetKernelPath(path));
      std::vector<double> out(dims.back(), -7);
      MlpForward(m, in.data(), ws, out.data());
      ASSERT_EQ(0, std::memcmp(out.data(), want.data(), sizeof(double) * out.size()))
          << "path " << path << " shape " << shape << " trial " << t;
    }
  }
}

TEST(MlpForwardRest, EveryOutputWidthOnEveryPath) {
  Rng g(29);
  for (int out = 1; out <= 40; ++out) ExpectBitIdentical({7, 64, out}, 20, g);
  for (int out = 1; out <= 40; ++out) ExpectBitIdentical({3, out, 5}, 20, g);
  internal::SetKernelPath(internal::AvailableKernelPaths().back());
}

TEST(MlpForwardRest, CommittedPolicyShapes) {
  Rng g(30);
  ExpectBitIdentical({7, 64, 64, 6}, 300, g);   // PR-PR, RV-RV
  ExpectBitIdentical({35, 64, 64, 1}, 300, g);  // PC1-PC1
  ExpectBitIdentical({7, 128, 128, 6}, 100, g);
  internal::SetKernelPath(internal::AvailableKernelPaths().back());
}

}  // namespace
}  // namespace sa::policies
