// The paper's pseudo-code notation for rules and reward functions (sections 3.3-3.7):
// formatting a program or rule the way the paper prints it, parsing printed text back, and a
// canonical order-free form to compare the two rule by rule. Load-time / report code (allocates).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "skills/reward.h"
#include "skills/taxonomy.h"

namespace sa::skills {

/// Canonical form of a reward function: the set of penalties with their phase, the set of
/// reward atoms (AND) and the phase the reward is evaluated in. Sorted, duplicates removed.
struct RewardSpec {
  std::vector<PenaltyTerm> penalties;
  std::vector<Atom> reward;
  Phase reward_phase = Phase::kAlways;
};

/// The canonical form of a compiled program.
RewardSpec SpecOf(const RewardProgram& program);

/// The canonical form of one rule applied to `axis` (S for A rules; T or U for B rules).
RewardSpec SpecOf(const Rule& rule, Axis axis);

/// Parses printed pseudo-code such as
///   Reward NC-PC-b
///     if NOT(AfterTransition):
///       if |U - feature-u| > delta-gap, then penalty
///     else:
///       if F-u > delta-collision, then penalty
///       if S = goal-s AND T = goal-t, then reward
/// Also accepts the flat form "if NOT(AfterTransition) AND <cond>, then penalty", a leading
/// rule label ("B5:"), "and" for AND, and a missing "then". Anything else (e.g. the typo
/// "delta-collisoin") is an sa::InputError naming the line.
RewardSpec ParseReward(std::string_view text);

/// Differences, one line each ("penalty only in printed: [after] F-u > delta-collision",
/// "reward phase: derived after-transition, printed always"); empty when equal.
std::vector<std::string> Diff(const RewardSpec& derived, const RewardSpec& printed);

/// "F-t > delta-collision".
std::string AtomText(Atom atom);

/// "always", "before-transition", "after-transition".
std::string_view PhaseName(Phase phase);

/// The program in the paper's notation (one statement per line, each prefixed by `indent`),
/// e.g. for OR-RV:
///   if F-t > delta-collision, then penalty
///   if F-u > delta-collision, then penalty
///   if F+s < delta-zero AND S = goal-s, then reward
std::string FormatProgram(const RewardProgram& program, std::string_view indent = "");

/// One rule on one axis in the paper's notation, e.g. "if F-u > delta-collision, then penalty".
std::string FormatRule(const Rule& rule, Axis axis, std::string_view indent = "");

}  // namespace sa::skills
