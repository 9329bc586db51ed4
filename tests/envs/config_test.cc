// Bad env configs are errors naming the file, line and key; the CLI maps them to exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "envs/env_config.h"
#include "envs/factory.h"

namespace sa::envs {
namespace {

const std::string kBase =
    "skill: PR-PR\nmodel: ../../models/training/pr_pr.xml\ncontact:\n  stiffness_n_per_m: "
    "[10000, 30000]\nrandomisation:\n  max_error_deg: 15\n";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseEnvConfig(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnvConfig, ShippedConfigsLoad) {
  for (const char* n : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string path = std::string(SA_SOURCE_DIR) + "/configs/envs/" + n + ".yaml";
    EXPECT_NO_THROW(LoadEnvConfig(path)) << n;
    // The resolved YAML reads back to the same config.
    EnvConfig a = LoadEnvConfig(path);
    EnvConfig b = ParseEnvConfig(EnvConfigToYaml(a), path);
    EXPECT_EQ(EnvConfigToYaml(a), EnvConfigToYaml(b));
  }
}

TEST(EnvConfig, UnknownKey) {
  std::string e = ErrorOf(kBase + "contact_typo: 3\n");
  EXPECT_NE(e.find("bad.yaml:7:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'contact_typo'"), std::string::npos) << e;
  e = ErrorOf(kBase + "hand:\n  weld_stifness: 3\n");
  EXPECT_NE(e.find("'hand.weld_stifness'"), std::string::npos) << e;
}

TEST(EnvConfig, NegativeStiffness) {
  std::string e = ErrorOf(
      "skill: PR-PR\nmodel: x.xml\ncontact:\n  stiffness_n_per_m: [-5, 100]\n");
  EXPECT_NE(e.find("bad.yaml:4:22"), std::string::npos) << e;
  EXPECT_NE(e.find("contact.stiffness_n_per_m"), std::string::npos) << e;
}

TEST(EnvConfig, MaxErrorAbove90) {
  std::string e = ErrorOf("skill: PR-PR\nmodel: x.xml\nrandomisation:\n  max_error_deg: 95\n");
  EXPECT_NE(e.find("bad.yaml:4:18"), std::string::npos) << e;
  EXPECT_NE(e.find("randomisation.max_error_deg"), std::string::npos) << e;
}

TEST(EnvConfig, WrongTypeAndUnknownSkill) {
  std::string e = ErrorOf("skill: PR-PR\nmodel: x.xml\nsim:\n  substeps: ten\n");
  EXPECT_NE(e.find("sim.substeps"), std::string::npos) << e;
  e = ErrorOf("skill: XX-YY\nmodel: x.xml\n");
  EXPECT_NE(e.find("'skill'"), std::string::npos) << e;
  // A key of another skill is unknown here.
  e = ErrorOf(kBase + "thresholds:\n  target_force_n: 10\n");
  EXPECT_NE(e.find("unknown key 'thresholds.target_force_n'"), std::string::npos) << e;
}

TEST(EnvConfig, MissingModelFile) {
  EnvConfig c = ParseEnvConfig("skill: PR-PR\nmodel: /nonexistent/scene.xml\n", "bad.yaml");
  try {
    MakeEnvs(c, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"), std::string::npos);
  }
}

int RunCli(const std::string& args) {
  const std::string cmd = std::string(SA_BINARY_DIR) + "/cli/skillagent " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(Cli, BadInputExitsWithCode2) {
  const std::string cfg = std::string(SA_SOURCE_DIR) + "/configs/envs/pr_pr.yaml";
  EXPECT_EQ(RunCli("eval --env " + cfg + " --episodes 0"), 2);
  EXPECT_EQ(RunCli("eval --env /nonexistent.yaml"), 2);
  EXPECT_EQ(RunCli("eval --env " + cfg + " --controller telepathy"), 2);
  EXPECT_EQ(RunCli("eval"), 2);
  const std::string bad = std::string(SA_BINARY_DIR) + "/bad_env.yaml";
  std::ofstream(bad) << "skill: PR-PR\nmodel: x.xml\ncontact: [1, 2\n";
  EXPECT_EQ(RunCli("eval --env " + bad), 2);
  EXPECT_EQ(RunCli("eval --env " + cfg + " --episodes 3 --controller open-loop"), 0);
  EXPECT_EQ(RunCli("eval --help"), 0);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A policy trained with another observation history does not fit the env: exit 2, not garbage.
TEST(Cli, PolicyWithOtherObservationIsRefused) {
  const std::string src = SA_SOURCE_DIR, bin = SA_BINARY_DIR;
  std::string text = ReadText(src + "/configs/envs/pc1_pc1.yaml");
  const size_t at = text.find("history_steps: 2");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "history_steps: 0");
  text.replace(text.find("model: ../../"), 13, "model: " + src + "/");
  const std::string env = bin + "/pc1_no_history.yaml";
  std::ofstream(env) << text;
  const std::string policy = src + "/models/policies/pc1_pc1.h5";
  EXPECT_EQ(RunCli("eval --env " + env + " --policy " + policy + " --episodes 2"), 2);
  EXPECT_EQ(RunCli("eval --env " + src + "/configs/envs/pc1_pc1.yaml --policy " + policy +
                   " --episodes 2"), 0);
}

// The train config's env_overrides reach the training envs and the run's saved env config.
TEST(Cli, TrainAppliesEnvOverrides) {
  const std::string src = SA_SOURCE_DIR, bin = SA_BINARY_DIR;
  const std::string cfg = bin + "/tiny_overrides.yaml", run = bin + "/tiny_overrides_run";
  std::ofstream(cfg) << "env: " << src << "/configs/envs/pc1_pc1.yaml\n"
                     << "n_envs: 2\ntotal_steps: 256\nenv_overrides:\n  randomisation:\n    max_error_deg: 12.5\n"
                     << "    hand_stiffness_scale: [0.5, 2]\n"
                     << "ppo:\n  n_steps: 64\n  batch_size: 64\n  n_epochs: 1\n"
                     << "eval:\n  every_steps: 1000000\n  episodes: 1\n";
  std::system(("rm -rf " + run).c_str());
  ASSERT_EQ(RunCli("train " + cfg + " --out " + run + " --threads 1 --quiet"), 0);
  const std::string saved = ReadText(run + "/env_config.yaml");
  EXPECT_NE(saved.find("max_error_deg: 12.5"), std::string::npos) << saved;
  EXPECT_NE(saved.find("hand_stiffness_scale: [0.5, 2]"), std::string::npos) << saved;
  EXPECT_NE(ReadText(run + "/config.yaml").find("max_error_deg: 12.5"), std::string::npos);
}

// Overrides (a train config's env_overrides, eval --set) are read as strictly as the file: an
// unknown key or a value out of range names the key and where the override came from.
TEST(EnvConfig, OverridesAreMergedAndCheckedStrictly) {
  const std::string src = SA_SOURCE_DIR;
  const std::string path = src + "/configs/envs/pr_pr.yaml";
  EnvOverrides ov;
  ov.Set("randomisation.max_error_deg=25.5", "--set");
  ov.Set("hand.weld_stiffness_n_per_m=2500", "--set");
  ov.Set("contact.friction=[0.5, 0.8]", "--set");
  const EnvConfig c = LoadEnvConfig(path, "", ov);
  EXPECT_EQ(c.common.max_error_deg, 25.5);
  EXPECT_EQ(c.common.weld_stiffness_n_per_m, 2500);
  EXPECT_EQ(c.common.friction, Range(0.5, 0.8));
  EXPECT_EQ(c.common.impedance_d, LoadEnvConfig(path).common.impedance_d);  // the rest: the file's
  for (const char* bad : {"hand.weld_stiffnes=2500", "randomisation.max_error_deg=95",
                          "hand.impedance_d=stiff"}) {
    EnvOverrides b;
    b.Set(bad, "--set");
    try {
      LoadEnvConfig(path, "", b);
      FAIL() << bad;
    } catch (const InputError& e) {
      const std::string what = e.what(), key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(what.find(key), std::string::npos) << what;
      EXPECT_NE(what.find("--set"), std::string::npos) << what;
    }
  }
  EnvOverrides b;
  for (const char* malformed : {"max_error_deg", "=3", "a..b=1", "hand.impedance_d="})
    EXPECT_THROW(b.Set(malformed, "--set"), InputError) << malformed;
}

// The writer and the reader walk one field list: every resolved config reads back as itself,
// for every skill and terminal variant.
TEST(EnvConfig, ResolvedYamlRoundTripsForEverySkillAndVariant) {
  const std::string src = SA_SOURCE_DIR;
  for (const char* name : {"pr_pr", "rv_rv", "pc1_pc1"}) {
    const std::string path = src + "/configs/envs/" + name + ".yaml";
    const EnvConfig base = LoadEnvConfig(path);
    for (const std::string& t : skills::Terminations(base.common.skill)) {
      const EnvConfig c = LoadEnvConfig(path, t);
      const std::string yaml = EnvConfigToYaml(c);
      EXPECT_EQ(EnvConfigToYaml(ParseEnvConfig(yaml, "resolved.yaml")), yaml) << name << " " << t;
    }
  }
}

}  // namespace
}  // namespace sa::envs
