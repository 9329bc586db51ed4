// `skillagent export RUN_OR_CHECKPOINT -o policies/X.h5`: writes a policy file (HDF5, see
// docs/policy-format.md) from a trainer checkpoint, or from random weights (--random) for tests
// and benchmarks.
#include <iostream>
#include <memory>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "export/policy_writer.h"
#include "policies/policy.h"
#include "export/from_checkpoint.h"

namespace {

struct ExportArgs {
  std::string input;
  std::string out;
  std::vector<int> random;  // OBS,HIDDEN...,ACT
  uint64_t seed = 1;
  int reference_count = 16;
  std::string command;
  std::string json;
};

void RunExport(const ExportArgs& a) {
  using namespace sa;
  exporter::ExportOptions opt;
  opt.reference_count = a.reference_count;
  policies::PolicyData data;
  if (!a.random.empty()) {
    if (!a.input.empty()) throw InputError("export: give a run/checkpoint or --random, not both");
    const std::vector<int>& dims = a.random;
    if (dims.size() < 2) throw InputError("--random: need at least OBS,ACT (e.g. 10,64,64,3)");
    std::vector<int> hidden(dims.begin() + 1, dims.end() - 1);
    data = policies::RandomPolicyData(dims.front(), hidden, dims.back(), a.seed);
  } else {
    if (a.input.empty()) throw InputError("export: give RUN_OR_CHECKPOINT (or --random DIMS)");
    data = exporter::LoadCheckpointAsPolicyData(a.input, opt);
  }
  if (!a.command.empty()) data.command = a.command;
  std::cerr << "export: writing " << a.out << "\n";
  exporter::WritePolicyFile(data, a.out, opt);
  auto policy = policies::Policy::Load(a.out);
  const auto& d = policy->data();
  std::string hidden;
  for (size_t i = 0; i + 1 < d.actor.layers.size(); ++i)
    hidden += (i ? "-" : "") + std::to_string(d.actor.layers[i].w.rows());
  sa::cli::HumanOut(a.json) << "policy " << a.out << ": skill " << d.skill << ", obs "
                            << d.obs_dim() << ", act " << d.act_dim() << ", hidden "
                            << (hidden.empty() ? "none" : hidden) << ", " << d.train_steps
                            << " steps, seed " << d.seed << ", reference set of "
                            << d.reference_count << " verified\n";
  if (!a.json.empty()) {
    Json j = Json::MakeObject();
    j["policy"] = a.out;
    j["skill"] = d.skill;
    j["obs_dim"] = d.obs_dim();
    j["act_dim"] = d.act_dim();
    j["hidden"] = hidden;
    j["train_steps"] = static_cast<int64_t>(d.train_steps);
    j["seed"] = static_cast<uint64_t>(d.seed);
    j["source"] = d.source;
    j["weights_crc32"] = static_cast<uint64_t>(policies::WeightsChecksum(d));
    j["reference_count"] = d.reference_count;
    WriteJson(a.json, j);
  }
}

void SetupExport(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand(
      "export", "Write a policy file (.h5) from a training run or checkpoint (docs/policy-format.md)");
  cmd->add_option("run_or_checkpoint", args->input,
                  "Run folder (uses checkpoints/best.ckpt, else last.ckpt) or checkpoint file");
  cmd->add_option("-o,--out", args->out, "Policy file to write, e.g. policies/pr_pr.h5")->required();
  sa::cli::AddNumberList(
      cmd, "--random", args->random,
      "Instead of a checkpoint: random weights of sizes OBS,HIDDEN...,ACT (e.g. 10,64,64,3)", 1,
      4096);
  sa::cli::AddNumber(cmd, "--seed", args->seed, "Seed of --random weights", 0, UINT64_MAX);
  sa::cli::AddNumber(cmd, "--reference-count", args->reference_count,
                     "Rows of the embedded reference set", 1, 10000);
  cmd->add_option("--command", args->command, "The training command to record in the metadata");
  cmd->add_option("--json", args->json, "Write a summary as JSON to FILE ('-' for stdout)");
  cmd->callback([args] { RunExport(*args); });
}

}  // namespace
SA_REGISTER_VERB("export", SetupExport);
