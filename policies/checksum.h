// CRC-32 (IEEE 802.3, the polynomial of zlib and PNG), used by policy files for the weights
// checksum and the whole-file checksum: zlib's crc32, so Python's zlib.crc32 gives the same value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sa::policies {

/// CRC-32 of `n` bytes, continuing from `crc` (0 to start): Crc32(b, m + n) ==
/// Crc32(b + m, n, Crc32(b, m)).
uint32_t Crc32(const void* data, size_t n, uint32_t crc = 0);

}  // namespace sa::policies
