// `skillagent bench policy --policy FILE.h5 [--json FILE]`: latency of one Policy::Act call
// (median, p99), allocations per call, and the arithmetic bound of the matrix products.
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

void RunBench(const BenchArgs& a) {
  using namespace sa;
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
  for (int i = 0; i < 20000; ++i) policy->Act(&ref[size_t(i % nref) * o], ws, action.data());

  // Timer overhead (an empty timed region).
  std::vector<double> empty(20000);
  for (double& e : empty) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    e = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  const double timer_ns = Percentile(empty, 0.5);

  Json runs = Json::MakeArray();
  std::vector<double> medians, p99s, means;
  for (int r = 0; r < a.repeats; ++r) {
    std::vector<double> t(a.calls);
    const auto start = Clock::now();
    for (int64_t i = 0; i < a.calls; ++i) {
      const double* obs = &ref[size_t(i % nref) * o];
      const auto t0 = Clock::now();
      policy->Act(obs, ws, action.data());
      const auto t1 = Clock::now();
      t[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    const double wall = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    // Back-to-back calls without per-call timers: mean time per call.
    const auto b0 = Clock::now();
    for (int64_t i = 0; i < a.calls; ++i) policy->Act(&ref[size_t(i % nref) * o], ws, action.data());
    const double mean = std::chrono::duration<double, std::nano>(Clock::now() - b0).count() / a.calls;
    (void)wall;
    medians.push_back(Percentile(t, 0.5));
    p99s.push_back(Percentile(t, 0.99));
    means.push_back(mean);
    Json run = Json::MakeObject();
    run["median_ns"] = medians.back();
    run["p99_ns"] = p99s.back();
    run["mean_back_to_back_ns"] = mean;
    runs.Push(run);
    std::cerr << "bench policy: run " << r + 1 << "/" << a.repeats << ": median " << medians.back()
              << " ns, p99 " << p99s.back() << " ns, back-to-back mean " << mean << " ns\n";
  }

  // Allocations in 10000 calls (every allocation function, all threads), with a self-check that
  // the counter sees an allocation.
  const int64_t alloc_calls = 10000;
  const AllocationCounter count = FindAllocationCounter();
  int64_t allocs = -1;
  if (count != nullptr) {
    const uint64_t n0 = count();
    for (int64_t i = 0; i < alloc_calls; ++i)
      policy->Act(&ref[size_t(i % nref) * o], ws, action.data());
    allocs = static_cast<int64_t>(count() - n0);
    auto probe = std::make_unique<std::vector<double>>(1);
    if (count() == n0 + allocs) throw JobFailed("bench policy: the preloaded allocation counter "
                                                "did not see an allocation");
  }
  const bool counting = allocs >= 0;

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
  const double peak = policies::internal::PeakMultiplyAddsPerNs();
  const double bound_ns = macs / peak;
  const double median = Percentile(medians, 0.5);
  const double p99 = Percentile(p99s, 0.5);

  std::printf("policy %s (%s, %s)\n", a.policy.c_str(), policy->skill().c_str(), shape.c_str());
  std::printf("  Act latency: median %.0f ns, p99 %.0f ns (median of %d runs x %lld calls; "
              "timer overhead %.0f ns included)\n",
              median, p99, a.repeats, static_cast<long long>(a.calls), timer_ns);
  std::printf("  back-to-back mean %.0f ns per call\n", Percentile(means, 0.5));
  if (counting)
    std::printf("  allocations: %lld in %lld calls\n", static_cast<long long>(allocs),
                static_cast<long long>(alloc_calls));
  else
    std::printf("  allocations: not measured (run with LD_PRELOAD=<build>/tests/support/"
                "libsa_alloc_counter_preload.so)\n");
  std::printf("  arithmetic bound: %lld multiply-adds at %.1f per ns (%s kernel, %d lanes) = "
              "%.0f ns (+%lld tanh); median is %.1fx the bound; weights %lld bytes\n",
              static_cast<long long>(macs), peak, policies::internal::KernelPath().c_str(),
              policies::internal::KernelLanes(), bound_ns, static_cast<long long>(tanh_count),
              median / bound_ns, static_cast<long long>(weight_bytes));
  // PyTorch side by side, only when Debian's python3-torch is importable (never installed here).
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
    std::printf("  PyTorch batch-1 forward (1 thread): median %.0f ns, p99 %.0f ns; Act is %.1fx "
                "faster\n", torch_median, torch_p99, torch_median / median);
  else
    std::printf("  PyTorch side by side: %s\n", torch_status.c_str());
  if (!a.json.empty()) {
    Json j = Json::MakeObject();
    j["policy"] = a.policy;
    j["skill"] = policy->skill();
    j["network"] = shape;
    j["kernel"] = policies::internal::KernelPath();
    j["calls_per_run"] = static_cast<int64_t>(a.calls);
    j["runs"] = runs;
    j["median_ns"] = median;
    j["p99_ns"] = p99;
    j["mean_back_to_back_ns"] = Percentile(means, 0.5);
    j["timer_overhead_ns"] = timer_ns;
    // Exact integers: "allocations": 0 means none in "allocation_calls" calls (null: not measured).
    j["allocations"] = counting ? Json(allocs) : Json();
    j["allocation_calls"] = alloc_calls;
    j["multiply_adds"] = static_cast<int64_t>(macs);
    j["tanh_per_call"] = static_cast<int64_t>(tanh_count);
    j["weight_bytes"] = static_cast<int64_t>(weight_bytes);
    j["peak_multiply_adds_per_ns"] = peak;
    j["arithmetic_bound_ns"] = bound_ns;
    j["median_over_bound"] = median / bound_ns;
    Json torch = Json::MakeObject();
    torch["status"] = torch_status;
    torch["median_ns"] = torch_median > 0 ? Json(torch_median) : Json();
    torch["p99_ns"] = torch_p99 > 0 ? Json(torch_p99) : Json();
    torch["speedup_median"] = torch_median > 0 ? Json(torch_median / median) : Json();
    j["pytorch"] = torch;
    WriteJson(a.json, j);
  }
}

void SetupBenchPolicy(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("policy", "Latency of one Policy::Act call of a policy file");
  cmd->add_option("--policy", args->policy, "Policy file (.h5)")->required();
  cmd->add_option("--calls", args->calls, "Timed calls per run")->check(CLI::Range(100, 100000000));
  cmd->add_option("--repeats", args->repeats, "Runs (the median over runs is reported)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--kernel", args->kernel, "Force a kernel path: avx512, avx2 or sse2");
  cmd->add_option("--json", args->json, "Write results as JSON to FILE ('-' for stdout)");
  cmd->callback([args] { RunBench(*args); });
}

}  // namespace
SA_REGISTER_VERB("bench policy", SetupBenchPolicy);
