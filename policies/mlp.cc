#include "policies/mlp.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>

// The kernel uses GCC/Clang vector extensions: an 8-double vector type that the compiler lowers
// to whatever the target has (4 SSE2 registers, 2 AVX2 registers or one AVX-512 register). The
// arithmetic per lane is the same either way, so the clones below agree bit for bit. This file is
// compiled with -ffp-contract=off (policies/CMakeLists.txt) so that no clone fuses a*b+c.
// The kernel uses GCC/Clang vector extensions of the native width of each instruction set (2
// doubles for SSE2, 4 for AVX2, 8 for AVX-512), compiled three times and chosen once at run time.
// Every lane performs the same sequence of IEEE operations as the scalar code, so the three paths
// agree bit for bit (a test checks it). This file is compiled with -ffp-contract=off
// (policies/CMakeLists.txt) so that no path fuses a*b+c into an FMA.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(SA_NO_ISA_DISPATCH)
#define SA_ISA_DISPATCH 1
#endif
#define SA_INLINE inline __attribute__((always_inline))

namespace sa::policies {
namespace {

template <int W>
struct Vec {
  typedef double D __attribute__((vector_size(8 * W)));
  typedef int64_t I __attribute__((vector_size(8 * W)));
};

template <typename V>
SA_INLINE V Load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
template <typename V>
SA_INLINE void Store(double* p, V v) {
  std::memcpy(p, &v, sizeof(v));
}
template <typename V>
SA_INLINE V Splat(double x) {
  return V{} + x;
}

// tanh of W values, branch-free (every lane computes both branches and selects).
//  |x| <  0.625: tanh(x) = x + x z P(z) / Q(z), z = x^2 (Cephes tanh.c).
//  |x| >= 0.625: tanh(|x|) = (E - 1) / (E + 1), E = exp(2|x|) = 2^n (q + p) / (q - p), where
//                n = round(2|x| / ln 2), r = 2|x| - n ln 2, p = r P(r^2), q = Q(r^2) (Cephes exp.c),
//                rewritten so that the whole value needs one division:
//                tanh = (2^n (q + p) - (q - p)) / (2^n (q + p) + (q - p)).
// Both branches share that one division. 2|x| is capped at 44 (tanh rounds to 1 beyond ~19.06).
template <int W>
SA_INLINE typename Vec<W>::D TanhV(typename Vec<W>::D x) {
  using D = typename Vec<W>::D;
  using I = typename Vec<W>::I;
  const I bits = (I)x;
  const I sign = bits & (int64_t)0x8000000000000000ULL;
  const D ax = (D)(bits & (int64_t)0x7fffffffffffffffLL);
  // Small branch.
  const D z = ax * ax;
  const D sp = (Splat<D>(-9.64399179425052238628E-1) * z + -9.92877231001918586564E1) * z +
               -1.61468768441708447952E3;
  const D sq = ((z + 1.12811678491632931402E2) * z + 2.23548839060100448583E3) * z +
               4.84406305325125486048E3;
  const D small_num = ax * z * sp;
  // Large branch.
  const D t = ax < 22.0 ? ax + ax : Splat<D>(44.0);
  const D magic = Splat<D>(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to an integer
  const D shifted = t * 1.4426950408889634073599 + magic;
  const D n = shifted - magic;
  const D r = (t - n * 6.93145751953125E-1) - n * 1.42860682030941723212E-6;
  const D rr = r * r;
  const D p = r * ((Splat<D>(1.26177193074810590878E-4) * rr + 3.02994407707441961300E-2) * rr +
                   9.99999999999999999910E-1);
  const D q = ((Splat<D>(3.00198505138664455042E-6) * rr + 2.52448340349684104192E-3) * rr +
               2.27265548208155028766E-1) * rr + 2.00000000000000000009E0;
  const I n_int = (I)shifted - (I)magic;
  const D scale = (D)((n_int + 1023) << 52);
  const D a = scale * (q + p);
  const D b = q - p;
  // Select, divide once, restore the sign. NaN compares false: the small branch keeps it NaN.
  const auto big = ax >= 0.625;
  const D num = big ? a - b : small_num;
  const D den = big ? a + b : sq;
  const D quot = num / den;
  const D mag = big ? quot : ax + quot;
  return (D)((I)mag | sign);
}

template <int W>
SA_INLINE void TanhArray(double* x, int n) {
  using D = typename Vec<W>::D;
  int i = 0;
  for (; i + W <= n; i += W) Store(x + i, TanhV<W>(Load<D>(x + i)));
  if (i < n) {
    double tmp[W] = {};
    std::memcpy(tmp, x + i, sizeof(double) * (n - i));
    Store(tmp, TanhV<W>(Load<D>(tmp)));
    std::memcpy(x + i, tmp, sizeof(double) * (n - i));
  }
}

// The outputs left after Dense's blocks (fewer than kAcc vectors, e.g. the 6 action means): NF
// whole vectors and at most one partial vector, whose spare lanes read the next column's values
// (or zeros at the end of W) and are discarded. All in one pass over k, so that their
// accumulation chains (in terms long each) overlap instead of running one after the other; every
// lane follows the same order as Dense's blocks.
template <int W, int NF>
SA_INLINE void DenseRest(const double* w, const double* b, int out, int in, const double* x,
                         double* y, int j) {
  using D = typename Vec<W>::D;
  const int rest = out - j - NF * W;
  D acc[NF + 1] = {};
  for (int f = 0; f < NF; ++f) acc[f] = Load<D>(b + j + f * W);
  double tmp[W] = {};
  if (rest > 0) {
    std::memcpy(tmp, b + j + NF * W, sizeof(double) * rest);
    acc[NF] = Load<D>(tmp);
  }
  const double* c = w + j;
  if (rest == 0) {
    for (int k = 0; k < in; ++k, c += out) {
      const D xk = Splat<D>(x[k]);
      for (int f = 0; f < NF; ++f) acc[f] = acc[f] + Load<D>(c + f * W) * xk;
    }
  } else {
    const double* end = w + static_cast<size_t>(out) * in;
    int k = 0;
    for (; k < in && c + NF * W + W <= end; ++k, c += out) {
      const D xk = Splat<D>(x[k]);
      for (int f = 0; f < NF; ++f) acc[f] = acc[f] + Load<D>(c + f * W) * xk;
      acc[NF] = acc[NF] + Load<D>(c + NF * W) * xk;
    }
    for (; k < in; ++k, c += out) {
      const D xk = Splat<D>(x[k]);
      for (int f = 0; f < NF; ++f) acc[f] = acc[f] + Load<D>(c + f * W) * xk;
      double col[W] = {};
      std::memcpy(col, c + NF * W, sizeof(double) * rest);
      acc[NF] = acc[NF] + Load<D>(col) * xk;
    }
  }
  for (int f = 0; f < NF; ++f) Store(y + j + f * W, acc[f]);
  if (rest > 0) {
    Store(tmp, acc[NF]);
    std::memcpy(y + j + NF * W, tmp, sizeof(double) * rest);
  }
}

// DenseRest for nf = 0 .. NF whole vectors (compile-time register counts).
template <int W, int NF>
SA_INLINE void DenseRestDispatch(int nf, const double* w, const double* b, int out, int in,
                                 const double* x, double* y, int j) {
  if constexpr (NF == 0) {
    DenseRest<W, 0>(w, b, out, in, x, y, j);
  } else {
    if (nf == NF)
      DenseRest<W, NF>(w, b, out, in, x, y, j);
    else
      DenseRestDispatch<W, NF - 1>(nf, w, b, out, in, x, y, j);
  }
}

// y = b + sum_k W[:, k] x[k], k ascending (see mlp.h). W column-major out x in.
template <int W>
SA_INLINE void Dense(const double* w, const double* b, int out, int in, const double* x,
                     double* y) {
  using D = typename Vec<W>::D;
  constexpr int kAcc = W == 8 ? 4 : 8;  // register blocking: kAcc vector accumulators
  constexpr int kBlock = kAcc * W;
  int j = 0;
  for (; j + kBlock <= out; j += kBlock) {
    D acc[kAcc];
    for (int a = 0; a < kAcc; ++a) acc[a] = Load<D>(b + j + a * W);
    const double* c = w + j;
    for (int k = 0; k < in; ++k, c += out) {
      const D xk = Splat<D>(x[k]);
      for (int a = 0; a < kAcc; ++a) acc[a] = acc[a] + Load<D>(c + a * W) * xk;
    }
    for (int a = 0; a < kAcc; ++a) Store(y + j + a * W, acc[a]);
  }
  if (j < out) DenseRestDispatch<W, kAcc - 1>((out - j) / W, w, b, out, in, x, y, j);
}

template <int W>
SA_INLINE void ForwardT(const Mlp& mlp, const double* in, MlpWorkspace& ws, double* out) {
  const size_t n = mlp.layers.size();
  const double* x = in;
  for (size_t i = 0; i < n; ++i) {
    const DenseLayer& l = mlp.layers[i];
    double* y = ws.h[i].data();
    const int rows = static_cast<int>(l.w.rows());
    Dense<W>(l.w.data(), l.b.data(), rows, static_cast<int>(l.w.cols()), x, y);
    if (i + 1 < n) TanhArray<W>(y, rows);
    x = y;
  }
  if (n > 0) std::memcpy(out, x, sizeof(double) * mlp.layers[n - 1].w.rows());
}

// The kernel's inner step (acc += w * broadcast(x)) on data that stay in L1: the arithmetic peak
// of this path, in multiply-adds. Returns the sum so the work cannot be optimised away.
template <int W>
SA_INLINE double PeakT(int64_t columns) {
  using D = typename Vec<W>::D;
  constexpr int kAcc = 8;
  alignas(64) double w[kAcc * W];
  alignas(64) double x[64];
  for (int i = 0; i < kAcc * W; ++i) w[i] = 1e-3 * (i % 7);
  for (int i = 0; i < 64; ++i) x[i] = 1e-3 * (i % 5);
  D acc[kAcc] = {};
  for (int64_t k = 0; k < columns; ++k) {
    const D xk = Splat<D>(x[k & 63]);
    for (int a = 0; a < kAcc; ++a) acc[a] = acc[a] + Load<D>(w + a * W) * xk;
  }
  double s = 0;
  for (int a = 0; a < kAcc; ++a)
    for (int l = 0; l < W; ++l) s += acc[a][l];
  return s;
}

using ForwardFn = void (*)(const Mlp&, const double*, MlpWorkspace&, double*);
using TanhFn = void (*)(double*, int);
using PeakFn = double (*)(int64_t);

void ForwardSse2(const Mlp& m, const double* in, MlpWorkspace& ws, double* out) {
  ForwardT<2>(m, in, ws, out);
}
void TanhSse2(double* x, int n) { TanhArray<2>(x, n); }
double PeakSse2(int64_t c) { return PeakT<2>(c); }
#ifdef SA_ISA_DISPATCH
__attribute__((target("avx2"))) void ForwardAvx2(const Mlp& m, const double* in,
                                                 MlpWorkspace& ws, double* out) {
  ForwardT<4>(m, in, ws, out);
}
__attribute__((target("avx2"))) void TanhAvx2(double* x, int n) { TanhArray<4>(x, n); }
__attribute__((target("avx2"))) double PeakAvx2(int64_t c) { return PeakT<4>(c); }
__attribute__((target("avx512f"))) void ForwardAvx512(const Mlp& m, const double* in,
                                                      MlpWorkspace& ws, double* out) {
  ForwardT<8>(m, in, ws, out);
}
__attribute__((target("avx512f"))) void TanhAvx512(double* x, int n) { TanhArray<8>(x, n); }
__attribute__((target("avx512f"))) double PeakAvx512(int64_t c) { return PeakT<8>(c); }
#endif

struct Kernel {
  const char* name;
  ForwardFn forward;
  TanhFn tanh;
  PeakFn peak;
  int lanes;
};

constexpr Kernel kSse2{"sse2", ForwardSse2, TanhSse2, PeakSse2, 2};
#ifdef SA_ISA_DISPATCH
constexpr Kernel kAvx2{"avx2", ForwardAvx2, TanhAvx2, PeakAvx2, 4};
constexpr Kernel kAvx512{"avx512", ForwardAvx512, TanhAvx512, PeakAvx512, 8};
#endif

Kernel BestKernel() {
#ifdef SA_ISA_DISPATCH
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return kAvx512;
  if (__builtin_cpu_supports("avx2")) return kAvx2;
#endif
  return kSse2;
}

Kernel& ActiveKernel() {
  static Kernel k = BestKernel();
  return k;
}

}  // namespace

void MlpWorkspace::Resize(const Mlp& mlp) {
  h.resize(mlp.layers.size());
  for (size_t i = 0; i < mlp.layers.size(); ++i) h[i].resize(mlp.layers[i].w.rows());
}

void ActivateInPlace(Activation a, double* x, int n) {
  switch (a) {
    case Activation::kTanh:
      ActiveKernel().tanh(x, n);
      break;
  }
}

double Tanh(double x) {
  ActiveKernel().tanh(&x, 1);
  return x;
}

void MlpForward(const Mlp& mlp, const double* in, MlpWorkspace& ws, double* out) {
  ActiveKernel().forward(mlp, in, ws, out);
}

namespace internal {

std::string KernelPath() { return ActiveKernel().name; }

int KernelLanes() { return ActiveKernel().lanes; }

double PeakMultiplyAddsPerNs() {
  using Clock = std::chrono::steady_clock;
  const int64_t columns = 2000000;  // 8 accumulators x lanes multiply-adds per column
  const int lanes = ActiveKernel().lanes;
  double best = 0;
  volatile double sink = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = Clock::now();
    sink = sink + ActiveKernel().peak(columns);
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    best = std::max(best, double(columns) * 8 * lanes / ns);
  }
  return best;
}

std::vector<std::string> AvailableKernelPaths() {
  std::vector<std::string> out = {"sse2"};
#ifdef SA_ISA_DISPATCH
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) out.push_back("avx2");
  if (__builtin_cpu_supports("avx512f")) out.push_back("avx512");
#endif
  return out;
}

bool SetKernelPath(const std::string& name) {
  for (const std::string& p : AvailableKernelPaths()) {
    if (p != name) continue;
#ifdef SA_ISA_DISPATCH
    if (name == "avx512") ActiveKernel() = kAvx512;
    if (name == "avx2") ActiveKernel() = kAvx2;
#endif
    if (name == "sse2") ActiveKernel() = kSse2;
    return true;
  }
  return false;
}

}  // namespace internal

std::string ActivationName(Activation a) {
  switch (a) {
    case Activation::kTanh:
      return "tanh";
  }
  return "unknown";
}

bool ParseActivation(const std::string& name, Activation* a) {
  if (name == "tanh") {
    *a = Activation::kTanh;
    return true;
  }
  return false;
}

}  // namespace sa::policies
