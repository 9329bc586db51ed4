// `skillagent bench env`: control steps per second of the vectorised env, physics substeps per
// control step and the share of wall time inside mj_step; thread counts measured side by side.
#include <chrono>
#include <cstdio>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "envs/baselines.h"
#include "envs/contact_env.h"
#include "envs/factory.h"
#include "envs/vec_env.h"

namespace sa::cli {
namespace {

struct BenchEnvArgs {
  std::string env;
  std::vector<int> threads = {1, 2};
  int envs_per_thread = 8;
  int steps = 400;  // control steps per env
  int repeats = 3;
  std::string json;
};

struct BenchRow {
  int threads;
  double steps_per_s, physics_fraction, substeps;
};

BenchRow Measure(const envs::EnvConfig& cfg, int threads, const BenchEnvArgs& a) {
  const int n = threads * a.envs_per_thread;
  envs::VecEnv vec(envs::MakeEnvs(cfg, n), threads);
  std::vector<int64_t> physics_ns(n, 0);
  for (int i = 0; i < n; ++i)
    static_cast<envs::ContactEnv&>(vec.env(i)).set_physics_timer(&physics_ns[i]);
  const int od = vec.spec().obs_dim, ad = vec.spec().act_dim;
  std::vector<std::unique_ptr<policies::Controller>> ctrl;
  for (int i = 0; i < n; ++i) ctrl.push_back(envs::MakeBaseline("classical", cfg));
  std::vector<double> obs(n * od), act(n * ad), rew(n), fin(n * od);
  std::vector<uint8_t> term(n), trunc(n);
  vec.Reset(1, obs.data());
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < a.steps; ++t) {
    for (int i = 0; i < n; ++i) ctrl[i]->Act(obs.data() + i * od, act.data() + i * ad);
    vec.Step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), fin.data());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int64_t phys = 0;
  for (auto p : physics_ns) phys += p;
  BenchRow r;
  r.threads = threads;
  r.steps_per_s = n * a.steps / wall;
  // Physics time summed over threads, against the wall time of all threads.
  r.physics_fraction = (phys * 1e-9) / (wall * threads);
  r.substeps = cfg.common.substeps;
  return r;
}

void RunBenchEnv(const BenchEnvArgs& a) {
  envs::EnvConfig cfg = envs::LoadEnvConfig(a.env);
  const std::vector<int>& threads = a.threads;
  Json out;
  out["env"] = skills::Name(cfg.common.skill);
  out["envs_per_thread"] = a.envs_per_thread;
  out["control_steps_per_env"] = a.steps;
  out["substeps_per_control_step"] = cfg.common.substeps;
  out["timestep_s"] = cfg.common.timestep_s;
  Json runs = Json::MakeArray();
  std::vector<std::vector<double>> sps(threads.size());
  // Interleave thread counts so machine noise hits them alike.
  for (int rep = 0; rep < a.repeats; ++rep) {
    for (size_t k = 0; k < threads.size(); ++k) {
      BenchRow r = Measure(cfg, threads[k], a);
      sps[k].push_back(r.steps_per_s);
      std::fprintf(stderr, "bench env: %s threads %d: %.0f control steps/s, physics %.1f%%\n",
                   skills::Name(cfg.common.skill), r.threads, r.steps_per_s, 100 * r.physics_fraction);
      Json j;
      j["threads"] = r.threads;
      j["control_steps_per_s"] = r.steps_per_s;
      j["physics_fraction"] = r.physics_fraction;
      runs.Push(j);
    }
  }
  out["runs"] = runs;
  Json med;
  for (size_t k = 0; k < threads.size(); ++k) {
    std::sort(sps[k].begin(), sps[k].end());
    med[std::to_string(threads[k])] = sps[k][sps[k].size() / 2];
  }
  out["median_control_steps_per_s"] = med;
  std::FILE* human = HumanFile(a.json);
  std::fprintf(human, "%s: substeps/step %d;", skills::Name(cfg.common.skill), cfg.common.substeps);
  for (size_t k = 0; k < threads.size(); ++k)
    std::fprintf(human, " %d thread(s): %.0f steps/s (median of %d);", threads[k],
                 sps[k][sps[k].size() / 2], a.repeats);
  if (threads.size() == 2) {
    const double ratio = sps[1][sps[1].size() / 2] / sps[0][sps[0].size() / 2];
    out["speedup"] = ratio;
    std::fprintf(human, " speedup %.2fx", ratio);
  }
  std::fprintf(human, "\n");
  if (!a.json.empty()) WriteJson(a.json, out);
}

void SetupBenchEnv(CLI::App& app) {
  auto args = std::make_shared<BenchEnvArgs>();
  auto* cmd = app.add_subcommand("env", "Env stepping speed and the share of time in mj_step");
  cmd->add_option("--env", args->env, "Env config")->required();
  AddNumberList(cmd, "--threads", args->threads, "Thread counts to compare, e.g. 1,2", 1, 1024)
      ->capture_default_str();
  AddNumber(cmd, "--envs-per-thread", args->envs_per_thread, "Environments per thread", 1, 4096);
  AddNumber(cmd, "--steps", args->steps, "Control steps per environment", 1, 100000000);
  AddNumber(cmd, "--repeats", args->repeats, "Repetitions (the median is reported)", 1, 1000);
  cmd->add_option("--json", args->json, "Write results as JSON ('-' for stdout)");
  cmd->callback([args] { RunBenchEnv(*args); });
}

}  // namespace
}  // namespace sa::cli

SA_REGISTER_VERB("bench env", sa::cli::SetupBenchEnv);
