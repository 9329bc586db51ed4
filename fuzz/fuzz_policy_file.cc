// The policy-file loader (policies/policy.h, Policy::LoadImage: the bytes Load reads, opened with
// HDF5's core file-image driver). Each input is loaded twice: as given (the header checks:
// magic, version, size, CRC-32) and with its 512-byte header rewritten to match the bytes, so
// mutations reach HDF5's parser and the schema, shape and value checks behind it instead of
// stopping at the checksum. Seeds: models/policies/*.h5 and small exported files.
#include "fuzz/fuzz_util.h"
#include "policies/checksum.h"
#include "policies/policy.h"
#include "policies/policy_format.h"

namespace {

// The header export::WritePolicyFile writes (format::MakeHeader over the CRC-32 of the bytes).
std::string WithMatchingHeader(std::string image) {
  namespace f = sa::policies::format;
  if (image.size() < f::kUserBlockSize + 8) image.resize(f::kUserBlockSize + 8, '\0');
  const uint32_t crc =
      sa::policies::Crc32(image.data() + f::kUserBlockSize, image.size() - f::kUserBlockSize);
  image.replace(0, f::kUserBlockSize, f::MakeHeader(f::kFormatVersion, image.size(), crc));
  return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string image = sa::fuzz::AsString(data, size);
  sa::fuzz::RefuseOnlyAsInputError([&] { sa::policies::Policy::LoadImage(image, "fuzz.h5"); });
  sa::fuzz::RefuseOnlyAsInputError([&] {
    sa::fuzz::ActsFinitely(*sa::policies::Policy::LoadImage(WithMatchingHeader(image), "fuzz.h5"));
  });
  return 0;
}
