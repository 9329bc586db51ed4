// Helpers shared by the eval, tune and train verbs: building a controller from the command line,
// printing the metrics table, and writing the HTML report.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/evaluate.h"
#include "policies/controller.h"
#include "policies/policy.h"

namespace sa::cli {

/// A baseline by name, or (when given) a trained policy from a checkpoint / policy file acting
/// in `precision` (float32 needs a policy: InputError for a baseline).
std::unique_ptr<policies::Controller> MakeController(
    const envs::EnvConfig& cfg, const std::string& baseline, const std::string& checkpoint,
    const std::string& policy, policies::Precision precision = policies::Precision::kFloat64);

/// The value of `--precision` (float64 or float32); InputError (exit 2) naming the flag otherwise.
policies::Precision ParsePrecisionFlag(const std::string& value);

/// InputError naming `file` unless the policy (skill, obs_dim, act_dim) fits the env config,
/// where the policy names its inputs they are the env's observation components (e.g. the same
/// observation.history_steps), and its action means what the env's does (PC1-PC1: a correction
/// to the same classical PI, action.residual, or not).
void CheckPolicyFitsEnv(const envs::EnvConfig& cfg, const std::string& file,
                        const policies::Policy& policy);

/// One row per result to `out`: controller, success rate, forces and the env's specific metrics.
void PrintSummaryTable(const std::vector<envs::EvalResult>& results, std::FILE* out);

/// Writes DIR/index.html with PNG plots: force profiles, direction estimates, and success rate
/// against the error angle for the baselines and `extra` (if it is not a baseline); the
/// comparison table goes to `human`.
void WriteReport(const std::string& dir, const std::string& env_path, const envs::EnvConfig& cfg,
                 const policies::Controller& extra, const envs::EvalResult& main_result,
                 int threads, std::FILE* human);

}  // namespace sa::cli
