// The training config reader (ppo/train_config.h) on YAML text: configs/train/*.yaml seeds.
#include "fuzz/fuzz_util.h"
#include "ppo/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sa::fuzz::RefuseOnlyAsInputError([&] {
    sa::ppo::ParseTrainConfig(sa::fuzz::AsString(data, size),
                              sa::fuzz::SourcePath("configs/train/fuzz_input.yaml"));
  });
  return 0;
}
