// Writing policy files (format: docs/policy-format.md). Exporting the same data twice gives
// byte-identical files: no timestamps, a fixed object layout, a deterministic reference set.
#pragma once

#include <cstdint>
#include <string>

#include "policies/policy.h"

namespace sa::exporter {

struct ExportOptions {
  /// Rows of the embedded reference set when the data brings none.
  int reference_count = 16;
  /// Seed of the reference observations (mean +- 2 std of the frozen normalisation).
  uint64_t reference_seed = 20240613;
};

/// Fills an empty reference set: observations drawn deterministically from the normalisation
/// statistics (row 0 is the mean), and the actor outputs and actions that policies::MlpForward
/// (the trainer's kernel) computes for them. Observations without actions get their actions.
void AddReferenceSet(policies::PolicyData& data, const ExportOptions& options = {});

/// The bytes of a policy file for `data` (defaults filled, validated, reference set added and
/// verified). Throws sa::InputError if the data is inconsistent.
std::string PolicyFileImage(policies::PolicyData data, const ExportOptions& options = {});

/// Writes PolicyFileImage atomically (temporary file, fsync, rename) and loads it back.
void WritePolicyFile(const policies::PolicyData& data, const std::string& path,
                     const ExportOptions& options = {});

/// Recomputes the whole-file header (size and CRC-32) of a policy file edited on purpose with
/// HDF5 tools (h5py, h5repack): the loader otherwise rejects any modified byte. The file must
/// still carry the 512-byte policy user block.
void ResealPolicyFile(const std::string& path);

}  // namespace sa::exporter
