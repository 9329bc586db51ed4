// The task-model loader (executor/task_model.h): skills, parameters, inheritance and the
// taxonomy's sequence rule, on YAML text; configs/tasks/*.yaml seeds.
#include "executor/task_model.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sa::fuzz::RefuseOnlyAsInputError([&] {
    sa::executor::ParseTaskModel(sa::fuzz::AsString(data, size),
                                 sa::fuzz::SourcePath("configs/tasks/fuzz_input.yaml"));
  });
  return 0;
}
