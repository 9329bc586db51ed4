#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

#include "common/config.h"
#include "common/rng.h"
#include "export/policy_writer.h"
#include "tests/export/test_util.h"
#include "export/from_checkpoint.h"
#include "envs/factory.h"
#include "policies/policy_controller.h"
#include "ppo/checkpoint.h"
#include "ppo/evaluate.h"

namespace sa::testing {
namespace {

using policies::Policy;
using policies::PolicyData;

std::vector<double> RandomObs(int n, int dim, uint64_t seed) {
  Rng g(seed);
  std::vector<double> v(size_t(n) * dim);
  for (double& x : v) x = 2 * g.Normal();
  return v;
}

TEST(PolicyExport, RoundTripKeepsEverything) {
  PolicyData d = policies::RandomPolicyData(7, {32, 16}, 2, 5);
  d.skill = "PR-PR";
  d.train_config_yaml = "ppo:\n  lr: 0.0003\n";
  d.env_config_yaml = "env: pr_pr\n";
  d.train_steps = 123456;
  d.seed = 18446744073709551615ull;
  d.command = "skillagent train configs/train/pr_pr.yaml --seed 1";
  d.obs_norm.clip = 5;
  d.action_scale = {2, 1};
  d.action_offset = {0, 0.25};
  const std::string path = TempPath("rt.h5");
  exporter::WritePolicyFile(d, path);
  auto p = Policy::Load(path);
  const PolicyData& r = p->data();
  ASSERT_EQ(r.actor.layers.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.actor.layers[i].w, d.actor.layers[i].w);
    EXPECT_EQ(r.actor.layers[i].b, d.actor.layers[i].b);
  }
  EXPECT_EQ(r.skill, "PR-PR");
  EXPECT_EQ(r.obs_names, d.obs_names);
  EXPECT_EQ(r.act_names, d.act_names);
  EXPECT_EQ(r.obs_norm.mean, d.obs_norm.mean);
  EXPECT_EQ(r.obs_norm.var, d.obs_norm.var);
  EXPECT_EQ(r.obs_norm.clip, 5);
  EXPECT_EQ(r.log_std, d.log_std);
  EXPECT_EQ(r.action_scale, d.action_scale);
  EXPECT_EQ(r.action_offset, d.action_offset);
  EXPECT_EQ(r.train_config_yaml, d.train_config_yaml);
  EXPECT_EQ(r.env_config_yaml, d.env_config_yaml);
  EXPECT_EQ(r.train_steps, 123456);
  EXPECT_EQ(r.seed, d.seed);
  EXPECT_EQ(r.command, d.command);
  EXPECT_EQ(r.reference_count, 16);
  auto mem = Policy::FromData(d);
  policies::PolicyWorkspace w1(*p), w2(*mem);
  const auto obs = RandomObs(1000, 7, 3);
  for (int i = 0; i < 1000; ++i) {
    double a[2], b[2];
    p->Act(&obs[7 * i], w1, a);
    mem->Act(&obs[7 * i], w2, b);
    ASSERT_EQ(0, std::memcmp(a, b, sizeof(a)));
  }
  std::filesystem::remove(path);
}

TEST(PolicyExport, ExportingTwiceIsByteIdentical) {
  const PolicyData d = policies::RandomPolicyData(10, {64, 64}, 3, 9);
  const std::string a = exporter::PolicyFileImage(d);
  // HDF5 timestamps have one-second resolution: make sure a clock tick passes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const std::string b = exporter::PolicyFileImage(d);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "two exports differ";
  const std::string p1 = TempPath("a.h5"), p2 = TempPath("b.h5");
  exporter::WritePolicyFile(d, p1);
  exporter::WritePolicyFile(d, p2);
  EXPECT_TRUE(ReadAll(p1) == a);
  EXPECT_TRUE(ReadAll(p2) == a);
  std::filesystem::remove(p1);
  std::filesystem::remove(p2);
}

TEST(PolicyExport, H5dumpReadsIt) {
  if (std::system("command -v h5dump >/dev/null 2>&1") != 0) GTEST_SKIP() << "h5dump absent";
  const std::string path = TempPath("dump.h5"), out = TempPath("dump.txt");
  WriteAll(path, ValidImage());
  ASSERT_EQ(0, std::system(("h5dump -a /format " + path + " > " + out + " 2>&1").c_str()));
  EXPECT_NE(ReadAll(out).find("skillagents-policy"), std::string::npos) << ReadAll(out);
  ASSERT_EQ(0, std::system(("h5dump -H " + path + " > " + out + " 2>&1").c_str()));
  const std::string dump = ReadAll(out);
  for (const char* s : {"GROUP \"actor\"", "GROUP \"layer_2\"", "DATASET \"kernel\"",
                        "DATASET \"log_std\"", "DATASET \"config_yaml\"", "GROUP \"reference\""})
    EXPECT_NE(dump.find(s), std::string::npos) << s;
  std::filesystem::remove(path);
  std::filesystem::remove(out);
}

TEST(PolicyExport, PythonReferenceAgreesOn10000Observations) {
  if (std::system("/usr/bin/python3 -c 'import numpy, h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with numpy and h5py is not available";
  const std::string script = std::string(SA_SOURCE_DIR) + "/scripts/policy_reference.py";
  const std::string path = TempPath("py.h5"), obs_file = TempPath("obs.f64"),
                    act_file = TempPath("act.f64");
  WriteAll(path, ValidImage());
  auto p = Policy::Load(path);
  const auto obs = RandomObs(10000, 10, 77);
  std::vector<double> act(3 * 10000);
  policies::PolicyWorkspace ws(*p);
  for (int i = 0; i < 10000; ++i) p->Act(&obs[10 * i], ws, &act[3 * i]);
  WriteAll(obs_file, std::string(reinterpret_cast<const char*>(obs.data()), obs.size() * 8));
  WriteAll(act_file, std::string(reinterpret_cast<const char*>(act.data()), act.size() * 8));
  const std::string cmd = "/usr/bin/python3 " + script + " " + path + " --obs " + obs_file +
                          " --actions " + act_file + " --rtol 1e-5";
  EXPECT_EQ(0, std::system((cmd + " >/dev/null").c_str())) << cmd;
  // The comparison is real: a perturbed action fails it (exit 1).
  act[3 * 500 + 1] *= 1.001;
  WriteAll(act_file, std::string(reinterpret_cast<const char*>(act.data()), act.size() * 8));
  EXPECT_EQ(1, WEXITSTATUS(std::system((cmd + " >/dev/null").c_str())));
  for (const auto& f : {path, obs_file, act_file}) std::filesystem::remove(f);
}

TEST(PolicyExport, ATrainerReferenceSetMustBeReproduced) {
  PolicyData d = policies::RandomPolicyData(4, {8}, 2, 1);
  exporter::AddReferenceSet(d);
  EXPECT_NO_THROW(exporter::PolicyFileImage(d));
  d.reference_action[3] += 0.1;
  EXPECT_THROW(exporter::PolicyFileImage(d), InputError);
}

ppo::CheckpointPolicy RandomCheckpoint(uint64_t seed) {
  const PolicyData d = policies::RandomPolicyData(10, {64, 64}, 3, seed);
  ppo::CheckpointPolicy c;
  c.skill = "RV-RV";
  c.obs_dim = 10;
  c.act_dim = 3;
  c.obs_names = d.obs_names;
  c.act_names = d.act_names;
  c.actor = d.actor;
  c.log_std = Eigen::Map<const Eigen::VectorXd>(d.log_std.data(), 3);
  c.obs_norm.mean = Eigen::Map<const Eigen::VectorXd>(d.obs_norm.mean.data(), 10);
  c.obs_norm.var = Eigen::Map<const Eigen::VectorXd>(d.obs_norm.var.data(), 10);
  c.train_config_yaml = "seed: 3\n";
  c.seed = 3;
  c.steps = 1000;
  c.version = "skillagent 0.1.0";
  c.kind = "best";
  return c;
}

// The trainer's deterministic action, from the checkpoint: clamp(actor(normalised obs), -1, 1).
void TrainerAction(const ppo::CheckpointPolicy& c, const double* obs, double* action) {
  policies::MlpWorkspace ws;
  ws.Resize(c.actor);
  std::vector<double> z(c.obs_dim);
  c.obs_norm.Apply(obs, z.data());
  policies::MlpForward(c.actor, z.data(), ws, action);
  for (int k = 0; k < c.act_dim; ++k) action[k] = std::clamp(action[k], -1.0, 1.0);
}

// The acceptance parity: the runtime loaded from the exported file computes the trainer's
// deterministic action bit for bit.
TEST(PolicyExport, RuntimeEqualsTrainerBitForBitOn10000Observations) {
  for (bool norm : {true, false}) {
    ppo::CheckpointPolicy c = RandomCheckpoint(norm ? 11 : 12);
    c.obs_norm.enabled = norm;
    const PolicyData d = exporter::PolicyDataFromCheckpoint(c, "test checkpoint");
    auto p = Policy::LoadImage(exporter::PolicyFileImage(d), "ckpt.h5");
    policies::PolicyWorkspace ws(*p);
    const auto obs = RandomObs(10000, 10, 5);
    int clipped = 0;
    for (int i = 0; i < 10000; ++i) {
      double a[3], b[3];
      p->Act(&obs[10 * i], ws, a);
      TrainerAction(c, &obs[10 * i], b);
      ASSERT_EQ(0, std::memcmp(a, b, sizeof(a))) << "observation " << i;
      clipped += std::fabs(a[1]) == 1.0;
    }
    EXPECT_LT(clipped, 5000);
    EXPECT_EQ(p->data().skill, "RV-RV");
    EXPECT_EQ(p->data().train_steps, 1000);
  }
}

// `eval --policy FILE.h5` and `eval --checkpoint` give the same metrics to the last digit: the
// same episodes of the PR-PR env through the checkpoint's controller and the file's controller.
TEST(PolicyExport, EvalThroughThePolicyFileEqualsTheCheckpoint) {
  const std::string env = std::string(SA_SOURCE_DIR) + "/configs/envs/pr_pr.yaml";
  auto envs = envs::MakeEnvs(env, 2);
  const envs::EnvSpec& spec = envs[0]->spec();
  PolicyData d0 = policies::RandomPolicyData(spec.obs_dim, {64, 64}, spec.act_dim, 4);
  ppo::CheckpointPolicy c;
  c.skill = spec.name;
  c.obs_dim = spec.obs_dim;
  c.act_dim = spec.act_dim;
  c.obs_names = spec.obs_names;
  c.act_names = spec.act_names;
  c.actor = d0.actor;
  c.log_std = Eigen::VectorXd::Constant(spec.act_dim, -1.0);
  c.obs_norm.mean = Eigen::VectorXd::Zero(spec.obs_dim);
  c.obs_norm.var = Eigen::VectorXd::Constant(spec.obs_dim, 0.3);
  c.kind = "best";
  const policies::PolicyController from_checkpoint(Policy::FromData(ppo::ToPolicyData(c, "t")));
  const policies::PolicyController from_file(
      Policy::LoadImage(exporter::PolicyFileImage(exporter::PolicyDataFromCheckpoint(c, "t")),
                        "t.h5"));
  const auto a = ppo::RunEpisodes(envs, from_checkpoint, 12345, 6);
  const auto b = ppo::RunEpisodes(envs, from_file, 12345, 6);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].steps, b[i].steps);
    EXPECT_EQ(a[i].success, b[i].success);
    EXPECT_EQ(a[i].episode_return, b[i].episode_return);  // exact, not near
    EXPECT_EQ(a[i].mean_abs_force_n, b[i].mean_abs_force_n);
    EXPECT_EQ(a[i].peak_force_n, b[i].peak_force_n);
  }
}

}  // namespace
}  // namespace sa::testing
