// `--precision float64|float32` through the command line (eval, run) and `bench policy`'s two
// paths: a bad name or float32 without a policy is exit 2 naming the flag; float32 evaluates
// through the float32 path and says so; the benchmark times both paths without allocating.
#include <string>

#include "common/json.h"
#include "tests/cli/cli_fixture.h"

namespace {

using namespace sa::cli_test;

class CliPrecision : public CliFixture {
 protected:
  CliPrecision() : CliFixture("cli_precision", 120) {}
};

const std::string kEnv = "--env " + kSrc + "/configs/envs/pc1_pc1.yaml";
const std::string kPolicy = "--policy " + kSrc + "/models/policies/pc1_pc1.h5";
const std::string kRun = "run --task " + kSrc + "/configs/tasks/wipe.yaml --robot " + kSrc +
                         "/configs/robots/fetch.yaml";

TEST_F(CliPrecision, AnUnknownPrecisionIsExit2NamingTheFlag) {
  for (const char* bad : {"float16", "double", "FLOAT32", ""}) {
    const std::string want =
        std::string("error: --precision: '") + bad + "' is not a precision (choose float64 or float32)";
    EXPECT_REFUSED(Cli("eval " + kEnv + " " + kPolicy + " --episodes 1 --precision '" + bad + "'"),
                   want);
    EXPECT_REFUSED(Cli(kRun + " --precision '" + bad + "'"), want);
  }
}

TEST_F(CliPrecision, Float32WithoutAPolicyIsExit2) {
  EXPECT_REFUSED(Cli("eval " + kEnv + " --controller classical --episodes 1 --precision float32"),
                 "--precision float32: only a trained policy (--policy or --checkpoint) has a "
                 "float32 path");
  EXPECT_REFUSED(Cli(kRun + " --agents classical --precision float32"),
                 "--precision float32: only --agents policy has a float32 path");
}

TEST_F(CliPrecision, EvalRunsThePathItNames) {
  sa::Json j[2];
  const char* names[2] = {"float64", "float32"};
  for (int i = 0; i < 2; ++i) {
    const std::string json = (dir_ / (std::string(names[i]) + ".json")).string();
    const Result r = Cli("eval " + kEnv + " " + kPolicy + " --episodes 4 --threads 1 --precision " +
                         names[i] + " --json " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    j[i] = sa::ReadJsonFile(json);
    EXPECT_EQ(j[i].at("precision").AsString(), names[i]);
  }
  EXPECT_EQ(j[0].at("controller").AsString(), "policy");
  EXPECT_EQ(j[1].at("controller").AsString(), "policy-float32");
  EXPECT_EQ(j[0].at("episodes").AsInt64(), 4);
  EXPECT_EQ(j[1].at("episodes").AsInt64(), 4);
}

TEST_F(CliPrecision, BenchPolicyTimesBothPathsWithoutAllocating) {
  const std::string json = (dir_ / "bench.json").string();
  std::string env = "LD_PRELOAD=" SA_ALLOC_PRELOAD;
#if defined(SA_SANITIZED_BUILD)
  // AddressSanitizer checks that its runtime is the first library; the preloaded counter is built
  // with it (it counts through ASan's allocator hook) and comes first (as tests/export does).
  const char* asan = std::getenv("ASAN_OPTIONS");
  env += std::string(" ASAN_OPTIONS='") + (asan && *asan ? std::string(asan) + ":" : "") +
         "verify_asan_link_order=0'";
#endif
  const Result r = Cli("bench policy " + kPolicy + " --calls 2000 --repeats 1 --json " + json, env);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("float64 Act latency: median"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("float32 Act latency: median"), std::string::npos) << r.out;
  const sa::Json j = sa::ReadJsonFile(json);
  const sa::Json& f = j.at("float32");
  for (const sa::Json* p : {&j, &f}) {
    EXPECT_EQ(p->at("allocations").AsInt64(), 0);
    EXPECT_GE(p->at("allocation_calls").AsInt64(), 10000);
    EXPECT_GT(p->at("median_ns").AsDouble(), 0.0);
    EXPECT_EQ(p->at("runs").size(), 1u);
  }
  EXPECT_LT(f.at("max_reference_deviation").AsDouble(), f.at("tolerance").AsDouble());
  EXPECT_TRUE(f.at("problem").is_null());
  EXPECT_EQ(f.at("weight_bytes").AsInt64() * 2, j.at("weight_bytes").AsInt64());
  EXPECT_TRUE(j.at("pytorch").Find("speedup_median_float32") != nullptr);
}

}  // namespace
