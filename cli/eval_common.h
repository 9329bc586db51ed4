// Helpers shared by the eval, tune and train verbs: building a controller from the command line,
// printing the metrics table, and writing the HTML report.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/controller.h"
#include "envs/env_config.h"
#include "envs/evaluate.h"

namespace sa::cli {

/// A baseline by name, or (when given) a trained policy from a checkpoint / policy file.
std::unique_ptr<envs::Controller> MakeController(const envs::EnvConfig& cfg,
                                                 const std::string& baseline,
                                                 const std::string& checkpoint,
                                                 const std::string& policy);

/// One row per result: controller, success rate, forces and the env's specific metrics.
void PrintSummaryTable(const std::vector<envs::EvalResult>& results);

/// Writes DIR/index.html with PNG plots: force profiles, direction estimates, and success rate
/// against the error angle for the baselines and `extra` (if it is not a baseline).
void WriteReport(const std::string& dir, const std::string& env_path, const envs::EnvConfig& cfg,
                 const envs::Controller& extra, const envs::EvalResult& main_result, int threads);

}  // namespace sa::cli
