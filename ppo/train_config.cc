#include "ppo/train_config.h"

#include <sstream>

#include "common/config.h"

namespace sa::ppo {

namespace {
/// Records every key below `r` as read (they belong to the env config, whose strict reader
/// checks them); a leaf must be a number, a word or a list of numbers.
void MarkEnvOverridesRead(ConfigReader& r) {
  for (const auto& kv : r.node()) {
    const std::string key = KeyName(r.file(), kv.first, r.path());
    if (kv.second.IsMap()) {
      ConfigReader child = r.Child(key);
      MarkEnvOverridesRead(child);
    } else if (kv.second.IsSequence()) {
      r.Doubles(key, {});
    } else {
      r.String(key, "");
    }
  }
}

TrainConfig Parse(ConfigReader& r) {
  TrainConfig c;
  c.file = r.file();
  const std::string env = r.RequiredString("env");
  c.env = ResolveRelative(r.file(), env);
  c.n_envs = r.Int32("n_envs", c.n_envs, 1, 4096);
  c.total_steps = r.Int("total_steps", c.total_steps, 1);
  c.seed = static_cast<uint64_t>(r.Int("seed", static_cast<int64_t>(c.seed), 0));
  if (r.Has("env_overrides")) {
    ConfigReader ov = r.Child("env_overrides");
    MarkEnvOverridesRead(ov);  // checked key by key when the env config is read with them
    c.env_overrides = YAML::Clone(ov.node());
  }

  ConfigReader p = r.Child("ppo");
  c.n_steps = p.Int32("n_steps", c.n_steps, 1, 1 << 20);
  c.batch_size = p.Int32("batch_size", c.batch_size, 2, 1 << 20);
  c.n_epochs = p.Int32("n_epochs", c.n_epochs, 1, 1000);
  c.learning_rate = p.PositiveDouble("learning_rate", c.learning_rate);
  c.lr_schedule = p.Choice("lr_schedule", c.lr_schedule, {"constant", "linear"});
  c.gamma = p.Double("gamma", c.gamma, 0, 1);
  c.gae_lambda = p.Double("gae_lambda", c.gae_lambda, 0, 1);
  c.clip_range = p.PositiveDouble("clip_range", c.clip_range);
  c.ent_coef = p.Double("ent_coef", c.ent_coef, 0);
  c.vf_coef = p.Double("vf_coef", c.vf_coef, 0);
  c.max_grad_norm = p.PositiveDouble("max_grad_norm", c.max_grad_norm);
  c.target_kl = p.Double("target_kl", c.target_kl, 0);
  c.normalize_advantage = p.Bool("normalize_advantage", c.normalize_advantage);
  c.adam_eps = p.PositiveDouble("adam_eps", c.adam_eps);
  c.grad_shards = p.Int32("grad_shards", c.grad_shards, 1, 64);
  c.learner_precision = p.Choice("learner_precision", c.learner_precision, {"float64", "float32"});
  if (int64_t{c.n_steps} * c.n_envs < c.batch_size)
    p.Fail("batch_size", "batch_size " + std::to_string(c.batch_size) +
                             " exceeds the rollout size n_steps * n_envs = " +
                             std::to_string(int64_t{c.n_steps} * c.n_envs));

  ConfigReader pol = r.Child("policy");
  std::vector<double> def(c.hidden.begin(), c.hidden.end());
  std::vector<double> h = pol.Doubles("hidden", def);
  c.hidden.clear();
  for (double v : h) {
    if (v < 1 || v > 4096 || v != static_cast<int>(v))
      pol.Fail("hidden", "hidden sizes must be integers in [1, 4096]");
    c.hidden.push_back(static_cast<int>(v));
  }
  if (c.hidden.empty()) pol.Fail("hidden", "at least one hidden layer is required");
  c.log_std_init = pol.Double("log_std_init", c.log_std_init, -10, 5);
  c.log_std_schedule = pol.Choice("log_std_schedule", c.log_std_schedule, {"constant", "linear"});
  c.log_std_final = pol.Double("log_std_final", c.log_std_init, -10, 5);
  if (c.log_std_schedule == "linear" && c.log_std_final > c.log_std_init)
    pol.Fail("log_std_final", "log_std_final must not exceed log_std_init (the cap only anneals down)");
  pol.Choice("activation", "tanh", {"tanh"});

  ConfigReader n = r.Child("normalize");
  c.norm_obs = n.Bool("obs", c.norm_obs);
  c.norm_reward = n.Bool("reward", c.norm_reward);
  c.clip_obs = n.PositiveDouble("clip_obs", c.clip_obs);
  c.clip_reward = n.PositiveDouble("clip_reward", c.clip_reward);
  c.norm_epsilon = n.PositiveDouble("epsilon", c.norm_epsilon);

  ConfigReader e = r.Child("eval");
  c.eval_every_steps = e.Int("every_steps", c.eval_every_steps, 0);
  c.eval_start_steps = e.Int("start_steps", c.eval_start_steps, 0);
  c.eval_episodes = e.Int32("episodes", c.eval_episodes, 1, 1000000);
  c.eval_seed = static_cast<uint64_t>(e.Int("seed", static_cast<int64_t>(c.eval_seed), 0));

  ConfigReader ck = r.Child("checkpoint");
  c.checkpoint_every_iterations = ck.Int32("every_iterations", c.checkpoint_every_iterations, 1);
  r.Finish();
  return c;
}
}  // namespace

TrainConfig ReadTrainConfig(const std::string& path) {
  ConfigReader r = ConfigReader::FromFile(path);
  return Parse(r);
}

TrainConfig ParseTrainConfig(const std::string& text, const std::string& name) {
  ConfigReader r = ConfigReader::FromString(text, name);
  return Parse(r);
}

std::string CanonicalTrainYaml(const std::string& saved_yaml, const std::string& name) {
  ConfigReader r = ConfigReader::FromString(saved_yaml, name);
  TrainConfig c = Parse(r);
  c.env = r.RequiredString("env");  // as written (Parse resolves it from `name`'s folder)
  return c.ToYaml();
}

std::string TrainConfig::ToYaml() const {
  std::ostringstream o;
  o.precision(17);
  auto b = [](bool v) { return v ? "true" : "false"; };
  o << "env: " << env << "\n"
    << "n_envs: " << n_envs << "\n"
    << "total_steps: " << total_steps << "\n"
    << "seed: " << seed << "\n";
  if (env_overrides && env_overrides.size() > 0) {
    // In block style as a whole mapping: a parsed node keeps its block style, which a flow
    // context would emit as malformed YAML.
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "env_overrides" << YAML::Value << env_overrides
      << YAML::EndMap;
    o << e.c_str() << "\n";
  }
  o << "ppo:\n"
    << "  n_steps: " << n_steps << "\n"
    << "  batch_size: " << batch_size << "\n"
    << "  n_epochs: " << n_epochs << "\n"
    << "  learning_rate: " << learning_rate << "\n"
    << "  lr_schedule: " << lr_schedule << "\n"
    << "  gamma: " << gamma << "\n"
    << "  gae_lambda: " << gae_lambda << "\n"
    << "  clip_range: " << clip_range << "\n"
    << "  ent_coef: " << ent_coef << "\n"
    << "  vf_coef: " << vf_coef << "\n"
    << "  max_grad_norm: " << max_grad_norm << "\n"
    << "  target_kl: " << target_kl << "\n"
    << "  normalize_advantage: " << b(normalize_advantage) << "\n"
    << "  adam_eps: " << adam_eps << "\n"
    << "  grad_shards: " << grad_shards << "\n"
    << "  learner_precision: " << learner_precision << "\n"
    << "policy:\n"
    << "  hidden: [";
  for (size_t i = 0; i < hidden.size(); ++i) o << (i ? ", " : "") << hidden[i];
  o << "]\n"
    << "  activation: tanh\n"
    << "  log_std_init: " << log_std_init << "\n"
    << "  log_std_schedule: " << log_std_schedule << "\n"
    << "  log_std_final: " << log_std_final << "\n"
    << "normalize:\n"
    << "  obs: " << b(norm_obs) << "\n"
    << "  reward: " << b(norm_reward) << "\n"
    << "  clip_obs: " << clip_obs << "\n"
    << "  clip_reward: " << clip_reward << "\n"
    << "  epsilon: " << norm_epsilon << "\n"
    << "eval:\n"
    << "  every_steps: " << eval_every_steps << "\n"
    << "  start_steps: " << eval_start_steps << "\n"
    << "  episodes: " << eval_episodes << "\n"
    << "  seed: " << eval_seed << "\n"
    << "checkpoint:\n"
    << "  every_iterations: " << checkpoint_every_iterations << "\n";
  return o.str();
}

}  // namespace sa::ppo
