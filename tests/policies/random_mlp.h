// A random MLP for the kernel tests (mlp_test, mlp_f32_test, mlp_rest_test): layer i's weights N(0, 1/fan_in),
// biases N(0, 0.3^2), drawn from `g` in layer order, weights before biases.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "common/rng.h"
#include "policies/mlp.h"

namespace sa::policies::test {

// static: the test files are compiled with different floating-point flags (mlp_f32_test with
// -ffp-contract=off, mlp_rest_test for baseline x86-64), so each keeps its own copy instead of
// the linker merging one.
static inline Mlp RandomMlp(const std::vector<int>& dims, Rng& g) {
  Mlp m;
  for (size_t i = 0; i + 1 < dims.size(); ++i) {
    DenseLayer l;
    l.w.resize(dims[i + 1], dims[i]);
    l.b.resize(dims[i + 1]);
    for (Eigen::Index k = 0; k < l.w.size(); ++k) l.w.data()[k] = g.Normal() / std::sqrt(dims[i]);
    for (Eigen::Index k = 0; k < l.b.size(); ++k) l.b[k] = 0.3 * g.Normal();
    m.layers.push_back(std::move(l));
  }
  return m;
}

}  // namespace sa::policies::test
