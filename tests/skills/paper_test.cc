// The paper's printed rules and reward summaries, transcribed verbatim (typos included) from
// the paper (Takamatsu et al., "Designing Library of Skill-Agents"), and compared rule by rule with what the library
// derives from the skills' d-state transitions. Where the print disagrees with the derivation
// the library follows the derivation and the entry records the difference with a comment; typos
// are corrected by explicit (typo, fix) pairs that the test checks are really in the print.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "skills/notation.h"
#include "skills/reward.h"
#include "skills/taxonomy.h"

namespace sa::skills {
namespace {

struct Fix {
  const char* typo;
  const char* fixed;
};

// Applies the fixes, failing the test when a recorded typo is not in the printed text.
std::string ApplyFixes(std::string text, const std::vector<Fix>& fixes, const std::string& who) {
  for (const Fix& f : fixes) {
    size_t pos = text.find(f.typo);
    EXPECT_NE(pos, std::string::npos) << who << ": recorded typo '" << f.typo << "' not printed";
    while (pos != std::string::npos) {
      text.replace(pos, std::string(f.typo).size(), f.fixed);
      pos = text.find(f.typo, pos + std::string(f.fixed).size());
    }
  }
  return text;
}

std::string Lines(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += "  " + s + "\n";
  return out;
}

// ---------------------------------------------------------------------------------------------
// Section 3.3: the rules A1-A3 (on S) and B1-B9 (on T) as printed.
struct PrintedRule {
  RuleId id;
  const char* text;
  std::vector<Fix> fixes;
};

const std::vector<PrintedRule> kPrintedRules = {
    // 3.3.2 B9 prints "NOT(AfterTranstion)".
    {RuleId::kA1, R"(if S = goal-s, then reward)", {}},
    {RuleId::kA2, R"(if F-s > delta-zero, then reward)", {}},
    {RuleId::kA3,
     R"(if F+s < delta-zero AND S = goal-s,
  then reward)",
     {}},
    {RuleId::kB1, R"(if T = goal-t, then reward)", {}},
    {RuleId::kB2,
     R"(if F-t > delta-collision, then penalty
if F-t < delta-zero, then penalty)",
     {}},
    {RuleId::kB3, R"(if F-t > delta-collision, then penalty)", {}},
    {RuleId::kB4,
     R"(if NOT(AfterTransition):
  if |T - feature-t| > delta-gap,
    then penalty
else:
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty)",
     {}},
    {RuleId::kB5,
     R"(if NOT(AfterTransition):
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
else:
  if F-t < delta-zero AND T = goal-t,
    then reward)",
     {}},
    {RuleId::kB6,
     R"(if F-t > delta-collision, then penalty
if F-t < delta-zero, then penalty)",
     {}},
    {RuleId::kB7,
     R"(if F-t > delta-collision, then penalty
if F-t < delta-zero, then penalty)",
     {}},
    {RuleId::kB8,
     R"(if F-t > delta-collision, then penalty
if F-t < delta-zero AND T = goal-t,
  then reward)",
     {}},
    {RuleId::kB9,
     R"(if NOT(AfterTranstion):
  if |T - feature-t| > delta-gap,
    then penalty
else:
  if F-t > delta-collision, then penalty)",
     {{"AfterTranstion", "AfterTransition"}}},
};

TEST(Paper, RuleDefinitionsMatchSection33) {
  ASSERT_EQ(kPrintedRules.size(), static_cast<size_t>(kNumRules));
  for (const PrintedRule& p : kPrintedRules) {
    const Rule& rule = GetRule(p.id);
    const std::string name(RuleName(p.id));
    RewardSpec printed = ParseReward(ApplyFixes(p.text, p.fixes, name));
    auto diff = Diff(SpecOf(rule, rule.along_motion ? Axis::kS : Axis::kT), printed);
    EXPECT_TRUE(diff.empty()) << name << ":\n" << Lines(diff);
  }
}

// ---------------------------------------------------------------------------------------------
// Sections 3.4, 3.6, 3.7: the per-direction rule instances printed before each summary
// ("B5: if NOT(AfterTransition): ..."). Each names the rule and, through its atoms, the axis.
struct PrintedInstance {
  const char* skill;
  const char* text;
  std::vector<Fix> fixes;
};

