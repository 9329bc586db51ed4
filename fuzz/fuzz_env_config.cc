// The environment config reader (envs/env_config.h) on YAML text: configs/envs/*.yaml seeds.
#include "envs/env_config.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sa::fuzz::RefuseOnlyAsInputError([&] {
    sa::envs::ParseEnvConfig(sa::fuzz::AsString(data, size),
                             sa::fuzz::SourcePath("configs/envs/fuzz_input.yaml"));
  });
  return 0;
}
