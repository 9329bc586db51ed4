#include "policies/mlp.h"

#include <cmath>

namespace sa::policies {

void MlpWorkspace::Resize(const Mlp& mlp) {
  h.resize(mlp.layers.size());
  for (size_t i = 0; i < mlp.layers.size(); ++i) h[i].resize(mlp.layers[i].w.rows());
}

void ActivateInPlace(Activation a, double* x, int n) {
  switch (a) {
    case Activation::kTanh:
      for (int i = 0; i < n; ++i) x[i] = std::tanh(x[i]);
      break;
  }
}

void MlpForward(const Mlp& mlp, const double* in, MlpWorkspace& ws, double* out) {
  const size_t n = mlp.layers.size();
  Eigen::Map<const Eigen::VectorXd> x(in, mlp.in_dim());
  for (size_t i = 0; i < n; ++i) {
    const DenseLayer& l = mlp.layers[i];
    Eigen::VectorXd& y = ws.h[i];
    if (i == 0) {
      y.noalias() = l.w * x;
    } else {
      y.noalias() = l.w * ws.h[i - 1];
    }
    y += l.b;
    if (i + 1 < n) ActivateInPlace(mlp.activation, y.data(), static_cast<int>(y.size()));
  }
  Eigen::Map<Eigen::VectorXd>(out, mlp.out_dim()) = ws.h[n - 1];
}

}  // namespace sa::policies
