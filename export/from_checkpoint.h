// Filling policy-file data from a trainer checkpoint (ppo/checkpoint.h).
#pragma once

#include <string>

#include "export/policy_writer.h"
#include "policies/policy.h"
#include "ppo/checkpoint.h"

namespace sa::exporter {

/// Converts a loaded checkpoint policy (ppo::ToPolicyData: actor, log-std, frozen obs
/// normalisation, names and provenance). Also fills the reference set with the trainer's
/// deterministic actions computed from the checkpoint's own normalisation and actor, so that
/// loading the file proves trainer/runtime parity. `source` is recorded (e.g. "runs/pr_pr best
/// checkpoint").
policies::PolicyData PolicyDataFromCheckpoint(const ppo::CheckpointPolicy& checkpoint,
                                              const std::string& source,
                                              const ExportOptions& options = {});

/// ppo::LoadCheckpointPolicy(run_or_file) then PolicyDataFromCheckpoint. InputError on bad input.
policies::PolicyData LoadCheckpointAsPolicyData(const std::string& run_or_file,
                                                const ExportOptions& options = {});

}  // namespace sa::exporter
