// `--json` output read back with sa::Json::Parse (common/json.h), and the list options split by
// CLI11's delimiter (cli/verb.h AddNumberList): a bad item is refused naming the option and the
// item.
#include <string>

#include "common/json.h"
#include "tests/cli/cli_fixture.h"

namespace {

using namespace sa::cli_test;

class CliJson : public CliFixture {
 protected:
  CliJson() : CliFixture("cli_json", 60) {}
};

TEST_F(CliJson, ExportJsonReadsBackWithTheSeedExact) {
  // 2^64 - 59: the largest 64-bit prime, far above 2^53 where a double loses integers.
  const uint64_t seed = 18446744073709551557ULL;
  const std::string json = (dir_ / "export.json").string();
  const Result r = Cli("export --random 4,8,2 --seed " + std::to_string(seed) + " -o " +
                       (dir_ / "p.h5").string() + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  const sa::Json j = sa::ReadJsonFile(json);
  EXPECT_EQ(j.at("seed").AsUint64(), seed);
  EXPECT_NE(r.out.find("seed " + std::to_string(seed)), std::string::npos) << r.out;
  EXPECT_EQ(j.at("obs_dim").AsInt64(), 4);
  EXPECT_EQ(j.at("act_dim").AsInt64(), 2);
  EXPECT_EQ(j.at("hidden").AsString(), "8");
  EXPECT_EQ(j.at("policy").AsString(), (dir_ / "p.h5").string());
  EXPECT_LT(j.at("weights_crc32").AsUint64(), uint64_t{1} << 32);
  // The keys in the order the verb wrote them.
  std::string keys;
  for (const auto& kv : j.members()) keys += kv.first + " ";
  EXPECT_EQ(keys,
            "policy skill obs_dim act_dim hidden train_steps seed source weights_crc32 "
            "reference_count ");
}

TEST_F(CliJson, EvalJsonReadsBackWithTheSeedExact) {
  // Above 2^63 too: the summary once cast the seed to int64 (a negative number in the file).
  const uint64_t seed = 18446744073709551557ULL;
  const std::string json = (dir_ / "eval.json").string();
  const Result r = Cli("eval --env " + kSrc + "/configs/envs/pr_pr.yaml --controller open-loop " +
                       "--episodes 1 --threads 1 --seed " + std::to_string(seed) + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  const sa::Json j = sa::ReadJsonFile(json);
  EXPECT_EQ(j.at("seed").AsUint64(), seed);
  EXPECT_EQ(j.at("episodes").AsInt64(), 1);
  const double rate = j.at("success_rate").AsDouble();
  EXPECT_TRUE(rate == 0.0 || rate == 1.0) << rate;
}

TEST_F(CliJson, RobotFkJsonReadsBackAsNumbers) {
  // The tool pose at home: the --json numbers read back equal the printed ones to their 5 decimals
  // and form a unit quaternion (they are written in full, not to 10 digits).
  const std::string json = (dir_ / "fk.json").string();
  const Result r = Cli("robot fk --robot " + kSrc + "/configs/robots/fetch.yaml --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  const sa::Json j = sa::ReadJsonFile(json);
  ASSERT_EQ(j.at("pos").size(), 3u);
  ASSERT_EQ(j.at("quat").size(), 4u);
  double norm2 = 0;
  for (const auto& q : j.at("quat").elements()) norm2 += q.AsDouble() * q.AsDouble();
  EXPECT_NEAR(norm2, 1.0, 1e-12);
  char pos[64];
  std::snprintf(pos, sizeof pos, "pos %.5f,%.5f,%.5f", j.at("pos").at(0).AsDouble(),
                j.at("pos").at(1).AsDouble(), j.at("pos").at(2).AsDouble());
  EXPECT_NE(r.out.find(pos), std::string::npos) << pos << " not in: " << r.out;
}

TEST_F(CliJson, ListOptionRefusesABadItemNamingOptionAndItem) {
  const Result bad_dims = Cli("export --random 4,x,2 -o " + (dir_ / "p.h5").string());
  EXPECT_EQ(bad_dims.code, 2);
  EXPECT_NE(bad_dims.err.find("--random: 'x' is not a number"), std::string::npos) << bad_dims.err;
  EXPECT_FALSE(fs::exists(dir_ / "p.h5"));
  const std::string ik = "robot ik --robot " + kSrc + "/configs/robots/fetch.yaml ";
  const Result bad_pos = Cli(ik + "--pos 0.6,0,0.5cm --quat 1,0,0,0");
  EXPECT_EQ(bad_pos.code, 2);
  EXPECT_NE(bad_pos.err.find("--pos: '0.5cm' is not a number"), std::string::npos) << bad_pos.err;
  // Negative items are numbers, not options; the list reaches the verb whole.
  const std::string json = (dir_ / "eval.json").string();
  const Result neg = Cli("skills eval PC-NC-a --f-minus -3.5,0,0 --pos -0.5,0,1e-3 --json " + json);
  ASSERT_EQ(neg.code, 0) << neg.err;
  const sa::Json eval = sa::ReadJsonFile(json);
  EXPECT_FALSE(eval.at("reward").AsBool());
  // S = -0.5 against the default goal 0: the negative first item arrived.
  EXPECT_NE(eval.at("reason").AsString().find("|S - goal-s| = 0.5 m"), std::string::npos)
      << eval.at("reason").AsString();
  const Result short_list = Cli("skills eval PC-NC-a --pos 1,2");
  EXPECT_EQ(short_list.code, 2);
  EXPECT_NE(short_list.err.find("--pos: expected 3 numbers (s,t,u)"), std::string::npos)
      << short_list.err;
}

}  // namespace
