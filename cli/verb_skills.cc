// `skillagent skills`: the skill-agent library of the paper (section 3): every skill with its
// pre/post contact state, the rule per direction, and its reward in the paper's notation.
//   skillagent skills [--json FILE|-]            table of every skill
//   skillagent skills show OR-RV [--json FILE|-] derivation and reward of one skill
//   skillagent skills rules [--json FILE|-]      the design-principle rules A1-A3, B1-B9
//   skillagent skills eval PR-OP --f-minus 6,1,2  evaluate a skill's conditions on measurements
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "skills/notation.h"
#include "skills/reward.h"
#include "skills/taxonomy.h"

namespace {

using namespace sa::skills;

const char* kAxes[] = {"S", "T", "U"};

std::string Counts(const ContactState& s) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s (M=%d, D=%d, C=%d)", std::string(s.name).c_str(), s.dof.m,
                s.dof.d, s.dof.c);
  return buf;
}

std::string JoinAliases(const Skill& s) {
  std::string out;
  for (const std::string& a : s.aliases) out += (out.empty() ? "" : ", ") + a;
  return out;
}

std::string Needs(const Skill& s) {
  std::string out;
  auto add = [&](bool on, const char* what) {
    if (on) out += (out.empty() ? "" : ", ") + std::string(what);
  };
  add(s.needs_force, "force");
  add(s.needs_vision, "vision");
  add(s.needs_rl, "RL");
  return out.empty() ? "position only" : out;
}

