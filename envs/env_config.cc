#include "envs/env_config.h"

#include <sstream>

namespace sa::envs {

using skills::ContactSkill;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One field list per config struct (the templates below), walked by a reader (strict YAML in)
// and by a writer (resolved YAML out), so the two can never disagree on a key, a section or a
// skill's set of keys.

/// Reads fields: every accessor is ConfigReader's (ranges, position-naming errors).
class FieldReader {
 public:
  explicit FieldReader(ConfigReader root) { stack_.push_back(std::move(root)); }
  template <class Body>
  void Section(const char* key, Body body) {
    stack_.push_back(top().Child(key));
    body();
    stack_.pop_back();
  }
  void Num(const char* key, double& v, double min, double max) { v = top().Double(key, v, min, max); }
  void Positive(const char* key, double& v) { v = top().PositiveDouble(key, v); }
  void Int(const char* key, int& v, int min, int max) { v = top().Int32(key, v, min, max); }
  /// A randomised quantity: a number (fixed) or [lo, hi] (uniform per episode).
  void Range(const char* key, envs::Range& v, double min, double max) {
    ConfigReader& r = top();
    if (r.Has(key) && r.node()[key].IsScalar()) {
      const double x = r.Double(key, v.first, min, max);
      v = {x, x};
    } else {
      v = r.Range(key, v, min, max);
    }
  }
  void Choice(const char* key, std::string& v, const std::vector<std::string>& choices) {
    v = top().Choice(key, v, choices);
  }
  /// A bool stored as one of two words.
  void Flag(const char* key, bool& v, const char* off, const char* on) {
    v = top().Choice(key, v ? on : off, {off, on}) == on;
  }
  void Text(const char* key, std::string& v) { v = top().String(key, v); }
  void Bool(const char* key, bool& v) { v = top().Bool(key, v); }
  ConfigReader& top() { return stack_.back(); }

 private:
  std::vector<ConfigReader> stack_;
};

/// Writes fields as YAML, in the field list's order.
class FieldWriter {
 public:
  explicit FieldWriter(YAML::Emitter& e) : e_(e) {}
  template <class Body>
  void Section(const char* key, Body body) {
    e_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    body();
    e_ << YAML::EndMap;
  }
  void Num(const char* key, double& v, double, double) { e_ << YAML::Key << key << YAML::Value << v; }
  void Positive(const char* key, double& v) { e_ << YAML::Key << key << YAML::Value << v; }
  void Int(const char* key, int& v, int, int) { e_ << YAML::Key << key << YAML::Value << v; }
  void Range(const char* key, envs::Range& v, double, double) {
    e_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.first << v.second
       << YAML::EndSeq;
  }
  void Choice(const char* key, std::string& v, const std::vector<std::string>&) {
    e_ << YAML::Key << key << YAML::Value << v;
  }
  void Flag(const char* key, bool& v, const char* off, const char* on) {
    e_ << YAML::Key << key << YAML::Value << (v ? on : off);
  }
  void Bool(const char* key, bool& v) { e_ << YAML::Key << key << YAML::Value << v; }
  void Text(const char* key, std::string& v) {
    if (!v.empty()) e_ << YAML::Key << key << YAML::Value << v;  // optional: absent when empty
  }

