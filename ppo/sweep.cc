#include "ppo/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>

#include "common/config.h"
#include "envs/env_config.h"

namespace sa::ppo {

namespace fs = std::filesystem;

namespace {
std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                           c == '=' || c == '_')
                              ? c
                              : '_';
  return out;
}

Bar ReadBar(ConfigReader r) {
  Bar b;
  b.enabled = true;
  b.success = r.Double("success", -1, -1, 1);
  b.ratio = r.Double("ratio", -1, -1);
  b.detach = r.Double("detach", -1, -1, 1);
  b.penalty = r.Double("penalty", -1, -1, 1);
  b.settled = r.Double("settled", -1, -1);
  b.dir_error_deg = r.Double("dir_error_deg", -1, -1, 180);
  return b;
}

}  // namespace

// Applies dotted-key overrides to a train config file's YAML and parses the result strictly.
TrainConfig ConfigWithOverrides(const std::string& path, const std::vector<Override>& ov,
                                     const std::string& where) {
  if (ov.empty()) return ReadTrainConfig(path);
  YAML::Node root = YAML::Load(ReadFile(path, "train config"));
  for (const Override& o : ov) {
    std::vector<std::string> parts;
    std::stringstream ss(o.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    YAML::Node n = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (n[parts[i]] && !n[parts[i]].IsMap())
        throw InputError(where + ": override " + o.key + ": " + parts[i] + " is not a mapping");
      YAML::Node child = n[parts[i]];
      n.reset(child);
    }
    n[parts.back()] = YAML::Load(o.value);
  }
  try {
    return ParseTrainConfig(YAML::Dump(root) + "\n", path);
  } catch (const InputError& e) {
    throw InputError(where + ": with its overrides, " + e.what());
  }
}

// Reads the sweep file strictly and expands it into jobs (each config validated now, so bad
// input stops the sweep before any training).
Sweep ReadSweep(const std::string& path, const std::string& out, const SweepOverrides& o) {
  ConfigReader r = ConfigReader::FromFile(path);
  Sweep s;
  s.file = path;
  std::vector<double> seeds = r.Doubles("seeds", {1});
  for (double v : seeds)
    if (v < 0 || v != std::floor(v) || v > 9.0e15) r.Fail("seeds", "seeds must be integers >= 0");
  if (!o.seeds.empty()) seeds.assign(o.seeds.begin(), o.seeds.end());
  ConfigReader ev = r.Child("eval");
  s.episodes = ev.Int32("episodes", 500, 1);
  if (o.episodes > 0) s.episodes = o.episodes;
  s.eval_seed = static_cast<uint64_t>(ev.Int("seed", 12345, 0));
  s.baseline_controller =
      ev.Choice("baseline", "classical", {"classical", "open-loop", "direction-only"});
  // grid: every combination of these overrides applies to every job.
  std::vector<std::vector<Override>> grid = {{}};
  ConfigReader g = r.Child("grid");
  for (auto it = g.node().begin(); g.node().IsMap() && it != g.node().end(); ++it) {
    const std::string key = KeyName(g.file(), it->first, g.path());
    g.Doubles(key, {});  // numbers only (marks the key read)
    std::vector<std::vector<Override>> next;
    for (const auto& combo : grid)
      for (const YAML::Node& v : it->second) {
        auto c = combo;
        c.push_back({key, v.Scalar()});
        next.push_back(c);
      }
    grid = next;
  }
  const size_t n_jobs = r.SequenceSize("jobs");
  if (n_jobs == 0) r.Fail("jobs", "a sweep needs at least one job");
  std::map<std::string, int> baseline_of;
  for (size_t i = 0; i < n_jobs; ++i) {
    ConfigReader j = r.ChildAt("jobs", i);
    Job base;
    base.name = j.RequiredString("name");
    base.variant = j.String("variant", "default");
    base.config = ResolveRelative(path, j.RequiredString("config"));
    base.metric = j.Choice("metric", "mean_abs_force_n", {"mean_abs_force_n", "force_rmse_n"});
    if (j.Has("bar")) base.bar = ReadBar(j.Child("bar"));
    ConfigReader ov = j.Child("overrides");
    std::vector<Override> fixed;
    for (auto it = ov.node().begin(); ov.node().IsMap() && it != ov.node().end(); ++it) {
      const std::string key = KeyName(ov.file(), it->first, ov.path());
      ov.Double(key, 0);  // numbers only (marks the key read)
      fixed.push_back({key, it->second.Scalar()});
    }
    const std::string where = Where(path, j.node()) + " (job " + base.name + ")";
    for (const auto& combo : grid) {
      for (double seed : seeds) {
        Job job = base;
        job.overrides = fixed;
        job.overrides.insert(job.overrides.end(), combo.begin(), combo.end());
        job.seed = static_cast<uint64_t>(seed);
        job.cfg = ConfigWithOverrides(job.config, job.overrides, where);
        job.cfg.seed = job.seed;
        if (o.total_steps > 0) job.cfg.total_steps = o.total_steps;
        job.eval_env = job.cfg.env;
        // Bad env configs (or env_overrides) stop the sweep now, not after the first jobs.
        envs::LoadEnvConfig(job.eval_env);
        envs::LoadEnvConfig(job.cfg.env, "", {job.cfg.env_overrides, where});
        std::string dir = Slug(job.name + "-" + job.variant);
        for (const Override& o : job.overrides) {
          const std::string leaf = o.key.substr(o.key.rfind('.') + 1);
          dir.append("-").append(Slug(leaf + "=" + o.value));
        }
        job.run_dir = (fs::path(out) / (dir + "-s" + std::to_string(job.seed))).string();
        auto [it, fresh] = baseline_of.emplace(job.eval_env, int(s.baselines.size()));
        if (fresh) s.baselines.push_back(job.eval_env);
        job.baseline = it->second;
        s.jobs.push_back(job);
      }
    }
  }
  r.Finish();
  return s;
}


std::vector<int> AssignItems(const Sweep& s, int ranks) {
  const int n = int(s.baselines.size() + s.jobs.size());
  std::vector<double> cost(n);
  for (int k = 0; k < n; ++k)
    cost[k] = k < int(s.baselines.size()) ? 50.0 * s.episodes
                                          : double(s.jobs[k - s.baselines.size()].cfg.total_steps);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] > cost[b]; });
  std::vector<double> load(ranks, 0);
  std::vector<int> owner(n);
  for (int k : order) {
    const int q = int(std::min_element(load.begin(), load.end()) - load.begin());
    owner[k] = q;
    load[q] += cost[k];
  }
  return owner;
}


}  // namespace sa::ppo
