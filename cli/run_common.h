// The report of `skillagent run`: the summary, and the step traces of the recorded trial as the
// paper's figures plot them (scripts/run_report.py draws them into DIR/index.html).
#pragma once

#include <string>

#include "executor/run.h"

namespace sa::cli {

/// Writes DIR/data.json (RunJson plus trial 0's traces) and runs the plotting script.
void WriteRunReport(const std::string& dir, const std::string& task_path,
                    const std::string& robot_path, const executor::RunResult& result);

}  // namespace sa::cli