 private:
  YAML::Emitter& e_;
};

/// Every key of an env config below `skill`, `model` and `termination` (paper section 4.2 for
/// the scene, 4.3 for the skills' actions and thresholds).
template <class F>
void Fields(F& f, EnvConfig& c) {
  CommonConfig& m = c.common;
  const ContactSkill skill = m.skill;
  const bool pc1 = skill == ContactSkill::kPc1Pc1;
  f.Section("sim", [&] {
    f.Num("timestep_s", m.timestep_s, 1e-5, 0.02);
    f.Int("substeps", m.substeps, 1, 1000);
  });
  f.Section("episode", [&] {
    f.Int("max_steps", m.max_steps, 1, 100000);
    f.Num("step_m", m.step_m, 1e-5, 0.05);
    f.Int("ramp_steps", m.ramp_steps, 0, 100);
    f.Num("settle_s", m.settle_s, 0, 10);
  });
  f.Section("hand", [&] {
    f.Positive("weld_stiffness_n_per_m", m.weld_stiffness_n_per_m);
    f.Num("weld_damping_ratio_s", m.weld_damping_ratio_s, 0, 1);
    f.Positive("wrist_stiffness_nm_per_rad", m.wrist_stiffness_nm_per_rad);
    f.Num("impedance_d", m.impedance_d, 0.5, 0.95);
  });
  f.Section("contact", [&] {
    f.Range("stiffness_n_per_m", m.contact_stiffness_n_per_m, 1, 1e7);
    f.Num("damping_ratio_s", m.contact_damping_ratio_s, 0, 1);
    f.Range("friction", m.friction, 0, 5);
  });
  f.Section("observation", [&] {
    f.Num("noise_floor_n", m.noise_floor_n, 0, 100);
    f.Positive("f_step_n", m.f_step_n);
    f.Int("history_steps", m.history_steps, 0, 8);
    if (pc1) f.Bool("error_integral", m.error_integral);
    if (pc1) f.Bool("normal_error", m.normal_error);
  });
  f.Section("randomisation", [&] {
    f.Num("max_error_deg", m.max_error_deg, 0, 90);
    f.Range("hand_stiffness_scale", m.hand_stiffness_scale, 0.05, 20);
    if (skill == ContactSkill::kPrPr) {
      f.Range("axis_tilt_deg", c.pr_pr.axis_tilt_deg, 0, 45);
      f.Range("clearance_m", c.pr_pr.clearance_m, 0, 0.005);
      f.Range("stop_travel_m", c.pr_pr.stop_travel_m, -1, 1);
    } else if (skill == ContactSkill::kRvRv) {
      f.Range("radius_m", c.rv_rv.radius_m, 0.1, 1.5);
      f.Range("hinge_damping_nms", c.rv_rv.hinge_damping_nms, 0, 100);
      f.Range("hinge_tilt_deg", c.rv_rv.hinge_tilt_deg, 0, 45);
      f.Range("initial_angle_deg", c.rv_rv.initial_angle_deg, 0, 120);
    } else {
      f.Range("surface_tilt_deg", c.pc1.surface_tilt_deg, 0, 45);
      f.Range("initial_force_n", c.pc1.initial_force_n, 0, 1000);
    }
  });
  f.Section("thresholds", [&] {
    f.Num("delta_zero_n", m.delta_zero_n, 0, kInf);
    f.Positive("delta_collision_n", m.delta_collision_n);
    f.Positive("safety_stop_n", m.safety_stop_n);
    if (!pc1) f.Num("variant_delta_zero_n", m.variant_delta_zero_n, 0, kInf);
    if (skill == ContactSkill::kPrPr) {
      f.Num("goal_fraction", c.pr_pr.goal_fraction, 0, 1);
      f.Num("goal_travel_m", c.pr_pr.goal_travel_m, 0, 1);
    } else if (skill == ContactSkill::kRvRv) {
      f.Num("goal_angle_deg", c.rv_rv.goal_angle_deg, 1, 120);
    } else {
      f.Positive("target_force_n", c.pc1.target_force_n);
      f.Int("f_max", c.pc1.f_max, 1, 10000);
      f.Choice("reward_force_error", c.pc1.reward_force_error,
               {"normal", "normal_floor", "paper", "true_normal"});
    }
  });
  f.Section("action", [&] {
    if (pc1) {
      f.Num("dn_max_m", c.pc1.dn_max_m, 1e-6, 0.05);
      f.Num("correction_dead_zone", c.pc1.correction_dead_zone, 0, 0.9);
    } else {
      f.Flag("mode", c.direction.direction_only, "direction_and_yield", "direction_only");
      f.Num("dc_max", c.direction.dc_max, 1e-6, 1);
      f.Num("yield_max_m", c.direction.yield_max_m, 0, 0.05);
    }
    f.Flag("residual", m.residual_on_classical, "none", "classical");
  });
  if (pc1) {
    f.Section("reward", [&] {
      f.Num("action_rate_cost", c.pc1.action_rate_cost, 0, 100);
      f.Num("action_cost", c.pc1.action_cost, 0, 100);
    });
  }
  if (!pc1) {
    f.Section("reward", [&] {
      f.Num("yield_cost_n", c.direction.yield_cost_n, 0, 1000);
      f.Num("direction_cost_n_per_deg", c.direction.direction_cost_n_per_deg, 0, 100);
    });
  }
  f.Section("classical", [&] {
    if (pc1) {
      f.Num("kp_m_per_n", c.classical.kp_m_per_n, 0, 0.01);
      f.Num("ki_m_per_n", c.classical.ki_m_per_n, 0, 0.01);
    } else {
      f.Num("direction_gain", c.classical.direction_gain, 0, 1);
      f.Num("lateral_gain_m_per_n", c.classical.lateral_gain_m_per_n, 0, 0.01);
      f.Num("dead_band_n", c.classical.dead_band_n, 0, 100);
    }
    f.Text("tuned", c.classical.tuned);
  });
}

/// The defaults a terminal variant changes before its keys are read (section 4.3).
void ApplyVariantDefaults(EnvConfig& c) {
  if (c.common.termination == "PR-OP") c.pr_pr.stop_travel_m = {0.08, 0.15};  // the closed drawer
  if (c.common.termination == "RV-OR") c.rv_rv.initial_angle_deg = {40, 60};  // the open door
}

/// Merges `over` into `base` key by key (mappings recursively; anything else replaced).
/// `source` names where `over` comes from, for the message on a key that is not a name.
void Merge(YAML::Node base, const YAML::Node& over, const std::string& source) {
  for (const auto& kv : over) {
    const std::string key = KeyName(source, kv.first, "");
    YAML::Node b = base[key];
    if (b && b.IsMap() && kv.second.IsMap())
      Merge(b, kv.second, source);
    else
      base[key] = kv.second;
  }
}

}  // namespace