const std::vector<PrintedInstance> kPrintedInstances = {
    // 3.4.2 NC-TR prints "F-U" in its B9; 3.4.3 PC-TR (B6) and 3.6.2 PC2-PCN (B2) print
    // "penaly".
    {"PC-NC-a",
     R"(A3: if F+s < delta-zero AND S = goal-s,
      then reward)",
     {}},
    {"PC-NC-a", R"(B1: if T = goal-t, then reward)", {}},
    {"PC-NC-a", R"(B1: if U = goal-u, then reward)", {}},
    {"PC-NC-b", R"(A1: if S = goal-s, then reward)", {}},
    {"PC-NC-b", R"(B1: if T = goal-t, then reward)", {}},
    {"PC-NC-b",
     R"(B5: if NOT(AfterTransition):
      if F-u > delta-collision,
        then penalty
      if F-u < delta-zero, then penalty
    else:
      if F-u < delta-zero AND U = goal-u,
        then reward)",
     {}},
    {"NC-PC-a", R"(A2: if F-s > delta-zero, then reward)", {}},
    {"NC-PC-a", R"(B1: if T = goal-t, then reward)", {}},
    {"NC-PC-a", R"(B1: if U = goal-u, then reward)", {}},
    {"NC-PC-b", R"(A1: if S = goal-s, then reward)", {}},
    {"NC-PC-b", R"(B1: if T = goal-t, then reward)", {}},
    {"NC-PC-b",
     R"(B4: if NOT(AfterTransition):
      if |U - feature-u| > delta-gap,
        then penalty
    else:
      if F-u > delta-collision,
        then penalty
      if F-u < delta-zero, then penalty)",
     {}},
    {"TR-NC", R"(A1: if S = goal-s, then reward)", {}},
    {"TR-NC", R"(B1: if T = goal-t, then reward)", {}},
    {"TR-NC",
     R"(B8: if F-u > delta-collision, then penalty
    if F-u < delta-zero AND U = goal-u,
      then reward)",
     {}},
    {"NC-TR", R"(A1: if S = goal-s, then reward)", {}},
    {"NC-TR", R"(B1: if T = goal-t, then reward)", {}},
    {"NC-TR",
     R"(B9: if NOT(AfterTransition):
      if |U - feature-u| > delta-gap,
        then penalty
    else:
      if F-U > delta-collision,
        then penalty)",
     {{"F-U", "F-u"}}},
    {"TR-PC", R"(A1: if S = goal-s, then reward)", {}},
    {"TR-PC", R"(B1: if T = goal-t, then reward)", {}},
    {"TR-PC",
     R"(B7: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"PC-TR", R"(A1: if S = goal-s, then reward)", {}},
    {"PC-TR", R"(B1: if T = goal-t, then reward)", {}},
    {"PC-TR",
     R"(B6: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penaly)",
     {{"penaly", "penalty"}}},
    {"NC-NC", R"(A1: if S = goal-s, then reward)", {}},
    {"NC-NC", R"(B1: if T = goal-t, then reward)", {}},
    {"NC-NC", R"(B1: if U = goal-u, then reward)", {}},
    {"PC1-PC1", R"(A1: if S = goal-s, then reward)", {}},
    {"PC1-PC1", R"(B1: if T = goal-t, then reward)", {}},
    {"PC1-PC1",
     R"(B2: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"PC1-PC2", R"(A2: if F-s > delta-zero, then reward)", {}},
    {"PC1-PC2", R"(B1: if T = goal-t, then reward)", {}},
    {"PC1-PC2",
     R"(B2: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"PC2-PC1",
     R"(A3: if F+s < delta-zero and S = goal-s,
      then reward)",
     {}},
    {"PC2-PC1", R"(B1: if T = goal-t, then reward)", {}},
    {"PC2-PC1",
     R"(B2: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"PC2-PC2", R"(A1: if S = goal-s, then reward)", {}},
    {"PC2-PC2",
     R"(B2: if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty)",
     {}},
    {"PC2-PC2",
     R"(B2: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"PC2-PCN", R"(A2: if F-s > delta-zero, then reward)", {}},
    {"PC2-PCN",
     R"(B2: if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty)",
     {}},
    {"PC2-PCN",
     R"(B2: if F-u > delta-collision, then penaly
    if F-u < delta-zero, then penalty)",
     {{"penaly", "penalty"}}},
    {"PCN-PC2",
     R"(A3: if F+s < delta-zero AND S = goal-s,
      then reward)",
     {}},
    {"PCN-PC2",
     R"(B2: if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty)",
     {}},
    {"PCN-PC2",
     R"(B2: if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty)",
     {}},
    {"OR-RV",
     R"(A3: if F+s < delta-zero AND S = goal-s,
      then reward)",
     {}},
    {"OR-RV", R"(B3: if F-t > delta-collision, then penalty)", {}},
    {"OR-RV", R"(B3: if F-u > delta-collision, then penalty)", {}},
};

Axis AxisOfSpec(const RewardSpec& spec) {
  if (!spec.penalties.empty()) return spec.penalties[0].atom.axis;
  return spec.reward.at(0).axis;
}

TEST(Paper, PerDirectionRuleInstancesMatchDerivedRules) {
  for (const PrintedInstance& p : kPrintedInstances) {
    const Skill& skill = FindSkill(p.skill);
    const std::string text = ApplyFixes(p.text, p.fixes, p.skill);
    RewardSpec printed = ParseReward(text);
    const Axis axis = AxisOfSpec(printed);
    for (const PenaltyTerm& t : printed.penalties) EXPECT_EQ(t.atom.axis, axis) << text;
    for (const Atom& a : printed.reward) EXPECT_EQ(a.axis, axis) << text;
    const Rule& rule = skill.rule(axis);
    EXPECT_EQ(std::string(RuleName(rule.id)), text.substr(0, 2))
        << p.skill << " axis " << AxisLetter(axis);
    auto diff = Diff(SpecOf(rule, axis), printed);
    EXPECT_TRUE(diff.empty()) << p.skill << " " << text << "\n" << Lines(diff);
  }
}

