// Shared pieces of the libFuzzer targets (docs/reliability.md). A loader of outside input may refuse
// an input only with sa::InputError (the CLI's exit code 2); any other exception escapes the
// target and libFuzzer reports it as a finding, as it does a crash, a sanitizer report, a leak,
// a hang (-timeout) or a process exit (e.g. MuJoCo's default error handler).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config.h"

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

/// A file name under the source tree (relative paths in configs resolve from it, as they do for
/// the shipped configs next to it). The file itself is never read.
inline std::string SourcePath(const std::string& relative) {
  return std::string(SA_SOURCE_DIR) + "/" + relative;
}

}  // namespace sa::fuzz
