// fuzz_checkpoint's second step, shared with its regression tests (tests/fuzz_regressions/): the
// input with the header ppo::CheckpointData::Serialize would write for the payload behind its
// first 32 bytes, so that mutations reach the record parser. The input's version and record count
// are kept, so mutations of those still count.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "ppo/checkpoint.h"

namespace sa::fuzz {

inline std::string WithMatchingHeader(std::string s) {
  constexpr size_t kHeader = sa::ppo::kCheckpointHeaderBytes;
  if (s.size() < kHeader) s.resize(kHeader, '\0');
  uint32_t version, count;
  std::memcpy(&version, s.data() + 8, 4);
  std::memcpy(&count, s.data() + 12, 4);
  const std::string_view payload(s.data() + kHeader, s.size() - kHeader);
  return sa::ppo::CheckpointHeader(payload, count, version).append(payload);
}

}  // namespace sa::fuzz