// ---------------------------------------------------------------------------------------------
// Every "Reward <skill>" summary printed in sections 3.4-3.7 and appendices A-B (42; PR-PR has
// none, see below).
struct PrintedSummary {
  const char* skill;
  const char* where;  // section and paragraph
  const char* text;
  std::vector<Fix> fixes;
  std::vector<std::string> expected_diffs;  // derived vs printed, recorded discrepancies
  const char* note;
};

const std::vector<PrintedSummary> kPrintedSummaries = {
    {"PC-NC-a",
     "3.4.1 PC-NC-a",
     R"(Reward PC-NC-a (PTG11 (Pick) task)
  if F+s < delta-zero AND S = goal-s AND
     T = goal-t AND U = goal-u,
    then reward)",
     {},
     {},
     ""},
    {"PC-NC-b",
     "3.4.1 PC-NC-b",
     R"(Reward PC-NC-b
  if NOT(AfterTransition):
    if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty
  else:
    if S = goal-s AND T = goal-t AND
       F-u < delta-zero AND U = goal-u,
      then reward)",
     {},
     {},
     ""},
    {"NC-PC-a",
     "3.4.1 NC-PC-a",
     R"(Reward NC-PC-a (PTG13 (Place) task)
  if F-s > delta-zero AND T = goal-t AND
     U = goal-u, then reward)",
     {},
     {},
     ""},
    {"NC-PC-b",
     "3.4.1 NC-PC-b",
     R"(Reward NC-PC-b
  if NOT(AfterTransition):
    if |U - feature-u| > delta-gap,
      then penalty
  else:
    if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty
    if S = goal-s AND T = goal-t,
      then reward)",
     {},
     {},
     ""},
    {"TR-NC",
     "3.4.2 TR-NC",
     R"(Reward TR-NC
  if F-u > delta-collisoin, then penalty
  if S = goal-s AND T = goal-t AND
     F-u < delta-zero AND U = goal-u,
    then reward)",
     {{"delta-collisoin", "delta-collision"}},
     {},
     "Typo 'delta-collisoin' in the printed summary."},
    {"NC-TR",
     "3.4.2 NC-TR",
     R"(Reward NC-TR
  if NOT(AfterTransition):
    if |U - feature-u| > delta-gap,
      then penalty
  else:
    if F-u > delta-collision, then penalty
    if S = goal-S AND T = goal-t,
      then reward)",
     {{"goal-S", "goal-s"}},
     {},
     "Typo 'goal-S' in the printed summary."},
    {"TR-PC",
     "3.4.3 TR-PC",
     R"(Reward TR-PC
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if S = goal-s AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"PC-TR",
     "3.4.3 PC-TR",
     R"(Reward PC-TR
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if S = goal-s AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"NC-NC",
     "3.6.1",
     R"(Reward NC-NC (PTG12 (Bring) task)
  if S = goal-s AND T = goal-t AND
     U = goal-u, then reward)",
     {},
     {},
     ""},
    {"PC1-PC1",
     "3.6.2 PC1-PC1",
     R"(Reward PC1-PC1 (STG2 (Wipe) task)
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if S = goal-s AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"PC1-PC2",
     "3.6.2 PC1-PC2",
     R"(Reward PC1-PC2
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if F-s > delta-zero AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"PC2-PC1",
     "3.6.2 c) PC2-PC1",
     R"(Reward PC2-PC1
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if F+s < delta-zero AND S = goal-s AND
     T = goal-t, then reward)",
     {},
     {},
     ""},
    {"PC2-PC2",
     "3.6.2 PC2-PC2",
     R"(Reward PC2-PC2
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if F-u < delta-zeron, then penalty
  if S = goal-s, then reward)",
     {{"delta-zeron", "delta-zero"}},
     {},
     "Typo 'delta-zeron' in the printed summary."},
    {"PC2-PCN",
     "3.6.2 PC2-PCN",
     R"(Reward PC2-PCN
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if F-s > delta-zero, then reward)",
     {},
     {},
     ""},
    {"PCN-PC2",
     "3.6.2 PCN-PC2",
     R"(Reward PCN-PC2
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if F+s < delta-zero and S = goal-s,
    then reward)",
     {},
     {},
     "Printed lower-case 'and' (accepted by the notation)."},
    {"OR-RV",
     "3.7",
     R"(Reward OR-RV (PTG51 (Door-open) task)
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if F+s < delta-zero AND S = goal-s
    then reward)",
     {},
     {},
     ""},
    {"RV-OR",
     "3.7",
     R"(Reward RV-OR (PTG53 (Door-close) task)
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if F-s > delta-zero, then reward)",
     {},
     {},
     ""},
    {"RV-RV",
     "3.7",
     R"(Reward RV-RV (PTG52 (Door-adjust) task)
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"OP-PR",
     "A.1 OP-PR",
     R"(Reward OP-PR (PTG31 (Drawer-open) task)
  if F-t > delta-collision, penalty
  if F-u > delta-collision, penalty
  if F+s < delta-zero AND S = goal-s,
    then reward)",
     {},
     {},
     "Printed 'penalty' without 'then' (accepted by the notation)."},
    {"PR-OP",
     "A.1 PR-OP",
     R"(Reward PR-OP (PTG33 (Drawer-close) task)
  if F-t > delta-collision, penalty
  if F-u > delta-collision, penalty
  if F-s > delta-zero, reward)",
     {},
     {},
     "Printed 'penalty' / 'reward' without 'then' (accepted by the notation)."},
    {"PR-NC",
     "A.2 PR-NC",
     R"(Reward PR-NC
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if S = goal-s AND F-t < delta-zero AND
     T = goal-t AND F-u < delta-zero AND
     U = goal-u, then reward)",
     {},
     {},
     ""},
    {"NC-PR",
     "A.2 NC-PR",
     R"(Reward NC-PR
  if NOT(AfterTransition):
    if |T - feature-t| > delta-gap,
      then penalty
    if |U - feature-u| > delta-gap,
      then penalty
  else:
    if F-t > delta-collision, then penalty
    if F-u > delta-collision, then penalty
    if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"PR-PC",
     "A.3 PR-PC",
     R"(Reward PR-PC
 if F-t > delta-collision, then penalty
 if F-u > delta-collision, then penalty
 if F-u < delta-zero, then penalty
 if S = goal-s AND F-t < delta-zero AND
    T = goal-t, then reward)",
     {},
     {},
     ""},
    {"PC-PR",
     "A.3 PC-PR",
     R"(Reward PC-PR
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if NOT(AfterTransition) AND
     |U - feature-u| > delta-gap,
    then penalty
  if AfterTransition AND
     F-u > delta-collision, then penalty
  if S = goal-s, then reward)",
     {},
     {"reward phase: derived after-transition, printed always"},
     "Flat notation: the penalties carry NOT(AfterTransition) / AfterTransition but the reward is "
     "printed ungated, unlike the other skills with B4/B9 (NC-PC-b, NC-TR, NC-PR, NC-OT, PC-OT-b, "
     "TR-OT-b) whose reward sits in the else: branch. The library follows the phase model of "
     "section 3.3 (goal after the transition)."},
    {"PR-TR",
     "A.4 PR-TR",
     R"(Reward PR-TR
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if S = goal-s AND F-t < delta-zero AND
     T = goal-t, then reward)",
     {},
     {},
     ""},
    {"TR-PR",
     "A.4 TR-PR",
     R"(Reward TR-PR
  if F-u > delta-collision, then penalty
  if NOT(AfterTransition) AND
     |T - feature-t| > delta-gap,
    then penalty
  if AfterTransition AND
     F-t > delta-collision, then penalty
  if S = goal-s, then reward)",
     {},
     {"reward phase: derived after-transition, printed always"},
     "Flat notation: the penalties carry NOT(AfterTransition) / AfterTransition but the reward is "
     "printed ungated, unlike the other skills with B4/B9 (NC-PC-b, NC-TR, NC-PR, NC-OT, PC-OT-b, "
     "TR-OT-b) whose reward sits in the else: branch. The library follows the phase model of "
     "section 3.3 (goal after the transition)."},
    {"PR-OT",
     "A.5 PR-OT",
     R"(Reward PR-OT
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"OT-PR",
     "A.5 OT-PR",
     R"(Reward OT-PR
  if F-t > delta-collision, then penalty
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"OT-NC",
     "A.6 OT-NC",
     R"(Reward OT-NC
  if F-u > delta-collision, then penalty
  if NOT(AfterTransition):
    if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty
  else:
    if S = goal-s AND F-t < delta-zero AND
       T = goal-t AND F-u < delta-zero AND
       U = goal-u, then reward)",
     {},
     {},
     ""},
    {"NC-OT",
     "A.6 NC-OT",
     R"(Reward NC-OT
  if NOT(AfterTransiton):
    if |T - feature-t| > delta-gap,
      then penalty
    if |U - feature-u| > delta-gap,
      then penalty
  else:
    if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty
    if F-u > delta-collision, then penalty
    if S = goal-s, then reward)",
     {{"AfterTransiton", "AfterTransition"}},
     {},
     "Typo 'AfterTransiton' in the printed summary."},
    {"OT-PC-a",
     "A.7 OT-PC-a",
     R"(Reward OT-PC-a
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if S = goal-s AND F-u < delta-zero AND
     U = goal-u, then reward)",
     {},
     {},
     ""},
    {"OT-PC-b",
     "A.7 OT-PC-b",
     R"(Reward OT-PC-b
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if NOT(AfterTransition):
      if F-t > delta-collision,
        then penalty
      if F-t < delta-zero, then penalty
  else:
    if S = goal-s AND F-t < delta-zero AND
       T = goal-t, then reward)",
     {},
     {},
     ""},
    {"PC-OT-a",
     "A.7 PC-OT-a",
     R"(Reward PC-OT-a
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if NOT(AfterTransition) AND
     |U - feature-u| > delta-gap,
    then penalty
  if AfterTransition AND
     F-u > delta-collision, then penalty
  if S = goal-s, then reward)",
     {},
     {"reward phase: derived after-transition, printed always"},
     "Flat notation: the penalties carry NOT(AfterTransition) / AfterTransition but the reward is "
     "printed ungated, unlike the other skills with B4/B9 (NC-PC-b, NC-TR, NC-PR, NC-OT, PC-OT-b, "
     "TR-OT-b) whose reward sits in the else: branch. The library follows the phase model of "
     "section 3.3 (goal after the transition)."},
    {"PC-OT-b",
     "A.7 PC-OT-b",
     R"(Reward PC-OT-b
  if F-u > delta-collision, then penalty
  if F-u < delta-zero, then penalty
  if NOT(AfterTransition):
    if |T- feature-t| > delt-gap,
      then penalty
  else:
    if F-t > delta-collision, then penalty
    if F-t < delta-zero, then penalty
    if S = goal-s, then reward)",
     {{"delt-gap", "delta-gap"}},
     {},
     "Typo 'delt-gap' in the printed summary."},
    {"OT-TR-a",
     "A.8 OT-TR-a",
     R"(Reward OT-TR-a
  if F-u > delta-collision, then penalty
  if F+s < delta-zero AND S = goal-s AND
     T = goal-t, then reward)",
     {},
     {},
     ""},
    {"OT-TR-b",
     "A.8 OT-TR-b",
     R"(Reward OT-TR-b
  if F-t > delta-collision, then penalty
  if NOT(AfterTransition):
    if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty
  else:
    if S = goal-s AND F-u < delta-zero AND
       U = goal-u, then reward)",
     {},
     {},
     ""},
    {"TR-OT-a",
     "A.8 TR-OT-a",
     R"(Reward TR-OT-a
  if F-u > delta-collision, then penalty
  if F-s > delta-zero AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"TR-OT-b",
     "A.8 TR-OT-b",
     R"(Reward TR-OT-b
  if F-t > delta-collision, then penalty
  if NOT(AfterTransition):
    if |U - feature-u| > delta-gap,
      then penalty
  else:
    if F-u > delta-collision, then penalty
    if F-u < delta-zero, then penalty
    if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"TR-TR",
     "App. B.1",
     R"(Reward TR-TR
  if F-u > delta-collision, then penalty
  if S = goal-s AND T = goal-t,
    then reward)",
     {},
     {},
     ""},
    {"OT1-OT1",
     "App. B.2 OT1-OT1",
     R"(Reward OT1-OT1
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if S = goal-s, then reward)",
     {},
     {},
     ""},
    {"OT1-OT2",
     "App. B.2 OT1-OT2",
     R"(Reward OT1-OT2
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if F-s > delta-zero, then reward)",
     {},
     {},
     ""},
    {"OT2-OT1",
     "App. B.2 OT2-OT1",
     R"(Reward OT2-OT1
  if F-t > delta-collision, then penalty
  if F-t < delta-zero, then penalty
  if F-u > delta-collision, then penalty
  if F+s < delta-zero AND S = goal-s,
    then reward)",
     {},
     {},
     ""},
};