sa::Json StringArray(const std::vector<std::string>& v) {
  sa::Json a = sa::Json::MakeArray();
  for (const std::string& s : v) a.Push(s);
  return a;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

sa::Json RewardJson(const RewardProgram& p) {
  sa::Json r = sa::Json::MakeObject();
  sa::Json penalties = sa::Json::MakeArray();
  for (int i = 0; i < p.num_penalties; ++i) {
    sa::Json t = sa::Json::MakeObject();
    t["phase"] = std::string(PhaseName(p.penalties[i].phase));
    t["condition"] = AtomText(p.penalties[i].atom);
    penalties.Push(t);
  }
  r["penalties"] = penalties;
  sa::Json reward = sa::Json::MakeArray();
  for (int i = 0; i < p.num_reward; ++i) reward.Push(AtomText(p.reward[i]));
  r["reward"] = reward;
  r["reward_phase"] = std::string(PhaseName(p.reward_phase));
  r["text"] = StringArray(Lines(FormatProgram(p)));
  return r;
}

sa::Json SkillJson(const Skill& s) {
  sa::Json j = sa::Json::MakeObject();
  j["skill"] = s.name;
  j["aliases"] = StringArray(s.aliases);
  j["pre"] = std::string(s.pre->name);
  j["post"] = std::string(s.post->name);
  j["motion"] = s.motion() == Motion::kTranslation ? "translation" : "rotation";
  j["kind"] = s.kind == SkillKind::kInterstate ? "interstate" : "intrastate";
  for (int a = 0; a < kNumAxes; ++a) {
    sa::Json d = sa::Json::MakeObject();
    d["rule"] = std::string(RuleName(s.rules[a]->id));
    d["transition"] = TransitionText(s.transitions[a]);
    d["conditions"] = StringArray(Lines(FormatRule(*s.rules[a], static_cast<Axis>(a))));
    j[kAxes[a]] = d;
  }
  j["needs_force"] = s.needs_force;
  j["needs_vision"] = s.needs_vision;
  j["needs_rl"] = s.needs_rl;
  j["policy_skill"] = s.policy_skill.empty() ? sa::Json() : sa::Json(s.policy_skill);
  j["in_current_library"] = s.in_current_library;
  j["section"] = s.section;
  j["reward"] = RewardJson(Compile(s));
  return j;
}

void PrintTable(std::FILE* out) {
  std::fprintf(out, "%-9s %-36s %-11s %-8s %-8s %-8s %-20s %s\n", "SKILL", "ALIASES", "PRE>POST",
               "S", "T", "U", "NEEDS", "POLICY");
  for (const Skill& s : Skills()) {
    std::string rules[kNumAxes];
    for (int a = 0; a < kNumAxes; ++a) {
      rules[a] = std::string(RuleName(s.rules[a]->id)) + " " + TransitionText(s.transitions[a]);
    }
    std::string states = std::string(s.pre->name) + ">" + std::string(s.post->name);
    std::fprintf(out, "%-9s %-36s %-11s %-8s %-8s %-8s %-20s %s\n", s.name.c_str(),
                 JoinAliases(s).c_str(), states.c_str(), rules[0].c_str(), rules[1].c_str(),
                 rules[2].c_str(), Needs(s).c_str(),
                 s.policy_skill.empty() ? "-" : s.policy_skill.c_str());
  }
  std::fprintf(out, "%zu skills. `skillagent skills show NAME` prints one skill's derivation.\n",
               Skills().size());
}

void PrintSkill(const Skill& s, std::ostream& out) {
  out << s.name;
  if (!s.aliases.empty()) out << " (" << JoinAliases(s) << ")";
  out << "\n  " << (s.motion() == Motion::kTranslation ? "translational" : "rotational") << ", "
      << (s.kind == SkillKind::kInterstate ? "interstate" : "intrastate") << "; paper section "
      << s.section << (s.in_current_library ? "; in the current library (section 4.1)" : "")
      << "\n";
  out << "  pre   " << Counts(*s.pre) << "\n  post  " << Counts(*s.post) << "\n\n";
  out << "Derivation (d-state transition per direction -> rule, section 3.3):\n";
  for (int a = 0; a < kNumAxes; ++a) {
    const Rule& r = *s.rules[a];
    out << "  " << kAxes[a] << ": " << TransitionText(s.transitions[a]) << "  " << RuleName(r.id)
        << " (" << r.title << ")\n"
        << FormatRule(r, static_cast<Axis>(a), "        ");
  }
  out << "\nPenalties combine with OR, rewards with AND (section 3.4):\n";
  out << "  Reward " << s.name << "\n" << FormatProgram(Compile(s), "    ");
  out << "\n  needs: " << Needs(s);
  if (!s.policy_skill.empty() && s.policy_skill != s.name) {
    out << "; reuses the policy of " << s.policy_skill << " with its own termination";
  }
  out << "\n";
}

void PrintRules(std::ostream& out) {
  for (const Rule& r : Rules()) {
    out << RuleName(r.id) << ": " << r.title << " (" << TransitionText(r.transition)
        << (r.along_motion ? ", along the motion S" : ", orthogonal to the motion") << ")\n"
        << FormatRule(r, r.along_motion ? Axis::kS : Axis::kT, "    ");
  }
}

sa::Json RulesJson() {
  sa::Json a = sa::Json::MakeArray();
  for (const Rule& r : Rules()) {
    sa::Json j = sa::Json::MakeObject();
    j["rule"] = std::string(RuleName(r.id));
    j["transition"] = TransitionText(r.transition);
    j["along_motion"] = r.along_motion;
    j["title"] = std::string(r.title);
    j["conditions"] = StringArray(Lines(FormatRule(r, r.along_motion ? Axis::kS : Axis::kT)));
    a.Push(j);
  }
  return a;
}

// Bounds of `skills eval`'s numbers: forces (N) and positions along S, T, U (m or rad).
constexpr double kMaxForceN = 1e4;
constexpr double kMaxCoordinate = 100;

// Options of `skills eval`: one measurement and the thresholds.
struct EvalArgs {
  std::string skill, json;
  std::vector<double> f_minus = {0, 0, 0}, f_plus = {0, 0, 0}, position = {0, 0, 0};
  std::vector<double> goal = {0, 0, 0}, feature = {0, 0, 0}, goal_tolerance;
  bool after_transition = false;
  Thresholds th;
};

std::array<double, kNumAxes> Triple(const std::vector<double>& v, const std::string& option) {
  if (v.size() != kNumAxes) throw sa::InputError(option + ": expected 3 numbers (s,t,u)");
  return {v[0], v[1], v[2]};
}

void RunEval(const EvalArgs& a) {
  const RewardProgram p = CompileSkill(a.skill);
  Thresholds th = a.th;
  if (!a.goal_tolerance.empty()) th.goal_tolerance = Triple(a.goal_tolerance, "--goal-tol");
  ValidateThresholds(th);
  Measurements m;
  m.drag_minus_n = Triple(a.f_minus, "--f-minus");
  m.drag_plus_n = Triple(a.f_plus, "--f-plus");
  m.position = Triple(a.position, "--pos");
  m.goal = Triple(a.goal, "--goal");
  m.feature = Triple(a.feature, "--feature");
  m.after_transition = a.after_transition;
  const Evaluation e = Evaluate(p, th, m);
  if (!a.json.empty()) {
    sa::Json j = sa::Json::MakeObject();
    j["skill"] = std::string(p.skill.data());
    j["penalty"] = e.penalty;
    j["reward"] = e.reward;
    sa::Json fired = sa::Json::MakeArray();
    for (int i = 0; i < p.num_penalties; ++i) {
      if (e.penalties_fired & (1u << i)) fired.Push(AtomText(p.penalties[i].atom));
    }
    j["penalties_fired"] = fired;
    j["reason"] = std::string(e.Reason());
    sa::WriteJson(a.json, j);
  }
  sa::cli::HumanOut(a.json) << p.skill.data() << ": " << e.Reason() << "\n";
}

void AddEval(CLI::App* cmd) {
  auto* ev =
      cmd->add_subcommand("eval", "Evaluate a skill's penalties and reward on one measurement");
  auto a = std::make_shared<EvalArgs>();
  ev->add_option("skill", a->skill, "Skill name or alias")->required();
  using sa::cli::AddNumber;
  using sa::cli::AddNumberList;
  AddNumberList(ev, "--f-minus", a->f_minus, "F-s,F-t,F-u in N", -kMaxForceN, kMaxForceN);
  AddNumberList(ev, "--f-plus", a->f_plus, "F+s,F+t,F+u in N", -kMaxForceN, kMaxForceN);
  AddNumberList(ev, "--pos", a->position, "S,T,U (m or rad)", -kMaxCoordinate, kMaxCoordinate);
  AddNumberList(ev, "--goal", a->goal, "goal-s,goal-t,goal-u", -kMaxCoordinate, kMaxCoordinate);
  AddNumberList(ev, "--feature", a->feature, "feature-s,feature-t,feature-u", -kMaxCoordinate,
                kMaxCoordinate);
  ev->add_flag("--after-transition", a->after_transition, "Set the AfterTransition flag");
  AddNumber(ev, "--delta-zero", a->th.delta_zero_n, "delta-zero, N", 0.0, kMaxForceN);
  AddNumber(ev, "--delta-collision", a->th.delta_collision_n, "delta-collision, N", 0.0,
            kMaxForceN);
  AddNumber(ev, "--delta-gap", a->th.delta_gap, "delta-gap (m or rad)", 0.0, kMaxCoordinate);
  AddNumberList(ev, "--goal-tol", a->goal_tolerance, "goal tolerance s,t,u (m or rad)", 0.0,
                kMaxCoordinate);
  ev->add_option("--json", a->json, "Write the evaluation as JSON to FILE (- for stdout)");
  ev->callback([a] { RunEval(*a); });
}

void SetupSkills(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "skills", "List the skill-agent library: contact states, rules per direction, rewards");
  auto json = std::make_shared<std::string>();
  cmd->add_option("--json", *json, "Write the list as JSON to FILE (- for stdout)");

  auto* show = cmd->add_subcommand("show", "Print one skill's derivation and reward");
  auto name = std::make_shared<std::string>();
  auto show_json = std::make_shared<std::string>();
  show->add_option("skill", *name, "Skill name or alias, e.g. OR-RV, PTG32, Drawer-adjust")
      ->required();
  show->add_option("--json", *show_json, "Write the skill as JSON to FILE (- for stdout)");
  show->callback([name, show_json] {
    const Skill& s = FindSkill(*name);  // sa::InputError (exit 2) for an unknown name
    if (!show_json->empty()) sa::WriteJson(*show_json, SkillJson(s));
    PrintSkill(s, sa::cli::HumanOut(*show_json));
  });

  auto* rules = cmd->add_subcommand("rules", "Print the design-principle rules A1-A3, B1-B9");
  auto rules_json = std::make_shared<std::string>();
  rules->add_option("--json", *rules_json, "Write the rules as JSON to FILE (- for stdout)");
  rules->callback([rules_json] {
    if (!rules_json->empty()) sa::WriteJson(*rules_json, RulesJson());
    PrintRules(sa::cli::HumanOut(*rules_json));
  });

  AddEval(cmd);
  cmd->callback([cmd, json] {
    if (cmd->get_subcommands().size() > 0) return;  // show / rules / eval did the work
    if (!json->empty()) {
      sa::Json all = sa::Json::MakeArray();
      for (const Skill& s : Skills()) all.Push(SkillJson(s));
      sa::WriteJson(*json, all);
    }
    PrintTable(sa::cli::HumanFile(*json));
  });
}

}  // namespace
SA_REGISTER_VERB("skills", SetupSkills);
