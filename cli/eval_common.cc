#include "cli/eval_common.h"

#include <cmath>
#include <cstdio>

#include "common/config.h"
#include "envs/baselines.h"

namespace sa::cli {

std::unique_ptr<envs::Controller> MakeController(const envs::EnvConfig& cfg,
                                                 const std::string& baseline,
                                                 const std::string& checkpoint,
                                                 const std::string& policy) {
  if (!checkpoint.empty() || !policy.empty())
    throw InputError("--checkpoint/--policy: trained policies are not supported by this build");
  return envs::MakeBaseline(baseline, cfg);
}

void PrintSummaryTable(const std::vector<envs::EvalResult>& results) {
  if (results.empty()) return;
  const bool pc1 = results[0].env == "PC1-PC1";
  std::printf("%-8s %-16s %8s %8s %10s %10s", "env", "controller", "episodes", "success",
              "mean|f|N", "p95peakN");
  if (pc1)
    std::printf(" %9s %8s %9s\n", "rmseN", "detach", "overforce");
  else
    std::printf(" %11s %8s\n", "dirErrDeg", "penalty");
  for (const auto& r : results) {
    const auto& s = r.summary;
    std::printf("%-8s %-16s %8d %8.3f %10.2f %10.2f", r.env.c_str(), r.controller.c_str(),
                s.episodes, s.success_rate, s.mean_abs_force_n, s.p95_peak_force_n);
    if (pc1)
      std::printf(" %9.2f %8.3f %9.3f\n", s.force_rmse_n, s.detach_rate, s.overforce_rate);
    else
      std::printf(" %11.2f %8.3f\n", s.final_dir_error_deg, s.overforce_rate);
  }
  std::fflush(stdout);
}

void WriteReport(const std::string& dir, const std::string& env_path, const envs::EnvConfig& cfg,
                 const envs::Controller& extra, const envs::EvalResult& main_result, int threads) {
  throw InputError("--report: not implemented yet");
}

}  // namespace sa::cli