TEST(Paper, EverySkillButPrPrHasAPrintedSummary) {
  std::vector<std::string> missing;
  for (const Skill& s : Skills()) {
    bool found = false;
    for (const PrintedSummary& p : kPrintedSummaries) found |= s.name == p.skill;
    if (!found) missing.push_back(s.name);
  }
  EXPECT_EQ(missing, std::vector<std::string>{"PR-PR"});
  EXPECT_EQ(kPrintedSummaries.size(), Skills().size() - 1);
}

TEST(Paper, DerivedRewardsMatchPrintedSummaries) {
  for (const PrintedSummary& p : kPrintedSummaries) {
    const std::string text = ApplyFixes(p.text, p.fixes, p.skill);
    EXPECT_NE(text.find(std::string("Reward ") + p.skill), std::string::npos) << p.skill;
    RewardSpec printed;
    try {
      printed = ParseReward(text);
    } catch (const InputError& e) {
      ADD_FAILURE() << p.skill << " (" << p.where << "): " << e.what();
      continue;
    }
    auto diff = Diff(SpecOf(CompileSkill(p.skill)), printed);
    EXPECT_EQ(diff, p.expected_diffs) << p.skill << " (" << p.where << "): " << p.note << "\n"
                                      << Lines(diff);
  }
}

