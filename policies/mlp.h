// The MLP forward kernel shared by the trainer (acting) and the inference runtime, so trainer and
// runtime compute the same numbers by construction (docs/architecture.md). No MuJoCo, no trainer code here.
//
// Numerics (what "the same numbers" means): every dense layer computes, for each output j,
//   y[j] = (((b[j] + W[j,0] x[0]) + W[j,1] x[1]) + ...) + W[j,in-1] x[in-1]
// in exactly this order, with a separate IEEE multiply and add per term (no fused multiply-add),
// and the hidden activation is the project's own tanh (see Tanh below), not libm's. The kernel is
// vectorised across outputs (SSE2 / AVX2 / AVX-512 clones chosen at run time), and every lane
// performs the same sequence of IEEE operations as the scalar code, so the result is bit-identical
// on every x86-64 CPU, for every thread, and between the trainer and the runtime.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sa::policies {

enum class Activation { kTanh };

/// One dense layer y = W x + b; W is out x in (column-major, Eigen's default).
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
/// After MlpForward, h[i] holds layer i's output (activated for hidden layers).
struct MlpWorkspace {
  std::vector<Eigen::VectorXd> h;
  void Resize(const Mlp& mlp);
};

/// The hidden activation applied in place (the learner's batched forward uses the same function).
/// Element-wise and position-independent: x[i]'s result does not depend on n or on i.
void ActivateInPlace(Activation a, double* x, int n);

/// The kernel's tanh for one value: identical bits to ActivateInPlace(kTanh, &x, 1). Within 3 ulp
/// of the exact tanh (Cephes-style rational approximations with one division, branch-free);
/// tanh(-x) == -tanh(x), tanh(+-0) == +-0, tanh(+-inf) == +-1, NaN stays NaN.
double Tanh(double x);

/// out = mlp(in). `in` has in_dim values, `out` receives out_dim values. Allocation-free once
/// `ws` is sized for `mlp` (MlpWorkspace::Resize). `in` and `out` may not alias `ws`.
void MlpForward(const Mlp& mlp, const double* in, MlpWorkspace& ws, double* out);

/// Names of activations in files and configs ("tanh"); ParseActivation returns false if unknown.
std::string ActivationName(Activation a);
bool ParseActivation(const std::string& name, Activation* a);

namespace internal {
/// The instruction-set path MlpForward and ActivateInPlace use: "avx512", "avx2" or "sse2"
/// (the best the CPU supports, chosen once). All paths give identical bits.
std::string KernelPath();
std::vector<std::string> AvailableKernelPaths();
/// Doubles per vector of the active path (8, 4 or 2).
int KernelLanes();
/// The active path's measured arithmetic peak in multiply-adds per nanosecond: the kernel's inner
/// step (separate multiply and add, vectorised) on data resident in L1 (benchmarks; ~10 ms).
double PeakMultiplyAddsPerNs();
/// Switches the path (tests and benchmarks only; not thread-safe). False if unavailable.
bool SetKernelPath(const std::string& name);
}  // namespace internal

}  // namespace sa::policies
