// Regressions of the fuzz findings (docs/reliability.md, "Findings so far"): each reads its
// checked-in input from fuzz/corpus/<target>/regression_* and calls the loader the fuzz target
// calls (fuzz/fuzz_<target>.cc), which must refuse it with sa::InputError naming the key or record.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "common/config.h"
#include "envs/env_config.h"
#include "fuzz/checkpoint_reseal.h"
#include "ppo/checkpoint.h"

namespace {

std::string Corpus(const std::string& target, const std::string& name) {
  return std::string(SA_SOURCE_DIR) + "/fuzz/corpus/" + target + "/" + name;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "missing regression input " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The InputError message of `load`; fails the test if it returns or throws anything else.
template <typename F>
std::string InputErrorOf(F&& load) {
  try {
    load();
  } catch (const sa::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "the input was accepted";
  return {};
}

using sa::fuzz::WithMatchingHeader;

// The bytes in a file of the process's own (removed at scope exit), as fuzz_checkpoint and the
// CLI read them.
struct TempFile {
  TempFile(const std::string& bytes, const std::string& name)
      : path(testing::TempDir() + "sa_fuzz_regression_" + std::to_string(getpid()) + "_" + name) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  ~TempFile() { std::remove(path.c_str()); }
  const std::string path;
};

bool Has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

// fuzz_env_config: a mapping used as a key (`? substeps: 10`, line 6) escaped as yaml-cpp's
// BadConversion; ConfigReader::CheckUsed (common/config.cc, KeyName) refuses it naming
// file:line:column.
TEST(FuzzRegression, EnvConfigMappingAsKeyNamesTheLine) {
  const std::string text = ReadBytes(Corpus("fuzz_env_config", "regression_nonscalar_key.yaml"));
  ASSERT_FALSE(text.empty());
  const std::string file = std::string(SA_SOURCE_DIR) + "/configs/envs/fuzz_input.yaml";
  const std::string e = InputErrorOf([&] { sa::envs::ParseEnvConfig(text, file); });
  EXPECT_TRUE(Has(e, file + ":6:")) << e;
  EXPECT_TRUE(Has(e, "a key is a list or mapping; keys are plain names")) << e;
}

// fuzz_checkpoint: an empty f64/u64 record made the parser memcpy into a null data() (UBSan:
// nonnull argument; ppo/checkpoint.cc copies only when the record has elements). The finding's
// input: one empty f64 record, then the file ends inside the next record's name length. The
// null memcpy has no symptom in the plain build: without the guard these two tests fail under
// `scripts/test.sh --sanitize` (UBSan "null pointer passed as argument 1", -fno-sanitize-recover).
TEST(FuzzRegression, CheckpointEmptyRecordIsParsed) {
  const std::string bytes = ReadBytes(Corpus("fuzz_checkpoint", "regression_empty_record.ckpt"));
  ASSERT_FALSE(bytes.empty());
  // As given: the fuzz target's first step refuses the mutated magic.
  EXPECT_TRUE(Has(InputErrorOf([&] { sa::ppo::CheckpointData::Parse(bytes, "r.ckpt"); }),
                  "r.ckpt: not a skillagent checkpoint (bad magic)"));
  const std::string e = InputErrorOf(
      [&] { sa::ppo::CheckpointData::Parse(WithMatchingHeader(bytes), "r.ckpt"); });
  EXPECT_EQ(e, "r.ckpt: checkpoint is truncated");
  const TempFile file(WithMatchingHeader(bytes), "empty_record.ckpt");
  EXPECT_EQ(InputErrorOf([&] { sa::ppo::LoadCheckpointPolicy(file.path); }),
            file.path + ": checkpoint is truncated");
}

// The same finding in a well-formed checkpoint (regenerated from tiny_2_3_1.ckpt): meta/hidden
// is an empty u64 record and model/params an empty f64 record. Both parse as empty, and the
// loader refuses the network by name.
TEST(FuzzRegression, CheckpointEmptyRecordsRefusedByName) {
  const std::string path = Corpus("fuzz_checkpoint", "regression_empty_hidden_and_params.ckpt");
  const sa::ppo::CheckpointData d = sa::ppo::CheckpointData::Read(path);
  EXPECT_TRUE(d.U64("meta/hidden").empty());
  EXPECT_TRUE(d.F64("model/params").empty());
  EXPECT_EQ(InputErrorOf([&] { sa::ppo::LoadCheckpointPolicy(path); }),
            path + ": checkpoint record 'model/params' is too short for the network");
}

// fuzz_checkpoint (154 s): meta/obs_dim, act_dim or hidden beyond int. The cast went negative,
// the layer size wrapped to 0 and passed the length check; every dimension is now checked in
// [1, 65536] before any size arithmetic (ppo/checkpoint.cc, LoadCheckpointPolicy).
struct DimCase {
  const char* file;    // in fuzz/corpus/fuzz_checkpoint/
  bool fuzzer_header;  // a mutated file: rewrite the header as fuzz_checkpoint does
  const char* record;
  const char* value;
};

// The record's short name: gtest_discover_tests names each case by it (.../act_dim).
void PrintTo(const DimCase& c, std::ostream* os) {
  const std::string record = c.record;
  *os << record.substr(record.find('/') + 1);
}

class FuzzRegressionDim : public testing::TestWithParam<DimCase> {};

TEST_P(FuzzRegressionDim, CheckpointDimensionBeyondIntRefusedByName) {
  const DimCase& c = GetParam();
  std::string bytes = ReadBytes(Corpus("fuzz_checkpoint", c.file));
  ASSERT_FALSE(bytes.empty());
  if (c.fuzzer_header) bytes = WithMatchingHeader(bytes);
  const TempFile file(bytes, c.file);
  EXPECT_EQ(InputErrorOf([&] { sa::ppo::LoadCheckpointPolicy(file.path); }),
            file.path + ": checkpoint record '" + c.record + "' is " + c.value +
                ", not a dimension in [1, 65536]");
}

// act_dim: the fuzzer's own input (2^64 - 1, i.e. -1 as int); obs_dim (2^31, INT_MIN as int) and
// the second hidden layer (2^32 - 3, i.e. -3) regenerated from tiny_2_3_1.ckpt.
INSTANTIATE_TEST_SUITE_P(
    Findings, FuzzRegressionDim,
    testing::Values(
        DimCase{"regression_negative_dim.ckpt", true, "meta/act_dim", "18446744073709551615"},
        DimCase{"regression_obs_dim_beyond_int.ckpt", false, "meta/obs_dim", "2147483648"},
        DimCase{"regression_hidden_beyond_int.ckpt", false, "meta/hidden", "4294967293"}));
