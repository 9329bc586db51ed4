// `skillagent bench policy --policy FILE.h5 [--json FILE]`: latency of one Policy::Act call in
// float64 (the reference) and in float32 (the faster runtime path), run by turns (median, p99),
// allocations per call, the arithmetic bound of the matrix products, and PyTorch side by side.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <iostream>
#include <memory>
#include <random>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "policies/policy.h"

// Allocation counting: the shipped binary keeps the standard allocator. The counter
// (tests/support/alloc_counter.h) is a benchmark library preloaded into the process,
//   LD_PRELOAD=build/tests/support/libsa_alloc_counter_preload.so skillagent bench policy ...
// which counts every malloc/calloc/realloc/aligned allocation and operator new; this verb finds it
// by name and otherwise reports allocations as not measured.
namespace {
using AllocationCounter = uint64_t (*)();
AllocationCounter FindAllocationCounter() {
  return reinterpret_cast<AllocationCounter>(dlsym(RTLD_DEFAULT, "sa_allocation_count"));
}
}  // namespace

namespace {

struct BenchArgs {
  std::string policy;
  int64_t calls = 200000;
  int repeats = 5;
  std::string kernel;
  std::string json;
};

double Percentile(std::vector<double> v, double q) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// One precision's timings: per run the median and p99 of single timed calls and the mean of
// back-to-back calls, then the median over runs.
struct PathTimes {
  std::vector<double> medians, p99s, means;
  sa::Json runs = sa::Json::MakeArray();
  int64_t allocations = -1;  // in kAllocCalls calls; -1: not measured
  double median() const { return Percentile(medians, 0.5); }
  double p99() const { return Percentile(p99s, 0.5); }
  double mean() const { return Percentile(means, 0.5); }
};

constexpr int64_t kAllocCalls = 10000;

void RunBench(const BenchArgs& a) {
  using namespace sa;
  using policies::Precision;
  using Clock = std::chrono::steady_clock;
  if (!a.kernel.empty() && !policies::internal::SetKernelPath(a.kernel))
    throw InputError("--kernel: '" + a.kernel + "' is not available on this CPU");
  auto policy = policies::Policy::Load(a.policy);
  policies::PolicyWorkspace ws(*policy);
  const int o = policy->obs_dim(), n_act = policy->act_dim();
  // Observations from the file's reference set, cycled (realistic, in range).
  const auto& ref = policy->data().reference_obs;
  const int nref = policy->data().reference_count;
  std::vector<double> action(n_act);
  const Precision kPaths[2] = {Precision::kFloat64, Precision::kFloat32};
  auto act = [&](Precision p, int64_t i) {
    policy->Act(p, &ref[size_t(i % nref) * o], ws, action.data());
  };
  for (Precision p : kPaths)
    for (int i = 0; i < 20000; ++i) act(p, i);

  // Timer overhead (an empty timed region).
  std::vector<double> empty(20000);
  for (double& e : empty) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    e = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  const double timer_ns = Percentile(empty, 0.5);

  // The two precisions run by turns, so that both see the same load.
  PathTimes times[2];
  std::vector<double> t(a.calls);
  for (int r = 0; r < a.repeats; ++r) {
    for (int pi = 0; pi < 2; ++pi) {
      const Precision p = kPaths[pi];
      PathTimes& pt = times[pi];
      for (int64_t i = 0; i < a.calls; ++i) {
        const auto t0 = Clock::now();
        act(p, i);
        const auto t1 = Clock::now();
        t[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
      }
      // Back-to-back calls without per-call timers: mean time per call.
      const auto b0 = Clock::now();
      for (int64_t i = 0; i < a.calls; ++i) act(p, i);
      const double mean =
          std::chrono::duration<double, std::nano>(Clock::now() - b0).count() / a.calls;
      pt.medians.push_back(Percentile(t, 0.5));
      pt.p99s.push_back(Percentile(t, 0.99));
      pt.means.push_back(mean);
      Json run = Json::MakeObject();
      run["median_ns"] = pt.medians.back();
      run["p99_ns"] = pt.p99s.back();
      run["mean_back_to_back_ns"] = mean;
      pt.runs.Push(run);
      std::cerr << "bench policy: run " << r + 1 << "/" << a.repeats << " "
                << policies::PrecisionName(p) << ": median " << pt.medians.back() << " ns, p99 "
                << pt.p99s.back() << " ns, back-to-back mean " << mean << " ns\n";
    }
  }

  // Allocations in kAllocCalls calls of each path (every allocation function, all threads),
  // with a self-check that the counter sees an allocation.
  const AllocationCounter count = FindAllocationCounter();
  if (count != nullptr) {
    for (int pi = 0; pi < 2; ++pi) {
      const uint64_t n0 = count();
      for (int64_t i = 0; i < kAllocCalls; ++i) act(kPaths[pi], i);
      times[pi].allocations = static_cast<int64_t>(count() - n0);
    }
    const uint64_t n0 = count();
    auto probe = std::make_unique<std::vector<double>>(1);
    if (count() == n0) throw JobFailed("bench policy: the preloaded allocation counter "
                                       "did not see an allocation");
  }
  const bool counting = count != nullptr;

  // Arithmetic bound: multiply-adds of the matrix products at the kernel's measured peak.
  int64_t macs = 0, tanh_count = 0, weight_bytes = 0;
  std::string shape = std::to_string(o);
  const auto& layers = policy->data().actor.layers;
  for (size_t i = 0; i < layers.size(); ++i) {
    macs += layers[i].w.rows() * layers[i].w.cols();
    weight_bytes += 8 * (layers[i].w.size() + layers[i].b.size());
    if (i + 1 < layers.size()) tanh_count += layers[i].w.rows();
    shape += "-" + std::to_string(layers[i].w.rows());
  }
  const int64_t weight_bytes_f32 = policy->actor_float32().weight_bytes();
  const double peak[2] = {policies::internal::PeakMultiplyAddsPerNs(false),
                          policies::internal::PeakMultiplyAddsPerNs(true)};
  const double bound_ns[2] = {macs / peak[0], macs / peak[1]};

  std::FILE* human = sa::cli::HumanFile(a.json);
  std::fprintf(human, "policy %s (%s, %s)\n", a.policy.c_str(), policy->skill().c_str(),
               shape.c_str());
  std::fprintf(human,
               "  (median of %d runs x %lld calls, the two precisions by turns; timer overhead "
               "%.0f ns included)\n",
               a.repeats, static_cast<long long>(a.calls), timer_ns);
  for (int pi = 0; pi < 2; ++pi) {
    const PathTimes& pt = times[pi];
    std::fprintf(human,
                 "  %s Act latency: median %.0f ns, p99 %.0f ns; back-to-back mean %.0f ns\n",
                 policies::PrecisionName(kPaths[pi]).c_str(), pt.median(), pt.p99(), pt.mean());
  }
  std::fprintf(
      human,
      "  float32 vs the reference set: max deviation %.2g (1 + |value|) (tolerance %.0e)%s\n",
      policy->float32_max_deviation(), policies::kFloat32Tolerance,
      policy->float32_problem().empty() ? "" : "; REFUSED for controllers:");
  if (!policy->float32_problem().empty())
    std::fprintf(human, "    %s\n", policy->float32_problem().c_str());
  if (counting)
    std::fprintf(human, "  allocations: %lld (float64), %lld (float32) in %lld calls each\n",
                 static_cast<long long>(times[0].allocations),
                 static_cast<long long>(times[1].allocations), static_cast<long long>(kAllocCalls));
  else
    std::fprintf(human,
                 "  allocations: not measured (run with LD_PRELOAD=<build>/tests/support/"
                 "libsa_alloc_counter_preload.so)\n");
  std::fprintf(
      human,
      "  arithmetic bound: %lld multiply-adds (+%lld tanh), %s kernel: float64 at %.1f per "
      "ns (%d lanes) = %.0f ns, median %.1fx; float32 at %.1f per ns (%d lanes) = %.0f "
      "ns, median %.1fx; weights %lld / %lld bytes\n",
      static_cast<long long>(macs), static_cast<long long>(tanh_count),
      policies::internal::KernelPath().c_str(), peak[0], policies::internal::KernelLanes(false),
      bound_ns[0], times[0].median() / bound_ns[0], peak[1], policies::internal::KernelLanes(true),
      bound_ns[1], times[1].median() / bound_ns[1], static_cast<long long>(weight_bytes),
      static_cast<long long>(weight_bytes_f32));
  // PyTorch side by side, only when Debian's python3-torch is importable.
  double torch_median = -1, torch_p99 = -1;
  std::string torch_status = "python3-torch is not importable by /usr/bin/python3: not run";
  if (std::system("/usr/bin/python3 -c 'import torch, h5py, numpy' >/dev/null 2>&1") == 0) {
    const std::string cmd = "/usr/bin/python3 " + SourceDir() + "/scripts/policy_reference.py '" +
                            a.policy + "' --bench-torch " + std::to_string(std::min<int64_t>(a.calls, 20000));
    if (FILE* f = popen(cmd.c_str(), "r")) {
      if (std::fscanf(f, "torch_median_ns %lf p99_ns %lf", &torch_median, &torch_p99) == 2)
        torch_status = "measured";
      else
        torch_status = "the PyTorch script failed";
      pclose(f);
    }
  }
  if (torch_median > 0)
    std::fprintf(
        human,
        "  PyTorch batch-1 forward (scripts/policy_reference.py: float64, 1 thread): median "
        "%.0f ns, p99 %.0f ns; float64 Act is %.1fx faster, float32 Act %.1fx\n",
        torch_median, torch_p99, torch_median / times[0].median(),
        torch_median / times[1].median());
  else
    std::fprintf(human, "  PyTorch side by side: %s\n", torch_status.c_str());
  if (!a.json.empty()) {
    auto path_json = [&](int pi, Json& j) {
      const PathTimes& pt = times[pi];
      j["runs"] = pt.runs;
      j["median_ns"] = pt.median();
      j["p99_ns"] = pt.p99();
      j["mean_back_to_back_ns"] = pt.mean();
      // Exact integers: "allocations": 0 means none in "allocation_calls" calls (null: not
      // measured).
      j["allocations"] = counting ? Json(pt.allocations) : Json();
      j["allocation_calls"] = kAllocCalls;
      j["peak_multiply_adds_per_ns"] = peak[pi];
      j["arithmetic_bound_ns"] = bound_ns[pi];
      j["median_over_bound"] = pt.median() / bound_ns[pi];
    };
    // The top level is float64 (the reference path; the keys of the benchmark before float32),
    // "float32" the float32 path with the same keys.
    Json j = Json::MakeObject();
    j["policy"] = a.policy;
    j["skill"] = policy->skill();
    j["network"] = shape;
    j["kernel"] = policies::internal::KernelPath();
    j["calls_per_run"] = static_cast<int64_t>(a.calls);
    j["timer_overhead_ns"] = timer_ns;
    j["multiply_adds"] = static_cast<int64_t>(macs);
    j["tanh_per_call"] = static_cast<int64_t>(tanh_count);
    j["weight_bytes"] = static_cast<int64_t>(weight_bytes);
    path_json(0, j);
    Json f = Json::MakeObject();
    path_json(1, f);
    f["weight_bytes"] = static_cast<int64_t>(weight_bytes_f32);
    f["max_reference_deviation"] = policy->float32_max_deviation();
    f["tolerance"] = policies::kFloat32Tolerance;
    f["problem"] = policy->float32_problem().empty() ? Json() : Json(policy->float32_problem());
    j["float32"] = f;
    Json torch = Json::MakeObject();
    torch["status"] = torch_status;
    torch["dtype"] = "float64";
    torch["median_ns"] = torch_median > 0 ? Json(torch_median) : Json();
    torch["p99_ns"] = torch_p99 > 0 ? Json(torch_p99) : Json();
    torch["speedup_median"] = torch_median > 0 ? Json(torch_median / times[0].median()) : Json();
    torch["speedup_median_float32"] =
        torch_median > 0 ? Json(torch_median / times[1].median()) : Json();
    j["pytorch"] = torch;
    WriteJson(a.json, j);
  }
}

void SetupBenchPolicy(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "policy", "Latency of one Policy::Act call of a policy file, float64 and float32");
  cmd->add_option("--policy", args->policy, "Policy file (.h5)")->required();
  sa::cli::AddNumber(cmd, "--calls", args->calls, "Timed calls per run", 100, 100000000);
  sa::cli::AddNumber(cmd, "--repeats", args->repeats, "Runs (the median over runs is reported)", 1,
                     100);
  cmd->add_option("--kernel", args->kernel, "Force a kernel path: avx512, avx2 or sse2");
  cmd->add_option("--json", args->json, "Write results as JSON to FILE ('-' for stdout)");
  cmd->callback([args] { RunBench(*args); });
}

}  // namespace
SA_REGISTER_VERB("bench policy", SetupBenchPolicy);
