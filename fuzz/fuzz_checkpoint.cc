// The checkpoint loader (ppo/checkpoint.h): CheckpointData::Parse on the bytes as given (magic,
// version, size, FNV-1a checksum), then, with the 32-byte header rewritten to match the payload
// so mutations reach the record parser, the path of `eval --checkpoint` and `export`:
// LoadCheckpointPolicy (from a file, as the CLI reads it), ToPolicyData and Policy::FromData.
// Seeds: checkpoints of a tiny training run.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "fuzz/fuzz_util.h"
#include "policies/policy.h"
#include "ppo/checkpoint.h"

namespace {

constexpr size_t kHeader = 32;  // magic 8, version 4, record count 4, payload size 8, FNV-1a 8

uint64_t Fnv1a64(const char* data, size_t n) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string WithMatchingHeader(std::string s) {
  if (s.size() < kHeader) s.resize(kHeader, '\0');
  std::memcpy(s.data(), "SAPPOCKP", 8);
  const uint64_t size = s.size() - kHeader, sum = Fnv1a64(s.data() + kHeader, size);
  std::memcpy(s.data() + 16, &size, 8);
  std::memcpy(s.data() + 24, &sum, 8);
  return s;
}

std::string TempPath() {
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/sa_fuzz_checkpoint_" + std::to_string(getpid()) + ".ckpt";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes = sa::fuzz::AsString(data, size);
  sa::fuzz::RefuseOnlyAsInputError([&] { sa::ppo::CheckpointData::Parse(bytes, "fuzz.ckpt"); });

  static const std::string path = TempPath();
  const std::string fixed = WithMatchingHeader(bytes);
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    const bool ok = std::fwrite(fixed.data(), 1, fixed.size(), f) == fixed.size();
    if (std::fclose(f) != 0 || !ok) return 0;
  } else {
    return 0;
  }
  sa::fuzz::RefuseOnlyAsInputError([&] {
    const sa::ppo::CheckpointPolicy cp = sa::ppo::LoadCheckpointPolicy(path);
    auto policy = sa::policies::Policy::FromData(sa::ppo::ToPolicyData(cp, "fuzz"), "fuzz");
    sa::policies::PolicyWorkspace ws(*policy);
    std::vector<double> obs(policy->obs_dim(), 0.5), act(policy->act_dim());
    policy->Act(obs.data(), ws, act.data());
    for (double a : act)
      if (!std::isfinite(a)) __builtin_trap();
  });
  return 0;
}