TEST(Paper, RecordedTyposReallyBreakTheStrictNotation) {
  // A fix must be needed: without it the verbatim print does not parse.
  for (const PrintedSummary& p : kPrintedSummaries) {
    bool has_typo = false;
    for (const Fix& f : p.fixes) has_typo |= std::string(f.typo) != "";
    if (has_typo) {
      EXPECT_THROW(ParseReward(p.text), InputError) << p.skill;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Section 4.3: the control rules printed for the implemented skill agents.
struct PrintedControlRule {
  std::vector<const char*> skills;
  const char* where;
  const char* text;
  std::vector<Fix> fixes;
  bool penalties_only;  // "control rule without the termination condition"
};

const std::vector<PrintedControlRule> kControlRules = {
    // 4.3.1 prints "goal-S" and "goal-U" in the Pick (PC-NC-a) rule.
    {{"PC-NC-a"},
     "4.3.1",
     R"(if F+s < delta-zero AND S = goal-S AND
   T = goal-t AND U = goal-U, then reward)",
     {{"goal-S", "goal-s"}, {"goal-U", "goal-u"}},
     false},
    // 4.3.1 prints "goal-U" in the Place (NC-PC-a) rule.
    {{"NC-PC-a"},
     "4.3.1",
     R"(if F-s > delta-zero AND T = goal-t AND
   U = goal-U, then reward)",
     {{"goal-U", "goal-u"}},
     false},
    {{"OP-PR", "PR-PR", "PR-OP"},
     "4.3.2",
     R"(if F-t > delta-collision, then penalty
if F-u > delta-collision, then penalty)",
     {},
     true},
    {{"OR-RV", "RV-OR", "RV-RV"},
     "4.3.3",
     R"(if F-t > delta-collision, then penalty
if F-u > delta-collision, then penalty)",
     {},
     true},
    {{"PC1-PC1"},
     "4.3.4",
     R"(if F-u > delta-collision, then penalty
if F-u < delta-zero, then penalty
if S = goal-s AND T = goal-t, then reward)",
     {},
     false},
};

