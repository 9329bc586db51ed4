#include "policies/checksum.h"

#include <zlib.h>

namespace sa::policies {

uint32_t Crc32(const void* data, size_t n, uint32_t crc) {
  // zlib's crc32_z continues from a previous value the same way (0 starts) and takes a size_t.
  return static_cast<uint32_t>(crc32_z(crc, static_cast<const Bytef*>(data), n));
}

}  // namespace sa::policies
