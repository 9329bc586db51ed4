// The checkpoint loader (ppo/checkpoint.h): CheckpointData::Parse on the bytes as given (magic,
// version, size, FNV-1a checksum), then, with the 32-byte header rewritten to match the payload
// (ppo::CheckpointHeader, the writer's own) so mutations reach the record parser, the path of
// `eval --checkpoint` and `export`: LoadCheckpointPolicy (from a file, as the CLI reads it),
// ToPolicyData and Policy::FromData.
// Seeds: checkpoints of a tiny training run.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string_view>

#include "fuzz/fuzz_util.h"
#include "policies/policy.h"
#include "fuzz/checkpoint_reseal.h"
#include "ppo/checkpoint.h"

namespace {

using sa::fuzz::WithMatchingHeader;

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
    sa::fuzz::ActsFinitely(
        *sa::policies::Policy::FromData(sa::ppo::ToPolicyData(cp, "fuzz"), "fuzz"));
  });
  return 0;
}
