#include "skills/taxonomy.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

#include "common/config.h"

namespace sa::skills {
namespace {

using enum DState;
using P = Predicate;
using Ph = Phase;
using E = Effect;

// Table "DOF distribution" (section 3.2.2), with the groups of Figure "contact-states".
constexpr ContactState kStates[] = {
    {"NC", Motion::kTranslation, {3, 0, 0}, "NC", "no contact"},
    {"PC1", Motion::kTranslation, {2, 1, 0}, "PC", "partial contact, hemisphere"},
    {"TR", Motion::kTranslation, {2, 0, 1}, "TR", "two-directional translation"},
    {"PC2", Motion::kTranslation, {1, 2, 0}, "PC", "partial contact, crescent"},
    {"OT1", Motion::kTranslation, {1, 1, 1}, "OT", "one-way translation, hemi-circle"},
    {"PR", Motion::kTranslation, {1, 0, 2}, "PR", "prismatic"},
    {"PCN", Motion::kTranslation, {0, 3, 0}, "PC", "partial contact, polygon"},
    {"OT2", Motion::kTranslation, {0, 2, 1}, "OT", "one-way translation, arc"},
    {"OP", Motion::kTranslation, {0, 1, 2}, "OP", "one-way prismatic"},
    {"FT", Motion::kTranslation, {0, 0, 3}, "FT", "fixed (translation)"},
    {"NR", Motion::kRotation, {3, 0, 0}, "NR", "no rotational constraint"},
    {"RT1", Motion::kRotation, {2, 1, 0}, "RT", "partial rotation 1"},
    {"SP", Motion::kRotation, {2, 0, 1}, "SP", "spherical"},
    {"RT2", Motion::kRotation, {1, 2, 0}, "RT", "partial rotation 2"},
    {"OS1", Motion::kRotation, {1, 1, 1}, "OS", "one-way spherical 1"},
    {"RV", Motion::kRotation, {1, 0, 2}, "RV", "revolute"},
    {"RTN", Motion::kRotation, {0, 3, 0}, "RT", "partial rotation N"},
    {"OS2", Motion::kRotation, {0, 2, 1}, "OS", "one-way spherical 2"},
    {"OR", Motion::kRotation, {0, 1, 2}, "OR", "one-way revolute"},
    {"FR", Motion::kRotation, {0, 0, 3}, "FR", "fixed (rotation)"},
};

// The rules exactly as printed in section 3.3 (A on S, B on the placeholder T).
constexpr Atom S(P p) { return {p, Axis::kS}; }
constexpr Atom T(P p) { return {p, Axis::kT}; }

// 3.3.1 A1: "if S = goal-s, then reward"
constexpr Clause kA1[] = {{Ph::kAlways, E::kReward, S(P::kAtGoal)}};
// 3.3.1 A2: "if F-s > delta-zero, then reward"
constexpr Clause kA2[] = {{Ph::kAlways, E::kReward, S(P::kDragAboveZero)}};
// 3.3.1 A3: "if F+s < delta-zero AND S = goal-s, then reward"
constexpr Clause kA3[] = {{Ph::kAlways, E::kReward, S(P::kDragAlongBelowZero)},
                          {Ph::kAlways, E::kReward, S(P::kAtGoal)}};
// 3.3.2 B1: "if T = goal-t, then reward"
constexpr Clause kB1[] = {{Ph::kAlways, E::kReward, T(P::kAtGoal)}};
// 3.3.2 B2, B6, B7: "if F-t > delta-collision, then penalty / if F-t < delta-zero, then penalty"
constexpr Clause kKeepContact[] = {{Ph::kAlways, E::kPenalty, T(P::kDragAboveCollision)},
                                   {Ph::kAlways, E::kPenalty, T(P::kDragBelowZero)}};
// 3.3.2 B3: "if F-t > delta-collision, then penalty"
constexpr Clause kB3[] = {{Ph::kAlways, E::kPenalty, T(P::kDragAboveCollision)}};
// 3.3.2 B4: vision before the transition, keep contact after it.
constexpr Clause kB4[] = {{Ph::kBeforeTransition, E::kPenalty, T(P::kFeatureGap)},
                          {Ph::kAfterTransition, E::kPenalty, T(P::kDragAboveCollision)},
                          {Ph::kAfterTransition, E::kPenalty, T(P::kDragBelowZero)}};
// 3.3.2 B5: keep contact before the transition; after it, released and at the goal.
constexpr Clause kB5[] = {{Ph::kBeforeTransition, E::kPenalty, T(P::kDragAboveCollision)},
                          {Ph::kBeforeTransition, E::kPenalty, T(P::kDragBelowZero)},
                          {Ph::kAfterTransition, E::kReward, T(P::kDragBelowZero)},
                          {Ph::kAfterTransition, E::kReward, T(P::kAtGoal)}};
// 3.3.2 B8: "if F-t > delta-collision, then penalty / if F-t < delta-zero AND T = goal-t, then
// reward" (printed without an AfterTransition gate).
constexpr Clause kB8[] = {{Ph::kAlways, E::kPenalty, T(P::kDragAboveCollision)},
                          {Ph::kAlways, E::kReward, T(P::kDragBelowZero)},
                          {Ph::kAlways, E::kReward, T(P::kAtGoal)}};
// 3.3.2 B9: vision before the transition, no collision after it.
constexpr Clause kB9[] = {{Ph::kBeforeTransition, E::kPenalty, T(P::kFeatureGap)},
                          {Ph::kAfterTransition, E::kPenalty, T(P::kDragAboveCollision)}};

constexpr Rule kRules[] = {
    {RuleId::kA1, true, {kMaintenance, kMaintenance}, "maintenance to maintenance", kA1},
    {RuleId::kA2, true, {kMaintenance, kDetachment}, "maintenance to detachment", kA2},
    {RuleId::kA3, true, {kDetachment, kMaintenance}, "detachment to maintenance", kA3},
    {RuleId::kB1, false, {kMaintenance, kMaintenance}, "maintenance to maintenance", kB1},
    {RuleId::kB2, false, {kDetachment, kDetachment}, "detachment to detachment", kKeepContact},
    {RuleId::kB3, false, {kConstraint, kConstraint}, "constraint to constraint", kB3},
    {RuleId::kB4, false, {kMaintenance, kDetachment}, "maintenance to detachment", kB4},
    {RuleId::kB5, false, {kDetachment, kMaintenance}, "detachment to maintenance", kB5},
    {RuleId::kB6, false, {kDetachment, kConstraint}, "detachment to constraint", kKeepContact},
    {RuleId::kB7, false, {kConstraint, kDetachment}, "constraint to detachment", kKeepContact},
    {RuleId::kB8, false, {kConstraint, kMaintenance}, "constraint to maintenance", kB8},
    {RuleId::kB9, false, {kMaintenance, kConstraint}, "maintenance to constraint", kB9},
};

// The skills as typed from the paper: name, pre, post, d-state transitions in S, T, U, the
// section deriving it, aliases (PTG/STG names of section 4.1 and the task names used in the
// text), and membership of the current library (section 4.1). T and U follow the paper's
// summaries (which orthogonal direction it calls t and which u).
struct SkillRow {
  const char* name;
  const char* pre;
  const char* post;
  const char* s;
  const char* t;
  const char* u;
  const char* section;
  const char* aliases;  // comma separated
  bool current;
};

constexpr SkillRow kSkillRows[] = {
    // 3.4 Interstate transitions.
    {"PC-NC-a", "PC1", "NC", "D>M", "M>M", "M>M", "3.4.1", "PTG11,Pick,Pick-up", true},
    {"PC-NC-b", "PC1", "NC", "M>M", "M>M", "D>M", "3.4.1", "", false},
    {"NC-PC-a", "NC", "PC1", "M>D", "M>M", "M>M", "3.4.1", "PTG13,Place", true},
    {"NC-PC-b", "NC", "PC1", "M>M", "M>M", "M>D", "3.4.1", "", false},
    {"TR-NC", "TR", "NC", "M>M", "M>M", "C>M", "3.4.2", "", false},
    {"NC-TR", "NC", "TR", "M>M", "M>M", "M>C", "3.4.2", "", false},
    {"TR-PC", "TR", "PC1", "M>M", "M>M", "C>D", "3.4.3", "", false},
    {"PC-TR", "PC1", "TR", "M>M", "M>M", "D>C", "3.4.3", "", false},
    // 3.5 Other interstate transitions, derived in appendix A.
    {"PR-NC", "PR", "NC", "M>M", "C>M", "C>M", "3.5.1, A.2", "", false},
    {"NC-PR", "NC", "PR", "M>M", "M>C", "M>C", "3.5.1, A.2", "", false},
    {"PR-PC", "PR", "PC1", "M>M", "C>M", "C>D", "3.5.2, A.3", "", false},
    {"PC-PR", "PC1", "PR", "M>M", "D>C", "M>C", "3.5.2, A.3", "", false},
    {"PR-TR", "PR", "TR", "M>M", "C>M", "C>C", "3.5.3, A.4", "", false},
    {"TR-PR", "TR", "PR", "M>M", "M>C", "C>C", "3.5.3, A.4", "", false},
    {"PR-OT", "PR", "OT1", "M>M", "C>C", "C>D", "3.5.4, A.5", "", false},
    {"OT-PR", "OT1", "PR", "M>M", "C>C", "D>C", "3.5.4, A.5", "", false},
    {"OP-PR", "OP", "PR", "D>M", "C>C", "C>C", "3.5.5, A.1", "PTG31,Drawer-open,Drawer-opening",
     true},
    {"PR-OP", "PR", "OP", "M>D", "C>C", "C>C", "3.5.5, A.1", "PTG33,Drawer-close,Drawer-closing",
     true},
    {"OT-NC", "OT1", "NC", "M>M", "D>M", "C>M", "3.5.6, A.6", "", false},
    {"NC-OT", "NC", "OT1", "M>M", "M>D", "M>C", "3.5.6, A.6", "", false},
    {"OT-PC-a", "OT1", "PC1", "M>M", "D>D", "C>M", "3.5.7, A.7", "", false},
    {"OT-PC-b", "OT1", "PC1", "M>M", "D>M", "C>D", "3.5.7, A.7", "", false},
    {"PC-OT-a", "PC1", "OT1", "M>M", "D>D", "M>C", "3.5.7, A.7", "", false},
    {"PC-OT-b", "PC1", "OT1", "M>M", "M>D", "D>C", "3.5.7, A.7", "", false},
    {"OT-TR-a", "OT1", "TR", "D>M", "M>M", "C>C", "3.5.8, A.8", "", false},
    {"OT-TR-b", "OT1", "TR", "M>M", "C>C", "D>M", "3.5.8, A.8", "", false},
    {"TR-OT-a", "TR", "OT1", "M>D", "M>M", "C>C", "3.5.8, A.8", "", false},
    {"TR-OT-b", "TR", "OT1", "M>M", "C>C", "M>D", "3.5.8, A.8", "", false},
    // 3.6 Intrastate transitions (TR-TR and OT-OT derived in appendix B).
    {"NC-NC", "NC", "NC", "M>M", "M>M", "M>M", "3.6.1", "PTG12,Bring", true},
    {"PC1-PC1", "PC1", "PC1", "M>M", "M>M", "D>D", "3.6.2", "STG2,Wipe,Wiping", true},
    {"PC1-PC2", "PC1", "PC2", "M>D", "M>M", "D>D", "3.6.2", "", false},
    {"PC2-PC1", "PC2", "PC1", "D>M", "M>M", "D>D", "3.6.2", "", false},
    {"PC2-PC2", "PC2", "PC2", "M>M", "D>D", "D>D", "3.6.2", "", false},
    {"PC2-PCN", "PC2", "PCN", "M>D", "D>D", "D>D", "3.6.2", "", false},
    {"PCN-PC2", "PCN", "PC2", "D>M", "D>D", "D>D", "3.6.2", "", false},
    {"TR-TR", "TR", "TR", "M>M", "M>M", "C>C", "3.6.3, B.1", "", false},
    {"OT1-OT1", "OT1", "OT1", "M>M", "D>D", "C>C", "3.6.4, B.2", "", false},
    {"OT1-OT2", "OT1", "OT2", "M>D", "D>D", "C>C", "3.6.4, B.2", "", false},
    {"OT2-OT1", "OT2", "OT1", "D>M", "D>D", "C>C", "3.6.4, B.2", "", false},
    // PR-PR is named in section 4.1 and used in 4.3.2; its d-states follow from PR (M=1, C=2)
    // with motion along the maintenance dimension: A1, B3, B3 (the paper prints no derivation).
    {"PR-PR", "PR", "PR", "M>M", "C>C", "C>C", "4.3.2", "PTG32,Drawer-adjust", true},
    // 3.7 Rotational skills.
    {"OR-RV", "OR", "RV", "D>M", "C>C", "C>C", "3.7", "PTG51,Door-open,Door-opening", true},
    {"RV-OR", "RV", "OR", "M>D", "C>C", "C>C", "3.7", "PTG53,Door-close,Door-closing", true},
    {"RV-RV", "RV", "RV", "M>M", "C>C", "C>C", "3.7", "PTG52,Door-adjust", true},
};

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

DState ParseDState(char c) {
  switch (c) {
    case 'M':
      return kMaintenance;
    case 'D':
      return kDetachment;
    case 'C':
      return kConstraint;
  }
  throw std::logic_error(std::string("bad d-state letter ") + c);
}

Transition ParseTransition(std::string_view text) {
  if (text.size() != 3 || text[1] != '>') {
    throw std::logic_error("bad transition " + std::string(text));
  }
  return {ParseDState(text[0]), ParseDState(text[2])};
}

std::vector<std::string> SplitAliases(std::string_view text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) comma = text.size();
    out.emplace_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

bool IsMaintainingRule(const Rule& r) {
  return r.id == RuleId::kB1 || r.id == RuleId::kB2 || r.id == RuleId::kB3;
}

void DeriveNeeds(Skill& skill) {
  for (const Rule* rule : skill.rules) {
    for (const Clause& c : rule->clauses) {
      bool force = c.atom.predicate != P::kAtGoal && c.atom.predicate != P::kFeatureGap;
      skill.needs_force |= force;
      skill.needs_vision |= c.atom.predicate == P::kFeatureGap;
      // Section 4.2: RL learns to adjust the motion direction from force feedback, which is
      // what a force penalty asks for; pure position / termination conditions need none (4.3.1).
      skill.needs_rl |= force && c.effect == E::kPenalty;
    }
  }
}

Skill BuildSkill(const SkillRow& row) {
  Skill s;
  s.name = row.name;
  s.aliases = SplitAliases(row.aliases);
  s.pre = &FindState(row.pre);
  s.post = &FindState(row.post);
  s.transitions = {ParseTransition(row.s), ParseTransition(row.t), ParseTransition(row.u)};
  s.section = row.section;
  s.in_current_library = row.current;
  s.kind = s.pre->group == s.post->group ? SkillKind::kIntrastate : SkillKind::kInterstate;
  for (int a = 0; a < kNumAxes; ++a) {
    s.rules[a] = RuleFor(a == 0, s.transitions[a]);
    if (s.rules[a] == nullptr) {
      throw std::logic_error(s.name + ": no rule for " + TransitionText(s.transitions[a]));
    }
  }
  DeriveNeeds(s);
  return s;
}

// Section 4.3: a skill whose orthogonal d-states are kept reuses the policy of the intrastate
// skill with the same orthogonal rules and A1 along the motion.
void DerivePolicySkills(std::vector<Skill>& skills) {
  for (Skill& s : skills) {
    if (!IsMaintainingRule(*s.rules[1]) || !IsMaintainingRule(*s.rules[2])) continue;
    for (const Skill& base : skills) {
      if (base.motion() == s.motion() && base.rules[0]->id == RuleId::kA1 &&
          base.rules[1] == s.rules[1] && base.rules[2] == s.rules[2]) {
        s.policy_skill = base.name;
      }
    }
  }
}

std::vector<Skill> BuildSkills() {
  std::vector<Skill> skills;
  for (const SkillRow& row : kSkillRows) skills.push_back(BuildSkill(row));
  DerivePolicySkills(skills);
  return skills;
}

const std::vector<Skill>& SkillTable() {
  static const std::vector<Skill> skills = BuildSkills();
  return skills;
}

DofCounts Count(const std::array<Transition, kNumAxes>& ts, bool to) {
  DofCounts n;
  for (const Transition& t : ts) {
    switch (to ? t.to : t.from) {
      case kMaintenance:
        ++n.m;
        break;
      case kDetachment:
        ++n.d;
        break;
      case kConstraint:
        ++n.c;
        break;
    }
  }
  return n;
}

std::string CountText(DofCounts n) {
  return "(M=" + std::to_string(n.m) + ", D=" + std::to_string(n.d) + ", C=" + std::to_string(n.c) +
         ")";
}

}  // namespace

char DStateLetter(DState d) {
  switch (d) {
    case kMaintenance:
      return 'M';
    case kDetachment:
      return 'D';
    case kConstraint:
      return 'C';
  }
  return '?';
}

char AxisLetter(Axis a) { return "stu"[static_cast<int>(a)]; }

std::span<const ContactState> ContactStates() { return kStates; }

const ContactState& FindState(std::string_view name) {
  std::string key = Lower(name);
  for (const ContactState& s : kStates) {
    if (Lower(s.name) == key) return s;
  }
  throw InputError("unknown contact state '" + std::string(name) +
                   "' (translational: NC PC1 TR PC2 OT1 PR PCN OT2 OP FT; rotational: NR RT1 "
                   "SP RT2 OS1 RV RTN OS2 OR FR)");
}

std::string TransitionText(Transition t) { return {DStateLetter(t.from), '>', DStateLetter(t.to)}; }

std::string_view RuleName(RuleId id) {
  static constexpr std::string_view kNames[] = {"A1", "A2", "A3", "B1", "B2", "B3",
                                                "B4", "B5", "B6", "B7", "B8", "B9"};
  return kNames[static_cast<int>(id)];
}

std::span<const Rule> Rules() { return kRules; }

const Rule& GetRule(RuleId id) { return kRules[static_cast<int>(id)]; }

const Rule* RuleFor(bool along_motion, Transition t) {
  for (const Rule& r : kRules) {
    if (r.along_motion == along_motion && r.transition == t) return &r;
  }
  return nullptr;
}

std::span<const Skill> Skills() { return SkillTable(); }

const Skill& FindSkill(std::string_view name_or_alias) {
  const std::string key = Lower(name_or_alias);
  for (const Skill& s : SkillTable()) {
    if (Lower(s.name) == key) return s;
  }
  for (const Skill& s : SkillTable()) {
    for (const std::string& a : s.aliases) {
      if (Lower(a) == key) return s;
    }
  }
  // "PC-NC" names two scenarios (a and b) of section 3.4.1.
  std::string candidates;
  for (const Skill& s : SkillTable()) {
    if (Lower(s.name).starts_with(key + "-"))
      candidates += (candidates.empty() ? "" : ", ") + s.name;
  }
  if (!candidates.empty()) {
    throw InputError("skill '" + std::string(name_or_alias) + "' is ambiguous: " + candidates);
  }
  throw InputError("unknown skill '" + std::string(name_or_alias) +
                   "' (`skillagent skills` lists names and aliases such as PR-PR, PTG32, "
                   "Drawer-adjust)");
}

std::vector<std::string> CheckSkill(const Skill& s) {
  std::vector<std::string> problems;
  if (Count(s.transitions, false) != s.pre->dof) {
    problems.push_back(s.name + ": pre-state " + std::string(s.pre->name) + " " +
                       CountText(s.pre->dof) + " but the from d-states count " +
                       CountText(Count(s.transitions, false)));
  }
  if (Count(s.transitions, true) != s.post->dof) {
    problems.push_back(s.name + ": post-state " + std::string(s.post->name) + " " +
                       CountText(s.post->dof) + " but the to d-states count " +
                       CountText(Count(s.transitions, true)));
  }
  if (s.pre->motion != s.post->motion) problems.push_back(s.name + ": mixes motions");
  return problems;
}

std::vector<std::string> CheckCatalog() {
  std::vector<std::string> problems;
  std::map<std::string, std::string> seen;  // lower-case key -> owner
  for (const Skill& s : SkillTable()) {
    for (std::string& p : CheckSkill(s)) problems.push_back(std::move(p));
    std::vector<std::string> keys = s.aliases;
    keys.push_back(s.name);
    for (const std::string& k : keys) {
      auto [it, fresh] = seen.emplace(Lower(k), s.name);
      if (!fresh) problems.push_back("name '" + k + "' used by " + it->second + " and " + s.name);
    }
  }
  return problems;
}

}  // namespace sa::skills
