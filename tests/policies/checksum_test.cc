// CRC-32 comes from zlib: the standard check values, continuation, and the committed policy
// files (exported with the hand-written table CRC before) still load with their checksums.
#include "policies/checksum.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "policies/policy.h"
#include "policies/policy_format.h"

namespace sa::policies {
namespace {

TEST(Crc32, StandardCheckValues) {
  // The CRC-32/ISO-HDLC check value (zlib, PNG, Python's zlib.crc32).
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(Crc32("", 0), 0u);
  EXPECT_EQ(Crc32("The quick brown fox jumps over the lazy dog", 43), 0x414FA339u);
}

TEST(Crc32, ContinuesFromAPreviousValue) {
  const std::string s = "policy weights, layer by layer";
  for (size_t m = 0; m <= s.size(); ++m)
    EXPECT_EQ(Crc32(s.data() + m, s.size() - m, Crc32(s.data(), m)), Crc32(s.data(), s.size())) << m;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Crc32, CommittedPolicyFilesKeepTheirChecksums) {
  for (const char* skill : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string path = std::string(SA_SOURCE_DIR) + "/models/policies/" + skill + ".h5";
    const std::string image = ReadAll(path);
    ASSERT_GT(image.size(), format::kUserBlockSize) << path;
    // The file checksum in the header, as written at export time, equals zlib's value.
    unsigned header_crc = 0;
    const char* crc_line = std::strstr(image.c_str(), "file_crc32: 0x");
    ASSERT_NE(crc_line, nullptr) << path;
    ASSERT_EQ(std::sscanf(crc_line, "file_crc32: 0x%x", &header_crc), 1) << path;
    EXPECT_EQ(Crc32(image.data() + format::kUserBlockSize, image.size() - format::kUserBlockSize),
              header_crc)
        << path;
    // The loader checks both the file checksum and the weights checksum (attribute
    // weights_crc32, written at export) against zlib's values.
    EXPECT_NO_THROW(Policy::Load(path)) << path;
  }
}

}  // namespace
}  // namespace sa::policies