EnvConfig ParseConfig(ConfigReader r) {
  EnvConfig c;
  c.file = r.file();
  CommonConfig& m = c.common;
  m.skill = *skills::ContactSkillOf(r.Choice("skill", "", skills::ContactSkillNames()));
  m.model_path = ResolveRelative(r.file(), r.RequiredString("model"));
  m.termination = r.Choice("termination", skills::Name(m.skill), skills::Terminations(m.skill));
  ApplyVariantDefaults(c);
  FieldReader reader(r);
  Fields(reader, c);
  // The terminal variants judge contact along the motion with their own delta-zero.
  if (m.skill != ContactSkill::kPc1Pc1 && m.termination != skills::Name(m.skill))
    m.delta_zero_n = m.variant_delta_zero_n;
  if (m.delta_collision_n <= m.delta_zero_n)
    r.Child("thresholds").Fail("delta_collision_n", "must exceed delta_zero_n");
  r.Finish();
  return c;
}

EnvConfig LoadEnvConfig(const std::string& path) { return ParseConfig(ConfigReader::FromFile(path)); }

EnvConfig LoadEnvConfig(const std::string& path, const std::string& termination,
                        const EnvOverrides& overrides) {
  if (termination.empty() && overrides.empty()) return LoadEnvConfig(path);
  ConfigReader r = ConfigReader::FromFile(path);
  YAML::Node node = YAML::Clone(r.node());
  if (!overrides.empty()) Merge(node, overrides.node, overrides.source);
  if (!termination.empty()) node["termination"] = termination;
  if (overrides.empty()) return ParseConfig(ConfigReader(node, path, ""));
  try {
    return ParseConfig(ConfigReader(node, path, ""));
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (with the overrides of " + overrides.source + ")");
  }
}

void EnvOverrides::Set(const std::string& assignment, const std::string& option) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw InputError(option + " '" + assignment + "': expected KEY=VALUE, e.g. hand.impedance_d=0.8");
  std::vector<std::string> keys;
  std::stringstream ss(assignment.substr(0, eq));
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError(option + " '" + assignment + "': an empty key in the path");
    keys.push_back(k);
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(option + " '" + assignment + "': the value is not YAML (" + e.msg + ")");
  }
  if (!node.IsMap()) node.reset(YAML::Node(YAML::NodeType::Map));
  // Built from the leaf up: YAML::Node's operator= assigns through a handle, never rebinds it.
  YAML::Node leaf = value;
  for (size_t i = keys.size(); i-- > 0;) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[keys[i]] = leaf;
    leaf.reset(parent);
  }
  Merge(node, leaf, option);
  if (source.empty()) source = option;
}

EnvConfig ParseEnvConfig(const std::string& yaml_text, const std::string& name) {
  return ParseConfig(ConfigReader::FromString(yaml_text, name));
}

std::string EnvConfigToYaml(const EnvConfig& c) {
  EnvConfig copy = c;  // the field list takes references; writing changes nothing
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "skill" << YAML::Value << skills::Name(c.common.skill);
  e << YAML::Key << "model" << YAML::Value << c.common.model_path;
  e << YAML::Key << "termination" << YAML::Value << c.common.termination;
  FieldWriter writer(e);
  Fields(writer, copy);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

skills::AgentConfig AgentConfigFrom(const EnvConfig& c) {
  // One reader of the agent's keys: the executor's, on the YAML this config writes (a policy
  // file stores the same text), so the env's agent and the executor's cannot drift apart.
  return skills::ParseAgentConfig(EnvConfigToYaml(c), c.file.empty() ? "env config" : c.file);
}

}  // namespace sa::envs
