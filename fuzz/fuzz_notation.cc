// The reward notation parser (skills/notation.h): the paper's printed pseudo-code; seeds are the
// printed rewards of the skills and the flat one-line forms.
#include "fuzz/fuzz_util.h"
#include "skills/notation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sa::fuzz::RefuseOnlyAsInputError([&] {
    const sa::skills::RewardSpec spec = sa::skills::ParseReward(
        std::string_view(reinterpret_cast<const char*>(data), size));
    // What parses can be compared with itself (the code path of `skills eval`).
    if (!sa::skills::Diff(spec, spec).empty()) __builtin_trap();
  });
  return 0;
}
