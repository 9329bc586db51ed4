// The MLP forward kernel shared by the trainer (acting) and the inference runtime, so trainer and
// runtime compute the same numbers by construction (DESIGN.md). No MuJoCo, no trainer code here.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sa::policies {

enum class Activation { kTanh };

/// One dense layer y = W x + b; W is out x in.
struct DenseLayer {
  Eigen::MatrixXd w;
  Eigen::VectorXd b;
};

/// Hidden layers use `activation`; the last layer is linear.
struct Mlp {
  std::vector<DenseLayer> layers;
  Activation activation = Activation::kTanh;

  int in_dim() const { return layers.empty() ? 0 : static_cast<int>(layers.front().w.cols()); }
  int out_dim() const { return layers.empty() ? 0 : static_cast<int>(layers.back().w.rows()); }
};

/// Per-thread scratch for MlpForward: sized once by Resize, then no allocation per call.
struct MlpWorkspace {
  std::vector<Eigen::VectorXd> h;
  void Resize(const Mlp& mlp);
};

/// The hidden activation applied in place (the learner's batched forward uses the same function).
void ActivateInPlace(Activation a, double* x, int n);

/// out = mlp(in). `in` has in_dim values, `out` receives out_dim values. Allocation-free once
/// `ws` is sized for `mlp`.
void MlpForward(const Mlp& mlp, const double* in, MlpWorkspace& ws, double* out);

}  // namespace sa::policies