TEST(Paper, ControlRulesOfSection43MatchDerivedPrograms) {
  for (const PrintedControlRule& c : kControlRules) {
    for (const char* name : c.skills) {
      RewardSpec printed = ParseReward(ApplyFixes(c.text, c.fixes, name));
      RewardSpec derived = SpecOf(CompileSkill(name));
      if (c.penalties_only) {
        // The shared penalty part; each skill adds its own termination (section 4.3.2).
        derived.reward.clear();
        derived.reward_phase = Phase::kAlways;
      }
      auto diff = Diff(derived, printed);
      EXPECT_TRUE(diff.empty()) << name << " (" << c.where << "):\n" << Lines(diff);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The rule each direction uses, as the prose names it ("A3 can be applied", "B8 is applicable")
// with T/U as in the printed summary. RV-OR and RV-RV ("a similar consideration yields") and
// PR-PR are not spelled out in the paper.
struct NamedRules {
  const char* skill;
  const char* s;
  const char* t;
  const char* u;
};

const std::vector<NamedRules> kNamedRules = {
    {"PC-NC-a", "A3", "B1", "B1"}, {"PC-NC-b", "A1", "B1", "B5"}, {"NC-PC-a", "A2", "B1", "B1"},
    {"NC-PC-b", "A1", "B1", "B4"}, {"TR-NC", "A1", "B1", "B8"},   {"NC-TR", "A1", "B1", "B9"},
    {"TR-PC", "A1", "B1", "B7"},   {"PC-TR", "A1", "B1", "B6"},   {"PR-NC", "A1", "B8", "B8"},
    {"NC-PR", "A1", "B9", "B9"},   {"PR-PC", "A1", "B8", "B7"},   {"PC-PR", "A1", "B6", "B9"},
    {"PR-TR", "A1", "B8", "B3"},   {"TR-PR", "A1", "B9", "B3"},   {"PR-OT", "A1", "B3", "B7"},
    {"OT-PR", "A1", "B3", "B6"},   {"OP-PR", "A3", "B3", "B3"},   {"PR-OP", "A2", "B3", "B3"},
    {"OT-NC", "A1", "B5", "B8"},   {"NC-OT", "A1", "B4", "B9"},   {"OT-PC-a", "A1", "B2", "B8"},
    {"OT-PC-b", "A1", "B5", "B7"}, {"PC-OT-a", "A1", "B2", "B9"}, {"PC-OT-b", "A1", "B4", "B6"},
    {"OT-TR-a", "A3", "B1", "B3"}, {"OT-TR-b", "A1", "B3", "B5"}, {"TR-OT-a", "A2", "B1", "B3"},
    {"TR-OT-b", "A1", "B3", "B4"}, {"NC-NC", "A1", "B1", "B1"},   {"PC1-PC1", "A1", "B1", "B2"},
    {"PC1-PC2", "A2", "B1", "B2"}, {"PC2-PC1", "A3", "B1", "B2"}, {"PC2-PC2", "A1", "B2", "B2"},
    {"PC2-PCN", "A2", "B2", "B2"}, {"PCN-PC2", "A3", "B2", "B2"}, {"TR-TR", "A1", "B1", "B3"},
    {"OT1-OT1", "A1", "B2", "B3"}, {"OT1-OT2", "A2", "B2", "B3"}, {"OT2-OT1", "A3", "B2", "B3"},
    {"OR-RV", "A3", "B3", "B3"},
};

TEST(Paper, RulesNamedInTheTextMatchDerivedRules) {
  EXPECT_EQ(kNamedRules.size(), Skills().size() - 3);
  for (const NamedRules& n : kNamedRules) {
    const Skill& s = FindSkill(n.skill);
    EXPECT_EQ(RuleName(s.rule(Axis::kS).id), n.s) << n.skill;
    EXPECT_EQ(RuleName(s.rule(Axis::kT).id), n.t) << n.skill;
    EXPECT_EQ(RuleName(s.rule(Axis::kU).id), n.u) << n.skill;
  }
}

// ---------------------------------------------------------------------------------------------
// Every "(M=., D=., C=.)" printed in the text, against Table "DOF distribution". In the text PC
// and OT stand for PC1 and OT1 (section 3.6.2: interstate transitions occur from/to PC1).
struct PrintedCounts {
  const char* state;
  DofCounts dof;
  const char* where;
  bool known_discrepancy = false;
};

const std::vector<PrintedCounts> kPrintedCounts = {
    {"PC", {2, 1, 0}, "PC-NC and NC-PC"},
    {"NC", {3, 0, 0}, "PC-NC and NC-PC"},
    {"TR", {2, 0, 1}, "TR-NC"},
    {"NC", {3, 0, 0}, "TR-NC"},
    // 3.4.2 TR-NC: "it could transit to NC (M=3, D=0, C=0) or PC (M=2, D=0, C=1)": PC1 is
    // (M=2, D=1, C=0) in Table "DOF distribution" (and everywhere else); (2, 0, 1) is TR.
    {"PC", {2, 0, 1}, "TR-NC", true},
    {"NC", {3, 0, 0}, "NC-TR"},
    {"TR", {2, 0, 1}, "NC-TR"},
    {"PC", {2, 1, 0}, "PC-TR"},
    {"TR", {2, 0, 1}, "PC-TR"},
    {"PR", {1, 0, 2}, "PR-NC and NC-PR"},
    {"NC", {3, 0, 0}, "PR-NC and NC-PR"},
    {"PR", {1, 0, 2}, "PR-PC and PC-PR"},
    {"PC", {2, 1, 0}, "PR-PC and PC-PR"},
    {"PR", {1, 0, 2}, "PR-TR and TR-PR"},
    {"TR", {2, 0, 1}, "PR-TR and TR-PR"},
    {"PR", {1, 0, 2}, "PR-OT and OT-PR"},
    {"OT", {1, 1, 1}, "PR-OT and OT-PR"},
    {"OP", {0, 1, 2}, "OP-PR and PR-OP"},
    {"PR", {1, 0, 2}, "OP-PR and PR-OP"},
    {"OT", {1, 1, 1}, "OT-NC and NC-OT"},
    {"NC", {3, 0, 0}, "OT-NC and NC-OT"},
    {"OT", {1, 1, 1}, "OT-PC and PC-OT"},
    {"PC", {2, 1, 0}, "OT-PC and PC-OT"},
    {"OT", {1, 1, 1}, "OT-TR and TR-OT"},
    {"TR", {2, 0, 1}, "OT-TR and TR-OT"},
    {"NC", {3, 0, 0}, "NC-NC"},
    {"PC1", {2, 1, 0}, "PC-PC"},
    {"PC2", {1, 2, 0}, "PC-PC"},
    {"PCN", {0, 3, 0}, "PC-PC"},
    {"PC1", {2, 1, 0}, "PC1-PC1"},
    {"PC1", {2, 1, 0}, "PC1-PC2"},
    {"PC2", {1, 2, 0}, "PC1-PC2"},
    {"PC2", {1, 2, 0}, "PC2-PC2"},
    {"PC2", {1, 2, 0}, "PC2-PCN"},
    {"PCN", {0, 3, 0}, "PC2-PCN"},
    {"PCN", {0, 3, 0}, "PCN-PC2"},
    {"TR", {2, 0, 1}, "TR-TR"},
    {"OT1", {1, 1, 1}, "OT-OT"},
    {"OT2", {0, 2, 1}, "OT-OT"},
    {"OR", {0, 1, 2}, "Rotational skills"},
    {"RV", {1, 0, 2}, "Rotational skills"},
    {"OP", {0, 1, 2}, "OP-PR"},
    {"PR", {1, 0, 2}, "PR-OP"},
    {"OP", {0, 1, 2}, "PR-OP"},
    {"PR", {1, 0, 2}, "PR-NC"},
    {"NC", {3, 0, 0}, "PR-NC"},
    {"NC", {3, 0, 0}, "NC-PR"},
    {"PR", {1, 0, 2}, "NC-PR"},
    {"PR", {1, 0, 2}, "PR-PC"},
    {"PC", {2, 1, 0}, "PR-PC"},
    {"PC", {2, 1, 0}, "PC-PR"},
    {"PR", {1, 0, 2}, "PC-PR"},
    {"PR", {1, 0, 2}, "PR-TR"},
    {"TR", {2, 0, 1}, "PR-TR"},
    {"TR", {2, 0, 1}, "TR-PR"},
    {"PR", {1, 0, 2}, "TR-PR"},
    {"PR", {1, 0, 2}, "PR-OT"},
    {"OT", {1, 1, 1}, "PR-OT"},
    {"OT", {1, 1, 1}, "OT-PR"},
    {"PR", {1, 0, 2}, "OT-PR"},
    {"OT", {1, 1, 1}, "OT-NC"},
    {"NC", {3, 0, 0}, "OT-NC"},
    {"PC", {2, 1, 0}, "PC-OT-a: the detachment surface remains in contact"},
    {"OT", {1, 1, 1}, "PC-OT-a: the detachment surface remains in contact"},
    {"TR", {2, 0, 1}, "TR-OT-a motion toward the detachment surface"},
    {"OT", {1, 1, 1}, "TR-OT-a motion toward the detachment surface"},
    {"OT1", {1, 1, 1}, "OT1-OT2"},
    {"OT2", {0, 2, 1}, "OT1-OT2"},
    {"OT2", {0, 2, 1}, "OT2-OT1"},
    {"OT1", {1, 1, 1}, "OT2-OT1"},
};

TEST(Paper, CountsPrintedInTheTextMatchTheTable) {
  int discrepancies = 0;
  for (const PrintedCounts& p : kPrintedCounts) {
    std::string name = p.state;
    if (name == "PC") name = "PC1";
    if (name == "OT") name = "OT1";
    const bool match = FindState(name).dof == p.dof;
    EXPECT_EQ(match, !p.known_discrepancy) << p.state << " in " << p.where;
    discrepancies += p.known_discrepancy;
  }
  EXPECT_EQ(discrepancies, 1);
}

// ---------------------------------------------------------------------------------------------
// Section 4.1: the current library, with its PTG/STG names.
TEST(Paper, CurrentLibraryOfSection41) {
  const std::vector<std::pair<const char*, std::vector<const char*>>> listed = {
      {"PC-NC-a", {"PTG11", "Pick"}},        {"NC-NC", {"PTG12", "Bring"}},
      {"NC-PC-a", {"PTG13", "Place"}},       {"OP-PR", {"PTG31", "Drawer-open"}},
      {"PR-PR", {"PTG32", "Drawer-adjust"}}, {"PR-OP", {"PTG33", "Drawer-close"}},
      {"OR-RV", {"PTG51", "Door-open"}},     {"RV-RV", {"PTG52", "Door-adjust"}},
      {"RV-OR", {"PTG53", "Door-close"}},    {"PC1-PC1", {"STG2", "Wipe"}},
  };
  int current = 0;
  for (const Skill& s : Skills()) current += s.in_current_library;
  EXPECT_EQ(current, static_cast<int>(listed.size()));
  for (const auto& [name, aliases] : listed) {
    EXPECT_TRUE(FindSkill(name).in_current_library) << name;
    for (const char* a : aliases) EXPECT_EQ(FindSkill(a).name, name) << a;
  }
}

// Section 4.3: Pick, Bring and Place need no RL; the drawer, door and wipe agents do, and the
// drawer / door terminal variants reuse the PR-PR / RV-RV policies.
TEST(Paper, Section43NeedsAndPolicyReuse) {
  for (const char* n : {"PC-NC-a", "NC-NC", "NC-PC-a"}) EXPECT_FALSE(FindSkill(n).needs_rl) << n;
  for (const char* n : {"OP-PR", "PR-PR", "PR-OP", "OR-RV", "RV-RV", "RV-OR", "PC1-PC1"}) {
    EXPECT_TRUE(FindSkill(n).needs_rl) << n;
  }
  EXPECT_EQ(FindSkill("OP-PR").policy_skill, "PR-PR");
  EXPECT_EQ(FindSkill("PR-OP").policy_skill, "PR-PR");
  EXPECT_EQ(FindSkill("PR-PR").policy_skill, "PR-PR");
  EXPECT_EQ(FindSkill("OR-RV").policy_skill, "RV-RV");
  EXPECT_EQ(FindSkill("RV-OR").policy_skill, "RV-RV");
  EXPECT_EQ(FindSkill("PC1-PC1").policy_skill, "PC1-PC1");
  // The place agent is "almost the same as the PC-NC-a skill agent except for the termination".
  EXPECT_EQ(FindSkill("NC-PC-a").policy_skill, FindSkill("PC-NC-a").policy_skill);
}

}  // namespace
}  // namespace sa::skills
