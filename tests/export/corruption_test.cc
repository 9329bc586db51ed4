// Damaged and malformed policy files: every variant must be rejected with sa::InputError naming
// the file (and the dataset where one is at fault), never crash. Built a second time under
// AddressSanitizer + UBSan (policy_corruption_asan_test).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "common/config.h"
#include "common/rng.h"
#include "export/policy_writer.h"
#include "policies/checksum.h"
#include "policies/policy_format.h"
#include "tests/export/test_util.h"

namespace sa::testing {
namespace {

#define EXPECT_REJECTED(image, ...)                                                     \
  do {                                                                                  \
    const std::string msg_ = LoadError(image);                                          \
    EXPECT_FALSE(msg_.empty()) << "accepted: " << #image;                               \
    EXPECT_EQ(msg_.rfind("t.h5: ", 0), 0u) << msg_;                                     \
    for (const std::string& part : std::vector<std::string>{__VA_ARGS__})               \
      EXPECT_NE(msg_.find(part), std::string::npos) << "'" << part << "' not in: " << msg_; \
  } while (0)

TEST(PolicyFileCorruption, ValidImageLoads) { EXPECT_EQ(LoadError(ValidImage()), ""); }

TEST(PolicyFileCorruption, EveryTruncationIsRejected) {
  const std::string good = ValidImage();
  std::vector<size_t> sizes = {0, 1, 7, 8, 18, 19, 100, 511, 512, 513, 520, 1024, 4096,
                               good.size() / 2, good.size() - 512, good.size() - 8, good.size() - 1};
  Rng g(1);
  for (int i = 0; i < 200; ++i) sizes.push_back(g.Below(good.size()));
  for (size_t n : sizes) EXPECT_REJECTED(good.substr(0, n));
  EXPECT_REJECTED(good.substr(0, good.size() - 1), "truncated");
  EXPECT_REJECTED(good + std::string(3, '\0'), "trailing bytes");
}

TEST(PolicyFileCorruption, EveryByteFlipIsRejected) {
  const std::string good = ValidImage();
  int body_flips = 0, checksum_refusals = 0;
  // Every byte of the header and the first HDF5 metadata, then a sample (CRC-32 detects every
  // single-bit error anyway); the flipped bit varies.
#ifdef SA_UNDER_ASAN
  const size_t stride = 29;
#else
  const size_t stride = 5;
#endif
  std::string bad = good;
  for (size_t p = 0, i = 0; p < good.size(); p += (p < 4096 ? 1 : stride), ++i) {
    const char mask = static_cast<char>(1 << (i % 8));
    bad[p] ^= mask;
    const std::string msg = LoadError(bad);
    ASSERT_FALSE(msg.empty()) << "flip at byte " << p << " accepted";
    ASSERT_EQ(msg.rfind("t.h5: ", 0), 0u) << msg;
    if (p >= policies::format::kUserBlockSize) {
      ++body_flips;
      checksum_refusals += msg.find("file checksum mismatch") != std::string::npos;
    }
    bad[p] ^= mask;
  }
  // Every flip behind the header is caught by the whole-file CRC-32, before HDF5 reads a byte.
  EXPECT_EQ(checksum_refusals, body_flips);
  bad[good.size() - 100] ^= 0x40;
  EXPECT_REJECTED(bad, "file checksum mismatch");
}

// Flips behind a recomputed header reach libhdf5 and the schema checks: each must either be
// rejected cleanly or (bytes that do not matter, e.g. inside a name) load and run.
TEST(PolicyFileCorruption, ResealedByteFlipsNeverCrash) {
  const std::string good = ValidImage();
  const size_t ub = policies::format::kUserBlockSize;
  int rejected = 0, accepted = 0;
#ifdef SA_UNDER_ASAN
  const size_t stride = 83;
#else
  const size_t stride = 23;
#endif
  for (size_t p = ub; p < good.size(); p += stride) {
    std::string bad = good;
    bad[p] = static_cast<char>(bad[p] ^ (1 << (p % 8)));
    const uint32_t crc = policies::Crc32(bad.data() + ub, bad.size() - ub);
    bad.replace(0, ub, policies::format::MakeHeader(1, bad.size(), crc));
    (LoadError(bad).empty() ? accepted : rejected)++;
    // Every HDF5 object the loader opened is closed again, also on error paths.
    ASSERT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "flip at byte " << p;
  }
  std::cout << "resealed flips: " << rejected << " rejected, " << accepted
            << " harmless (loaded and ran)\n";
  EXPECT_GT(rejected, 4 * accepted);
}

TEST(PolicyFileCorruption, NotAPolicyFile) {
  EXPECT_REJECTED("", "not a policy file");
  EXPECT_REJECTED("hello: yaml\n", "not a policy file");
  EXPECT_REJECTED(std::string("\x89HDF\r\n\x1a\n", 8) + std::string(2000, '\0'),
                  "an HDF5 file but not a skillagents policy file");
  try {
    policies::Policy::Load("/nonexistent/dir/p.h5");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/p.h5: cannot open"), std::string::npos);
  }
  std::string v2 = ValidImage();
  const size_t ub = policies::format::kUserBlockSize;
  v2.replace(0, ub, policies::format::MakeHeader(2, v2.size(), policies::Crc32(v2.data() + ub, v2.size() - ub)));
  EXPECT_REJECTED(v2, "format version 2 is newer than this build reads (1)");
}

TEST(PolicyFileCorruption, MissingObjectsAreNamed) {
  const std::string good = ValidImage();
  for (const char* path :
       {"/actor/layer_0/kernel", "/actor/layer_2/bias", "/obs/mean", "/obs/var", "/obs/names",
        "/action/log_std", "/action/low", "/action/high", "/action/scale", "/action/offset",
        "/action/names", "/train/config_yaml", "/train/env_config_yaml", "/reference/obs",
        "/reference/action", "/reference/actor_output"}) {
    const std::string bad =
        EditImage(good, [&](hid_t f) { ASSERT_GE(H5Ldelete(f, path, H5P_DEFAULT), 0); });
    EXPECT_REJECTED(bad, std::string("dataset '") + path + "': missing");
  }
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { H5Ldelete(f, "/actor/layer_1", H5P_DEFAULT); }),
                  "group '/actor'", "num_layers is 3");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { H5Ldelete(f, "/obs", H5P_DEFAULT); }), "'/obs/");
  for (const char* attr : {"format", "format_version", "skill", "activation", "obs_dim",
                           "act_dim", "num_layers", "weights_crc32", "producer"}) {
    const std::string bad = EditImage(good, [&](hid_t f) { ASSERT_GE(H5Adelete(f, attr), 0); });
    EXPECT_REJECTED(bad, std::string("attribute '") + attr + "' of '/': missing");
  }
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { H5Adelete_by_name(f, "/obs", "clip", H5P_DEFAULT); }),
                  "attribute 'clip' of '/obs': missing");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { H5Adelete_by_name(f, "/train", "seed", H5P_DEFAULT); }),
                  "attribute 'seed' of '/train': missing");
}

