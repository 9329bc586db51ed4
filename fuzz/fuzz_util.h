// Shared pieces of the libFuzzer targets (docs/reliability.md). A loader of outside input may refuse
// an input only with sa::InputError (the CLI's exit code 2); any other exception escapes the
// target and libFuzzer reports it as a finding, as it does a crash, a sanitizer report, a leak,
// a hang (-timeout) or a process exit (e.g. MuJoCo's default error handler).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.h"
#include "policies/policy.h"

namespace sa::fuzz {

inline std::string AsString(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `load`; a refusal as bad input is the expected outcome for most inputs.
template <typename F>
void RefuseOnlyAsInputError(F&& load) {
  try {
    load();
  } catch (const sa::InputError&) {
  }
}

/// A loaded policy acts (its workspace sized from the file) with finite output; a non-finite
/// action is a finding (the policy and checkpoint targets).
inline void ActsFinitely(const sa::policies::Policy& policy) {
  sa::policies::PolicyWorkspace ws(policy);
  std::vector<double> obs(policy.obs_dim(), 0.5), act(policy.act_dim());
  policy.Act(obs.data(), ws, act.data());
  for (double a : act)
    if (!std::isfinite(a)) __builtin_trap();
}

/// A file name under the source tree (relative paths in configs resolve from it, as they do for
/// the shipped configs next to it). The file itself is never read.
inline std::string SourcePath(const std::string& relative) {
  return std::string(SA_SOURCE_DIR) + "/" + relative;
}

}  // namespace sa::fuzz