TEST(PolicyFileCorruption, MisshapenDatasetsAreNamed) {
  const std::string good = ValidImage();
  struct Case {
    const char* path;
    std::vector<hsize_t> dims;
    const char* expect;
  };
  const Case cases[] = {
      {"/actor/layer_1/kernel", {63, 64}, "dataset '/actor/layer_1/kernel': expected 64 rows"},
      {"/actor/layer_1/kernel", {64, 64, 1}, "dataset '/actor/layer_1/kernel': expected 2 dimensions"},
      {"/actor/layer_2/kernel", {64, 4}, "dataset '/actor/layer_2/kernel': the last layer must have act_dim = 3"},
      {"/actor/layer_1/bias", {65}, "dataset '/actor/layer_1/bias': expected shape [64], found [65]"},
      {"/actor/layer_0/kernel", {10, 65}, "dataset '/actor/layer_0/bias': expected shape [65], found [64]"},
      {"/obs/mean", {9}, "dataset '/obs/mean': expected shape [10], found [9]"},
      {"/obs/var", {10, 1}, "dataset '/obs/var': expected shape [10], found [10, 1]"},
      {"/action/log_std", {}, "dataset '/action/log_std': expected shape [3], found []"},
      {"/reference/obs", {16, 9}, "dataset '/reference/obs': expected shape [n, 10]"},
      {"/reference/action", {15, 3}, "dataset '/reference/action': expected shape [16, 3], found [15, 3]"},
      {"/obs/names", {10}, "dataset '/obs/names': expected strings"},
  };
  for (const Case& c : cases)
    EXPECT_REJECTED(EditImage(good, [&](hid_t f) { ReplaceDataset(f, c.path, c.dims); }), c.expect);
}

TEST(PolicyFileCorruption, NonFiniteValuesAreNamed) {
  const std::string good = ValidImage();
  const std::pair<const char*, double> cases[] = {
      {"/actor/layer_0/kernel", NAN}, {"/actor/layer_1/bias", INFINITY},
      {"/actor/layer_2/kernel", -INFINITY}, {"/obs/var", NAN}, {"/action/log_std", INFINITY},
      {"/reference/obs", NAN}};
  for (const auto& c : cases) {
    const char* path = c.first;  // clang 14 cannot capture a structured binding
    const double value = c.second;
    const std::string bad = EditImage(good, [&](hid_t f) {
      ModifyDataset(f, path, [&](std::vector<double>& v) { v[1] = value; });
    });
    EXPECT_REJECTED(bad, std::string("dataset '") + path + "': value 1 is", "finite");
  }
}

TEST(PolicyFileCorruption, WrongWeightsOrReferenceAreRejected) {
  const std::string good = ValidImage();
  // A changed weight: the weights checksum no longer matches.
  EXPECT_REJECTED(EditImage(good, [](hid_t f) {
                    ModifyDataset(f, "/actor/layer_1/kernel", [](auto& v) { v[7] += 1e-6; });
                  }),
                  "attribute 'weights_crc32' of '/': weights checksum");
  // A changed weight with a matching checksum: the reference set no longer reproduces.
  policies::PolicyData d = policies::RandomPolicyData(10, {64, 64}, 3, 2024);
  exporter::AddReferenceSet(d);
  d.actor.layers[1].w(3, 5) += 0.01;
  const uint32_t crc = policies::WeightsChecksum(d);
  EXPECT_REJECTED(EditImage(good, [&](hid_t f) {
                    ModifyDataset(f, "/actor/layer_1/kernel", [](auto& v) { v[5 * 64 + 3] += 0.01; });
                    SetIntAttr(f, "/", "weights_crc32", crc);
                  }),
                  "dataset '/reference/", "does not reproduce its own reference set");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) {
                    ModifyDataset(f, "/reference/action", [](auto& v) { v[4] += 1e-3; });
                  }),
                  "dataset '/reference/action': row 1 component 1");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { SetIntAttr(f, "/", "format_version", 7); }),
                  "attribute 'format_version' of '/'", "version 7 is newer");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { SetIntAttr(f, "/", "obs_dim", 11); }),
                  "dataset '/actor/layer_0/kernel': expected 11 rows");
  EXPECT_REJECTED(EditImage(good, [](hid_t f) { SetIntAttr(f, "/", "num_layers", 1000); }),
                  "attribute 'num_layers' of '/': out of range");
}

}  // namespace
}  // namespace sa::testing
